#include "model/document_edits.h"

#include <algorithm>
#include <cassert>
#include <functional>
#include <optional>
#include <utility>

#include "campath/document_check.h"
#include "model/demo_scene.h"
#include "model/edit_description.h"
#include "model/keyframe_capture.h"
#include "model/path_insertion.h"
#include "model/user_scene.h"

namespace app {

campath::Diagnostics editorWarnings(const campath::Document& document) {
    campath::Diagnostics out;
    const auto& keys = document.keyframes.keys();
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const campath::Keyframe& k = keys[i];
        if (k.position != k.lookAt) continue;
        const bool empty = k.position == glm::dvec3(0.0) && k.velocity == 0.0 && k.tangentLength == 0.0;
        out.push_back(campath::Diagnostic::atKeyframe(
            campath::Diagnostic::Severity::Warning, campath::Diagnostic::Code::Invalid, i, "",
            empty ? "is empty (all zero, at the origin): set its pose with Ctrl+U or in the sheet"
                  : "looks at its own position (no view direction): set its look-at"));
    }
    return out;
}

namespace {

void refreshDiagnostics(EditorState& s) {
    // The CLI's judgement (errors: the CLI refuses the file), then the editor's own warnings.
    s.diagnosticsStale = false;
    s.diagnostics = campath::checkDocument(s.document, s.path);
    const campath::Diagnostics editor = editorWarnings(s.document);
    s.diagnostics.insert(s.diagnostics.end(), editor.begin(), editor.end());
    s.keyProblems.assign(s.document.keyframes.size(), KeyProblem::None);
    for (const campath::Diagnostic& d : s.diagnostics) {
        if (s.keyProblems.empty()) continue;
        const KeyProblem p = d.severity == campath::Diagnostic::Severity::Error ? KeyProblem::Error : KeyProblem::Warning;
        if (!d.segment) {
            if (d.keyframe && *d.keyframe < s.keyProblems.size() && s.keyProblems[*d.keyframe] < p)
                s.keyProblems[*d.keyframe] = p;
            continue;
        }
        const std::size_t i = *d.segment;
        // Both keys of segment i; a closed loop's closing segment ends at key 0.
        for (std::size_t k : {i, (i + 1) % s.keyProblems.size()})
            if (k < s.keyProblems.size() && s.keyProblems[k] < p) s.keyProblems[k] = p;
    }
}

// After s.path was baked anew from s.document (rebuildPath, or a path baked elsewhere): the
// selection fits the keys, every key is new to the renderer, the diagnostics are fresh.
void pathReplaced(EditorState& s) {
    s.selection.clampTo(s.document.keyframes.size());
    s.pathRevision.markAll(s.document.keyframes.size());
    refreshDiagnostics(s);
}

std::string keyName(std::size_t i) { return "key " + std::to_string(i + 1); }

// After an edit that changes the key count or order: only the current key is selected.
void selectCurrentOnly(EditorState& s) {
    if (s.document.keyframes.empty()) s.selection.clear();
    else s.selection.selectOnly(s.document.keyframes.current());
}

// A discrete edit (insert, delete): records one undo step named `label`, applies `edit`,
// rebakes. Returns whether the document changed.
bool applyEdit(EditorState& s, const std::string& label, const std::function<void(campath::Document&)>& edit) {
    const campath::Document before = s.document;
    edit(s.document);
    if (s.document == before) return false;
    s.history.record(before, label);
    rebuildPath(s);
    return true;
}

// After a change made by setKeyframe or setPathSettings: part of the running widget edit, or an
// undo step of its own from `before`.
void noteChange(EditorState& s, const std::optional<campath::Document>& before) {
    if (s.editBefore) s.editChanged = true;
    else if (before) s.history.record(*before, describeChange(*before, s.document));
}

}  // namespace

namespace {

// The shared part of both replaceDocument overloads: `baked` is the path of `document`, or
// nullopt to bake it here.
void installDocument(EditorState& s, campath::Document document, std::optional<campath::CameraPath> baked,
                     const std::string& filePath) {
    s.document = std::move(document);
    s.filePath = filePath;
    watchFile(s.disk, filePath);
    s.history.clear();
    s.savedRevision = s.history.revision();
    s.editBefore.reset();
    s.editChanged = false;
    s.handleDrag = {};
    s.playback.time = 0.0;
    s.playback.playing = false;
    if (baked) {
        // An invariant of the caller (loadAndBake bakes exactly this document), not user input.
        assert(baked->keyframeCount() == s.document.keyframes.size());
        s.path = std::move(*baked);
        pathReplaced(s);
    } else {
        rebuildPath(s);
    }
    selectCurrentOnly(s);
}

}  // namespace

void replaceDocument(EditorState& s, campath::Document document, const std::string& filePath) {
    installDocument(s, std::move(document), std::nullopt, filePath);
}

void replaceDocument(EditorState& s, campath::Document document, campath::CameraPath baked, const std::string& filePath) {
    installDocument(s, std::move(document), std::move(baked), filePath);
}

void restoreDocument(EditorState& s, campath::Document document, const std::string& filePath) {
    replaceDocument(s, std::move(document), filePath);
    // Revision 0 is never a live revision (UndoHistory starts at 1), so this counts as unsaved.
    s.savedRevision = 0;
}

void importDocument(EditorState& s, campath::Document document) {
    if (s.editBefore) endWidgetEdit(s);
    s.history.record(s.document);
    s.document = std::move(document);
    // A new document: never saved over the file that was open.
    s.filePath.clear();
    watchFile(s.disk, s.filePath);
    s.handleDrag = {};
    s.playback.time = 0.0;
    s.playback.playing = false;
    rebuildPath(s);
    selectCurrentOnly(s);
}

void rebuildPath(EditorState& s) {
    s.path.rebuild(s.document);
    pathReplaced(s);
}

void beginWidgetEdit(EditorState& s) {
    s.editBefore = s.document;
    s.editChanged = false;
}

void refreshStaleDiagnostics(EditorState& s) {
    if (s.diagnosticsStale) refreshDiagnostics(s);
}

void endWidgetEdit(EditorState& s) {
    refreshStaleDiagnostics(s);
    if (s.editBefore && s.editChanged && !(*s.editBefore == s.document))
        s.history.record(*s.editBefore, describeChange(*s.editBefore, s.document));
    s.editBefore.reset();
    s.editChanged = false;
}

void setKeyframe(EditorState& s, std::size_t index, const campath::Keyframe& key) {
    if (index >= s.document.keyframes.size() || s.document.keyframes[index] == key) return;
    std::optional<campath::Document> before;
    if (!s.editBefore) before = s.document;
    const KeyChange change = classifyKeyChange(s.document.keyframes[index], key);
    s.document.keyframes.set(index, key);
    if (s.path.keyframeCount() == s.document.keyframes.size() && s.path.settings() == s.document.settings) {
        s.path.updateKeyframe(s.document, index);
        s.pathRevision.markKey(index, change);
    } else {
        s.path.rebuild(s.document);
        s.pathRevision.markAll(s.document.keyframes.size());
    }
    if (s.editBefore && s.document.keyframes.size() > kLiveDiagnosticsUpTo) s.diagnosticsStale = true;
    else refreshDiagnostics(s);
    noteChange(s, before);
}

void setKeyframes(EditorState& s, std::span<const std::size_t> indices, std::span<const campath::Keyframe> keys) {
    const std::size_t n = s.document.keyframes.size();
    const std::size_t count = std::min(indices.size(), keys.size());
    std::optional<campath::Document> before;
    std::vector<std::size_t> changed;
    std::vector<KeyChange> changes;  // parallel to changed
    changed.reserve(count);
    changes.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t k = indices[i];
        if (k >= n || s.document.keyframes[k] == keys[i]) continue;
        if (!s.editBefore && !before) before = s.document;
        changes.push_back(classifyKeyChange(s.document.keyframes[k], keys[i]));
        s.document.keyframes.set(k, keys[i]);
        changed.push_back(k);
    }
    if (changed.empty()) return;
    const bool sameShape = s.path.keyframeCount() == n && s.path.settings() == s.document.settings;
    // Each key update re-bakes the (at most 4) segments that read it; past a quarter of the keys
    // one whole re-bake is cheaper.
    if (sameShape && changed.size() * 4 <= n) {
        for (std::size_t i = 0; i < changed.size(); ++i) {
            s.path.updateKeyframe(s.document, changed[i]);
            s.pathRevision.markKey(changed[i], changes[i]);
        }
    } else {
        s.path.rebuild(s.document);
        s.pathRevision.markAll(n);
    }
    if (s.editBefore && n > kLiveDiagnosticsUpTo) s.diagnosticsStale = true;
    else refreshDiagnostics(s);
    noteChange(s, before);
}

void setPathSettings(EditorState& s, const campath::PathSettings& settings) {
    if (s.document.settings == settings) return;
    std::optional<campath::Document> before;
    if (!s.editBefore) before = s.document;
    s.document.settings = settings;
    rebuildPath(s);
    noteChange(s, before);
}

void requestAxesFit(EditorState& s) {
    s.timeline.fitRequested = true;
    s.velocityView.fitRequested = true;
}

void replaceKeyframes(EditorState& s, std::vector<campath::Keyframe> keys, const campath::PathSettings& settings,
                      const std::string& label) {
    const bool changed = applyEdit(s, label, [&](campath::Document& d) {
        d.keyframes = campath::KeyframeList(std::move(keys));
        d.settings = settings;
    });
    selectCurrentOnly(s);
    if (changed) requestAxesFit(s);
}

bool replaceKeyframeList(EditorState& s, campath::KeyframeList keys, const std::string& label,
                         std::vector<std::size_t> selected) {
    if (s.editBefore) endWidgetEdit(s);
    const double before = s.path.duration();
    const bool changed = applyEdit(s, label, [&](campath::Document& d) { d.keyframes = std::move(keys); });
    // The path's end was in view and now runs past it (a paste, a duplicate): fit the axes to show
    // the new keys. A zoomed-in view (the end out of view already) is kept.
    if (changed && before <= s.timeline.t1 && s.path.duration() > s.timeline.t1) requestAxesFit(s);
    const std::size_t n = s.document.keyframes.size();
    std::erase_if(selected, [n](std::size_t i) { return i >= n; });
    s.selection.assign(std::move(selected));
    if (s.selection.empty()) selectCurrentOnly(s);
    return changed;
}

void insertEmptyKeyframe(EditorState& s) {
    const std::size_t index = s.document.keyframes.empty() ? 0 : s.document.keyframes.current() + 1;
    applyEdit(s, "insert empty " + keyName(index), [](campath::Document& d) { d.keyframes.insertEmpty(); });
    selectCurrentOnly(s);
    s.statusMessage = "inserted empty " + keyName(index) + " at the origin: set its pose (Ctrl+U) before using it";
}

bool insertKeyframeOnPath(EditorState& s) {
    const auto insertion = keyframeOnPath(s.document, s.path);
    if (!insertion) {
        s.statusMessage = "Insert needs two keys (a segment to split): add keys with Ctrl+N";
        return false;
    }
    applyEdit(s, "insert " + keyName(insertion->index), [&](campath::Document& d) {
        d.keyframes.set(insertion->segment, insertion->before);
        d.keyframes.insertAt(insertion->index, insertion->key);
    });
    selectCurrentOnly(s);
    s.statusMessage = "inserted " + keyName(insertion->index) + " halfway (in time) between " +
                      keyName(insertion->segment) + " and " +
                      keyName(insertion->index < s.document.keyframes.size() - 1 ? insertion->index + 1 : 0);
    return true;
}

void deleteCurrentKeyframe(EditorState& s) {
    if (s.document.keyframes.empty()) {
        s.statusMessage = "no keyframe to delete";
        return;
    }
    const std::size_t index = s.document.keyframes.current();
    applyEdit(s, "delete " + keyName(index), [](campath::Document& d) { d.keyframes.removeCurrent(); });
    s.selection.onErased(index);
    if (s.selection.empty()) selectCurrentOnly(s);
    s.statusMessage = "deleted " + keyName(index);
}

void setSceneReference(EditorState& s, const std::optional<campath::SceneReference>& scene) {
    s.userScene.overridePath.clear();
    applyEdit(s, scene ? "scene " + scene->file : std::string("use the test scene"), [&](campath::Document& d) { d.scene = scene; });
    s.statusMessage = scene ? "scene: " + scene->file : "using the test scene";
}

std::optional<double> focusDistance(const EditorState& s) {
    return castSceneRay(s, s.camera.position, cameraForward(s.camera));
}

bool insertKeyframeFromView(EditorState& s) {
    const campath::KeyframeList& keys = s.document.keyframes;
    const campath::Keyframe* current = keys.empty() ? nullptr : &keys[keys.current()];
    const glm::dvec3 forward = cameraForward(s.camera);
    if (current && hasSamePose(*current, s.camera.position, forward)) {
        s.statusMessage = "not inserted: the view is " + keyName(keys.current()) +
                          "'s pose (fly or turn first; Ctrl+U updates a key)";
        return false;
    }
    const campath::Keyframe k = captureKeyframe(s.camera.position, forward, focusDistance(s), current);
    const std::size_t index = keys.empty() ? 0 : keys.current() + 1;
    applyEdit(s, "insert " + keyName(index), [&](campath::Document& d) { d.keyframes.insert(k); });
    selectCurrentOnly(s);
    s.statusMessage = "inserted " + keyName(index) + " from the view";
    return true;
}

void updateKeyframeFromView(EditorState& s) {
    const campath::KeyframeList& keys = s.document.keyframes;
    if (keys.empty()) return;
    const std::size_t i = keys.current();
    const campath::Keyframe captured =
        captureKeyframe(s.camera.position, cameraForward(s.camera), focusDistance(s), &keys[i]);
    campath::Keyframe k = keys[i];
    k.position = captured.position;
    k.lookAt = captured.lookAt;
    setKeyframe(s, i, k);
    s.statusMessage = "updated " + keyName(i) + " from the view";
}

// After an undo or redo that changed the path's duration from `before`: the axes refit when the
// path's end was in the timeline's view and now runs past it (as after a paste), or when the path
// now fills less than a quarter of the view that showed all of it (undoing a New orbit of 120 s
// back to 10 s). A zoomed-in view (the end out of view before) is kept.
void refitAfterHistoryStep(EditorState& s, double before) {
    const double after = s.path.duration();
    if (after == before) return;
    const TimelineView& v = s.timeline;
    const bool endWasInView = before <= v.t1;
    const bool runsPast = after > v.t1;
    const bool leftMostlyEmpty = v.t0 <= 0.0 && after < 0.25 * (v.t1 - v.t0);
    if (endWasInView && (runsPast || leftMostlyEmpty)) requestAxesFit(s);
}

bool undoEdit(EditorState& s) {
    if (s.editBefore) endWidgetEdit(s);
    const std::string label = s.history.undoLabel();
    const std::size_t countBefore = s.document.keyframes.size();
    const double durationBefore = s.path.duration();
    if (!s.history.undo(s.document)) {
        s.statusMessage = "nothing to undo";
        return false;
    }
    rebuildPath(s);
    // The same keys (a value edit): the selection still means them; else select the current key.
    if (s.document.keyframes.size() != countBefore) selectCurrentOnly(s);
    refitAfterHistoryStep(s, durationBefore);
    s.statusMessage = "undid \"" + label + "\"";
    return true;
}

bool redoEdit(EditorState& s) {
    if (s.editBefore) endWidgetEdit(s);
    const std::string label = s.history.redoLabel();
    const std::size_t countBefore = s.document.keyframes.size();
    const double durationBefore = s.path.duration();
    if (!s.history.redo(s.document)) {
        s.statusMessage = "nothing to redo";
        return false;
    }
    rebuildPath(s);
    // The same keys (a value edit): the selection still means them; else select the current key.
    if (s.document.keyframes.size() != countBefore) selectCurrentOnly(s);
    refitAfterHistoryStep(s, durationBefore);
    s.statusMessage = "redid \"" + label + "\"";
    return true;
}

void selectKeyframe(EditorState& s, std::size_t index) {
    if (!s.document.keyframes.setCurrent(index)) return;
    s.selection.selectOnly(index);
}

void clickKeyframe(EditorState& s, std::size_t index, SelectClick kind) {
    if (index >= s.document.keyframes.size()) return;
    s.selection.click(index, kind);
    if (kind != SelectClick::Toggle || s.selection.contains(index)) s.document.keyframes.setCurrent(index);
}

void selectKeyframes(EditorState& s, std::vector<std::size_t> indices, bool add) {
    const std::size_t n = s.document.keyframes.size();
    std::erase_if(indices, [n](std::size_t i) { return i >= n; });
    if (add) indices.insert(indices.end(), s.selection.indices().begin(), s.selection.indices().end());
    s.selection.assign(std::move(indices));
    if (!s.selection.empty() && !s.selection.contains(s.document.keyframes.current()))
        s.document.keyframes.setCurrent(s.selection.indices().front());
}

std::vector<std::size_t> selectionTargets(const EditorState& s) {
    if (!s.selection.empty()) return s.selection.indices();
    if (s.document.keyframes.empty()) return {};
    return {s.document.keyframes.current()};
}

void stepSelection(EditorState& s, KeyStep step) {
    campath::KeyframeList& keys = s.document.keyframes;
    switch (step) {
        case KeyStep::First: keys.first(); break;
        case KeyStep::Previous: keys.previous(); break;
        case KeyStep::Next: keys.next(); break;
        case KeyStep::Last: keys.last(); break;
    }
    if (!keys.empty()) s.selection.selectOnly(keys.current());
}

void markSaved(EditorState& s, const std::string& filePath) {
    s.filePath = filePath;
    s.savedRevision = s.history.revision();
}

}  // namespace app

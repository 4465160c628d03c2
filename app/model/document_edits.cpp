#include "model/document_edits.h"

#include <functional>
#include <utility>

#include "model/keyframe_capture.h"
#include "model/demo_scene.h"

namespace app {
namespace {

void refreshDiagnostics(EditorState& s) {
    s.diagnostics = s.path.diagnostics();
    s.keyProblems.assign(s.document.keyframes.size(), KeyProblem::None);
    for (const campath::Diagnostic& d : s.diagnostics) {
        if (!d.segment || s.keyProblems.empty()) continue;
        const std::size_t i = *d.segment;
        const KeyProblem p = d.severity == campath::Diagnostic::Severity::Error ? KeyProblem::Error : KeyProblem::Warning;
        // Both keys of segment i; a closed loop's closing segment ends at key 0.
        for (std::size_t k : {i, (i + 1) % s.keyProblems.size()})
            if (k < s.keyProblems.size() && s.keyProblems[k] < p) s.keyProblems[k] = p;
    }
}

// A discrete edit (insert, delete): records one undo step, applies `edit`, rebakes.
void applyEdit(EditorState& s, const std::function<void(campath::Document&)>& edit) {
    const campath::Document before = s.document;
    edit(s.document);
    if (s.document == before) return;
    s.history.record(before);
    rebuildPath(s);
}

// After a change made by setKeyframe or setPathSettings: part of the running widget edit, or an
// undo step of its own from `before`.
void noteChange(EditorState& s, const std::optional<campath::Document>& before) {
    if (s.editBefore) s.editChanged = true;
    else if (before) s.history.record(*before);
}

}  // namespace

void replaceDocument(EditorState& s, campath::Document document, const std::string& filePath) {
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
    rebuildPath(s);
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
}

void rebuildPath(EditorState& s) {
    s.path.rebuild(s.document);
    s.pathRevision.markAll(s.document.keyframes.size());
    refreshDiagnostics(s);
}

void beginWidgetEdit(EditorState& s) {
    s.editBefore = s.document;
    s.editChanged = false;
}

void endWidgetEdit(EditorState& s) {
    if (s.editBefore && s.editChanged && !(*s.editBefore == s.document)) s.history.record(*s.editBefore);
    s.editBefore.reset();
    s.editChanged = false;
}

void setKeyframe(EditorState& s, std::size_t index, const campath::Keyframe& key) {
    if (index >= s.document.keyframes.size() || s.document.keyframes[index] == key) return;
    std::optional<campath::Document> before;
    if (!s.editBefore) before = s.document;
    s.document.keyframes.set(index, key);
    if (s.path.keyframeCount() == s.document.keyframes.size() && s.path.settings() == s.document.settings) {
        s.path.updateKeyframe(s.document, index);
        s.pathRevision.markKey(index);
    } else {
        s.path.rebuild(s.document);
        s.pathRevision.markAll(s.document.keyframes.size());
    }
    refreshDiagnostics(s);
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

void insertEmptyKeyframe(EditorState& s) {
    applyEdit(s, [](campath::Document& d) { d.keyframes.insertEmpty(); });
}

void deleteCurrentKeyframe(EditorState& s) {
    applyEdit(s, [](campath::Document& d) { d.keyframes.removeCurrent(); });
}

std::optional<double> focusDistance(const EditorState& s) {
    return castRay(s.scene, s.camera.position, cameraForward(s.camera));
}

void insertKeyframeFromView(EditorState& s) {
    const campath::KeyframeList& keys = s.document.keyframes;
    const campath::Keyframe* current = keys.empty() ? nullptr : &keys[keys.current()];
    const campath::Keyframe k = captureKeyframe(s.camera.position, cameraForward(s.camera), focusDistance(s), current);
    applyEdit(s, [&](campath::Document& d) { d.keyframes.insert(k); });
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
}

bool undoEdit(EditorState& s) {
    if (s.editBefore) endWidgetEdit(s);
    if (!s.history.undo(s.document)) return false;
    rebuildPath(s);
    return true;
}

bool redoEdit(EditorState& s) {
    if (s.editBefore) endWidgetEdit(s);
    if (!s.history.redo(s.document)) return false;
    rebuildPath(s);
    return true;
}

void selectKeyframe(EditorState& s, std::size_t index) { s.document.keyframes.setCurrent(index); }

void stepSelection(EditorState& s, KeyStep step) {
    campath::KeyframeList& keys = s.document.keyframes;
    switch (step) {
        case KeyStep::First: keys.first(); break;
        case KeyStep::Previous: keys.previous(); break;
        case KeyStep::Next: keys.next(); break;
        case KeyStep::Last: keys.last(); break;
    }
}

void markSaved(EditorState& s, const std::string& filePath) {
    s.filePath = filePath;
    s.savedRevision = s.history.revision();
}

}  // namespace app

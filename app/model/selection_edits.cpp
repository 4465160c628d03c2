#include "model/selection_edits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "campath/scene_file.h"
#include "model/count_text.h"
#include "model/diagnostic_text.h"
#include "model/document_edits.h"

namespace app {
namespace {

std::string keysText(std::size_t n) { return countText(n, "key", "keys"); }

// The document's keys with the (ascending, valid) `targets` removed.
std::vector<campath::Keyframe> withoutTargets(const campath::KeyframeList& keys, const std::vector<std::size_t>& targets) {
    std::vector<campath::Keyframe> kept;
    kept.reserve(keys.size() - targets.size());
    std::size_t t = 0;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (t < targets.size() && targets[t] == i) {
            ++t;
            continue;
        }
        kept.push_back(keys[i]);
    }
    return kept;
}

// `keys` as a list whose current key is `current` (clamped to the list; none when empty).
campath::KeyframeList listWithCurrent(std::vector<campath::Keyframe> keys, std::size_t current) {
    const std::size_t n = keys.size();
    campath::KeyframeList list(std::move(keys));
    if (n > 0) list.setCurrent(std::min(current, n - 1));
    return list;
}

// The first error of a failed parse, as the status bar shows it.
std::string parseError(const campath::LoadResult& loaded, std::size_t keyCount) {
    const campath::Diagnostic* error = campath::firstError(loaded.diagnostics);
    if (error) return diagnosticDisplayText(*error, keyCount);
    return "the clipboard's scene has no keyframes";
}

}  // namespace

void selectAllKeyframes(EditorState& s) {
    const std::size_t n = s.document.keyframes.size();
    std::vector<std::size_t> all(n);
    for (std::size_t i = 0; i < n; ++i) all[i] = i;
    selectKeyframes(s, std::move(all));
    s.statusMessage = "selected all " + keysText(n);
}

void selectNoKeyframes(EditorState& s) {
    if (s.selection.empty()) return;
    selectKeyframes(s, {});
    s.statusMessage = "selection cleared";
}

void deleteSelection(EditorState& s) {
    const std::vector<std::size_t> targets = selectionTargets(s);
    if (targets.empty()) {
        s.statusMessage = "no keyframe to delete";
        return;
    }
    const campath::KeyframeList& keys = s.document.keyframes;
    std::vector<campath::Keyframe> kept = withoutTargets(keys, targets);
    const std::size_t current = targets.front();  // the first key after the deleted one now has its place
    const std::size_t n = kept.size();
    const std::string what = targets.size() == 1 ? "key " + std::to_string(targets.front() + 1) : keysText(targets.size());
    std::vector<std::size_t> selected;
    if (n > 0) selected.push_back(std::min(current, n - 1));
    replaceKeyframeList(s, listWithCurrent(std::move(kept), current), "delete " + what, std::move(selected));
    s.statusMessage = "deleted " + what;
}

void duplicateSelection(EditorState& s) {
    const std::vector<std::size_t> targets = selectionTargets(s);
    if (targets.empty()) {
        s.statusMessage = "no keyframe to duplicate";
        return;
    }
    const campath::KeyframeList& keys = s.document.keyframes;
    std::vector<campath::Keyframe> all = keys.keys();
    const std::size_t at = targets.back() + 1;
    std::vector<campath::Keyframe> copies;
    copies.reserve(targets.size());
    for (const std::size_t i : targets) copies.push_back(keys[i]);
    all.insert(all.begin() + static_cast<std::ptrdiff_t>(at), copies.begin(), copies.end());
    std::vector<std::size_t> selected(copies.size());
    for (std::size_t j = 0; j < selected.size(); ++j) selected[j] = at + j;
    const std::string what = keysText(copies.size());
    replaceKeyframeList(s, listWithCurrent(std::move(all), at), "duplicate " + what, std::move(selected));
    s.statusMessage = "duplicated " + what + " (after key " + std::to_string(at) + ")";
}

std::string selectionClipboardText(const EditorState& s) {
    const std::vector<std::size_t> targets = selectionTargets(s);
    if (targets.empty()) return {};
    campath::Document copy;
    copy.settings = s.document.settings;
    std::vector<campath::Keyframe> keys;
    keys.reserve(targets.size());
    for (const std::size_t i : targets) keys.push_back(s.document.keyframes[i]);
    copy.keyframes = campath::KeyframeList(std::move(keys));
    return campath::serializeScene(copy);
}

void copySelection(EditorState& s, Clipboard& clipboard) {
    const std::string text = selectionClipboardText(s);
    if (text.empty()) {
        s.statusMessage = "no keyframe to copy";
        return;
    }
    clipboard.setText(text);
    s.statusMessage = "copied " + keysText(selectionTargets(s).size()) + " to the clipboard";
}

void cutSelection(EditorState& s, Clipboard& clipboard) {
    const std::string text = selectionClipboardText(s);
    if (text.empty()) {
        s.statusMessage = "no keyframe to cut";
        return;
    }
    clipboard.setText(text);
    const std::size_t n = selectionTargets(s).size();
    deleteSelection(s);
    s.statusMessage = "cut " + keysText(n) + " to the clipboard";
}

bool pasteKeyframes(EditorState& s, Clipboard& clipboard) {
    const std::string text = clipboard.text();
    if (text.empty()) {
        s.statusMessage = "paste refused: the clipboard has no text";
        return false;
    }
    const campath::LoadResult loaded = campath::parseScene(text, "clipboard");
    if (!loaded.document || loaded.document->keyframes.empty()) {
        s.statusMessage = "paste refused: " +
                          parseError(loaded, loaded.document ? loaded.document->keyframes.size() : 0);
        return false;
    }
    const std::vector<campath::Keyframe>& pasted = loaded.document->keyframes.keys();
    std::vector<campath::Keyframe> all = s.document.keyframes.keys();
    const std::size_t at = s.document.keyframes.empty() ? 0 : s.document.keyframes.current() + 1;
    all.insert(all.begin() + static_cast<std::ptrdiff_t>(at), pasted.begin(), pasted.end());
    if (all.size() > campath::kMaxKeyframes) {
        s.statusMessage = "paste refused: the path would have more than " + std::to_string(campath::kMaxKeyframes) + " keys";
        return false;
    }
    std::vector<std::size_t> selected(pasted.size());
    for (std::size_t j = 0; j < selected.size(); ++j) selected[j] = at + j;
    const std::string what = keysText(pasted.size());
    replaceKeyframeList(s, listWithCurrent(std::move(all), at), "paste " + what, std::move(selected));
    s.statusMessage = "pasted " + what + " after key " + std::to_string(at);
    return true;
}

std::string setFieldForSelection(EditorState& s, KeyField field, double value) {
    const std::vector<std::size_t> targets = selectionTargets(s);
    if (targets.empty()) return s.statusMessage = "no keyframe to set";
    if (keyFieldSize(field) != 1)
        return s.statusMessage = std::string(keyFieldName(field)) + " cannot be set for several keys at once";
    if (std::isnan(value)) return s.statusMessage = std::string(keyFieldName(field)) + ": not a number, unchanged";
    const double v = clampKeyFieldValue(field, value);
    std::vector<campath::Keyframe> keys;
    keys.reserve(targets.size());
    for (const std::size_t i : targets) {
        campath::Keyframe k = s.document.keyframes[i];
        switch (field) {
            case KeyField::Velocity: k.velocity = v; break;
            case KeyField::TangentLength: k.tangentLength = v; break;
            case KeyField::Fov: k.fov = v; break;
            case KeyField::Roll: k.roll = v; break;
            default: break;
        }
        keys.push_back(k);
    }
    setKeyframes(s, targets, keys);
    char text[160];
    std::snprintf(text, sizeof text, "%s of %s set to %g%s", keyFieldName(field), keysText(targets.size()).c_str(), v,
                  v != value ? " (clamped)" : "");
    return s.statusMessage = text;
}

std::optional<double> commonFieldValue(const EditorState& s, KeyField field) {
    const std::vector<std::size_t> targets = selectionTargets(s);
    if (targets.empty() || keyFieldSize(field) != 1) return std::nullopt;
    double first = 0.0;
    readKeyField(s.document.keyframes[targets.front()], field, &first);
    for (const std::size_t i : targets) {
        double v = 0.0;
        readKeyField(s.document.keyframes[i], field, &v);
        if (v != first) return std::nullopt;
    }
    return first;
}

void reverseSelection(EditorState& s) {
    const std::vector<std::size_t> targets = selectionTargets(s);
    if (targets.size() < 2) {
        s.statusMessage = "reverse: select at least two keys";
        return;
    }
    const campath::KeyframeList& keys = s.document.keyframes;
    std::vector<campath::Keyframe> all = keys.keys();
    for (std::size_t a = 0, b = targets.size() - 1; a < b; ++a, --b) std::swap(all[targets[a]], all[targets[b]]);
    // Runs of adjacent places: the durations of the segments inside a run reverse with it; its last
    // place keeps the duration of the segment leaving the run.
    for (std::size_t r = 0; r < targets.size();) {
        std::size_t e = r;
        while (e + 1 < targets.size() && targets[e + 1] == targets[e] + 1) ++e;
        const std::size_t first = targets[r], last = targets[e];
        for (std::size_t p = first; p < last; ++p) all[p].duration = keys[first + last - 1 - p].duration;
        all[last].duration = keys[last].duration;
        r = e + 1;
    }
    // The current key: the same place.
    const std::size_t current = keys.current();
    const std::string what = keysText(targets.size());
    replaceKeyframeList(s, listWithCurrent(std::move(all), current), "reverse " + what, targets);
    s.statusMessage = "reversed the order of " + what;
}

}  // namespace app

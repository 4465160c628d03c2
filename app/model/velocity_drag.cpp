#include "model/velocity_drag.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "campath/keyframe.h"
#include "model/document_edits.h"

namespace app {

std::string velocityLockReason(const EditorState& s, std::size_t key) {
    const campath::KeyframeList& keys = s.document.keyframes;
    if (key >= keys.size() || key >= s.path.keyframeCount()) return "no such keyframe";
    char text[160];
    if (s.path.keyframeHold(key) > 0.0) {
        std::snprintf(text, sizeof text, "key %zu rests %.3g s (hold): it arrives and leaves at speed 0", key + 1,
                      s.path.keyframeHold(key));
        return text;
    }
    // The segments before and after the key (wrapping on a closed path).
    const std::size_t segments = s.path.segmentCount();
    const std::size_t before = key > 0 ? key - 1 : (s.document.settings.closed && segments > 0 ? segments - 1 : segments);
    for (const std::size_t seg : {before, key}) {
        if (seg >= segments || !s.path.segment(seg).pinned) continue;
        std::snprintf(text, sizeof text, "segment %zu-%zu has a pinned duration: the velocity is solved for it",
                      seg + 1, seg + 2 > keys.size() ? std::size_t{1} : seg + 2);
        return text;
    }
    if (s.path.velocitySolved(key)) {
        if (s.document.settings.duration)
            std::snprintf(text, sizeof text, "the total duration is set (%.3g s): the velocities are scaled to reach it",
                          *s.document.settings.duration);
        else
            std::snprintf(text, sizeof text, "the path solves key %zu's velocity (%.3f u/s)", key + 1,
                          s.path.solvedVelocity(key));
        return text;
    }
    return "";
}

bool beginVelocityDrag(EditorState& s, std::size_t key) {
    VelocityView& vv = s.velocityView;
    if (vv.dragging || !velocityLockReason(s, key).empty()) return false;
    selectKeyframe(s, key);
    beginWidgetEdit(s);
    vv.dragging = true;
    vv.dragKey = key;
    return true;
}

double dragVelocity(EditorState& s, double velocity) {
    VelocityView& vv = s.velocityView;
    if (!vv.dragging || vv.dragKey >= s.document.keyframes.size()) return 0.0;
    campath::Keyframe k = s.document.keyframes[vv.dragKey];
    if (std::isnan(velocity)) return k.velocity;
    k.velocity = std::clamp(velocity, 0.0, campath::kMaxVelocity);
    setKeyframe(s, vv.dragKey, k);
    return k.velocity;
}

void endVelocityDrag(EditorState& s) {
    VelocityView& vv = s.velocityView;
    if (!vv.dragging) return;
    vv.dragging = vv.pointerDrag = false;
    endWidgetEdit(s);
}

}  // namespace app

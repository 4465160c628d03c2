#include "model/bench_edit.h"

#include <cmath>

#include <vector>

#include "model/document_edits.h"
#include "model/transform_edits.h"
#include "model/velocity_drag.h"

namespace app {

std::optional<BenchEdit> parseBenchEdit(const std::string& name) {
    if (name == "velocity") return BenchEdit::Velocity;
    if (name == "gizmo") return BenchEdit::Gizmo;
    return std::nullopt;
}

namespace {

void gizmoFrame(EditorState& s, int frame) {
    if (!s.transform.dragging) {
        if (frame != 0 || s.document.keyframes.empty()) return;
        std::vector<std::size_t> all(s.document.keyframes.size());
        for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
        selectKeyframes(s, std::move(all));
        s.transform.mode = GizmoMode::Translate;
        if (!beginTransformDrag(s)) return;
    }
    KeyTransform t;
    t.offset = glm::dvec3(std::sin(0.05 * (frame + 1)), 0.25 * std::cos(0.03 * (frame + 1)), 0.0);
    dragTransform(s, t);
}

}  // namespace

void benchEditFrame(EditorState& s, BenchEdit edit, int frame) {
    if (edit == BenchEdit::Gizmo) return gizmoFrame(s, frame);
    if (edit != BenchEdit::Velocity) return;
    const std::size_t keys = s.document.keyframes.size();
    if (!s.velocityView.dragging) {
        if (frame != 0) return;
        for (std::size_t i = keys / 2; i < keys; ++i)
            if (beginVelocityDrag(s, i)) break;
        if (!s.velocityView.dragging) return;
    }
    if (s.editBefore && s.velocityView.dragKey < s.editBefore->keyframes.size()) {
        const double base = s.editBefore->keyframes[s.velocityView.dragKey].velocity;
        dragVelocity(s, base * (1.0 + 0.5 * std::sin(0.7 * (frame + 1))));
    }
}

void endBenchEdit(EditorState& s) {
    endVelocityDrag(s);
    endTransformDrag(s);
}

}  // namespace app

#include "model/bench_edit.h"

#include <cmath>

#include "model/velocity_drag.h"

namespace app {

std::optional<BenchEdit> parseBenchEdit(const std::string& name) {
    if (name == "velocity") return BenchEdit::Velocity;
    return std::nullopt;
}

void benchEditFrame(EditorState& s, BenchEdit edit, int frame) {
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

void endBenchEdit(EditorState& s) { endVelocityDrag(s); }

}  // namespace app

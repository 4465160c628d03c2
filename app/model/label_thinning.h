#pragma once
#include <cstddef>
#include <vector>

namespace app {

// A label that may be drawn: its anchor on screen (pixels in [0, width) x [0, height)), its depth
// (distance from the eye, any unit; smaller = nearer) and what it labels (a key index).
struct LabelCandidate {
    float x = 0.0f, y = 0.0f;
    float depth = 0.0f;
    std::size_t key = 0;
};

// The labels to draw, like a map's: at most one per cellWidth x cellHeight cell of the
// width x height screen, the nearest candidate (smallest depth; the lower key on a tie) winning
// its cell; candidates off the screen or with a non-finite position or depth are dropped. `keep`
// (a key index; none when no candidate has it) is always drawn and wins its cell. Writes the
// chosen candidates' keys to `out` in ascending key order. Costs O(candidates + cells).
void thinLabels(const std::vector<LabelCandidate>& candidates, float width, float height, float cellWidth,
                float cellHeight, std::size_t keep, std::vector<std::size_t>& out);

}  // namespace app

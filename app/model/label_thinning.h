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
    // The label's text box relative to the anchor (pixels; left <= right, top <= bottom). All 0:
    // a point, which collides with nothing.
    float left = 0.0f, top = 0.0f, right = 0.0f, bottom = 0.0f;
};

// A screen rectangle [left, right) x [top, bottom) in pixels that labels must not cover (the HUD).
struct LabelBox {
    float left = 0.0f, top = 0.0f, right = 0.0f, bottom = 0.0f;
};

// The labels to draw, like a map's: at most one per cellWidth x cellHeight cell of the
// width x height screen, the nearest candidate (smallest depth; the lower key on a tie) winning
// its cell; candidates off the screen or with a non-finite position or depth are dropped. `keep`
// (a key index; none when no candidate has it) is always drawn and wins its cell. Writes the
// chosen candidates' keys to `out` in ascending key order.
// Then no two drawn labels overlap: the cells' winners are placed nearest first (`keep` before
// all), and one whose box would overlap a box placed before it or a `reserved` box, or would not
// lie inside the screen (cut by its edge), is left out (`keep` is drawn regardless). Boxes that only touch do not overlap.
// Costs O(candidates + cells log cells).
void thinLabels(const std::vector<LabelCandidate>& candidates, float width, float height, float cellWidth,
                float cellHeight, std::size_t keep, std::vector<std::size_t>& out,
                const std::vector<LabelBox>& reserved = {});

}  // namespace app

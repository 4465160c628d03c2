#include "model/screen_cells.h"

#include <algorithm>
#include <cmath>

namespace app {

void ScreenCells::reset(float width, float height, float cellWidth, float cellHeight) {
    if (!(width > 0.0f) || !(height > 0.0f) || !std::isfinite(width) || !std::isfinite(height)) {
        width = 0.0f;
        height = 0.0f;
    }
    cellWidth_ = std::isfinite(cellWidth) ? std::max(1.0f, cellWidth) : 1.0f;
    cellHeight_ = std::isfinite(cellHeight) ? std::max(1.0f, cellHeight) : 1.0f;
    width_ = width;
    height_ = height;
    columns_ = static_cast<int>(std::ceil(width / cellWidth_));
    rows_ = static_cast<int>(std::ceil(height / cellHeight_));
    cells_.assign(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_), 0);
}

long ScreenCells::cellOf(float x, float y) const {
    if (!(x >= 0.0f) || !(y >= 0.0f) || !(x < width_) || !(y < height_)) return -1;  // NaN fails all
    const int c = std::min(columns_ - 1, static_cast<int>(x / cellWidth_));
    const int r = std::min(rows_ - 1, static_cast<int>(y / cellHeight_));
    return static_cast<long>(r) * columns_ + c;
}

bool ScreenCells::taken(float x, float y) const {
    const long c = cellOf(x, y);
    return c >= 0 && cells_[static_cast<std::size_t>(c)] != 0;
}

bool ScreenCells::take(float x, float y) {
    const long c = cellOf(x, y);
    if (c < 0 || cells_[static_cast<std::size_t>(c)]) return false;
    cells_[static_cast<std::size_t>(c)] = 1;
    return true;
}

template <typename Visit>
bool ScreenCells::probeLine(float ax, float ay, float bx, float by, Visit visit) const {
    const float dx = bx - ax, dy = by - ay;
    if (!std::isfinite(dx) || !std::isfinite(dy)) return false;
    // Steps of at most half a cell along the longer axis; a segment off the whole screen is
    // clipped first so a huge projected length costs nothing.
    float t0 = 0.0f, t1 = 1.0f;
    const float lo[2] = {0.0f, 0.0f}, hi[2] = {width_, height_}, p[2] = {ax, ay}, d[2] = {dx, dy};
    for (int k = 0; k < 2; ++k) {
        if (d[k] == 0.0f) {
            if (p[k] < lo[k] || p[k] >= hi[k]) return false;
            continue;
        }
        float a = (lo[k] - p[k]) / d[k], b = (hi[k] - p[k]) / d[k];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
    }
    if (t0 > t1) return false;
    const float span = std::max(std::abs(dx) / cellWidth_, std::abs(dy) / cellHeight_) * (t1 - t0);
    const int steps = static_cast<int>(std::ceil(span * 2.0f));
    for (int i = 0; i <= steps; ++i) {
        const float t = steps == 0 ? t0 : t0 + (t1 - t0) * static_cast<float>(i) / static_cast<float>(steps);
        const long c = cellOf(ax + dx * t, ay + dy * t);
        if (c >= 0 && visit(static_cast<std::size_t>(c))) return true;
    }
    return false;
}

bool ScreenCells::anyFreeOnLine(float ax, float ay, float bx, float by) const {
    return probeLine(ax, ay, bx, by, [&](std::size_t c) { return cells_[c] == 0; });
}

void ScreenCells::takeLine(float ax, float ay, float bx, float by) {
    std::vector<unsigned char>& cells = cells_;
    probeLine(ax, ay, bx, by, [&](std::size_t c) {
        cells[c] = 1;
        return false;
    });
}

}  // namespace app

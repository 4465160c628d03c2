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

bool ScreenCells::take(float x, float y) {
    const long c = cellOf(x, y);
    if (c < 0 || cells_[static_cast<std::size_t>(c)]) return false;
    cells_[static_cast<std::size_t>(c)] = 1;
    return true;
}

template <typename Visit>
bool ScreenCells::probeLine(float ax, float ay, float bx, float by, Visit visit) const {
    if (columns_ == 0 || rows_ == 0) return false;
    if (!std::isfinite(ax) || !std::isfinite(ay) || !std::isfinite(bx) || !std::isfinite(by)) return false;
    // Clip to the grid first (in double: a projected end may be far off screen), then walk the
    // cells the segment crosses, one by one (Amanatides and Woo's grid traversal).
    const double p[2] = {ax, ay}, d[2] = {static_cast<double>(bx) - ax, static_cast<double>(by) - ay};
    const double hi[2] = {width_, height_};
    double t0 = 0.0, t1 = 1.0;
    for (int k = 0; k < 2; ++k) {
        if (d[k] == 0.0) {
            if (p[k] < 0.0 || p[k] >= hi[k]) return false;
            continue;
        }
        double a = (0.0 - p[k]) / d[k], b = (hi[k] - p[k]) / d[k];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
    }
    if (t0 > t1) return false;
    const double size[2] = {cellWidth_, cellHeight_};
    const int limit[2] = {columns_ - 1, rows_ - 1};
    int cell[2], end[2], step[2];
    double tMax[2], tDelta[2];
    for (int k = 0; k < 2; ++k) {
        const double from = p[k] + d[k] * t0, to = p[k] + d[k] * t1;
        cell[k] = std::clamp(static_cast<int>(std::floor(from / size[k])), 0, limit[k]);
        end[k] = std::clamp(static_cast<int>(std::floor(to / size[k])), 0, limit[k]);
        step[k] = d[k] > 0.0 ? 1 : d[k] < 0.0 ? -1 : 0;
        if (step[k] == 0) {
            tMax[k] = tDelta[k] = INFINITY;
            continue;
        }
        const double boundary = (cell[k] + (step[k] > 0 ? 1 : 0)) * size[k];
        tMax[k] = (boundary - p[k]) / d[k];  // in the parameter of the whole segment
        tDelta[k] = size[k] / std::abs(d[k]);
    }
    for (int i = 0, n = columns_ + rows_ + 2; i < n; ++i) {
        if (visit(static_cast<std::size_t>(cell[1]) * static_cast<std::size_t>(columns_) +
                  static_cast<std::size_t>(cell[0])))
            return true;
        if (cell[0] == end[0] && cell[1] == end[1]) break;
        int k = tMax[0] < tMax[1] ? 0 : 1;
        if (cell[k] == end[k]) k = 1 - k;  // rounding near the far end: the other axis is left
        if (cell[k] == end[k] || step[k] == 0) break;
        cell[k] += step[k];
        tMax[k] += tDelta[k];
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

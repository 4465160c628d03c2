#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>

namespace app {

// Occupancy of a screen area cut into cells of cellWidth x cellHeight pixels: the density
// thinning of the viewport's overlays (path lines, key dots, labels), like a map's labels. Pixel
// coordinates run over [0, width) x [0, height); points outside are in no cell.
class ScreenCells {
public:
    // A grid of free cells over width x height pixels (each >= 0; a non-finite or negative size
    // gives an empty grid), cells of cellWidth x cellHeight pixels (each >= 1; smaller is taken as 1).
    void reset(float width, float height, float cellWidth, float cellHeight);
    // Index of the cell holding pixel (x, y), or -1 when it is outside the grid (or not finite).
    // Inline with taken(): the path's density thinning asks five times per segment.
    long cellOf(float x, float y) const {
        if (!(x >= 0.0f) || !(y >= 0.0f) || !(x < width_) || !(y < height_)) return -1;  // NaN fails all
        const int c = std::min(columns_ - 1, static_cast<int>(x / cellWidth_));
        const int r = std::min(rows_ - 1, static_cast<int>(y / cellHeight_));
        return static_cast<long>(r) * columns_ + c;
    }
    // Cells across and down.
    int columns() const { return columns_; }
    int rows() const { return rows_; }
    // True when (x, y) is in the grid and its cell is taken.
    bool taken(float x, float y) const {
        const long c = cellOf(x, y);
        return c >= 0 && cells_[static_cast<std::size_t>(c)] != 0;
    }
    // Takes the cell of (x, y); returns true when it was free (false: taken before, or outside).
    bool take(float x, float y);
    // True when some cell of the grid that the segment a-b passes through is free (ends that are
    // not finite: false).
    bool anyFreeOnLine(float ax, float ay, float bx, float by) const;
    // Takes every cell of the grid that the segment a-b passes through.
    void takeLine(float ax, float ay, float bx, float by);

private:
    template <typename Visit>
    bool probeLine(float ax, float ay, float bx, float by, Visit visit) const;
    float cellWidth_ = 1.0f, cellHeight_ = 1.0f;
    float width_ = 0.0f, height_ = 0.0f;
    int columns_ = 0, rows_ = 0;
    std::vector<unsigned char> cells_;  // columns_ x rows_, row-major; 1 = taken
};

}  // namespace app

#include "model/label_thinning.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/screen_cells.h"

namespace app {

namespace {

bool overlaps(const LabelBox& a, const LabelBox& b) {
    return a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
}

// Boxes placed so far, bucketed by the grid cells they cover, so a new box is tested only against
// the boxes near it.
class PlacedBoxes {
public:
    explicit PlacedBoxes(const ScreenCells& grid, float cellWidth, float cellHeight)
        : grid_(grid), cellWidth_(std::max(cellWidth, 1.0f)), cellHeight_(std::max(cellHeight, 1.0f)),
          head_(static_cast<std::size_t>(grid.columns()) * static_cast<std::size_t>(grid.rows()), kEnd) {}
    bool collides(const LabelBox& b) const {
        bool hit = false;
        forCells(b, [&](std::size_t cell) {
            for (std::size_t e = head_[cell]; e != kEnd && !hit; e = entries_[e].next) hit = overlaps(boxes_[entries_[e].box], b);
        });
        return hit;
    }
    void add(const LabelBox& b) {
        if (!(b.right > b.left) || !(b.bottom > b.top)) return;  // a point: collides with nothing
        boxes_.push_back(b);
        forCells(b, [&](std::size_t cell) {
            entries_.push_back({boxes_.size() - 1, head_[cell]});
            head_[cell] = entries_.size() - 1;
        });
    }

private:
    static constexpr std::size_t kEnd = std::numeric_limits<std::size_t>::max();
    template <typename Visit>
    void forCells(const LabelBox& b, Visit visit) const {
        if (!(b.right > b.left) || !(b.bottom > b.top) || grid_.columns() == 0) return;
        if (!std::isfinite(b.left) || !std::isfinite(b.right) || !std::isfinite(b.top) || !std::isfinite(b.bottom)) return;
        const auto column = [&](float x) { return std::clamp(static_cast<int>(std::floor(x / cellWidth_)), 0, grid_.columns() - 1); };
        const auto row = [&](float y) { return std::clamp(static_cast<int>(std::floor(y / cellHeight_)), 0, grid_.rows() - 1); };
        for (int r = row(b.top); r <= row(b.bottom); ++r)
            for (int c = column(b.left); c <= column(b.right); ++c)
                visit(static_cast<std::size_t>(r) * static_cast<std::size_t>(grid_.columns()) + static_cast<std::size_t>(c));
    }
    struct Entry {
        std::size_t box, next;
    };
    const ScreenCells& grid_;
    float cellWidth_, cellHeight_;
    std::vector<std::size_t> head_;  // per cell: its latest entry
    std::vector<Entry> entries_;
    std::vector<LabelBox> boxes_;
};

}  // namespace

void thinLabels(const std::vector<LabelCandidate>& candidates, float width, float height, float cellWidth,
                float cellHeight, std::size_t keep, std::vector<std::size_t>& out, const std::vector<LabelBox>& reserved) {
    out.clear();
    ScreenCells grid;
    grid.reset(width, height, cellWidth, cellHeight);
    if (candidates.empty() || grid.columns() == 0) return;
    constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
    // Per cell: the index (into candidates) of the winner so far.
    std::vector<std::size_t> winner(static_cast<std::size_t>(grid.columns()) * static_cast<std::size_t>(grid.rows()),
                                    kNone);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const LabelCandidate& c = candidates[i];
        if (!std::isfinite(c.depth)) continue;
        const long cell = grid.cellOf(c.x, c.y);
        if (cell < 0) continue;
        std::size_t& w = winner[static_cast<std::size_t>(cell)];
        if (w == kNone) {
            w = i;
            continue;
        }
        const LabelCandidate& o = candidates[w];
        if (o.key == keep) continue;  // the kept key holds its cell
        if (c.key == keep || c.depth < o.depth || (c.depth == o.depth && c.key < o.key)) w = i;
    }
    // The cells' winners, kept key first, then nearest first (the lower key on a tie).
    std::vector<std::size_t> order;
    for (std::size_t w : winner)
        if (w != kNone) order.push_back(w);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const LabelCandidate &ca = candidates[a], &cb = candidates[b];
        if ((ca.key == keep) != (cb.key == keep)) return ca.key == keep;
        if (ca.depth != cb.depth) return ca.depth < cb.depth;
        return ca.key < cb.key;
    });
    PlacedBoxes placed(grid, cellWidth, cellHeight);
    PlacedBoxes blocked(grid, cellWidth, cellHeight);
    for (const LabelBox& r : reserved) blocked.add(r);
    for (std::size_t w : order) {
        const LabelCandidate& c = candidates[w];
        const LabelBox box{c.x + c.left, c.y + c.top, c.x + c.right, c.y + c.bottom};
        const bool inside = box.left >= 0.0f && box.top >= 0.0f && box.right <= width && box.bottom <= height;
        if (c.key != keep && (!inside || placed.collides(box) || blocked.collides(box))) continue;
        placed.add(box);
        out.push_back(c.key);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace app

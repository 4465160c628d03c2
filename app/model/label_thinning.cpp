#include "model/label_thinning.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/screen_cells.h"

namespace app {

void thinLabels(const std::vector<LabelCandidate>& candidates, float width, float height, float cellWidth,
                float cellHeight, std::size_t keep, std::vector<std::size_t>& out) {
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
    for (std::size_t w : winner)
        if (w != kNone) out.push_back(candidates[w].key);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace app

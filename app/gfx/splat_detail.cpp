#include "gfx/splat_detail.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace app {
namespace {

// A 32-bit integer hash (the "lowbias32" mixer): spreads neighbouring indices over the range.
std::uint32_t hashIndex(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

}  // namespace

std::vector<std::uint32_t> splatDetailRanks(const ScenePoints& points, const SceneSplats& gaussians) {
    const std::size_t n = points.positions.size();
    std::vector<std::uint32_t> ranks(n);
    if (n == 0) return ranks;
    const bool full = gaussians.count() == n;
    std::vector<float> importance(n, 1.0f);
    if (full) {
        for (std::size_t i = 0; i < n; ++i) {
            glm::vec3 s = glm::abs(gaussians.scales[i]);
            // The two largest of the three axes.
            const float lo = std::min({s.x, s.y, s.z});
            const float area = (s.x * s.y * s.z) / std::max(lo, 1e-30f);
            const float v = gaussians.opacities[i] * (std::isfinite(area) ? area : 0.0f);
            importance[i] = std::isfinite(v) ? v : 0.0f;
        }
    }
    std::vector<std::uint32_t> byImportance(n);
    std::iota(byImportance.begin(), byImportance.end(), 0u);
    std::sort(byImportance.begin(), byImportance.end(), [&](std::uint32_t a, std::uint32_t b) {
        if (importance[a] != importance[b]) return importance[a] > importance[b];
        const std::uint32_t ha = hashIndex(a), hb = hashIndex(b);
        return ha != hb ? ha < hb : a < b;
    });
    for (std::size_t r = 0; r < n; ++r) ranks[byImportance[r]] = static_cast<std::uint32_t>(r);
    return ranks;
}

std::size_t splatDetailKeep(std::size_t n, float fraction) {
    if (n == 0) return 0;
    if (!std::isfinite(fraction) || fraction >= 1.0f) return n;
    const double keep = std::round(static_cast<double>(std::max(fraction, 0.0f)) * static_cast<double>(n));
    return std::clamp<std::size_t>(static_cast<std::size_t>(keep), 1, n);
}

void splatDetailSubset(const std::vector<std::uint32_t>& order, const std::vector<std::uint32_t>& ranks,
                       std::size_t keep, std::vector<std::uint32_t>& out) {
    out.clear();
    if (keep >= ranks.size()) {
        out = order;
        return;
    }
    out.reserve(std::min(order.size(), keep));
    for (const std::uint32_t i : order)
        if (ranks[i] < keep) out.push_back(i);
}

}  // namespace app

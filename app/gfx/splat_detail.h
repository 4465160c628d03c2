#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "scene/scene_model.h"

namespace app {

// Level of detail for splats while the camera moves: a fixed subset of the splats, the ones that
// carry the most light, drawn in place of all of them (docs/splats.md, "Detail while flying").

// Per splat i, its rank in decreasing importance, 0 = most important: importance is the opacity
// times the area of the splat's two largest axes (s1 s2, scene units^2), a view-independent proxy
// for "opacity x projected area" (the projected area of every splat shrinks with the same 1/d^2
// at a given depth). Ties (and points-only data, `gaussians` empty: all alike) are broken by a hash
// of the index, so that equal splats are thinned evenly over the scene, not by file position.
// The ranks are a permutation of 0..n-1, n = points.positions.size().
std::vector<std::uint32_t> splatDetailRanks(const ScenePoints& points, const SceneSplats& gaussians);

// How many of n splats a detail fraction keeps: round(fraction x n) clamped to [min(n, 1), n];
// fraction >= 1 (or not finite): n, fraction <= 0: still 1 (a moving frame never goes blank).
std::size_t splatDetailKeep(std::size_t n, float fraction);

// Writes to `out` the entries of `order` (splat indices, any order) whose rank is below `keep`,
// in the same order (so a back-to-front order stays back to front). Indices must be < ranks.size().
void splatDetailSubset(const std::vector<std::uint32_t>& order, const std::vector<std::uint32_t>& ranks,
                       std::size_t keep, std::vector<std::uint32_t>& out);

}  // namespace app

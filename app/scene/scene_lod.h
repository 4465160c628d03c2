#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace app {

struct SceneModel;

// How much the viewport may draw while the camera moves (llvmpipe at 1280x720 keeps a frame within
// 33 ms at about these counts; README "Benchmarks"). Both > 0.
struct LodBudget {
    std::size_t triangles = 100'000;
    std::size_t points = 40'000;
};

// The simplified version of a big SceneModel that the viewport draws while the camera moves: index
// lists over the model's own vertex and point arrays (no second copy of the geometry). An empty list
// means "draw that part at full detail" (it is within the budget already).
struct SceneLod {
    // Empty, or one simplified triangle list per SceneModel::meshes entry (indices into that mesh's
    // positions, three per triangle; may be empty for a mesh simplified away).
    std::vector<std::vector<std::uint32_t>> meshIndices;
    // Empty, or the indices of the points kept (ascending, distinct, < points.positions.size()).
    std::vector<std::uint32_t> pointIndices;
    // What is drawn while moving (the full counts when a part is not simplified).
    std::size_t triangles = 0;
    std::size_t points = 0;

    bool simplifiesMeshes() const { return !meshIndices.empty(); }
    bool simplifiesPoints() const { return !pointIndices.empty(); }
    bool active() const { return simplifiesMeshes() || simplifiesPoints(); }
    // Heap bytes of the index lists.
    std::size_t bytes() const;
};

// Build the simplified version of `model` for `budget`: meshes (when their triangles exceed the
// budget) by meshoptimizer's edge-collapse simplifier, falling back to its sloppy (vertex
// clustering) simplifier where collapses stop early, each mesh getting its share of the budget; points
// (when more than the budget) as a stratified random subset: one point from each of `budget` equal
// runs of the file order, chosen by a fixed hash (the same subset every run). `cancel` (may be null)
// set: returns what is built so far, inactive.
SceneLod buildSceneLod(const SceneModel& model, const LodBudget& budget, const std::atomic<bool>* cancel = nullptr);

// What the viewport draws while moving, for the status bar: "drawing N of M triangles while moving"
// (and/or "N of M points"); "" when `model.lod` is inactive.
std::string movingDetailText(const SceneModel& model);

// The stratified subset alone: `keep` distinct ascending indices in [0, count) (all of them when
// keep >= count; none when keep == 0).
std::vector<std::uint32_t> stratifiedSubset(std::size_t count, std::size_t keep);

}  // namespace app

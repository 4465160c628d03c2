#include "scene/scene_lod.h"

#include <algorithm>
#include <cassert>

#include <meshoptimizer.h>

#include "scene/scene_model.h"

namespace app {
namespace {

// A 64-bit mix (splitmix64's finaliser): a fixed, well-spread hash of a run's number.
std::uint64_t mix(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

// Meshes above this many triangles go straight to clustering: edge collapses cost about 1.7 s for
// 1,000,000 triangles on the shared machine, clustering 0.22 s (README "Benchmarks").
constexpr std::size_t kCollapseLimit = 250'000;

// Simplify one mesh to about `targetTriangles` (>= 1). Edge collapses keep the shape best; where they
// stop above 1.5x the target (UV seams and borders are locked) or the mesh is too big for them,
// clustering reaches it.
std::vector<std::uint32_t> simplifyMesh(const SceneMesh& mesh, std::size_t targetTriangles) {
    const std::size_t targetIndices = targetTriangles * 3;
    const float* positions = &mesh.positions[0].x;
    std::vector<std::uint32_t> out(mesh.indices.size());
    float error = 0.0f;
    std::size_t n = mesh.indices.size();
    if (mesh.triangleCount() <= kCollapseLimit)
        n = meshopt_simplify(out.data(), mesh.indices.data(), mesh.indices.size(), positions, mesh.positions.size(),
                             sizeof(glm::vec3), targetIndices, 0.05f, 0, &error);
    if (n > targetIndices + targetIndices / 2)
        n = meshopt_simplifySloppy(out.data(), mesh.indices.data(), mesh.indices.size(), positions,
                                   mesh.positions.size(), sizeof(glm::vec3), targetIndices, 1.0f, &error);
    out.resize(n);
    out.shrink_to_fit();
    return out;
}

}  // namespace

std::size_t SceneLod::bytes() const {
    std::size_t b = pointIndices.capacity() * sizeof(std::uint32_t);
    for (const auto& m : meshIndices) b += m.capacity() * sizeof(std::uint32_t);
    return b;
}

std::string movingDetailText(const SceneModel& m) {
    const SceneLod& lod = m.lod;
    if (!lod.active()) return "";
    std::string text = "drawing ";
    if (lod.simplifiesMeshes())
        text += std::to_string(lod.triangles) + " of " + std::to_string(m.triangleCount()) + " triangles";
    if (lod.simplifiesMeshes() && lod.simplifiesPoints()) text += " and ";
    if (lod.simplifiesPoints()) text += std::to_string(lod.points) + " of " + std::to_string(m.pointCount()) + " points";
    return text + " while moving";
}

std::vector<std::uint32_t> stratifiedSubset(std::size_t count, std::size_t keep) {
    std::vector<std::uint32_t> out;
    if (keep == 0 || count == 0) return out;
    keep = std::min(keep, count);
    out.reserve(keep);
    for (std::size_t r = 0; r < keep; ++r) {
        // Run r is [r * count / keep, (r + 1) * count / keep): non-empty as keep <= count.
        const std::size_t begin = static_cast<std::size_t>((static_cast<unsigned __int128>(r) * count) / keep);
        const std::size_t end = static_cast<std::size_t>((static_cast<unsigned __int128>(r + 1) * count) / keep);
        assert(end > begin);
        out.push_back(static_cast<std::uint32_t>(begin + mix(r) % (end - begin)));
    }
    return out;
}

SceneLod buildSceneLod(const SceneModel& model, const LodBudget& budget, const std::atomic<bool>* cancel) {
    SceneLod lod;
    const auto cancelled = [cancel] { return cancel && cancel->load(); };
    const std::size_t triangles = model.triangleCount();
    lod.triangles = triangles;
    lod.points = model.pointCount();
    if (triangles > budget.triangles && budget.triangles > 0) {
        lod.meshIndices.resize(model.meshes.size());
        lod.triangles = 0;
        for (std::size_t i = 0; i < model.meshes.size(); ++i) {
            if (cancelled()) return {};
            const SceneMesh& mesh = model.meshes[i];
            if (mesh.indices.empty() || mesh.positions.empty()) continue;
            // This mesh's share of the budget, at least one triangle so no part vanishes.
            const std::size_t share = std::max<std::size_t>(
                1, static_cast<std::size_t>(static_cast<double>(budget.triangles) * mesh.triangleCount() / triangles));
            lod.meshIndices[i] = share >= mesh.triangleCount() ? mesh.indices : simplifyMesh(mesh, share);
            lod.triangles += lod.meshIndices[i].size() / 3;
        }
    }
    if (cancelled()) return {};
    if (model.pointCount() > budget.points && budget.points > 0) {
        lod.pointIndices = stratifiedSubset(model.pointCount(), budget.points);
        lod.points = lod.pointIndices.size();
    }
    return lod;
}

}  // namespace app

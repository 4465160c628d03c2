// The simplified version drawn while the camera moves (app/scene/scene_lod): the point subset's
// properties over random sizes, mesh simplification to a budget over generated meshes, and what the
// status bar says.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>

#include "scene/scene_lod.h"
#include "scene/scene_model.h"

namespace {

// A wavy n x n vertex grid over [0, 1]^2 (2 (n-1)^2 triangles): simplification has curvature to keep.
app::SceneMesh wavyGrid(int n, float phase) {
    app::SceneMesh m;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const float x = float(i) / float(n - 1), z = float(j) / float(n - 1);
            m.positions.push_back({x, 0.1f * std::sin(6.0f * x + phase) * std::cos(5.0f * z), z});
            m.normals.push_back({0, 1, 0});
        }
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            const std::uint32_t a = std::uint32_t(j * n + i), b = a + 1, c = a + std::uint32_t(n), d = c + 1;
            m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
        }
    return m;
}

app::SceneModel pointCloud(std::size_t n) {
    app::SceneModel m;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (std::size_t i = 0; i < n; ++i) m.points.positions.push_back({u(rng), u(rng), u(rng)});
    m.points.colours.assign(n, glm::u8vec4(255));
    return m;
}

}  // namespace

TEST_CASE("stratifiedSubset: keep distinct ascending indices, one from each of `keep` equal runs (random sizes)") {
    std::mt19937_64 rng(42);
    for (int trial = 0; trial < 200; ++trial) {
        const std::size_t count = std::uniform_int_distribution<std::size_t>(0, 5000)(rng);
        const std::size_t keep = std::uniform_int_distribution<std::size_t>(0, 6000)(rng);
        const std::vector<std::uint32_t> s = app::stratifiedSubset(count, keep);
        CAPTURE(count);
        CAPTURE(keep);
        REQUIRE(s.size() == std::min(count, keep));
        for (std::size_t r = 0; r < s.size(); ++r) {
            REQUIRE(s[r] < count);
            if (r > 0) REQUIRE(s[r] > s[r - 1]);
            // Run r of the file order holds exactly the r-th kept point.
            REQUIRE(s[r] >= r * count / s.size());
            REQUIRE(s[r] < (r + 1) * count / s.size());
        }
        REQUIRE(app::stratifiedSubset(count, keep) == s);  // the same subset every run
    }
}

TEST_CASE("stratifiedSubset: not a plain stride (a stride aliases with rows of a scan)") {
    const std::vector<std::uint32_t> s = app::stratifiedSubset(100000, 1000);
    std::set<std::uint32_t> offsets;
    for (std::size_t r = 0; r < s.size(); ++r) offsets.insert(s[r] - std::uint32_t(r * 100));
    CHECK(offsets.size() > 50);  // offsets within the runs of 100 vary
}

TEST_CASE("buildSceneLod: within the budget nothing is simplified") {
    struct Row {
        int grid;
        std::size_t points, triangleBudget, pointBudget;
    };
    const Row rows[] = {{10, 0, 1000, 10}, {30, 500, 1682, 500}, {2, 1, 2, 1}};
    for (const Row& r : rows) {
        app::SceneModel m = pointCloud(r.points);
        m.meshes.push_back(wavyGrid(r.grid, 0.0f));
        const app::SceneLod lod = app::buildSceneLod(m, {r.triangleBudget, r.pointBudget});
        CAPTURE(r.grid);
        CHECK_FALSE(lod.active());
        CHECK(lod.triangles == m.triangleCount());
        CHECK(lod.points == m.pointCount());
        CHECK(app::movingDetailText(m).empty());  // m.lod is still inactive
    }
}

TEST_CASE("buildSceneLod: big meshes meet the triangle budget, shared in proportion, indices valid") {
    struct Row {
        std::vector<int> grids;
        std::size_t budget;
    };
    const Row rows[] = {{{200}, 4000}, {{150, 60, 20}, 3000}, {{120, 120}, 500}};
    for (const Row& r : rows) {
        app::SceneModel m;
        for (std::size_t i = 0; i < r.grids.size(); ++i) m.meshes.push_back(wavyGrid(r.grids[i], float(i)));
        REQUIRE(m.triangleCount() > r.budget);
        m.lod = app::buildSceneLod(m, {r.budget, 100});
        const app::SceneLod& lod = m.lod;
        CAPTURE(r.budget);
        REQUIRE(lod.simplifiesMeshes());
        CHECK_FALSE(lod.simplifiesPoints());
        REQUIRE(lod.meshIndices.size() == m.meshes.size());
        std::size_t total = 0;
        for (std::size_t i = 0; i < m.meshes.size(); ++i) {
            const auto& idx = lod.meshIndices[i];
            REQUIRE(idx.size() % 3 == 0);
            for (std::uint32_t v : idx) REQUIRE(v < m.meshes[i].positions.size());
            // Each mesh keeps something, at most its share of the budget and a half.
            const double share = double(r.budget) * m.meshes[i].triangleCount() / m.triangleCount();
            CHECK(idx.size() / 3 >= 1);
            CHECK(double(idx.size() / 3) <= std::max(1.0, 1.5 * share) + 1.0);
            total += idx.size() / 3;
        }
        CHECK(total == lod.triangles);
        CHECK(lod.triangles <= r.budget * 3 / 2);
        CHECK(lod.triangles >= r.budget / 4);  // not simplified away
        CHECK(app::movingDetailText(m) == "drawing " + std::to_string(lod.triangles) + " of " +
                                              std::to_string(m.triangleCount()) + " triangles while moving");
    }
}

TEST_CASE("buildSceneLod: a big point cloud keeps exactly the point budget, and the text says both") {
    app::SceneModel m = pointCloud(50000);
    m.meshes.push_back(wavyGrid(100, 0.5f));
    m.lod = app::buildSceneLod(m, {2000, 7000});
    REQUIRE(m.lod.simplifiesPoints());
    CHECK(m.lod.pointIndices == app::stratifiedSubset(50000, 7000));
    CHECK(m.lod.points == 7000);
    CHECK(m.lod.bytes() >= 7000 * sizeof(std::uint32_t));
    CHECK(app::movingDetailText(m) == "drawing " + std::to_string(m.lod.triangles) + " of " +
                                          std::to_string(m.triangleCount()) + " triangles and 7000 of 50000 points while moving");
}

TEST_CASE("buildSceneLod: a cancelled build is inactive") {
    app::SceneModel m = pointCloud(10000);
    m.meshes.push_back(wavyGrid(60, 0.0f));
    const std::atomic<bool> cancel{true};
    const app::SceneLod lod = app::buildSceneLod(m, {100, 100}, &cancel);
    CHECK_FALSE(lod.active());
}

// The splats' detail while flying (app/gfx/splat_detail): importance ranks, the kept count and the
// subset of an order. Pure functions, no GL (linked into splat_tests).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "gfx/splat_detail.h"

namespace {

// n random splats: opacity in (0, 1), scales over two decades.
void randomSplats(std::size_t n, std::uint32_t seed, app::ScenePoints& points, app::SceneSplats& g) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (std::size_t i = 0; i < n; ++i) {
        points.positions.push_back({u(rng), u(rng), u(rng)});
        g.scales.push_back({std::pow(10.0f, -3.0f + 2.0f * u(rng)), std::pow(10.0f, -3.0f + 2.0f * u(rng)),
                            std::pow(10.0f, -3.0f + 2.0f * u(rng))});
        g.rotations.push_back(glm::quat(1, 0, 0, 0));
        g.opacities.push_back(0.01f + 0.98f * u(rng));
        g.sh.insert(g.sh.end(), {0.0f, 0.0f, 0.0f});
    }
}

float importanceOf(const app::SceneSplats& g, std::size_t i) {
    glm::vec3 s = g.scales[i];
    std::sort(&s[0], &s[0] + 3);
    return g.opacities[i] * s[1] * s[2];
}

}  // namespace

TEST_CASE("splatDetailRanks: a permutation, more opacity x area ranks first (random inputs)") {
    for (std::uint32_t seed : {1u, 2u, 3u}) {
        app::ScenePoints points;
        app::SceneSplats g;
        randomSplats(2000, seed, points, g);
        const std::vector<std::uint32_t> ranks = app::splatDetailRanks(points, g);
        REQUIRE(ranks.size() == 2000);
        std::vector<std::uint32_t> sorted = ranks;
        std::sort(sorted.begin(), sorted.end());
        std::vector<std::uint32_t> iota(2000);
        std::iota(iota.begin(), iota.end(), 0u);
        CHECK(sorted == iota);
        // Splat at rank r is at least as important as the one at rank r + 1.
        std::vector<std::size_t> byRank(2000);
        for (std::size_t i = 0; i < 2000; ++i) byRank[ranks[i]] = i;
        std::size_t wrong = 0;
        for (std::size_t r = 0; r + 1 < 2000; ++r) wrong += importanceOf(g, byRank[r]) < importanceOf(g, byRank[r + 1]);
        CHECK(wrong == 0);
    }
}

TEST_CASE("splatDetailRanks: equal splats (and points-only data) are thinned evenly over the index range") {
    app::ScenePoints points;
    points.positions.assign(10000, glm::vec3(0.0f));
    const app::SceneSplats none;  // points only
    app::SceneSplats equal;
    equal.scales.assign(10000, glm::vec3(0.01f));
    equal.rotations.assign(10000, glm::quat(1, 0, 0, 0));
    equal.opacities.assign(10000, 0.5f);
    equal.sh.assign(30000, 0.0f);
    for (const app::SceneSplats* g : {&none, static_cast<const app::SceneSplats*>(&equal)}) {
        const std::vector<std::uint32_t> ranks = app::splatDetailRanks(points, *g);
        REQUIRE(ranks.size() == 10000);
        // Keep a quarter: each tenth of the file keeps 250 +- 25 % (a file-order cut would keep 1000 or 0).
        for (int block = 0; block < 10; ++block) {
            int kept = 0;
            for (int i = block * 1000; i < (block + 1) * 1000; ++i) kept += ranks[i] < 2500;
            CHECK(kept > 187);
            CHECK(kept < 313);
        }
    }
    CHECK(app::splatDetailRanks(app::ScenePoints{}, none).empty());
}

TEST_CASE("splatDetailKeep: round(fraction x n) within [1, n]") {
    struct Row {
        std::size_t n;
        float fraction;
        std::size_t keep;
    };
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (const Row& r : {Row{0, 0.5f, 0}, Row{10, 1.0f, 10}, Row{10, 2.0f, 10}, Row{10, 0.25f, 3}, Row{10, 0.24f, 2},
                         Row{10, 0.0f, 1}, Row{10, -1.0f, 1}, Row{10, nan, 10}, Row{200000, 0.1f, 20000}}) {
        CAPTURE(r.n);
        CAPTURE(r.fraction);
        CHECK(app::splatDetailKeep(r.n, r.fraction) == r.keep);
    }
}

TEST_CASE("splatDetailSubset: the entries ranked below keep, in the order's own order (random inputs)") {
    std::mt19937 rng(7);
    for (std::size_t n : {1u, 2u, 100u, 5000u}) {
        std::vector<std::uint32_t> ranks(n);
        std::iota(ranks.begin(), ranks.end(), 0u);
        std::shuffle(ranks.begin(), ranks.end(), rng);
        // An order of some of the splats (those "in front"), shuffled.
        std::vector<std::uint32_t> order;
        for (std::uint32_t i = 0; i < n; ++i)
            if (rng() % 4 != 0 || n == 1) order.push_back(i);
        std::shuffle(order.begin(), order.end(), rng);
        for (std::size_t keep : {std::size_t(0), std::size_t(1), n / 3, n, n + 5}) {
            std::vector<std::uint32_t> out{12345u};  // replaced, not appended to
            app::splatDetailSubset(order, ranks, keep, out);
            std::vector<std::uint32_t> want;
            for (std::uint32_t i : order)
                if (ranks[i] < keep) want.push_back(i);
            CAPTURE(n);
            CAPTURE(keep);
            CHECK(out == want);
        }
    }
}

// Density thinning of the viewport's overlays (ScreenCells, thinLabels) and the per-edit work of a
// drag on a long path (diagnostics checked when the drag ends).
#include <doctest/doctest.h>
#include <algorithm>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <vector>

#include "campath/diagnostic.h"
#include "model/document_edits.h"
#include "model/editor_state.h"
#include "model/label_thinning.h"
#include "model/screen_cells.h"
#include "model/velocity_drag.h"

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

}  // namespace

TEST_CASE("screen cells: cell of a pixel, outside and non-finite points in none") {
    app::ScreenCells g;
    g.reset(100.0f, 50.0f, 10.0f, 20.0f);
    CHECK(g.columns() == 10);
    CHECK(g.rows() == 3);  // 50 / 20 rounded up
    struct Case {
        float x, y;
        long cell;
    };
    const Case cases[] = {
        {0.0f, 0.0f, 0},      {9.99f, 19.99f, 0}, {10.0f, 0.0f, 1},  {99.9f, 49.9f, 29}, {55.0f, 25.0f, 15},
        {-0.01f, 5.0f, -1},   {100.0f, 5.0f, -1}, {5.0f, 50.0f, -1}, {kNaN, 5.0f, -1},   {5.0f, kInf, -1},
    };
    for (const Case& c : cases) {
        CAPTURE(c.x);
        CAPTURE(c.y);
        CHECK(g.cellOf(c.x, c.y) == c.cell);
    }
    CHECK(g.take(55.0f, 25.0f));
    CHECK_FALSE(g.take(51.0f, 39.0f));  // the same cell
    CHECK(g.taken(59.0f, 20.0f));
    CHECK_FALSE(g.taken(61.0f, 20.0f));
    CHECK_FALSE(g.take(-5.0f, 5.0f));  // outside: nothing to take
    CHECK_FALSE(g.taken(-5.0f, 5.0f));

    g.reset(-1.0f, kNaN, 0.0f, kNaN);  // bad sizes: an empty grid, cells of 1 pixel
    CHECK(g.columns() == 0);
    CHECK(g.cellOf(0.0f, 0.0f) == -1);
    CHECK_FALSE(g.anyFreeOnLine(0.0f, 0.0f, 10.0f, 10.0f));
}

TEST_CASE("screen cells: a taken line has no free cell left on it, lines off the grid have none") {
    app::ScreenCells g;
    g.reset(64.0f, 64.0f, 4.0f, 4.0f);
    CHECK(g.anyFreeOnLine(2.0f, 2.0f, 60.0f, 30.0f));
    g.takeLine(2.0f, 2.0f, 60.0f, 30.0f);
    CHECK_FALSE(g.anyFreeOnLine(2.0f, 2.0f, 60.0f, 30.0f));
    CHECK_FALSE(g.anyFreeOnLine(30.0f, 16.0f, 31.0f, 16.5f));  // a piece of it
    CHECK(g.anyFreeOnLine(2.0f, 60.0f, 60.0f, 60.0f));          // elsewhere
    CHECK_FALSE(g.anyFreeOnLine(-100.0f, -5.0f, 200.0f, -5.0f));  // above the grid
    CHECK_FALSE(g.anyFreeOnLine(kNaN, 0.0f, 10.0f, 10.0f));
    // A line from far outside that crosses the grid is clipped, not skipped.
    CHECK(g.anyFreeOnLine(-1e9f, 50.0f, 1e9f, 50.0f));
    g.takeLine(-1e9f, 50.0f, 1e9f, 50.0f);
    CHECK_FALSE(g.anyFreeOnLine(0.0f, 50.0f, 63.0f, 50.0f));
}

TEST_CASE("screen cells: over random lines, every point of a taken line is in a taken cell") {
    std::mt19937 rng(19);
    std::uniform_real_distribution<float> coord(-40.0f, 340.0f), t01(0.0f, 1.0f), cell(1.0f, 12.0f);
    for (int round = 0; round < 200; ++round) {
        app::ScreenCells g;
        g.reset(300.0f, 200.0f, cell(rng), cell(rng));
        const float ax = coord(rng), ay = coord(rng), bx = coord(rng), by = coord(rng);
        g.takeLine(ax, ay, bx, by);
        CAPTURE(round);
        CHECK_FALSE(g.anyFreeOnLine(ax, ay, bx, by));
        for (int k = 0; k < 50; ++k) {
            const float t = t01(rng);
            const float x = ax + (bx - ax) * t, y = ay + (by - ay) * t;
            if (g.cellOf(x, y) >= 0) CHECK(g.taken(x, y));
        }
    }
}

TEST_CASE("label thinning: one label per cell, the nearest wins, the kept key always") {
    using C = app::LabelCandidate;
    constexpr std::size_t none = static_cast<std::size_t>(-1);
    struct Case {
        const char* what;
        std::vector<C> candidates;
        std::size_t keep;
        std::vector<std::size_t> expected;
    };
    const Case cases[] = {
        {"nothing", {}, none, {}},
        {"apart: both", {{5, 5, 3.0f, 0}, {45, 5, 9.0f, 1}}, none, {0, 1}},
        {"one cell: the nearer", {{5, 5, 3.0f, 0}, {30, 15, 2.0f, 7}}, none, {7}},
        {"one cell, same depth: the lower key", {{5, 5, 2.0f, 9}, {30, 15, 2.0f, 4}}, none, {4}},
        {"the kept key wins its cell though farther", {{5, 5, 1.0f, 0}, {6, 6, 50.0f, 3}, {7, 7, 0.5f, 5}}, 3, {3}},
        {"off the screen and non-finite dropped",
         {{-1, 5, 1.0f, 0}, {5, 100, 1.0f, 1}, {kNaN, 5, 1.0f, 2}, {5, 5, kNaN, 3}, {85, 5, 1.0f, 4}},
         none,
         {}},
        {"rows of 20 px", {{5, 5, 1.0f, 0}, {5, 25, 2.0f, 1}, {5, 39, 1.0f, 2}}, none, {0, 2}},
    };
    std::vector<std::size_t> out;
    for (const Case& c : cases) {
        CAPTURE(c.what);
        app::thinLabels(c.candidates, 80.0f, 60.0f, 40.0f, 20.0f, c.keep, out);
        CHECK(out == c.expected);
    }
}

TEST_CASE("label thinning: over random candidates, each occupied cell shows exactly its nearest key") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> x(-20.0f, 660.0f), y(-20.0f, 380.0f), depth(0.1f, 100.0f);
    for (int round = 0; round < 100; ++round) {
        std::vector<app::LabelCandidate> candidates;
        const int n = 1 + static_cast<int>(rng() % 2000);
        for (int i = 0; i < n; ++i) candidates.push_back({x(rng), y(rng), depth(rng), static_cast<std::size_t>(i)});
        const std::size_t keep = rng() % static_cast<std::size_t>(n);
        std::vector<std::size_t> out;
        app::thinLabels(candidates, 640.0f, 360.0f, 40.0f, 20.0f, keep, out);
        app::ScreenCells g;
        g.reset(640.0f, 360.0f, 40.0f, 20.0f);
        std::map<long, std::size_t> best;  // cell -> expected key
        for (const app::LabelCandidate& c : candidates) {
            const long cell = g.cellOf(c.x, c.y);
            if (cell < 0) continue;
            auto it = best.find(cell);
            if (it == best.end()) {
                best[cell] = c.key;
                continue;
            }
            const app::LabelCandidate& o = candidates[it->second];
            if (o.key == keep) continue;
            if (c.key == keep || c.depth < o.depth) it->second = c.key;
        }
        std::vector<std::size_t> expected;
        for (const auto& [cell, key] : best) expected.push_back(key);
        std::sort(expected.begin(), expected.end());
        CAPTURE(round);
        CHECK(out == expected);
        CHECK(out.size() <= static_cast<std::size_t>(g.columns() * g.rows()));
        if (g.cellOf(candidates[keep].x, candidates[keep].y) >= 0)
            CHECK(std::binary_search(out.begin(), out.end(), keep));
    }
}

namespace {

// n keys on a line; key 5 stops (velocity 0).
campath::Document lineWithStop(int n) {
    std::vector<campath::Keyframe> keys;
    for (int i = 0; i < n; ++i) {
        campath::Keyframe k;
        k.position = {3.0 * i, 1.0, 0.0};
        k.lookAt = {3.0 * i + 1.0, 1.0, 0.0};
        k.velocity = i == 5 ? 0.0 : 2.0;
        k.tangentLength = 1.0;
        keys.push_back(k);
    }
    campath::Document d;
    d.keyframes = campath::KeyframeList(keys);
    return d;
}

}  // namespace

TEST_CASE("document edits: a drag on a long path checks the document when it ends, a short one live") {
    struct Case {
        int keys;
        bool live;
    };
    for (const Case c : {Case{20, true}, Case{static_cast<int>(app::kLiveDiagnosticsUpTo) + 1, false}}) {
        CAPTURE(c.keys);
        app::EditorState s;
        app::replaceDocument(s, lineWithStop(c.keys), "");
        REQUIRE_FALSE(campath::hasErrors(s.diagnostics));
        REQUIRE(app::beginVelocityDrag(s, 6));
        app::dragVelocity(s, 0.0);  // keys 5 and 6 both stop: segment 5 never arrives
        CHECK(s.document.keyframes[6].velocity == 0.0);
        CHECK(campath::hasErrors(s.diagnostics) == c.live);
        CHECK(s.diagnosticsStale == !c.live);
        app::endVelocityDrag(s);
        CHECK_FALSE(s.diagnosticsStale);
        CHECK(campath::hasErrors(s.diagnostics));
        REQUIRE(s.keyProblems.size() == static_cast<std::size_t>(c.keys));
        CHECK(s.keyProblems[5] == app::KeyProblem::Error);
        CHECK(s.keyProblems[6] == app::KeyProblem::Error);
    }
}

TEST_CASE("label thinning: drawn labels never overlap each other or a reserved box") {
    using app::LabelCandidate;
    const std::size_t none = std::numeric_limits<std::size_t>::max();
    // Boxes 30 x 10 px to the right of the anchor.
    const auto label = [](float x, float y, float depth, std::size_t key) {
        return LabelCandidate{x, y, depth, key, 0.0f, 0.0f, 30.0f, 10.0f};
    };
    struct Case {
        const char* what;
        std::vector<LabelCandidate> candidates;
        std::vector<app::LabelBox> reserved;
        std::size_t keep;
        std::vector<std::size_t> expected;
    };
    const std::vector<Case> cases = {
        {"neighbouring cells, overlapping boxes: the nearer", {label(38, 5, 2.0f, 0), label(41, 6, 1.0f, 1)}, {}, none, {1}},
        {"neighbouring cells, boxes apart", {label(5, 5, 2.0f, 0), label(41, 6, 1.0f, 1)}, {}, none, {0, 1}},
        {"touching boxes are both drawn", {label(5, 5, 2.0f, 0), label(45, 5, 1.0f, 1)}, {}, none, {0, 1}},
        {"the kept key wins though farther", {label(38, 5, 9.0f, 4), label(41, 6, 1.0f, 1)}, {}, 4, {4}},
        {"a reserved box drops a label", {label(5, 5, 1.0f, 0), label(45, 25, 1.0f, 1)}, {{0, 0, 60, 12}}, none, {1}},
        {"but not the kept key", {label(5, 5, 1.0f, 0)}, {{0, 0, 60, 12}}, 0, {0}},
        {"a box cut by the screen's edge is left out", {label(60, 5, 1.0f, 0), label(5, 55, 1.0f, 1)}, {}, none, {}},
        {"unless it is the kept key's", {label(60, 5, 1.0f, 0)}, {}, 0, {0}},
    };
    std::vector<std::size_t> out;
    for (const Case& c : cases) {
        CAPTURE(c.what);
        app::thinLabels(c.candidates, 80.0f, 60.0f, 40.0f, 20.0f, c.keep, out, c.reserved);
        CHECK(out == c.expected);
    }
    // Property over random dense paths: no two drawn boxes overlap, none covers the reserved box,
    // the kept key is drawn, and every cell winner left out overlaps a drawn or reserved box.
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> x(-20.0f, 660.0f), y(-20.0f, 380.0f), depth(0.1f, 100.0f), wide(8.0f, 60.0f);
    const app::LabelBox hud{6.0f, 4.0f, 400.0f, 22.0f};
    const auto boxOf = [](const LabelCandidate& c) { return app::LabelBox{c.x + c.left, c.y + c.top, c.x + c.right, c.y + c.bottom}; };
    const auto overlap = [](const app::LabelBox& a, const app::LabelBox& b) {
        return a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
    };
    for (int round = 0; round < 50; ++round) {
        std::vector<LabelCandidate> candidates;
        const int n = 1 + static_cast<int>(rng() % 3000);
        for (int i = 0; i < n; ++i)
            candidates.push_back({x(rng), y(rng), depth(rng), static_cast<std::size_t>(i), 5.0f, -17.0f, 5.0f + wide(rng), 0.0f});
        const std::size_t keep = rng() % static_cast<std::size_t>(n);
        std::vector<std::size_t> winners, drawn;
        app::thinLabels(candidates, 640.0f, 360.0f, 40.0f, 20.0f, keep, winners);  // points: the cell winners
        for (auto& c : candidates) c.bottom = 0.0f, c.top = -17.0f;
        app::thinLabels(candidates, 640.0f, 360.0f, 40.0f, 20.0f, keep, drawn, {hud});
        const bool keepOnScreen = std::find(winners.begin(), winners.end(), keep) != winners.end();
        CHECK((std::find(drawn.begin(), drawn.end(), keep) != drawn.end()) == keepOnScreen);
        for (std::size_t a = 0; a < drawn.size(); ++a) {
            const app::LabelBox box = boxOf(candidates[drawn[a]]);
            if (drawn[a] != keep) {
                CHECK_FALSE(overlap(box, hud));
                CHECK((box.left >= 0.0f && box.top >= 0.0f && box.right <= 640.0f && box.bottom <= 360.0f));
            }
            for (std::size_t b = a + 1; b < drawn.size(); ++b) CHECK_FALSE(overlap(box, boxOf(candidates[drawn[b]])));
        }
        for (std::size_t w : winners) {
            if (std::find(drawn.begin(), drawn.end(), w) != drawn.end()) continue;
            const app::LabelBox box = boxOf(candidates[w]);
            bool blocked = overlap(box, hud) || box.left < 0.0f || box.top < 0.0f || box.right > 640.0f || box.bottom > 360.0f;
            for (std::size_t d : drawn) blocked = blocked || overlap(boxOf(candidates[w]), boxOf(candidates[d]));
            CHECK(blocked);
        }
        CHECK(std::is_sorted(drawn.begin(), drawn.end()));
    }
}

// ArcLengthPool (issue 19, memory per key): the tables of a path in shared blocks. Each test
// compares what the pool holds against the tables built on their own.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "campath/detail/arc_length_pool.h"
#include "campath/detail/arc_length_table.h"
#include "campath/camera_path.h"
#include "test_support.h"

using campath::ArcLengthEntry;
using campath::ArcLengthMeasure;
using campath::ArcLengthMethod;
using campath::ArcLengthPool;
using campath::ArcLengthTable;
using campath::HermiteSegment;
using campath::PathSettings;

namespace {

// n seeded random curves (positions and tangents in [-10, 10]).
std::vector<HermiteSegment> randomCurves(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> x(-10.0, 10.0);
    std::vector<HermiteSegment> curves;
    for (std::size_t i = 0; i < n; ++i)
        curves.emplace_back(glm::dvec3(x(rng), x(rng), x(rng)), glm::dvec3(x(rng), x(rng), x(rng)),
                            glm::dvec3(x(rng), x(rng), x(rng)), glm::dvec3(x(rng), x(rng), x(rng)));
    return curves;
}

// A synthetic table of n breakpoints whose values name it (tag): the pool does not read them.
std::vector<ArcLengthEntry> taggedTable(std::size_t n, double tag) {
    std::vector<ArcLengthEntry> t(n);
    for (std::size_t k = 0; k < n; ++k) t[k] = {static_cast<double>(k) / static_cast<double>(n - 1), tag + static_cast<double>(k)};
    return t;
}

// True when slot i of `pool` holds exactly `table`.
bool holds(const ArcLengthPool& pool, std::size_t i, const std::vector<ArcLengthEntry>& table) {
    const ArcLengthPool::Slot& slot = pool.slot(i);
    if (slot.count != table.size() || slot.capacity < slot.count) return false;
    const ArcLengthEntry* e = pool.entries(slot);
    for (std::size_t k = 0; k < table.size(); ++k)
        if (e[k].u != table[k].u || e[k].s != table[k].s) return false;
    return true;
}

}  // namespace

TEST_CASE("arc-length pool: writers split as a parallel bake does give every table exactly, in every method") {
    const std::vector<HermiteSegment> curves = randomCurves(300, 19);
    for (const ArcLengthMethod method : {ArcLengthMethod::Accurate, ArcLengthMethod::Table, ArcLengthMethod::TableLerp,
                                         ArcLengthMethod::Midpoint, ArcLengthMethod::Variance}) {
        // Parts of 1, 7 and 292 segments; expected sizes too small (extra blocks) and too large.
        for (const std::size_t expectedPerSegment : {std::size_t{1}, std::size_t{40}}) {
            CAPTURE(static_cast<int>(method));
            CAPTURE(expectedPerSegment);
            PathSettings settings;
            settings.arcLength = method;
            settings.arcLengthSamples = 25;
            ArcLengthPool pool;
            pool.reset(curves.size());
            const std::size_t cuts[] = {0, 1, 8, curves.size()};
            std::vector<ArcLengthEntry> scratch;
            bool withinEstimates = true;  // every part's tables fit its writer's first block
            for (int part = 2; part >= 0; --part) {  // adopted out of order: slots are re-pointed
                const std::size_t estimate = (cuts[part + 1] - cuts[part]) * expectedPerSegment;
                ArcLengthPool::Writer writer(estimate);
                std::size_t stored = 0;
                for (std::size_t i = cuts[part]; i < cuts[part + 1]; ++i) {
                    ArcLengthTable::build(curves[i], settings, scratch);
                    pool.setSlot(i, writer.store(scratch));
                    stored += scratch.size();
                }
                withinEstimates = withinEstimates && stored <= std::max<std::size_t>(estimate, 64);
                pool.adopt(std::move(writer), cuts[part], cuts[part + 1]);
            }
            std::size_t total = 0;
            for (std::size_t i = 0; i < curves.size(); ++i) {
                const ArcLengthMeasure measure = ArcLengthTable::build(curves[i], settings, scratch);
                total += scratch.size();
                REQUIRE(holds(pool, i, scratch));
                // The inverse on the pool's copy is the standalone table's, bit for bit.
                const ArcLengthTable alone(curves[i], settings);
                const ArcLengthPool::Slot& slot = pool.slot(i);
                for (int k = 0; k <= 20; ++k) {
                    const double d = measure.length * k / 20.0;
                    CHECK(ArcLengthTable::parameterAt(curves[i], method, pool.entries(slot), slot.count, measure, d) ==
                          alone.parameterAt(curves[i], d));
                }
            }
            // Every writer's last block was cut to its used part; only short-estimate overflow
            // blocks before it may keep a tail.
            CHECK(pool.entriesInUse() == total);
            CHECK(pool.entriesHeld() >= total);
            if (withinEstimates) CHECK(pool.entriesHeld() == total);
            if (expectedPerSegment == 40 && method != ArcLengthMethod::Midpoint && method != ArcLengthMethod::Variance)
                CHECK(withinEstimates);
        }
    }
}

TEST_CASE("arc-length pool: edits in place, moves to the edit block, compaction, deep copies") {
    constexpr std::size_t kSlots = 64;
    ArcLengthPool pool;
    pool.reset(kSlots);
    std::vector<std::vector<ArcLengthEntry>> expected(kSlots);
    ArcLengthPool::Writer writer(kSlots * 10);
    for (std::size_t i = 0; i < kSlots; ++i) {
        expected[i] = taggedTable(10, 1000.0 * static_cast<double>(i));
        pool.setSlot(i, writer.store(expected[i]));
    }
    pool.adopt(std::move(writer), 0, kSlots);
    const auto allHeld = [&] {
        for (std::size_t i = 0; i < kSlots; ++i)
            if (!holds(pool, i, expected[i])) return false;
        return true;
    };
    REQUIRE(allHeld());

    SUBCASE("a table that fits its place stays there") {
        const ArcLengthPool::Slot before = pool.slot(5);
        for (const std::size_t n : {std::size_t{10}, std::size_t{3}, std::size_t{2}, std::size_t{10}}) {
            expected[5] = taggedTable(n, 7.0 * static_cast<double>(n));
            pool.assign(5, expected[5]);
            CHECK(pool.slot(5).block == before.block);
            CHECK(pool.slot(5).offset == before.offset);
            CHECK(pool.slot(5).capacity == before.capacity);
        }
        CHECK(allHeld());
        CHECK(pool.entriesInUse() == kSlots * 10);
    }
    SUBCASE("a larger table moves, with room to grow by a quarter, and leaves the others alone") {
        expected[7] = taggedTable(12, 0.5);
        pool.assign(7, expected[7]);
        CHECK(pool.slot(7).capacity == 15);
        const ArcLengthPool::Slot moved = pool.slot(7);
        expected[7] = taggedTable(15, 0.25);  // fits the room: stays
        pool.assign(7, expected[7]);
        CHECK(pool.slot(7).offset == moved.offset);
        CHECK(pool.slot(7).block == moved.block);
        CHECK(allHeld());
        CHECK(pool.entriesInUse() == kSlots * 10 - 10 + 15);
    }
    SUBCASE("growing tables compact the pool when the unused places pile up; a copy is not affected") {
        const ArcLengthPool copy = pool;
        const std::vector<std::vector<ArcLengthEntry>> copied = expected;
        std::size_t maxHeld = 0;
        for (std::size_t n = 11; n <= 3000; n = n * 5 / 4 + 1) {
            for (std::size_t i = 0; i < kSlots; i += 3) {
                expected[i] = taggedTable(n, static_cast<double>(i * 7919 + n));
                pool.assign(i, expected[i]);
            }
            REQUIRE(allHeld());
            maxHeld = std::max(maxHeld, pool.entriesHeld());
            // Unused places never exceed half the used ones for long: at most the bound, plus one
            // round of moves (each up to 1.25 x 3000 breakpoints) past it.
            CHECK(pool.entriesHeld() <= pool.entriesInUse() + pool.entriesInUse() / 2 + 65536 + 22 * 3750 + 4096);
        }
        CHECK(maxHeld > 65536);  // compaction was reached
        for (std::size_t i = 0; i < kSlots; ++i) CHECK(holds(copy, i, copied[i]));
    }
}

TEST_CASE("arc-length pool in a path: edits that grow and shrink tables (moves to the edit block) match a full bake") {
    std::mt19937_64 rng(1919);
    std::uniform_real_distribution<double> shift(-4.0, 4.0);
    for (const ArcLengthMethod method : {ArcLengthMethod::Accurate, ArcLengthMethod::Midpoint}) {
        CAPTURE(static_cast<int>(method));
        PathSettings s;
        s.arcLength = method;
        campath::Document doc = testing::randomDocument(rng, 40, s);
        campath::CameraPath incremental(doc);
        for (int edit = 0; edit < 400; ++edit) {
            const std::size_t k = 3 + rng() % (doc.keyframes.size() - 6);
            campath::Keyframe changed = doc.keyframes[k];
            // Long tangents make loops (more pieces: the table moves), short ones shrink it again.
            changed.tangentLength = edit % 2 == 0 ? 20.0 + 20.0 * std::abs(shift(rng)) : 0.05;
            changed.position += glm::dvec3(shift(rng), shift(rng), shift(rng));
            doc.keyframes.set(k, changed);
            incremental.updateKeyframe(doc, k);
        }
        const campath::CameraPath full(doc);
        REQUIRE(full.segmentCount() == incremental.segmentCount());
        for (std::size_t i = 0; i < full.segmentCount(); ++i) CHECK(full.segment(i).length == incremental.segment(i).length);
        // A copy evaluates as its original.
        const campath::CameraPath copy = incremental;
        for (int j = 0; j <= 400; ++j) {
            const double t = full.duration() * j / 400;
            const campath::CameraPose a = full.evaluate(t), b = incremental.evaluate(t);
            CHECK(glm::length(a.position - b.position) < 1e-9);
            CHECK(copy.evaluate(t).position == b.position);
        }
    }
}

#include <algorithm>
#include <atomic>
#include <random>
#include <stdexcept>
#include <vector>

#include <doctest/doctest.h>

#include "campath/camera_path.h"
#include "campath/detail/parallel_for.h"
#include "test_support.h"

TEST_CASE("parallelFor: every index exactly once, in chunks that do not overlap") {
    struct Case {
        std::size_t count, minPerThread;
    };
    for (const Case c : {Case{0, 1}, Case{1, 1}, Case{2, 1}, Case{7, 3}, Case{3999, 2000}, Case{4000, 2000},
                         Case{4001, 2000}, Case{100000, 2000}, Case{5, 0}}) {
        CAPTURE(c.count);
        CAPTURE(c.minPerThread);
        std::vector<std::atomic<int>> visits(c.count);
        std::atomic<int> calls{0}, badRanges{0};
        campath::parallelFor(c.count, c.minPerThread, [&](std::size_t begin, std::size_t end) {
            if (!(begin <= end && end <= c.count)) ++badRanges;  // (doctest asserts stay on this thread)
            ++calls;
            for (std::size_t i = begin; i < end; ++i) ++visits[i];
        });
        CHECK(badRanges.load() == 0);
        std::size_t once = 0;
        for (std::size_t i = 0; i < c.count; ++i) once += visits[i].load() == 1;
        CHECK(once == c.count);
        CHECK(calls.load() <= static_cast<int>(campath::kMaxBakeThreads));
        if (c.count == 0) CHECK(calls.load() == 0);
        // Below two chunks' worth the caller's thread does it all, in one call.
        if (c.count > 0 && c.count < 2 * std::max<std::size_t>(1, c.minPerThread)) CHECK(calls.load() == 1);
    }
}

TEST_CASE("parallelFor: an exception of a chunk reaches the caller after all chunks ran") {
    std::atomic<std::size_t> done{0};
    CHECK_THROWS_AS(campath::parallelFor(10000, 100,
                                         [&](std::size_t begin, std::size_t end) {
                                             done += end - begin;
                                             if (begin == 0) throw std::runtime_error("chunk 0");
                                         }),
                    std::runtime_error);
    CHECK(done.load() == 10000);
}

TEST_CASE("CameraPath: a bake split over threads gives each segment the bits of a one-thread bake") {
    // 6,000 keys bake on several threads (kMinSegmentsPerThread 2,000); a window of 6 keys around
    // segment i bakes in one thread and holds everything segment i's geometry reads.
    std::mt19937_64 rng(6000);
    const campath::Document doc = testing::randomDocument(rng, 6000);
    const campath::CameraPath big(doc);
    const campath::CameraPath again(doc);
    REQUIRE(big.segmentCount() == 5999);
    const auto& keys = doc.keyframes.keys();
    for (std::size_t i = 2; i + 3 < keys.size(); i += 211) {
        CAPTURE(i);
        const campath::CameraPath window(testing::documentOf(
            std::vector<campath::Keyframe>(keys.begin() + static_cast<std::ptrdiff_t>(i - 2), keys.begin() + static_cast<std::ptrdiff_t>(i + 4))));
        CHECK(big.segment(i).length == window.segment(2).length);
        CHECK(big.keyTangent(i) == window.keyTangent(2));
        for (double u : {0.0, 0.125, 0.5, 0.9, 1.0}) CHECK(big.curvePoint(i, u) == window.curvePoint(2, u));
    }
    // Deterministic: two bakes evaluate to the same bits.
    std::uniform_real_distribution<double> t(0.0, big.duration());
    for (int k = 0; k < 2000; ++k) {
        const double at = t(rng);
        REQUIRE(big.positionAt(at) == again.positionAt(at));
    }
}

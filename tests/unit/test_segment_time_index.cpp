#include <random>

#include <doctest/doctest.h>

#include "campath/segment_time_index.h"

using campath::SegmentTimeIndex;

TEST_CASE("segment time index: start times, find and updates agree with a plain prefix sum") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> dur(0.0, 3.0);
    for (std::size_t n : {1u, 2u, 3u, 5u, 8u, 13u, 100u}) {
        std::vector<double> d(n);
        for (double& x : d) x = dur(rng);
        d[n / 2] = 0.0;  // a zero-duration segment is skipped by find
        SegmentTimeIndex index;
        index.assign(d);
        for (int edit = 0; edit < 20; ++edit) {
            const std::size_t i = rng() % n;
            d[i] = edit % 5 == 0 ? 0.0 : dur(rng);
            index.set(i, d[i]);
        }
        double prefix = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            CHECK(index.startTime(i) == doctest::Approx(prefix).epsilon(1e-13));
            CHECK(index.duration(i) == d[i]);
            if (d[i] > 0.0) {
                double start = -1.0;
                const double t = prefix + 0.5 * d[i];
                CHECK(index.find(t, start) == i);
                CHECK(start == doctest::Approx(prefix).epsilon(1e-13));
                // At a segment's own start time find returns that segment exactly.
                CHECK(index.find(index.startTime(i), start) == i);
            }
            prefix += d[i];
        }
        CHECK(index.total() == doctest::Approx(prefix).epsilon(1e-13));
        double start = 0.0;
        CHECK(index.find(index.total(), start) == n);
        CHECK(index.find(index.total() + 1.0, start) == n);
    }
}

TEST_CASE("segment time index: empty") {
    SegmentTimeIndex index;
    index.assign({});
    double start = 1.0;
    CHECK(index.total() == 0.0);
    CHECK(index.find(0.0, start) == 0);
    CHECK(start == 0.0);
}

#include <random>

#include <doctest/doctest.h>

#include "campath/detail/segment_time_index.h"

using campath::SegmentTimeIndex;

TEST_CASE("segment time index: start times, flips, find and updates agree with plain prefix sums") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> dur(0.0, 3.0);
    for (std::size_t n : {1u, 2u, 3u, 5u, 8u, 9u, 13u, 31u, 32u, 33u, 64u, 65u, 100u, 1000u, 1025u, 5000u, 33000u}) {
        std::vector<double> d(n);
        std::vector<std::uint8_t> f(n);
        for (std::size_t i = 0; i < n; ++i) {
            d[i] = dur(rng);
            f[i] = rng() % 4 == 0;
        }
        d[n / 2] = 0.0;  // a zero-duration segment is skipped by find
        SegmentTimeIndex index;
        index.assign(d, f);
        for (int edit = 0; edit < 20; ++edit) {
            const std::size_t i = rng() % n;
            d[i] = edit % 5 == 0 ? 0.0 : dur(rng);
            f[i] = rng() % 3 == 0;
            index.set(i, d[i], f[i]);
        }
        double prefix = 0.0;
        bool parity = false;
        for (std::size_t i = 0; i < n; ++i) {
            CAPTURE(i);
            CHECK(index.startTime(i) == doctest::Approx(prefix).epsilon(1e-13));
            CHECK(index.flipsBefore(i) == parity);
            CHECK(index.duration(i) == d[i]);
            CHECK(index.flip(i) == (f[i] != 0));
            if (d[i] > 0.0) {
                const auto mid = index.find(prefix + 0.5 * d[i]);
                CHECK(mid.segment == i);
                CHECK(mid.start == doctest::Approx(prefix).epsilon(1e-13));
                CHECK(mid.flipsBefore == parity);
                // At a segment's own start time find returns that segment exactly.
                CHECK(index.find(index.startTime(i)).segment == i);
            }
            prefix += d[i];
            parity ^= f[i] != 0;
        }
        CHECK(index.total() == doctest::Approx(prefix).epsilon(1e-13));
        CHECK(index.flipsBefore(n) == parity);
        CHECK(index.find(index.total()).segment == n);
        CHECK(index.find(index.total() + 1.0).segment == n);
        CHECK(index.find(index.total()).flipsBefore == parity);
    }
}

TEST_CASE("segment time index: empty") {
    SegmentTimeIndex index;
    index.assign({}, {});
    CHECK(index.total() == 0.0);
    const auto where = index.find(0.0);
    CHECK(where.segment == 0);
    CHECK(where.start == 0.0);
    CHECK_FALSE(index.flipsBefore(0));
}

TEST_CASE("segment time index: setRange gives the same index as set() on each segment") {
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> dur(0.0, 3.0);
    for (std::size_t n : {1u, 31u, 33u, 1025u, 33000u}) {
        std::vector<double> d(n);
        std::vector<std::uint8_t> f(n);
        for (std::size_t i = 0; i < n; ++i) d[i] = dur(rng);
        SegmentTimeIndex one, range;
        one.assign(d, f);
        range.assign(d, f);
        for (int edit = 0; edit < 20; ++edit) {
            const std::size_t begin = rng() % n, count = std::min<std::size_t>(n - begin, rng() % 100);
            std::vector<double> nd(count);
            std::vector<std::uint8_t> nf(count);
            for (std::size_t j = 0; j < count; ++j) {
                nd[j] = dur(rng);
                nf[j] = rng() % 3 == 0;
                one.set(begin + j, nd[j], nf[j] != 0);
            }
            range.setRange(begin, nd, nf);
            for (std::size_t i = 0; i <= n; i += 1 + n / 50) {
                CHECK(range.startTime(i) == one.startTime(i));
                CHECK(range.flipsBefore(i) == one.flipsBefore(i));
            }
            CHECK(range.total() == one.total());
        }
    }
}

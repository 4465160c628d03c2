#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <doctest/doctest.h>

#include "campath/detail/sin_cos.h"

namespace {

// Distance of a from b in units of b's last place (the spacing of doubles at |b|).
double ulpsFrom(double a, double b) {
    const double gap = std::nextafter(std::abs(b), std::numeric_limits<double>::infinity()) - std::abs(b);
    return std::abs(a - b) / gap;
}

}  // namespace

TEST_CASE("sinCos: within 2 ulp of std::sin and std::cos over random angles of every range") {
    std::mt19937_64 rng(1764);
    struct Range {
        double limit;
        const char* what;
    };
    const Range ranges[] = {{1e-6, "tiny"}, {0.8, "the reduced range"}, {3.2, "slerp angles [0, pi]"},
                            {100.0, "many turns"}, {campath::kSinCosFastRange, "the fast range's end"}};
    for (const Range& range : ranges) {
        CAPTURE(range.what);
        std::uniform_real_distribution<double> angle(-range.limit, range.limit);
        double worst = 0.0;
        for (int i = 0; i < 200000; ++i) {
            const double x = angle(rng);
            const campath::SinCos sc = campath::sinCos(x);
            worst = std::max({worst, ulpsFrom(sc.sin, std::sin(x)), ulpsFrom(sc.cos, std::cos(x))});
        }
        CHECK(worst <= 2.0);
    }
}

TEST_CASE("sinCos: exact values, quadrant boundaries, the library fallback and NaN") {
    const double pi = 3.14159265358979323846;
    const campath::SinCos zero = campath::sinCos(0.0);
    CHECK(zero.sin == 0.0);
    CHECK(zero.cos == 1.0);
    // Either side of each multiple of pi/4 (where the reduction changes quadrant).
    for (int k = -16; k <= 16; ++k) {
        for (double offset : {-1e-12, 0.0, 1e-12}) {
            const double x = k * pi / 4 + offset;
            const campath::SinCos sc = campath::sinCos(x);
            CHECK(std::abs(sc.sin - std::sin(x)) <= 2.3e-16);
            CHECK(std::abs(sc.cos - std::cos(x)) <= 2.3e-16);
        }
    }
    for (double x : {2e5, -7.5e8, 1e300}) {  // beyond the fast range: the library's values
        CHECK(campath::sinCos(x).sin == std::sin(x));
        CHECK(campath::sinCos(x).cos == std::cos(x));
    }
    const campath::SinCos nan = campath::sinCos(std::numeric_limits<double>::quiet_NaN());
    CHECK(std::isnan(nan.sin));
    CHECK(std::isnan(nan.cos));
}

TEST_CASE("sinCosPair: bit for bit sinCos of each lane, the fallback when either lane is out of range") {
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> angle(-10.0, 10.0);
    const auto same = [](const campath::SinCos& x, const campath::SinCos& y) {
        return std::memcmp(&x, &y, sizeof x) == 0;
    };
    std::vector<double> cases;
    for (int i = 0; i < 100000; ++i) cases.push_back(angle(rng));
    for (int k = -8; k <= 8; ++k)  // quadrant boundaries, signed zeros, the fast range's end
        for (double offset : {-1e-13, 0.0, 1e-13}) cases.push_back(k * 0.78539816339744830962 + offset);
    cases.insert(cases.end(), {0.0, -0.0, campath::kSinCosFastRange, -campath::kSinCosFastRange, 2e5, 1e300,
                               std::numeric_limits<double>::quiet_NaN()});
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const double a = cases[i], b = cases[(i * 7919 + 13) % cases.size()];
        campath::SinCos pa, pb;
        campath::sinCosPair(a, b, pa, pb);
        const campath::SinCos ea = campath::sinCos(a), eb = campath::sinCos(b);
        if (std::isnan(a) ? !(std::isnan(pa.sin) && std::isnan(pa.cos)) : !same(pa, ea)) ++mismatches;
        if (std::isnan(b) ? !(std::isnan(pb.sin) && std::isnan(pb.cos)) : !same(pb, eb)) ++mismatches;
    }
    CHECK(mismatches == 0);
}

#include <cmath>
#include <random>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "campath/detail/arc_length_table.h"
#include "reference_arc_length.h"

using campath::ArcLengthMethod;
using campath::ArcLengthTable;
using campath::HermiteSegment;

TEST_CASE("arc length: straight segment with uniform parametrization") {
    const HermiteSegment c({0, 0, 0}, {3, 4, 0}, {3, 4, 0}, {3, 4, 0});
    const ArcLengthTable arc(c, ArcLengthMethod::Accurate, 10);
    CHECK(arc.length() == doctest::Approx(5.0).epsilon(1e-15));
    for (double d : {0.0, 0.5, 1.25, 2.5, 4.999, 5.0}) CHECK(arc.parameterAt(c, d) == doctest::Approx(d / 5.0).epsilon(1e-14));
}

TEST_CASE("arc length: straight segment with zero tangents, s(u) = 3u^2 - 2u^3 (speed 0 at both ends)") {
    const HermiteSegment c({0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {0, 0, 0});
    const ArcLengthTable arc(c, ArcLengthMethod::Accurate, 10);
    CHECK(arc.length() == doctest::Approx(1.0).epsilon(1e-15));
    for (int k = 0; k <= 200; ++k) {
        const double u = k / 200.0;
        const double s = 3 * u * u - 2 * u * u * u;
        CHECK(arc.distanceAt(c, u) == doctest::Approx(s).epsilon(1e-13));
        CHECK(std::abs(arc.parameterAt(c, s) - u) < 1e-9);
        CHECK(std::abs(c.position(arc.parameterAt(c, s)).x - s) < 1e-11);  // the inverse's tolerance is 1e-12 L
    }
}

TEST_CASE("arc length: a cusp (C'(1/2) = 0, the path goes out and comes back)") {
    // T0 = +x, T1 = -x, P0 = P1: C'(u) = (1 - 2u, 0, 0); s(u) = u - u^2, then u^2 - u + 1/2.
    const HermiteSegment c({0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {-1, 0, 0});
    const ArcLengthTable arc(c, ArcLengthMethod::Accurate, 10);
    CHECK(arc.length() == doctest::Approx(0.5).epsilon(1e-14));
    for (int k = 0; k <= 100; ++k) {
        const double d = 0.5 * k / 100.0;
        const double u = arc.parameterAt(c, d);
        const double s = u <= 0.5 ? u - u * u : u * u - u + 0.5;
        CHECK(std::abs(s - d) < 1e-10 * 0.5);  // 1e-10 L
    }
    // Distances within the inverse's tolerance of the cusp (C' = 0 at u = 1/2): the camera must
    // be at the cusp point, not a Newton step of f / |C'| ~ 0 away.
    for (double offset : {-3e-13, -1e-13, 0.0, 1e-13, 3e-13}) {
        const double u = arc.parameterAt(c, 0.25 + offset);
        CHECK(std::abs(c.position(u).x - 0.25) < 1e-9);
    }
}

TEST_CASE("arc length: a point segment has length 0 and returns u = 0") {
    const HermiteSegment c({1, 2, 3}, {1, 2, 3}, {0, 0, 0}, {0, 0, 0});
    for (ArcLengthMethod m : {ArcLengthMethod::Accurate, ArcLengthMethod::Table}) {
        const ArcLengthTable arc(c, m, 10);
        CHECK(arc.length() == 0.0);
        CHECK(arc.parameterAt(c, 0.0) == 0.0);
        CHECK(arc.parameterAt(c, 1.0) == 0.0);
    }
}

TEST_CASE("arc length: accurate mode matches an independent reference on random segments (1e-9 L)") {
    std::mt19937_64 rng(2003);
    std::uniform_real_distribution<double> p(-10, 10), t(-30, 30);
    double worstLength = 0.0, worstPosition = 0.0;
    for (int trial = 0; trial < 40; ++trial) {
        const glm::dvec3 p0(p(rng), p(rng), p(rng)), p1(p(rng), p(rng), p(rng));
        glm::dvec3 t0(t(rng), t(rng), t(rng)), t1(t(rng), t(rng), t(rng));
        if (trial % 8 == 1) t0 = glm::dvec3(0.0);              // zero tangent
        if (trial % 8 == 2) t1 = -t0, t0 = 3.0 * (p1 - p0);    // tight turn
        if (trial % 8 == 3) t0 = t1 = 12.0 * glm::normalize(p0 - p1);  // loop with near-cusps
        const HermiteSegment c(p0, p1, t0, t1);
        const testing::ReferenceArcLength ref(p0, p1, t0, t1);
        const ArcLengthTable arc(c, ArcLengthMethod::Accurate, 10);
        const double L = static_cast<double>(ref.length());
        worstLength = std::max(worstLength, std::abs(arc.length() - L) / L);
        for (int k = 1; k < 25; ++k) {
            const double d = L * k / 25.0;
            const glm::dvec3 mine = c.position(arc.parameterAt(c, d));
            const glm::dvec3 exact = ref.position(ref.parameterAt(d));
            worstPosition = std::max(worstPosition, glm::length(mine - exact) / L);
        }
    }
    MESSAGE("worst relative length error " << worstLength << ", worst position error / L " << worstPosition);
    CHECK(worstLength < 1e-11);
    CHECK(worstPosition < 1e-9);
}

TEST_CASE("arc length: table mode is the thesis' uniform chord table with nearest-entry lookup") {
    const HermiteSegment c({0, 0, 0}, {10, 0, 0}, {0, 0, 20}, {0, 0, -20});
    for (int n : {1, 4, 10, 37}) {
        const ArcLengthTable arc(c, ArcLengthMethod::Table, n);
        CHECK(arc.entryCount() == static_cast<std::size_t>(n) + 1);
        std::vector<double> s(n + 1, 0.0);
        for (int k = 1; k <= n; ++k) s[k] = s[k - 1] + glm::length(c.position(double(k) / n) - c.position(double(k - 1) / n));
        CHECK(arc.length() == doctest::Approx(s[n]).epsilon(1e-14));
        for (int q = 0; q <= 50; ++q) {
            const double d = s[n] * q / 50.0;
            const double u = arc.parameterAt(c, d);
            // u is one of the table's u values, and its s is the nearest to d.
            const double k = u * n;
            REQUIRE(std::abs(k - std::round(k)) < 1e-12);
            const int ki = static_cast<int>(std::round(k));
            for (int j = 0; j <= n; ++j) CHECK(std::abs(s[ki] - d) <= std::abs(s[j] - d) + 1e-12);
        }
    }
}

TEST_CASE("arc length: tableLerp interpolates linearly between the table's entries") {
    const HermiteSegment c({0, 0, 0}, {10, 0, 0}, {0, 0, 20}, {0, 0, -20});
    const ArcLengthTable lerp(c, ArcLengthMethod::TableLerp, 10);
    const ArcLengthTable table(c, ArcLengthMethod::Table, 10);
    CHECK(lerp.length() == table.length());
    // At entries both agree; between them u is linear in distance.
    const double s3 = lerp.distanceAt(c, 0.3), s4 = lerp.distanceAt(c, 0.4);
    CHECK(lerp.parameterAt(c, s3) == doctest::Approx(0.3).epsilon(1e-12));
    CHECK(lerp.parameterAt(c, 0.25 * s3 + 0.75 * s4) == doctest::Approx(0.375).epsilon(1e-12));
}

TEST_CASE("arc length: adaptive chord methods meet their own criteria and converge") {
    const HermiteSegment c({0, 0, 0}, {10, 0, 0}, {0, 0, 30}, {0, 30, 0});
    const testing::ReferenceArcLength ref({0, 0, 0}, {10, 0, 0}, {0, 0, 30}, {0, 30, 0});
    const double L = static_cast<double>(ref.length());
    struct Case {
        ArcLengthMethod method;
        double coarse, fine;
    };
    for (const Case& k : {Case{ArcLengthMethod::Midpoint, 1e-1, 1e-4}, Case{ArcLengthMethod::Variance, 1e-2, 1e-9}}) {
        double errors[2];
        std::size_t entries[2];
        for (int level = 0; level < 2; ++level) {
            campath::PathSettings s;
            s.arcLength = k.method;
            s.midpointTolerance = s.varianceTolerance = level == 0 ? k.coarse : k.fine;
            const ArcLengthTable arc(c, s);
            entries[level] = arc.entryCount();
            CHECK(arc.entryCount() >= 5);  // at least 4 pieces
            CHECK(arc.length() <= L * (1 + 1e-12));  // chords never exceed the arc
            double worst = 0.0;
            for (int q = 1; q < 100; ++q) {
                const double d = arc.length() * q / 100.0;
                const glm::dvec3 mine = c.position(arc.parameterAt(c, d));
                const glm::dvec3 exact = ref.position(ref.parameterAt(d * L / arc.length()));
                worst = std::max(worst, glm::length(mine - exact));
            }
            errors[level] = worst;
        }
        CHECK(entries[1] > entries[0]);
        CHECK(errors[1] < 0.1 * errors[0]);
    }
}

TEST_CASE("arc length: every method is exact on a uniformly parametrized straight segment") {
    const HermiteSegment c({1, 1, 1}, {4, 5, 1}, {3, 4, 0}, {3, 4, 0});
    for (ArcLengthMethod m : {ArcLengthMethod::Accurate, ArcLengthMethod::TableLerp, ArcLengthMethod::Midpoint,
                              ArcLengthMethod::Variance}) {
        campath::PathSettings s;
        s.arcLength = m;
        const ArcLengthTable arc(c, s);
        CHECK(arc.length() == doctest::Approx(5.0).epsilon(1e-14));
        for (double d : {0.7, 2.5, 4.1}) CHECK(arc.parameterAt(c, d) == doctest::Approx(d / 5).epsilon(1e-12));
    }
}

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "campath/detail/view_direction.h"
#include "test_support.h"

using campath::GreatCircleArc;
using campath::ViewCurve;
using campath::ViewInterpolation;

namespace {
glm::dvec3 randomUnit(std::mt19937_64& rng) {
    std::normal_distribution<double> n;
    return glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
}
double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}
}  // namespace

TEST_CASE("slerp: constant angular speed along the great circle, exact ends") {
    std::mt19937_64 rng(1);
    for (int trial = 0; trial < 200; ++trial) {
        const glm::dvec3 a = randomUnit(rng), b = randomUnit(rng);
        const GreatCircleArc arc(a, b);
        const double theta = angleBetween(a, b);
        CHECK(arc.angle() == doctest::Approx(theta).epsilon(1e-12));
        CHECK(arc.at(0.0) == a);
        CHECK(arc.at(1.0) == b);
        for (double u : {0.1, 0.37, 0.5, 0.9}) {
            const glm::dvec3 d = arc.at(u);
            CHECK(glm::length(d) == doctest::Approx(1.0).epsilon(1e-14));
            CHECK(angleBetween(a, d) == doctest::Approx(u * theta).epsilon(1e-9));
            CHECK(angleBetween(d, b) == doctest::Approx((1 - u) * theta).epsilon(1e-9));
            // rotate() carries `a` onto at(u)
            CHECK(glm::length(arc.rotate(a, u) - d) < 1e-12);
        }
    }
}

TEST_CASE("slerp: angle ~ 0 stays put, angle 180 turns about world up and is flagged") {
    const glm::dvec3 z(0, 0, 1);
    const GreatCircleArc same(z, z);
    CHECK(same.angle() == 0.0);
    CHECK(same.at(0.5) == z);
    CHECK_FALSE(same.ambiguous());

    const GreatCircleArc opposite(z, -z);
    CHECK(opposite.ambiguous());
    const glm::dvec3 mid = opposite.at(0.5);
    CHECK(std::abs(mid.y) < 1e-12);            // stays horizontal: rotation about world up
    CHECK(std::abs(std::abs(mid.x) - 1.0) < 1e-12);
    CHECK(glm::length(opposite.at(1.0) + z) < 1e-15);

    const glm::dvec3 up(0, 1, 0);
    const GreatCircleArc overTheTop(up, -up);  // parallel to up: turn about world +X
    CHECK(overTheTop.ambiguous());
    CHECK(std::abs(overTheTop.at(0.5).x) < 1e-12);
    CHECK(std::abs(std::abs(overTheTop.at(0.5).z) - 1.0) < 1e-12);
    for (double u = 0; u <= 1.0; u += 0.05) CHECK(testing::finite(overTheTop.at(u)));
}

TEST_CASE("smooth view interpolation passes through the keys and is C1 across them") {
    std::mt19937_64 rng(5);
    for (int trial = 0; trial < 100; ++trial) {
        glm::dvec3 d[5];
        d[0] = randomUnit(rng);
        for (int i = 1; i < 5; ++i) d[i] = glm::normalize(d[i - 1] + 0.9 * randomUnit(rng));
        // Segments 1 (d1 -> d2) and 2 (d2 -> d3), each with its neighbours.
        const ViewCurve s1(ViewInterpolation::Smooth, d[0], d[1], d[2], d[3]);
        const ViewCurve s2(ViewInterpolation::Smooth, d[1], d[2], d[3], d[4]);
        CHECK(glm::length(s1.at(0.0) - d[1]) < 1e-15);
        CHECK(glm::length(s1.at(1.0) - d[2]) < 1e-15);
        CHECK(glm::length(s2.at(0.0) - d[2]) < 1e-15);
        for (double u = 0.05; u < 1.0; u += 0.1) CHECK(glm::length(s1.at(u)) == doctest::Approx(1.0).epsilon(1e-12));
        // dD/du at the shared key from both sides (one-sided differences, second order): equal.
        // (Before issue 16 the control points were normalize(D +- delta) without projecting delta
        // onto the tangent plane, and the angular speeds differed by atan2(perp, 1 + along) /
        // atan2(perp, 1 - along).)
        const double h = 1e-5;
        const glm::dvec3 left = (3.0 * s1.at(1.0) - 4.0 * s1.at(1.0 - h) + s1.at(1.0 - 2 * h)) / (2 * h);
        const glm::dvec3 right = (-3.0 * s2.at(0.0) + 4.0 * s2.at(h) - s2.at(2 * h)) / (2 * h);
        CHECK(glm::length(left - right) <= 1e-6 * glm::length(left));
    }
}

TEST_CASE("slerp view interpolation is only C0 at keys: its angular velocity jumps (the thesis' chapter 6)") {
    const glm::dvec3 d0 = glm::normalize(glm::dvec3(1, 0, 0)), d1 = glm::normalize(glm::dvec3(0, 0, 1)),
                     d2 = glm::normalize(glm::dvec3(0, 1, 1));
    const ViewCurve s0(ViewInterpolation::Slerp, d0, d0, d1, d2);
    const ViewCurve s1(ViewInterpolation::Slerp, d0, d1, d2, d2);
    const double h = 1e-6;
    const glm::dvec3 left = (s0.at(1.0) - s0.at(1.0 - h)) / h;
    const glm::dvec3 right = (s1.at(h) - s1.at(0.0)) / h;
    CHECK(glm::length(left - right) > 0.1);
}

TEST_CASE("great-circle arc: maxAbsY is the largest |y| along the arc (against dense sampling)") {
    std::mt19937_64 rng(4711);
    std::normal_distribution<double> g(0.0, 1.0);
    const auto randomUnit = [&] { return glm::normalize(glm::dvec3(g(rng), g(rng), g(rng))); };
    for (int trial = 0; trial < 2000; ++trial) {
        const glm::dvec3 from = randomUnit();
        glm::dvec3 to = randomUnit();
        if (trial % 10 == 0) to = -from;  // antipodal: the world-up rule picks the circle
        if (trial % 10 == 1) to = from;   // no turn
        const campath::GreatCircleArc arc(from, to);
        double sampled = 0.0;
        for (int k = 0; k <= 4000; ++k) sampled = std::max(sampled, std::abs(arc.at(k / 4000.0).y));
        CAPTURE(trial);
        CHECK(arc.maxAbsY() >= sampled - 1e-12);
        // Between samples |y| can rise by at most (angle / 4000)^2 / 2 above them.
        CHECK(arc.maxAbsY() <= sampled + 1e-6);
    }
}

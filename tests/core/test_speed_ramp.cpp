#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "campath/detail/speed_ramp.h"

using campath::SpeedProfile;
using campath::SpeedRamp;

TEST_CASE("speed ramp: mean speed and ramp bounds, table-driven") {
    struct Case {
        double va, vb, alpha;
        double a, b, mean;
    };
    const Case cases[] = {
        {2, 2, 0.25, 0.25, 0.75, 2.0},
        {1, 3, 0.25, 0.25, 0.75, 2.0},        // symmetric ramp: (va + vb) / 2
        {3, 1, 0.1, 0.1, 0.9, 2.0},
        {0, 2, 0.25, 0.0, 0.75, 0.75 * 1.0 + 0.25 * 2.0},  // va = 0: ramp starts at 0
        {2, 0, 0.25, 0.25, 1.0, 0.5 + 0.75 * 1.0},         // vb = 0: ramp ends at 1
        {0, 0, 0.25, 0.0, 1.0, 0.0},
        {1, 5, 0.0, 0.0, 1.0, 3.0},
        {1, 5, 0.5, 0.5, 0.5, 3.0},                        // step at the middle
    };
    for (const Case& c : cases) {
        CAPTURE(c.va);
        CAPTURE(c.vb);
        CAPTURE(c.alpha);
        for (SpeedProfile p : {SpeedProfile::Linear, SpeedProfile::Sine}) {
            const SpeedRamp r(c.va, c.vb, c.alpha, p);
            CHECK(r.rampStart() == doctest::Approx(c.a));
            CHECK(r.rampEnd() == doctest::Approx(c.b));
            CHECK(r.meanSpeed() == doctest::Approx(c.mean).epsilon(1e-14));
            CHECK(r.distanceAt(1.0) == doctest::Approx(c.mean).epsilon(1e-14));
            CHECK(r.speedAt(0.0) == doctest::Approx(c.va));
            CHECK(r.speedAt(1.0) == doctest::Approx(c.vb));
        }
    }
}

TEST_CASE("speed ramp: distance is the integral of speed (both profiles)") {
    for (SpeedProfile p : {SpeedProfile::Linear, SpeedProfile::Sine}) {
        for (double alpha : {0.0, 0.1, 0.25, 0.4}) {
            const SpeedRamp r(1.5, 4.0, alpha, p);
            // Simpson with many panels: the integrand is piecewise smooth, so use panels aligned
            // with the ramp ends.
            double prevTau = 0.0, integral = 0.0;
            for (int k = 1; k <= 4000; ++k) {
                const double tau = k / 4000.0;
                const double mid = 0.5 * (prevTau + tau);
                integral += (tau - prevTau) / 6.0 * (r.speedAt(prevTau) + 4.0 * r.speedAt(mid) + r.speedAt(tau));
                prevTau = tau;
                CHECK(r.distanceAt(tau) == doctest::Approx(integral).epsilon(1e-7));
            }
        }
    }
}

TEST_CASE("speed ramp: sine profile's closed-form distance") {
    // va = 1, vb = 3, alpha = 0.25: a = 0.25, b = 0.75, width 0.5.
    const SpeedRamp r(1.0, 3.0, 0.25, SpeedProfile::Sine);
    const double pi = std::numbers::pi;
    for (double tau : {0.3, 0.5, 0.6, 0.75}) {
        const double x = (tau - 0.25) / 0.5;
        const double expected = 0.25 + (tau - 0.25) + 2.0 * 0.5 * (x / 2.0 - std::sin(pi * x) / (2.0 * pi));
        CHECK(r.distanceAt(tau) == doctest::Approx(expected).epsilon(1e-14));
    }
    CHECK(r.speedAt(0.5) == doctest::Approx(2.0));  // midpoint of the ramp: w(1/2) = 1/2
    // The sine ramp starts and ends with zero acceleration: speed near the ends is almost flat.
    CHECK(r.speedAt(0.2501) - 1.0 < 1e-6);
}

TEST_CASE("speed ramp: tau outside [0, 1] is clamped") {
    const SpeedRamp r(1.0, 2.0, 0.25, SpeedProfile::Linear);
    CHECK(r.distanceAt(-1.0) == 0.0);
    CHECK(r.distanceAt(2.0) == doctest::Approx(r.meanSpeed()));
    CHECK(r.speedAt(-3.0) == 1.0);
    CHECK(r.speedAt(7.0) == 2.0);
}

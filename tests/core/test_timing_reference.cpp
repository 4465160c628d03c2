// The timing contract (docs/timing.md) against an independent long-double reference: tangents,
// arc lengths (reference_arc_length.h), mean speeds, the timeline with holds and the closed
// seam are written out again here; only the solved velocities are read from campath, and they
// are checked by the constraints and the optimality condition of the minimal-change solve.
#include <cmath>
#include <random>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "campath/camera_path.h"
#include "reference_arc_length.h"
#include "test_support.h"

namespace {

using Real = long double;

// Linear-profile ramp of the contract: v0 for tau < a, linear to v1 until b, v1 after; a = 0
// when v0 == 0, b = 1 when v1 == 0.
struct RefRamp {
    Real v0, v1, a, b;
    RefRamp(Real va, Real vb, Real alpha) : v0(va), v1(vb), a(va == 0 ? 0 : alpha), b(vb == 0 ? 1 : 1 - alpha) {}
    Real mean() const { return v0 * a + (v0 + v1) * (b - a) / 2 + v1 * (1 - b); }
    // integral_0^tau v.
    Real distance(Real tau) const {
        tau = std::clamp(tau, Real(0), Real(1));
        const Real before = std::min(tau, a), within = std::clamp(tau, a, b) - a, after = std::clamp(tau, b, Real(1)) - b;
        const Real width = b - a;
        const Real x = width > 0 ? within / width : 0;
        return v0 * before + v0 * within + (v1 - v0) * width * x * x / 2 + v1 * after;
    }
};

struct RefPath {
    std::vector<testing::ReferenceArcLength> arcs;
    std::vector<Real> starts, holds, durations;
    std::vector<RefRamp> ramps;
    std::vector<glm::dvec3> keyPositions;

    // Position at time t by the contract, with the reference's own timeline.
    glm::dvec3 positionAt(Real t) const {
        std::size_t i = 0;
        while (i + 1 < arcs.size() && t >= starts[i + 1]) ++i;
        const Real tau = durations[i] > 0 ? (t - starts[i] - holds[i]) / durations[i] : 0;
        const Real d = durations[i] * ramps[i].distance(tau);
        return arcs[i].position(arcs[i].parameterAt(d));
    }
};

// View-mode tangent lambda * normalize(B - P), in long double.
glm::dvec3 refTangent(const campath::Keyframe& k) {
    Real d[3], len = 0;
    for (int c = 0; c < 3; ++c) {
        d[c] = static_cast<Real>(k.lookAt[c]) - static_cast<Real>(k.position[c]);
        len += d[c] * d[c];
    }
    len = std::sqrt(len);
    glm::dvec3 t;
    for (int c = 0; c < 3; ++c) t[c] = static_cast<double>(static_cast<Real>(k.tangentLength) * d[c] / len);
    return t;
}

RefPath referenceOf(const campath::Document& doc, const campath::CameraPath& path) {
    RefPath r;
    const auto& keys = doc.keyframes.keys();
    const std::size_t n = keys.size(), segments = doc.settings.closed ? n : n - 1;
    const Real alpha = doc.settings.easeFraction;
    Real t = 0;
    for (std::size_t i = 0; i < segments; ++i) {
        const std::size_t j = (i + 1) % n;
        r.arcs.emplace_back(keys[i].position, keys[j].position, refTangent(keys[i]), refTangent(keys[j]), 256);
        r.ramps.emplace_back(path.solvedVelocity(i), path.solvedVelocity(j), alpha);
        r.holds.push_back(keys[i].hold);
        r.durations.push_back(r.arcs.back().length() / r.ramps.back().mean());
        r.starts.push_back(t);
        t += keys[i].hold + r.durations.back();
    }
    r.starts.push_back(t + (doc.settings.closed ? 0 : keys[n - 1].hold));  // the end
    return r;
}

}  // namespace

TEST_CASE("timing reference: pinned durations, holds, total duration and closed paths against long double") {
    std::mt19937_64 rng(1616);
    int optimalityChecks = 0, used = 0, withHolds = 0, closedWithPins = 0;
    for (int trial = 0; trial < 40; ++trial) {
        CAPTURE(trial);
        campath::PathSettings s;
        s.easeFraction = 0.05 * static_cast<double>(trial % 10);
        s.closed = trial % 3 == 2;
        if (trial % 4 == 3) s.duration = 40.0 + trial;
        campath::Document doc = testing::randomDocument(rng, 5 + rng() % 4, s);
        std::vector<campath::Keyframe> keys = doc.keyframes.keys();
        const campath::CameraPath free(doc);
        const std::size_t segments = free.segmentCount();
        for (std::size_t i = 0; i < segments; ++i)
            if (rng() % 2) keys[i].duration = free.segment(i).duration * std::uniform_real_distribution<double>(0.7, 1.4)(rng);
        for (std::size_t i = 0; i < keys.size(); ++i)
            if (rng() % 6 == 0 && !keys[i].duration && !keys[(i + keys.size() - 1) % keys.size()].duration) keys[i].hold = 1.25;
        doc.keyframes = campath::KeyframeList(keys);
        const campath::CameraPath path(doc);
        if (!path.diagnostics().empty()) continue;  // an infeasible draw (covered by test_timing.cpp)
        const RefPath ref = referenceOf(doc, path);
        ++used;
        bool anyHold = false, anyPin = false;
        for (const campath::Keyframe& k : keys) {
            anyHold = anyHold || k.hold > 0.0;
            anyPin = anyPin || k.duration.has_value();
        }
        withHolds += anyHold;
        closedWithPins += s.closed && anyPin;
        const std::size_t n = keys.size();
        // Pinned durations, with the reference's own arc lengths and mean speeds.
        for (std::size_t i = 0; i < segments; ++i) {
            if (!keys[i].duration) continue;
            CHECK(path.segment(i).pinned);
            CHECK(std::abs(ref.durations[i] - *keys[i].duration) <= 1e-12L * *keys[i].duration);
        }
        // The timeline: arrivals at keys, the total duration.
        for (std::size_t i = 0; i < segments; ++i)
            CHECK(std::abs(path.keyframeTime(i) - ref.starts[i]) <= 1e-11L * (1 + ref.starts[i]));
        CHECK(std::abs(path.duration() - ref.starts.back()) <= 1e-12L * ref.starts.back());
        if (s.duration) CHECK(std::abs(ref.starts.back() - *s.duration) <= 1e-12L * *s.duration);
        // Positions at random times, holds included.
        for (int k = 0; k < 40; ++k) {
            const double t = std::uniform_real_distribution<double>(0.0, path.duration())(rng);
            const std::size_t seg = path.evaluate(t).segment;
            CHECK(glm::length(path.positionAt(t) - ref.positionAt(t)) <= 1e-9 * static_cast<double>(ref.arcs[seg].length()));
        }
        for (std::size_t i = 0; i < n; ++i) {
            if (keys[i].hold == 0.0) continue;
            const double mid = path.keyframeTime(i) + 0.5 * keys[i].hold;
            CHECK(glm::length(path.positionAt(mid) - keys[i].position) < 1e-12);
        }
        // Closed: the last segment ends at key 0 with key 0's tangent.
        if (s.closed) CHECK(glm::length(path.curvePoint(segments - 1, 1.0) - keys[0].position) < 1e-12);
        // Optimality of each run without stops: v - u is orthogonal to the null space of A, which
        // for coefficients (1/2, 1/2) is z = (1, -1, 1, ...) over the run's keys.
        for (std::size_t i = 0; i < segments; ++i) {
            const std::size_t prev = (i + segments - 1) % segments;
            if (!keys[i].duration || (keys[prev].duration && (s.closed || i > 0))) continue;  // not a run's start
            std::size_t m = 0;
            while (m < segments && keys[(i + m) % n].duration) ++m;
            bool clean = true;
            for (std::size_t r = 0; r <= m; ++r) {
                const std::size_t k = (i + r) % n;
                clean = clean && keys[k].hold == 0.0 && keys[k].velocity > 0.0 && path.solvedVelocity(k) > 0.0;
            }
            if (!clean || m == segments) continue;
            Real dot = 0, scale = 0, sign = 1;
            for (std::size_t r = 0; r <= m; ++r, sign = -sign) {
                const std::size_t k = (i + r) % n;
                dot += sign * (static_cast<Real>(path.solvedVelocity(k)) - keys[k].velocity);
                scale += std::abs(static_cast<Real>(path.solvedVelocity(k)) - keys[k].velocity) + keys[k].velocity;
            }
            CHECK(std::abs(dot) <= 1e-12L * scale);
            ++optimalityChecks;
        }
    }
    CHECK(optimalityChecks >= 10);
    CHECK(used >= 24);
    CHECK(withHolds >= 6);
    CHECK(closedWithPins >= 4);
    MESSAGE(used << " paths (" << withHolds << " with holds, " << closedWithPins << " closed with pins), "
                 << optimalityChecks << " runs checked for minimal change");
}

#include <algorithm>
#include <cmath>
#include <random>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "campath/camera_path.h"
#include "campath/tangents.h"
#include "test_support.h"

using campath::CameraPath;
using campath::CameraPose;
using campath::Document;
using testing::key;

namespace {
void checkFinite(const CameraPose& p) {
    CHECK(testing::finite(p.position));
    CHECK(testing::finite(p.lookAt));
    CHECK(testing::finite(p.frame.forward));
    CHECK(testing::finite(p.frame.up));
    CHECK(testing::finite(p.frame.right));
    CHECK(std::isfinite(p.fov));
    CHECK(std::isfinite(p.roll));
    CHECK(std::isfinite(p.speed));
}
}  // namespace

TEST_CASE("camera path: 0 keys is an empty path, 1 key a still camera") {
    const CameraPath empty(Document{});
    CHECK(empty.keyframeCount() == 0);
    CHECK(empty.segmentCount() == 0);
    CHECK(empty.duration() == 0.0);
    checkFinite(empty.evaluate(0.0));
    checkFinite(empty.evaluate(-5.0));
    CHECK(empty.speedAt(1.0) == 0.0);
    CHECK(empty.diagnostics().empty());

    const CameraPath one(testing::documentOf({key({1, 2, 3}, {1, 2, 0}, 2, 5, 45, 10)}));
    CHECK(one.duration() == 0.0);
    CHECK(one.segmentCount() == 0);
    for (double t : {-1.0, 0.0, 3.0}) {
        const CameraPose p = one.evaluate(t);
        CHECK(p.position == glm::dvec3(1, 2, 3));
        CHECK(glm::length(p.lookAt - glm::dvec3(1, 2, 0)) < 1e-15);
        CHECK(p.fov == 45.0);
        CHECK(p.roll == 10.0);
    }
    CHECK(one.keyframeTime(0) == 0.0);
}

TEST_CASE("camera path: straight segment at constant speed is exact") {
    // Tangents equal P1 - P0: C(u) = P0 + u (P1 - P0), |C'| = 10.
    const Document doc = testing::documentOf({key({0, 1, 0}, {10, 1, 0}, 2, 10), key({10, 1, 0}, {20, 1, 0}, 2, 10)});
    const CameraPath path(doc);
    CHECK(path.segment(0).length == doctest::Approx(10.0).epsilon(1e-14));
    CHECK(path.duration() == doctest::Approx(5.0).epsilon(1e-14));
    for (double t = 0; t <= 5.0; t += 0.25) {
        const CameraPose p = path.evaluate(t);
        CHECK(p.position.x == doctest::Approx(2.0 * t).epsilon(1e-12));
        CHECK(p.speed == 2.0);
        CHECK(glm::length(p.lookAt - (p.position + glm::dvec3(10, 0, 0))) < 1e-12);
    }
    CHECK(path.evaluate(-1.0).position == glm::dvec3(0, 1, 0));   // clamped
    CHECK(path.evaluate(99.0).position == glm::dvec3(10, 1, 0));
}

TEST_CASE("camera path: symmetric ramps give T = 2L / (va + vb), durations add up") {
    std::mt19937_64 rng(11);
    for (double alpha : {0.0, 0.1, 0.25, 0.5}) {
        for (auto profile : {campath::SpeedProfile::Linear, campath::SpeedProfile::Sine}) {
            campath::PathSettings s;
            s.easeFraction = alpha;
            s.speedProfile = profile;
            const Document doc = testing::randomDocument(rng, 6, s);
            const CameraPath path(doc);
            double sum = 0.0;
            for (std::size_t i = 0; i < path.segmentCount(); ++i) {
                const campath::SegmentInfo info = path.segment(i);
                const double va = doc.keyframes[i].velocity, vb = doc.keyframes[i + 1].velocity;
                CHECK(info.duration == doctest::Approx(2.0 * info.length / (va + vb)).epsilon(1e-13));
                CHECK(info.startTime == doctest::Approx(sum).epsilon(1e-13));
                sum += info.duration;
            }
            CHECK(path.duration() == doctest::Approx(sum).epsilon(1e-13));
        }
    }
}

TEST_CASE("camera path: tangent modes") {
    const std::vector<campath::Keyframe> keys{key({0, 0, 0}, {0, 0, 5}, 1, 2), key({4, 0, 0}, {4, 3, 0}, 1, 3),
                                              key({8, 2, 0}, {8, 2, 0}, 1, 4)};  // last: lookAt == position
    // view: lambda * view direction; lookAt == position falls back to catmullRom.
    CHECK(glm::length(campath::tangent(keys, 0, campath::TangentMode::View) - glm::dvec3(0, 0, 2)) < 1e-15);
    CHECK(glm::length(campath::tangent(keys, 1, campath::TangentMode::View) - glm::dvec3(0, 3, 0)) < 1e-15);
    const glm::dvec3 fallback = 4.0 * glm::normalize(glm::dvec3(4, 2, 0));  // P2 - P1 (index clamped)
    CHECK(glm::length(campath::tangent(keys, 2, campath::TangentMode::View) - fallback) < 1e-14);
    // catmullRom: lambda * normalize(P_{i+1} - P_{i-1}), clamped.
    CHECK(glm::length(campath::tangent(keys, 0, campath::TangentMode::CatmullRom) - glm::dvec3(2, 0, 0)) < 1e-15);
    CHECK(glm::length(campath::tangent(keys, 1, campath::TangentMode::CatmullRom) - 3.0 * glm::normalize(glm::dvec3(8, 2, 0))) < 1e-15);
    // Everything coincident: zero tangent.
    const std::vector<campath::Keyframe> same{key({1, 1, 1}, {1, 1, 1}, 1, 2), key({1, 1, 1}, {1, 1, 1}, 1, 2)};
    CHECK(campath::tangent(same, 0, campath::TangentMode::View) == glm::dvec3(0.0));
    CHECK(glm::length(campath::viewDirection(same, 0)) == doctest::Approx(1.0));
}

TEST_CASE("camera path properties over random paths (accurate mode)") {
    std::mt19937_64 rng(42);
    for (int trial = 0; trial < 24; ++trial) {
        campath::PathSettings s;
        s.easeFraction = std::uniform_real_distribution<double>(0.0, 0.5)(rng);
        s.speedProfile = trial % 2 ? campath::SpeedProfile::Sine : campath::SpeedProfile::Linear;
        s.tangentMode = trial % 3 == 0 ? campath::TangentMode::CatmullRom : campath::TangentMode::View;
        s.viewInterpolation = trial % 4 < 2 ? campath::ViewInterpolation::Slerp : campath::ViewInterpolation::Smooth;
        const std::size_t n = 2 + rng() % 7;
        const Document doc = testing::randomDocument(rng, n, s);
        const CameraPath path(doc);
        CAPTURE(trial);
        REQUIRE(path.diagnostics().empty());

        // Passes through each keyframe at its start time, looking at its lookAt.
        for (std::size_t i = 0; i < n; ++i) {
            const CameraPose p = path.evaluate(path.keyframeTime(i));
            const double scale = 1.0 + glm::length(doc.keyframes[i].position);
            CHECK(glm::length(p.position - doc.keyframes[i].position) < 1e-9 * scale);
            CHECK(glm::length(p.lookAt - doc.keyframes[i].lookAt) < 1e-9 * scale);
            CHECK(p.fov == doctest::Approx(doc.keyframes[i].fov));
        }
        // Position is C1 in t at interior keys: velocity from both sides agrees (and equals v_i).
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const double t = path.keyframeTime(i), h = 1e-6;
            const glm::dvec3 left = (path.positionAt(t) - path.positionAt(t - h)) / h;
            const glm::dvec3 right = (path.positionAt(t + h) - path.positionAt(t)) / h;
            const double v = doc.keyframes[i].velocity;
            CHECK(glm::length(left - right) < 1e-3 * v);
            CHECK(glm::length(right) == doctest::Approx(v).epsilon(1e-4));
        }
        // |dP/dt| equals the speed profile, and the view direction is unit.
        std::uniform_real_distribution<double> when(0.0, path.duration());
        double worst = 0.0;
        for (int k = 0; k < 400; ++k) {
            const double t = when(rng), h = 1e-6;
            const CameraPose p = path.evaluate(t);
            checkFinite(p);
            CHECK(glm::length(p.frame.forward) == doctest::Approx(1.0).epsilon(1e-12));
            if (t + h > path.duration()) continue;
            const double measured = glm::length(path.positionAt(t + h) - p.position) / h;
            const double expected = 0.5 * (p.speed + path.speedAt(t + h));
            worst = std::max(worst, std::abs(measured - expected) / expected);
        }
        CHECK(worst < 1e-6);
    }
}

TEST_CASE("camera path: fov and roll are linear in u, look distance interpolates") {
    const Document doc = testing::documentOf({key({0, 0, 0}, {0, 0, -2}, 1, 1, 30, 0), key({4, 0, 0}, {4, 0, -6}, 1, 1, 90, 40)});
    const CameraPath path(doc);
    for (int k = 0; k <= 20; ++k) {
        const CameraPose p = path.evaluate(path.duration() * k / 20);
        CHECK(p.fov == doctest::Approx(30 + 60 * p.u).epsilon(1e-12));
        CHECK(p.roll == doctest::Approx(40 * p.u).epsilon(1e-12));
        CHECK(glm::length(p.lookAt - p.position) == doctest::Approx(2 + 4 * p.u).epsilon(1e-12));
    }
}

TEST_CASE("camera path: degenerate input never gives NaN or Inf") {
    const std::vector<std::vector<campath::Keyframe>> cases{
        {key({1, 1, 1}, {1, 1, 2}, 1, 2), key({1, 1, 1}, {1, 1, 2}, 1, 2)},                 // coincident keys
        {key({1, 1, 1}, {1, 1, 2}, 1, 0), key({1, 1, 1}, {1, 1, 2}, 1, 0)},                 // coincident, no tangents
        {key({0, 0, 0}, {0, 0, 0}, 1, 2), key({3, 0, 0}, {3, 0, 0}, 1, 2)},                 // lookAt == position
        {key({0, 0, 0}, {1, 0, 0}, 1, 0), key({3, 0, 0}, {4, 0, 0}, 2, 0)},                 // zero tangents
        {key({0, 0, 0}, {0, 0, 1}, 1, 2), key({3, 0, 0}, {3, 0, -1}, 1, 2)},                // opposite views
        {key({0, 0, 0}, {0, 5, 0}, 1, 2), key({3, 0, 0}, {3, 5, 0}, 1, 2)},                 // straight up
        {key({0, 0, 0}, {0, 5, 0}, 1, 2), key({3, 0, 0}, {3, -5, 0}, 1, 2)},                // up, then down
        {key({0, 0, 0}, {0, 0, 0}, 0, 0), key({0, 0, 0}, {0, 0, 0}, 0, 0)},                 // all zero
        {key({0, 0, 0}, {1, 0, 0}, 2, 5), key({0, 0, 0}, {0, 0, 0}, 0, 0), key({5, 0, 0}, {6, 0, 0}, 2, 5)},
        {key({1e6, 0, 0}, {1e6, 0, 1}, 1e3, 1e5), key({-1e6, 0, 0}, {0, 0, 0}, 1e-3, 1e-6)},  // huge and tiny
    };
    for (std::size_t c = 0; c < cases.size(); ++c) {
        CAPTURE(c);
        for (auto view : {campath::ViewInterpolation::Slerp, campath::ViewInterpolation::Smooth}) {
            for (auto method : {campath::ArcLengthMethod::Accurate, campath::ArcLengthMethod::Table}) {
                campath::PathSettings s;
                s.viewInterpolation = view;
                s.arcLength = method;
                const CameraPath path(testing::documentOf(cases[c], s));
                CHECK(std::isfinite(path.duration()));
                for (int k = -1; k <= 41; ++k) checkFinite(path.evaluate(path.duration() * k / 40.0));
            }
        }
    }
}

TEST_CASE("camera path: diagnostics name the segment") {
    // Segment 1 has both velocities 0: an error. Segment 0 turns the view 180 degrees: a warning.
    const Document doc = testing::documentOf({key({0, 0, 0}, {0, 0, 1}, 1, 2), key({3, 0, 0}, {3, 0, -1}, 0, 2),
                                              key({6, 0, 0}, {7, 0, 0}, 0, 2)});
    const CameraPath path(doc);
    const campath::Diagnostics d = path.diagnostics();
    REQUIRE(d.size() == 2);
    CHECK(d[0].severity == campath::Diagnostic::Severity::Warning);
    CHECK(d[0].place() == "segments[0]");
    CHECK(d[0].segment == std::optional<std::size_t>{0});
    CHECK(d[0].code == campath::Diagnostic::Code::AmbiguousTurn);
    CHECK(d[1].severity == campath::Diagnostic::Severity::Error);
    CHECK(d[1].segment == std::optional<std::size_t>{1});
    CHECK_FALSE(d[1].keyframe.has_value());
    CHECK(d[1].code == campath::Diagnostic::Code::SegmentNeverArrives);
    CHECK(d[1].text() == "segments[1]: keyframes 1 and 2 both have velocity 0: the camera would never arrive");
    CHECK(path.segment(1).duration == 0.0);
    checkFinite(path.evaluate(path.duration()));
}

TEST_CASE("camera path: a single-key edit re-bakes exactly what a full bake gives") {
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> shift(-3.0, 3.0);
    for (auto tangentMode : {campath::TangentMode::View, campath::TangentMode::CatmullRom}) {
        for (auto view : {campath::ViewInterpolation::Slerp, campath::ViewInterpolation::Smooth}) {
            campath::PathSettings s;
            s.tangentMode = tangentMode;
            s.viewInterpolation = view;
            Document doc = testing::randomDocument(rng, 30, s);
            CameraPath incremental(doc);
            for (int edit = 0; edit < 60; ++edit) {
                const std::size_t k = rng() % doc.keyframes.size();
                campath::Keyframe changed = doc.keyframes[k];
                switch (edit % 5) {
                    case 0: changed.position += glm::dvec3(shift(rng), shift(rng), shift(rng)); break;
                    case 1: changed.lookAt = changed.position + glm::dvec3(0, 5, 0); break;  // look up
                    case 2: changed.velocity = std::abs(shift(rng)) + 0.1; break;
                    case 3: changed.tangentLength = std::abs(shift(rng)); break;
                    default: changed.lookAt = changed.position; break;  // undefined view direction
                }
                doc.keyframes.set(k, changed);
                incremental.updateKeyframe(doc, k);
            }
            const CameraPath full(doc);
            REQUIRE(full.duration() == doctest::Approx(incremental.duration()).epsilon(1e-14));
            for (int k = 0; k <= 500; ++k) {
                const double t = full.duration() * k / 500;
                const CameraPose a = full.evaluate(t), b = incremental.evaluate(t);
                CHECK(glm::length(a.position - b.position) < 1e-9);
                CHECK(glm::length(a.frame.up - b.frame.up) < 1e-9);
                CHECK(glm::length(a.lookAt - b.lookAt) < 1e-9);
            }
        }
    }
}

TEST_CASE("camera path: table mode stays on the curve but its speed is stepwise (the thesis' stutter)") {
    std::mt19937_64 rng(3);
    campath::PathSettings s;
    s.arcLength = campath::ArcLengthMethod::Table;
    const Document doc = testing::randomDocument(rng, 5, s);
    const CameraPath table(doc);
    s.arcLength = campath::ArcLengthMethod::Accurate;
    Document accurateDoc = doc;
    accurateDoc.settings = s;
    const CameraPath accurate(accurateDoc);
    // The lengths differ by the chord error; the camera positions lie on the same curve points.
    CHECK(table.segment(0).length < accurate.segment(0).length);
    int jumps = 0;
    glm::dvec3 prev = table.positionAt(0.0);
    for (int k = 1; k <= 600; ++k) {
        const glm::dvec3 p = table.positionAt(table.duration() * k / 600);
        if (glm::length(p - prev) == 0.0) ++jumps;  // stood still for a frame: stutter
        prev = p;
    }
    CHECK(jumps > 100);
}

TEST_CASE("camera path property: random degenerate keyframes (duplicates, zeros, huge and tiny) stay finite") {
    std::mt19937_64 rng(123);
    // Values drawn from a set that provokes degenerate geometry.
    const double magnitudes[] = {0.0, 0.0, 1e-300, 1e-12, 1e-6, 1.0, 3.0, 1e6, 1e9};
    const auto pick = [&](auto& arr) { return arr[rng() % std::size(arr)]; };
    const auto coord = [&] {
        const double m = pick(magnitudes);
        return (rng() % 2 ? -1.0 : 1.0) * m;
    };
    const double speeds[] = {0.0, 1e-300, 1e-9, 1.0, 5.0, 1e9};
    for (int trial = 0; trial < 400; ++trial) {
        const std::size_t n = 1 + rng() % 6;
        std::vector<campath::Keyframe> keys;
        for (std::size_t i = 0; i < n; ++i) {
            campath::Keyframe k;
            if (!keys.empty() && rng() % 3 == 0) {
                k = keys.back();  // duplicate
            } else {
                k.position = {coord(), coord(), coord()};
                k.lookAt = rng() % 4 == 0 ? k.position : glm::dvec3(coord(), coord(), coord());
                k.velocity = pick(speeds);
                k.tangentLength = std::abs(coord());
                k.fov = rng() % 2 ? 60.0 : 179.9;
                k.roll = coord() > 0 ? 1e6 : 0.0;
            }
            keys.push_back(k);
        }
        campath::PathSettings s;
        s.viewInterpolation = trial % 2 ? campath::ViewInterpolation::Smooth : campath::ViewInterpolation::Slerp;
        s.tangentMode = trial % 3 ? campath::TangentMode::View : campath::TangentMode::CatmullRom;
        s.arcLength = trial % 5 ? campath::ArcLengthMethod::Accurate : campath::ArcLengthMethod::Table;
        const campath::Document doc = testing::documentOf(keys, s);
        const CameraPath path(doc);
        CAPTURE(trial);
        REQUIRE(std::isfinite(path.duration()));
        for (int k = 0; k <= 20; ++k) checkFinite(path.evaluate(path.duration() * k / 20.0));
        for (std::size_t i = 0; i < path.segmentCount(); ++i) REQUIRE(std::isfinite(path.segment(i).length));
    }
}

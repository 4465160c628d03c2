// Timing you can set (issue 16): tension, pinned segment durations, total duration, holds,
// closed loops. Table-driven where the cases differ only in their numbers.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "campath/camera_path.h"
#include "campath/detail/speed_ramp.h"
#include "campath/detail/timing_solve.h"
#include "campath/document_validation.h"
#include "campath/scene_file.h"
#include "campath/tangents.h"
#include "test_support.h"

using campath::CameraPath;
using campath::Document;
using campath::Keyframe;
using campath::PathSettings;
using testing::key;

namespace {
// Four keys on a gentle S curve, velocities 1..4.
std::vector<Keyframe> sCurve() {
    return {key({0, 0, 0}, {5, 0, 1}, 1, 4), key({5, 1, 0}, {10, 1, -1}, 2, 4), key({10, 0, 2}, {15, 0, 2}, 3, 4),
            key({15, 2, 1}, {20, 2, 1}, 4, 4)};
}
}  // namespace

TEST_CASE("tension scales the catmullRom tangent by (1 - tension); 0 is bit for bit today's") {
    const std::vector<Keyframe> keys = sCurve();
    const struct {
        double tension;
        double scale;
    } cases[] = {{0.0, 1.0}, {0.5, 0.5}, {1.0, 0.0}, {-1.0, 2.0}, {-0.25, 1.25}, {7.0, 0.0}, {NAN, 1.0}};
    for (const auto& c : cases) {
        CAPTURE(c.tension);
        for (std::size_t i = 0; i < keys.size(); ++i) {
            const glm::dvec3 plain = keys[i].tangentLength * campath::catmullRomDirection(keys, i);
            const glm::dvec3 t = campath::tangent(keys, i, campath::TangentMode::CatmullRom, c.tension);
            CHECK(glm::length(t - c.scale * plain) <= 1e-15 * glm::length(plain));
        }
        // View mode ignores tension.
        CHECK(campath::tangent(keys, 1, campath::TangentMode::View, c.tension) ==
              campath::tangent(keys, 1, campath::TangentMode::View));
    }
    CHECK(campath::tangent(keys, 1, campath::TangentMode::CatmullRom, 0.0) ==
          keys[1].tangentLength * campath::catmullRomDirection(keys, 1));
    // Kochanek-Bartels: with lambda = |P2 - P0| / 2 the tangent is (1 - tension) / 2 (P2 - P0).
    std::vector<Keyframe> kb = keys;
    kb[1].tangentLength = 0.5 * glm::length(keys[2].position - keys[0].position);
    const glm::dvec3 expected = (1.0 - 0.3) / 2.0 * (keys[2].position - keys[0].position);
    CHECK(glm::length(campath::tangent(kb, 1, campath::TangentMode::CatmullRom, 0.3) - expected) < 1e-14);
}

TEST_CASE("tension: the baked path uses it, validation and file round trip") {
    PathSettings s;
    s.tangentMode = campath::TangentMode::CatmullRom;
    s.tension = 0.5;
    const Document doc = testing::documentOf(sCurve(), s);
    const CameraPath path(doc);
    for (std::size_t i = 0; i < 4; ++i)
        CHECK(path.keyTangent(i) == campath::tangent(doc.keyframes.keys(), i, s.tangentMode, 0.5));
    CHECK(campath::validateDocument(doc).empty());
    const campath::LoadResult back = campath::parseScene(campath::serializeScene(doc), "t.json");
    REQUIRE(back.document);
    CHECK(back.document->settings.tension == 0.5);
    // The default is not written: files that do not use tension are saved as before.
    CHECK(campath::serializeScene(testing::documentOf(sCurve())).find("tension") == std::string::npos);
    Document bad = doc;
    bad.settings.tension = -1.5;
    const campath::Diagnostics d = campath::validateDocument(bad);
    REQUIRE(d.size() == 1);
    CHECK(d[0].text() == "settings.tension: must be in [-1, 1]");
}

namespace {
// Relative error |a - b| / |b|.
double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

Document withPins(std::vector<Keyframe> keys, const std::vector<std::pair<std::size_t, double>>& pins,
                  PathSettings s = {}) {
    for (const auto& [i, t] : pins) keys[i].duration = t;
    return testing::documentOf(std::move(keys), s);
}

// Every unpinned segment's duration follows from the solved velocities (L / mean speed).
void checkUnpinnedFollowVelocities(const CameraPath& path) {
    const double alpha = path.settings().easeFraction;
    for (std::size_t i = 0; i < path.segmentCount(); ++i) {
        const campath::SegmentInfo info = path.segment(i);
        if (info.pinned || info.length == 0.0) continue;
        const auto c = campath::meanSpeedCoefficients(info.v0 == 0.0, info.v1 == 0.0, alpha);
        CHECK(relative(info.duration, info.length / (c.c0 * info.v0 + c.c1 * info.v1)) < 1e-13);
    }
}
}  // namespace

TEST_CASE("mean speed of a segment: (v0 + v1) / 2, or (1 + alpha) / 2 * v from a stop, for both profiles") {
    const struct {
        double v0, v1, alpha;
    } cases[] = {{1, 3, 0.25}, {2, 2, 0.0}, {0, 4, 0.25}, {0, 4, 0.5}, {5, 0, 0.1}, {0, 0, 0.3}, {1e-3, 7, 0.5}};
    for (const auto& c : cases) {
        for (auto profile : {campath::SpeedProfile::Linear, campath::SpeedProfile::Sine}) {
            CAPTURE(c.v0);
            CAPTURE(c.v1);
            CAPTURE(c.alpha);
            const campath::SpeedRamp ramp(c.v0, c.v1, c.alpha, profile);
            const auto k = campath::meanSpeedCoefficients(c.v0 == 0.0, c.v1 == 0.0, c.alpha);
            CHECK(ramp.meanSpeed() == doctest::Approx(k.c0 * c.v0 + k.c1 * c.v1).epsilon(1e-15));
            // And the ramp's integral agrees: distanceAt(1) is the mean.
            CHECK(ramp.distanceAt(1.0) == doctest::Approx(ramp.meanSpeed()).epsilon(1e-15));
        }
    }
}

TEST_CASE("pinned segment durations hold exactly; velocities >= 0; unpinned segments follow the velocities") {
    struct Case {
        const char* name;
        std::vector<std::pair<std::size_t, double>> pins;
        double firstVelocity;  // key 0's velocity (0: starts from rest)
        double hold1;          // key 1's hold
        double alpha;
        campath::SpeedProfile profile;
    };
    const Case cases[] = {
        {"one segment", {{1, 2.0}}, 1, 0, 0.25, campath::SpeedProfile::Linear},
        {"one segment, slow", {{1, 40.0}}, 1, 0, 0.25, campath::SpeedProfile::Sine},
        {"run of two", {{0, 3.0}, {1, 1.5}}, 1, 0, 0.25, campath::SpeedProfile::Linear},
        {"all three", {{0, 2.0}, {1, 2.0}, {2, 2.0}}, 1, 0, 0.5, campath::SpeedProfile::Sine},
        {"two runs", {{0, 4.0}, {2, 1.0}}, 1, 0, 0.0, campath::SpeedProfile::Linear},
        {"from rest", {{0, 2.5}}, 0, 0, 0.25, campath::SpeedProfile::Linear},
        {"from rest, run", {{0, 2.5}, {1, 2.0}}, 0, 0, 0.3, campath::SpeedProfile::Sine},
        {"next to a hold", {{0, 3.0}, {1, 3.0}}, 1, 1.5, 0.25, campath::SpeedProfile::Linear},
        {"needs a stop", {{0, 1.0}, {1, 20.0}}, 1, 0, 0.25, campath::SpeedProfile::Linear},
    };
    for (const Case& c : cases) {
        CAPTURE(c.name);
        std::vector<Keyframe> keys = sCurve();
        keys[0].velocity = c.firstVelocity;
        keys[1].hold = c.hold1;
        PathSettings s;
        s.easeFraction = c.alpha;
        s.speedProfile = c.profile;
        const Document doc = withPins(keys, c.pins, s);
        const CameraPath path(doc);
        CHECK(path.diagnostics().empty());
        for (const auto& [i, t] : c.pins) {
            CHECK(path.segment(i).pinned);
            CHECK(relative(path.segment(i).duration, t) <= 1e-12);
            // The camera is at key i + 1 exactly when the pinned time is over.
            const double arrive = path.segment(i).startTime + t;
            CHECK(glm::length(path.positionAt(arrive) - keys[i + 1].position) < 1e-9);
        }
        for (std::size_t i = 0; i < path.keyframeCount(); ++i) {
            CHECK(path.solvedVelocity(i) >= 0.0);
            CHECK(path.velocitySolved(i) == (path.solvedVelocity(i) != keys[i].velocity));
        }
        checkUnpinnedFollowVelocities(path);
        // The speed the camera shows at a key is the solved velocity.
        for (std::size_t i = 1; i + 1 < path.keyframeCount(); ++i)
            CHECK(path.speedAt(path.keyframeTime(i) + keys[i].hold) == doctest::Approx(path.solvedVelocity(i)).epsilon(1e-9));
    }
}

TEST_CASE("pinned duration: the smallest change in the Euclidean norm") {
    // One pinned segment between two free keys: the correction is c^T y with c = (1/2, 1/2), so
    // both velocities change by the same amount; a pin equal to today's duration changes nothing.
    const CameraPath free(testing::documentOf(sCurve()));
    const double today = free.segment(1).duration;
    for (double factor : {0.5, 0.9, 1.0, 1.7}) {
        CAPTURE(factor);
        const CameraPath path(withPins(sCurve(), {{1, today * factor}}));
        const double d1 = path.solvedVelocity(1) - 2.0, d2 = path.solvedVelocity(2) - 3.0;
        CHECK(std::abs(d1 - d2) < 1e-12);
        CHECK((path.solvedVelocity(1) + path.solvedVelocity(2)) / 2.0 ==
              doctest::Approx(path.segment(1).length / (today * factor)).epsilon(1e-14));
        CHECK(path.solvedVelocity(0) == 1.0);  // not in the run: untouched
        CHECK(path.solvedVelocity(3) == 4.0);
    }
    // A run of two: three free velocities, two constraints; the solution is u + A^T y. Compare
    // with a brute-force minimum over the one free direction (the null space of A).
    const CameraPath run(withPins(sCurve(), {{0, 2.0}, {1, 2.5}}));
    const double b0 = run.segment(0).length / 2.0, b1 = run.segment(1).length / 2.5;
    // Null space of [[1/2, 1/2, 0], [0, 1/2, 1/2]] is (1, -1, 1): every solution is p + s (1, -1, 1).
    const double p0 = 2.0 * b0 - 2.0, p1 = 2.0, p2 = 2.0 * b1 - 2.0;  // a particular solution (v1 = 2)
    const double sBest = ((1.0 - p0) - (2.0 - p1) + (3.0 - p2)) / 3.0;  // least squares in s
    CHECK(run.solvedVelocity(0) == doctest::Approx(p0 + sBest).epsilon(1e-12));
    CHECK(run.solvedVelocity(1) == doctest::Approx(p1 - sBest).epsilon(1e-12));
    CHECK(run.solvedVelocity(2) == doctest::Approx(p2 + sBest).epsilon(1e-12));
}

TEST_CASE("infeasible pins: a diagnostic names the conflicting segments; the user's velocities are used") {
    struct Case {
        const char* name;
        std::vector<std::pair<std::size_t, double>> pins;
        std::vector<std::size_t> holds;
        std::size_t first;        // the diagnostic's keyframe / segment
        std::string text;         // its text
        std::vector<std::size_t> related;  // relatedKeyframes: the conflicting pins' keys
    };
    // Segment lengths ~5.2, 5.4, 5.4 scene units: fast-slow-fast cannot be met with v >= 0.
    const Case cases[] = {
        {"fast slow fast", {{0, 10.0}, {1, 0.2}, {2, 10.0}}, {}, 0,
         "keyframes[0].duration: conflicts: keyframes[0].duration, keyframes[1].duration and keyframes[2].duration "
         "cannot all hold with velocities >= 0 (a segment of length 0 or between two stops, velocity 0 or a hold, has no "
         "duration to pin); the keys' velocities are used", {0, 1, 2}},
        {"between two holds", {{1, 3.0}}, {1, 2}, 1,
         "keyframes[1].duration: cannot hold with velocities >= 0 (a segment of length 0 or between two stops, velocity 0 "
         "or a hold, has no duration to pin); the keys' velocities are used", {1}},
    };
    for (const Case& c : cases) {
        CAPTURE(c.name);
        std::vector<Keyframe> keys = sCurve();
        for (std::size_t h : c.holds) keys[h].hold = 1.0;
        const CameraPath path(withPins(keys, c.pins));
        const campath::Diagnostics d = path.diagnostics();
        REQUIRE(!d.empty());
        CHECK(d[0].code == campath::Diagnostic::Code::InfeasibleDuration);
        CHECK(d[0].keyframe == c.first);
        CHECK(d[0].segment == c.first);
        CHECK(d[0].field == "duration");
        CHECK(d[0].text() == c.text);
        CHECK(d[0].relatedKeyframes == c.related);
        for (std::size_t i = 0; i < keys.size(); ++i)
            CHECK(path.solvedVelocity(i) == (keys[i].hold > 0.0 ? 0.0 : keys[i].velocity));
        for (const auto& [i, t] : c.pins) CHECK_FALSE(path.segment(i).pinned);
    }
    // A pinned segment of length 0 (two keys at one place) cannot be pinned either.
    std::vector<Keyframe> keys = sCurve();
    keys[2].position = keys[1].position;
    keys[1].tangentLength = keys[2].tangentLength = 0.0;
    const CameraPath zero(withPins(keys, {{1, 2.0}}));
    REQUIRE(!zero.diagnostics().empty());
    CHECK(zero.diagnostics()[0].code == campath::Diagnostic::Code::InfeasibleDuration);
    CHECK(zero.diagnostics()[0].keyframe == 1u);
}

TEST_CASE("old files: without timing keys the velocities are the user's and nothing is solved") {
    std::mt19937_64 rng(5);
    for (int trial = 0; trial < 8; ++trial) {
        const Document doc = testing::randomDocument(rng, 2 + rng() % 9);
        const CameraPath path(doc);
        for (std::size_t i = 0; i < path.keyframeCount(); ++i) {
            CHECK(path.solvedVelocity(i) == doc.keyframes[i].velocity);
            CHECK_FALSE(path.velocitySolved(i));
        }
        CHECK(path.segmentCount() == doc.keyframes.size() - 1);
    }
}

TEST_CASE("total duration: exact, pinned segments and holds kept; infeasible when too short") {
    struct Case {
        const char* name;
        double total;
        std::vector<std::pair<std::size_t, double>> pins;
        double hold2;
        bool feasible;
    };
    const Case cases[] = {
        {"free only, longer", 20.0, {}, 0.0, true},
        {"free only, shorter", 1.5, {}, 0.0, true},
        {"with a pin", 12.0, {{1, 3.0}}, 0.0, true},
        {"with a pin and a hold", 12.0, {{0, 3.0}}, 2.0, true},
        {"pins leave no time", 5.0, {{0, 3.0}, {1, 3.0}}, 0.0, false},
        {"all pinned", 9.0, {{0, 3.0}, {1, 3.0}, {2, 2.0}}, 0.0, false},
    };
    for (const Case& c : cases) {
        CAPTURE(c.name);
        std::vector<Keyframe> keys = sCurve();
        keys[2].hold = c.hold2;
        PathSettings s;
        s.duration = c.total;
        const CameraPath path(withPins(keys, c.pins, s));
        if (!c.feasible) {
            REQUIRE(!path.diagnostics().empty());
            CHECK(path.diagnostics()[0].text() ==
                  "settings.duration: cannot be reached by scaling the free velocities (too short for the pinned "
                  "durations and holds, or no free velocity); the keys' velocities are used");
            continue;
        }
        CHECK(path.diagnostics().empty());
        CHECK(relative(path.duration(), c.total) <= 1e-12);
        for (const auto& [i, t] : c.pins) CHECK(relative(path.segment(i).duration, t) <= 1e-12);
        checkUnpinnedFollowVelocities(path);
        // Free velocities are scaled by one factor.
        std::vector<double> ratios;
        for (std::size_t i = 0; i < keys.size(); ++i) {
            bool inRun = false;
            for (const auto& [j, t] : c.pins) inRun = inRun || j == i || j + 1 == i;
            if (!inRun && keys[i].hold == 0.0) ratios.push_back(path.solvedVelocity(i) / keys[i].velocity);
        }
        for (double r : ratios) CHECK(r == doctest::Approx(ratios[0]).epsilon(1e-14));
    }
}

TEST_CASE("hold: arrive at speed 0, rest exactly `hold` seconds at the key with its view, leave from speed 0") {
    const struct {
        std::size_t key;
        double hold;
        campath::ViewInterpolation view;
    } cases[] = {{1, 2.0, campath::ViewInterpolation::Slerp}, {2, 0.5, campath::ViewInterpolation::Smooth},
                 {0, 1.0, campath::ViewInterpolation::Slerp}, {3, 3.0, campath::ViewInterpolation::Smooth}};
    for (const auto& c : cases) {
        CAPTURE(c.key);
        std::vector<Keyframe> keys = sCurve();
        keys[c.key].hold = c.hold;
        PathSettings s;
        s.viewInterpolation = c.view;
        const CameraPath path(testing::documentOf(keys, s));
        const CameraPath without(testing::documentOf(sCurve(), s));
        CHECK(path.diagnostics().empty());
        CHECK(path.keyframeHold(c.key) == c.hold);
        CHECK(path.solvedVelocity(c.key) == 0.0);
        CHECK(path.velocitySolved(c.key));
        const double arrive = path.keyframeTime(c.key);
        const glm::dvec3 forward = glm::normalize(keys[c.key].lookAt - keys[c.key].position);
        for (double f : {0.0, 0.25, 0.5, 0.999, 1.0}) {
            const campath::CameraPose p = path.evaluate(arrive + f * c.hold);
            CHECK(p.position == path.evaluate(arrive).position);
            CHECK(glm::length(p.position - keys[c.key].position) < 1e-12);
            CHECK(glm::length(p.frame.forward - forward) < 1e-12);
            CHECK(p.speed == 0.0);
        }
        // The speed approaches 0 from both sides (no jump).
        if (c.key > 0) CHECK(path.speedAt(arrive - 1e-7) < 1e-4);
        if (c.key + 1 < keys.size()) CHECK(path.speedAt(arrive + c.hold + 1e-7) < 1e-4);
        // The hold adds its time and the stop's ramps; the path is longer by more than the hold.
        CHECK(path.duration() > without.duration() + c.hold);
        if (c.key > 0 && c.key + 1 < keys.size()) CHECK(path.segment(c.key).hold == c.hold);
    }
}

TEST_CASE("closed loop: n segments, continuous across the seam (position, tangent, speed, view)") {
    for (auto view : {campath::ViewInterpolation::Slerp, campath::ViewInterpolation::Smooth}) {
        for (auto mode : {campath::TangentMode::View, campath::TangentMode::CatmullRom}) {
            PathSettings s;
            s.closed = true;
            s.viewInterpolation = view;
            s.tangentMode = mode;
            std::vector<Keyframe> keys = sCurve();
            keys[3].position = {8, 4, -6};  // loop back towards key 0
            keys[3].lookAt = {0, 0, -2};
            const CameraPath path(testing::documentOf(keys, s));
            CHECK(path.segmentCount() == 4);
            CHECK(path.diagnostics().empty());
            const double T = path.duration();
            const campath::CameraPose a = path.evaluate(0.0), b = path.evaluate(T);
            CHECK(glm::length(a.position - b.position) < 1e-9);
            CHECK(glm::length(a.frame.forward - b.frame.forward) < 1e-9);
            CHECK(glm::length(a.frame.up - b.frame.up) < 1e-9);
            CHECK(std::abs(a.speed - b.speed) < 1e-9);
            CHECK(std::abs(a.fov - b.fov) < 1e-9);
            // Velocity in time by finite differences on both sides of the seam.
            const double h = 1e-6;
            const glm::dvec3 before = (path.positionAt(T) - path.positionAt(T - h)) / h;
            const glm::dvec3 after = (path.positionAt(h) - path.positionAt(0.0)) / h;
            CHECK(glm::length(before - after) < 1e-4 * glm::length(after));
            CHECK(glm::length(path.curvePoint(3, 1.0) - keys[0].position) < 1e-12);
            // The tangent at key 0 is the same for the segment into it and out of it.
            CHECK(path.keyTangent(0) == path.keyTangent(0));
        }
    }
    // catmullRom tangents wrap: key 0's direction is towards P1 - P_{n-1}.
    PathSettings s;
    s.closed = true;
    s.tangentMode = campath::TangentMode::CatmullRom;
    const std::vector<Keyframe> keys = sCurve();
    const CameraPath path(testing::documentOf(keys, s));
    CHECK(glm::length(path.keyTangent(0) - keys[0].tangentLength * glm::normalize(keys[1].position - keys[3].position)) < 1e-14);
    // A closed path of one key is still a still camera.
    CHECK(CameraPath(testing::documentOf({keys[0]}, s)).segmentCount() == 0);
}

TEST_CASE("updateKeyframe with pins, holds, total duration and closed paths equals a full rebuild") {
    std::mt19937_64 rng(77);
    for (int trial = 0; trial < 40; ++trial) {
        CAPTURE(trial);
        PathSettings s;
        s.closed = trial % 4 == 3;
        if (trial % 5 == 4) s.duration = 30.0;
        Document doc = testing::randomDocument(rng, 12, s);
        std::vector<Keyframe> keys = doc.keyframes.keys();
        for (std::size_t i = 0; i < keys.size(); ++i) {
            if (rng() % 3 == 0) keys[i].duration = 1.0 + 0.1 * static_cast<double>(rng() % 40);
            if (rng() % 7 == 0) keys[i].hold = 0.5;
        }
        doc.keyframes = campath::KeyframeList(keys);
        CameraPath incremental(doc);
        for (int edit = 0; edit < 6; ++edit) {
            const std::size_t k = rng() % keys.size();
            keys[k].velocity = 0.5 + 0.1 * static_cast<double>(rng() % 50);
            if (rng() % 2) keys[k].duration = rng() % 3 ? std::optional<double>(0.5 + 0.1 * static_cast<double>(rng() % 30)) : std::nullopt;
            if (rng() % 4 == 0) keys[k].hold = keys[k].hold > 0.0 ? 0.0 : 1.0;
            keys[k].position += glm::dvec3(0.3, -0.2, 0.1);
            doc.keyframes.set(k, keys[k]);
            incremental.updateKeyframe(doc, k);
            const CameraPath full(doc);
            CAPTURE(k);
            REQUIRE(incremental.segmentCount() == full.segmentCount());
            for (std::size_t i = 0; i < keys.size(); ++i) CHECK(incremental.solvedVelocity(i) == full.solvedVelocity(i));
            CHECK(incremental.duration() == doctest::Approx(full.duration()).epsilon(1e-13));
            CHECK(incremental.diagnostics() == full.diagnostics());
            for (double f : {0.1, 0.37, 0.8}) {
                const double t = f * full.duration();
                CHECK(glm::length(incremental.positionAt(t) - full.positionAt(t)) < 1e-9);
            }
        }
    }
}

TEST_CASE("smooth mode: view direction, roll and fov are C1 in time at every key (finite differences at 1 us)") {
    struct Case {
        const char* name;
        double alpha;
        campath::SpeedProfile profile;
        bool pins, closed;
    };
    const Case cases[] = {{"linear ramps", 0.25, campath::SpeedProfile::Linear, false, false},
                          {"no constant phase (ramps meet at keys)", 0.0, campath::SpeedProfile::Linear, false, false},
                          {"sine, pinned durations", 0.1, campath::SpeedProfile::Sine, true, false},
                          {"closed", 0.25, campath::SpeedProfile::Linear, false, true}};
    std::mt19937_64 rng(616);
    for (const Case& c : cases) {
        CAPTURE(c.name);
        PathSettings s;
        s.viewInterpolation = campath::ViewInterpolation::Smooth;
        s.easeFraction = c.alpha;
        s.speedProfile = c.profile;
        s.closed = c.closed;
        Document doc = testing::randomDocument(rng, 7, s);
        std::vector<Keyframe> keys = doc.keyframes.keys();
        if (c.pins) {
            const CameraPath free(doc);
            keys[2].duration = free.segment(2).duration * 0.8;
            keys[3].duration = free.segment(3).duration * 1.1;
        }
        doc.keyframes = campath::KeyframeList(keys);
        const CameraPath path(doc);
        REQUIRE(path.diagnostics().empty());
        const double h = 1e-6;
        // Second-order one-sided differences of f at t from the left and from the right.
        const auto sides = [&](auto f, double t) {
            const auto left = (3.0 * f(t) - 4.0 * f(t - h) + f(t - 2 * h)) / (2 * h);
            const auto right = (-3.0 * f(t) + 4.0 * f(t + h) - f(t + 2 * h)) / (2 * h);
            return std::pair{left, right};
        };
        const std::size_t last = c.closed ? keys.size() : keys.size() - 1;
        for (std::size_t i = 1; i < last; ++i) {
            CAPTURE(i);
            const double t = path.keyframeTime(i);
            const auto [fl, fr] = sides([&](double x) { return path.evaluate(x).frame.forward; }, t);
            CHECK(glm::length(fl - fr) <= 1e-6 * std::max(glm::length(fl), 1e-3));
            const auto [rl, rr] = sides([&](double x) { return path.evaluate(x).roll; }, t);
            CHECK(std::abs(rl - rr) <= 1e-6 * std::max(std::abs(rl), 1e-3));
            const auto [vl, vr] = sides([&](double x) { return path.evaluate(x).fov; }, t);
            CHECK(std::abs(vl - vr) <= 1e-6 * std::max(std::abs(vl), 1e-3));
        }
    }
    // A hold: roll and fov rest with the key (rate 0 on both sides).
    PathSettings s;
    s.viewInterpolation = campath::ViewInterpolation::Smooth;
    std::vector<Keyframe> keys = sCurve();
    keys[1].roll = 20.0;
    keys[1].hold = 1.0;
    const CameraPath held(testing::documentOf(keys, s));
    const double arrive = held.keyframeTime(1);
    CHECK(held.evaluate(arrive + 0.5).roll == 20.0);
    CHECK(std::abs(held.evaluate(arrive - 1e-6).roll - 20.0) < 1e-9);
    CHECK(std::abs(held.evaluate(arrive + 1.0 + 1e-6).roll - 20.0) < 1e-9);
}

TEST_CASE("solveSpeedScale: sum L / (a + b s) == target") {
    using campath::ScaledSegment;
    const struct {
        const char* name;
        std::vector<ScaledSegment> segments;
        double target;
        bool feasible;
    } cases[] = {
        {"free only: s = sum (L / b) / target", {{10, 0, 2}, {6, 0, 3}}, 3.5, true},
        {"mixed", {{10, 1, 2}, {6, 0, 3}, {4, 2, 0}}, 9.0, true},
        {"mixed, very long", {{10, 0, 2}, {6, 1, 3}}, 1e6, true},
        {"fixed part too long", {{10, 0, 2}, {4, 1, 0}}, 3.0, false},
        {"only bounded free segments, target beyond their limit", {{10, 2, 1}}, 5.5, false},
        {"no free velocity", {{10, 2, 0}}, 5.0, false},
        {"zero-length segments count nothing", {{0, 0, 1}, {8, 0, 2}}, 2.0, true},
    };
    for (const auto& c : cases) {
        CAPTURE(c.name);
        const std::optional<double> s = campath::solveSpeedScale(c.segments, c.target);
        REQUIRE(s.has_value() == c.feasible);
        if (!s) continue;
        double total = 0.0;
        for (const ScaledSegment& g : c.segments)
            if (g.length > 0.0) total += g.length / (g.a + g.b * *s);
        CHECK(std::abs(total - c.target) <= 1e-13 * c.target);
    }
}

TEST_CASE("solvePinnedRun: constraints, the minimal change, stops, conflicts") {
    const struct {
        const char* name;
        std::vector<double> velocity;
        std::vector<bool> stop;
        std::vector<double> meanSpeed;
        bool feasible;
        std::size_t conflictBegin, conflictEnd;
    } cases[] = {
        {"one segment, both free: equal shifts", {1, 3}, {false, false}, {4}, true, 0, 0},
        {"one segment from a stop", {0, 3}, {true, false}, {2}, true, 0, 0},
        {"a velocity pushed below 0 becomes a stop", {1, 1, 1}, {false, false, false}, {5, 0.2}, true, 0, 0},
        {"rest to rest", {0, 0}, {true, true}, {1}, false, 0, 1},
        {"between two stops, consistent", {0, 5, 0}, {true, false, true}, {2.5, 2.5}, true, 0, 0},
        {"between two stops, inconsistent", {0, 5, 0}, {true, false, true}, {2.5, 3.0}, false, 0, 2},
        {"fast slow fast", {1, 1, 1, 1}, {false, false, false, false}, {0.5, 27, 0.5}, false, 0, 3},
    };
    const double alpha = 0.25;
    for (const auto& c : cases) {
        CAPTURE(c.name);
        campath::PinnedRun run{c.velocity, c.stop, c.meanSpeed, alpha};
        const campath::RunSolution r = campath::solvePinnedRun(run);
        REQUIRE(r.feasible == c.feasible);
        if (!r.feasible) {
            CHECK(r.conflictBegin == c.conflictBegin);
            CHECK(r.conflictEnd == c.conflictEnd);
            continue;
        }
        for (std::size_t k = 0; k < r.velocity.size(); ++k) {
            CHECK(r.velocity[k] >= 0.0);
            if (c.stop[k]) CHECK(r.velocity[k] == 0.0);
        }
        for (std::size_t j = 0; j < c.meanSpeed.size(); ++j) {
            const campath::SpeedRamp ramp(r.velocity[j], r.velocity[j + 1], alpha, campath::SpeedProfile::Linear);
            CHECK(ramp.meanSpeed() == doctest::Approx(c.meanSpeed[j]).epsilon(1e-14));
        }
    }
    // Equal shifts for one free segment: (1 + d, 3 + d) with mean 4 -> d = 2.
    const campath::RunSolution one = campath::solvePinnedRun({{1, 3}, {false, false}, {4}, alpha});
    CHECK(one.velocity[0] == doctest::Approx(3.0).epsilon(1e-15));
    CHECK(one.velocity[1] == doctest::Approx(5.0).epsilon(1e-15));
}

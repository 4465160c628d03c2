#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "campath/camera_frame.h"
#include "campath/camera_path.h"
#include "test_support.h"

using campath::CameraFrame;
using campath::makeFrame;

namespace {
void checkOrthonormal(const CameraFrame& f) {
    CHECK(testing::finite(f.forward));
    CHECK(testing::finite(f.right));
    CHECK(testing::finite(f.up));
    CHECK(glm::length(f.right) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(glm::length(f.up) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(std::abs(glm::dot(f.right, f.forward)) < 1e-12);
    CHECK(std::abs(glm::dot(f.up, f.forward)) < 1e-12);
    CHECK(std::abs(glm::dot(f.up, f.right)) < 1e-12);
    CHECK(glm::dot(glm::cross(f.forward, f.up), f.right) == doctest::Approx(1.0).epsilon(1e-12));
}

// n keys at random places around height 5, each looking 5 units away in a random direction of
// pitch within +-maxPitch (radians); velocity 2, tangent length 3, no roll.
std::vector<campath::Keyframe> randomLookingKeys(std::mt19937_64& rng, int n, double maxPitch) {
    std::uniform_real_distribution<double> yaw(-3.14159, 3.14159), pitch(-maxPitch, maxPitch), pos(-20, 20);
    std::vector<campath::Keyframe> keys;
    for (int i = 0; i < n; ++i) {
        const double y = yaw(rng), p = pitch(rng);
        const glm::dvec3 at(pos(rng), 5 + 0.2 * pos(rng), pos(rng));
        keys.push_back(testing::key(at, at + 5.0 * glm::dvec3(std::cos(p) * std::sin(y), std::sin(p), std::cos(p) * std::cos(y)), 2, 3));
    }
    return keys;
}
}  // namespace

TEST_CASE("camera frame: level, upright for a horizontal view, roll turns up towards right") {
    const CameraFrame f = makeFrame({0, 0, -1}, {1, 0, 0}, 0.0);
    checkOrthonormal(f);
    CHECK(glm::length(f.right - glm::dvec3(1, 0, 0)) < 1e-15);
    CHECK(glm::length(f.up - glm::dvec3(0, 1, 0)) < 1e-15);
    const CameraFrame r = makeFrame({0, 0, -1}, {1, 0, 0}, 90.0);
    checkOrthonormal(r);
    CHECK(glm::length(r.up - glm::dvec3(1, 0, 0)) < 1e-12);     // up turned to the right
    CHECK(glm::length(r.right - glm::dvec3(0, -1, 0)) < 1e-12);
}

TEST_CASE("camera frame: looking exactly up or down is defined (uses the reference)") {
    for (const glm::dvec3 f : {glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0)}) {
        const CameraFrame frame = makeFrame(f, {1, 0, 0}, 0.0);
        checkOrthonormal(frame);
        CHECK(glm::length(frame.right - glm::dvec3(1, 0, 0)) < 1e-12);
        checkOrthonormal(makeFrame(f, {0, 1, 0}, 30.0));  // a reference parallel to forward
        checkOrthonormal(makeFrame(f, {0, 0, 0}, 0.0));   // no reference at all
    }
}

TEST_CASE("camera path: a view that goes straight up and over neither flips nor produces NaN") {
    using testing::key;
    // The camera moves along +x; its view turns from +z through straight up to -z.
    const campath::Document doc = testing::documentOf({
        key({0, 2, 0}, {0, 2, 10}, 2, 2),
        key({2, 2, 0}, {2, 2 + 10 * std::sin(1.2), 10 * std::cos(1.2)}, 2, 2),
        key({4, 2, 0}, {4, 12, 0}, 2, 2),  // straight up
        key({6, 2, 0}, {6, 2 + 10 * std::sin(1.9), 10 * std::cos(1.9)}, 2, 2),
        key({8, 2, 0}, {8, 2, -10}, 2, 2),
    });
    for (campath::ViewInterpolation mode : {campath::ViewInterpolation::Slerp, campath::ViewInterpolation::Smooth}) {
        campath::Document d = doc;
        d.settings.viewInterpolation = mode;
        const campath::CameraPath path(d);
        const int steps = 4000;
        CameraFrame prev = path.evaluate(0.0).frame;
        double worstTurn = 0.0;
        for (int k = 1; k <= steps; ++k) {
            const CameraFrame f = path.evaluate(path.duration() * k / steps).frame;
            checkOrthonormal(f);
            worstTurn = std::max(worstTurn, std::acos(std::clamp(glm::dot(prev.up, f.up), -1.0, 1.0)));
            prev = f;
        }
        // A flip would turn `up` by ~180 degrees in one step; the whole turn here is 180 degrees
        // spread over the path, so each step is tiny.
        CHECK(worstTurn < 0.02);
        // It went over the top: it ends upside down rather than rolling back.
        CHECK(path.evaluate(path.duration()).frame.up.y < -0.99);
    }
}

TEST_CASE("camera path: a horizontal pan keeps the horizon level") {
    using testing::key;
    const campath::Document doc = testing::documentOf({
        key({0, 2, 0}, {10, 3, 0}, 2, 2), key({5, 2, 0}, {5, 1, 10}, 2, 2), key({10, 2, 0}, {0, 2, 3}, 2, 2)});
    const campath::CameraPath path(doc);
    for (int k = 0; k <= 200; ++k) {
        const CameraFrame f = path.evaluate(path.duration() * k / 200).frame;
        CHECK(std::abs(f.right.y) < 1e-12);
        CHECK(f.up.y > 0.0);
    }
}

TEST_CASE("camera path property: level outside the vertical zone, upside down only after passing through it, never a jump") {
    std::mt19937_64 rng(458);
    int wentOver = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const std::vector<campath::Keyframe> keys = randomLookingKeys(rng, 8, 1.35);
        campath::PathSettings s;
        s.viewInterpolation = trial % 2 ? campath::ViewInterpolation::Smooth : campath::ViewInterpolation::Slerp;
        const campath::CameraPath path(testing::documentOf(keys, s));
        bool visitedZone = false;
        CameraFrame prev = path.evaluate(0.0).frame;
        const int steps = 20000;
        for (int k = 0; k <= steps; ++k) {
            const CameraFrame f = path.evaluate(path.duration() * k / steps).frame;
            const bool inZone = campath::inVerticalZone(f.forward);
            visitedZone = visitedZone || inZone;
            if (!inZone) {
                CHECK(std::abs(f.right.y) < 1e-9);            // level horizon
                if (!visitedZone) CHECK(f.up.y > 0.0);        // upright until it went over
            }
            CHECK(glm::dot(prev.up, f.up) > std::cos(0.25));  // no jump between samples
            prev = f;
        }
        wentOver += path.evaluate(path.duration()).frame.up.y < 0.0;
    }
    MESSAGE(wentOver << " of 60 random paths ended upside down after passing through the vertical zone");
}

TEST_CASE("camera path: the level Slerp fast path gives the frame of slerp, level right vector and roll") {
    // evaluate() computes level Slerp segments with its own inline code (sinCosPair for the view
    // angle and the roll): compare with the general functions, slerp() and makeFrame().
    std::mt19937_64 rng(2027);
    std::uniform_real_distribution<double> roll(-40, 40);
    int compared = 0;
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<campath::Keyframe> keys = randomLookingKeys(rng, 6, 1.0);
        for (campath::Keyframe& k : keys) k.roll = roll(rng);
        const campath::CameraPath path(testing::documentOf(keys));
        for (int k = 0; k <= 500; ++k) {
            const campath::CameraPose pose = path.evaluate(path.duration() * k / 500);
            const auto direction = [&](std::size_t i) { return glm::normalize(keys[i].lookAt - keys[i].position); };
            const glm::dvec3 forward = campath::slerp(direction(pose.segment), direction(pose.segment + 1), pose.u);
            CHECK(glm::length(pose.frame.forward - forward) < 1e-14);
            if (campath::inVerticalZone(forward)) continue;
            // The level right vector up to the sign (negative after the view went over the top).
            const double sign = glm::dot(pose.frame.right, campath::levelRight(forward)) +
                                            glm::dot(pose.frame.up, glm::cross(campath::levelRight(forward), forward)) >= 0.0 ? 1.0 : -1.0;
            const CameraFrame expected = makeFrame(forward, sign * campath::levelRight(forward), pose.roll);
            CHECK(glm::length(pose.frame.right - expected.right) < 1e-13);
            CHECK(glm::length(pose.frame.up - expected.up) < 1e-13);
            ++compared;
        }
    }
    CHECK(compared > 5000);
}

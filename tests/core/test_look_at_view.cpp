// ViewInterpolation::LookAt: the look-at point follows a curve through the keys' lookAt points.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "campath/camera_frame.h"
#include "campath/camera_path.h"
#include "campath/detail/frame_track.h"
#include "campath/scene_file.h"
#include "test_support.h"

namespace {

double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

campath::PathSettings lookAtSettings(bool closed, campath::TangentMode tangents) {
    campath::PathSettings s;
    s.viewInterpolation = campath::ViewInterpolation::LookAt;
    s.closed = closed;
    s.tangentMode = tangents;
    return s;
}

}  // namespace

TEST_CASE("lookAt view interpolation: file name round trip, and files without it keep slerp") {
    const struct {
        const char* text;
        campath::ViewInterpolation expected;
    } cases[] = {
        {R"({"version": 1, "settings": {"viewInterpolation": "lookAt"}, "keyframes": []})", campath::ViewInterpolation::LookAt},
        {R"({"version": 1, "settings": {"viewInterpolation": "smooth"}, "keyframes": []})", campath::ViewInterpolation::Smooth},
        {R"({"version": 1, "settings": {}, "keyframes": []})", campath::ViewInterpolation::Slerp},
    };
    for (const auto& c : cases) {
        CAPTURE(c.text);
        const campath::LoadResult r = campath::parseScene(c.text, "t.json");
        REQUIRE(r.document);
        CHECK(r.document->settings.viewInterpolation == c.expected);
        const campath::LoadResult again = campath::parseScene(campath::serializeScene(*r.document), "again.json");
        REQUIRE(again.document);
        CHECK(again.document->settings.viewInterpolation == c.expected);
    }
    CHECK(campath::settingName(campath::ViewInterpolation::LookAt) == "lookAt");
    CHECK(campath::parseViewInterpolation("lookAt") == campath::ViewInterpolation::LookAt);
    CHECK(!campath::parseViewInterpolation("lookat"));  // names are case-sensitive
    CHECK(campath::viewInterpolationNames().find("\"lookAt\"") != std::string::npos);
}

TEST_CASE("lookAt view interpolation: keys sharing one look-at point look exactly at it at random t") {
    std::mt19937_64 rng(1801);
    std::uniform_real_distribution<double> centre(-30.0, 30.0);
    double worst = 0.0;
    for (int trial = 0; trial < 200; ++trial) {
        const bool closed = trial % 2 == 1;
        const auto tangents = trial % 4 < 2 ? campath::TangentMode::CatmullRom : campath::TangentMode::View;
        campath::Document doc = testing::randomDocument(rng, 2 + trial % 9, lookAtSettings(closed, tangents));
        const glm::dvec3 b(centre(rng), centre(rng), centre(rng));
        std::vector<campath::Keyframe> keys = doc.keyframes.keys();
        for (campath::Keyframe& k : keys) k.lookAt = b;
        doc.keyframes = campath::KeyframeList(std::move(keys));
        const campath::CameraPath path(doc);
        std::uniform_real_distribution<double> time(0.0, path.duration());
        for (int s = 0; s < 50; ++s) {
            const double t = time(rng);
            const campath::CameraPose pose = path.evaluate(t);
            const glm::dvec3 towards = b - pose.position;
            if (glm::length(towards) < 1e-3) continue;  // the camera passes through the point
            const double error = angleBetween(pose.frame.forward, towards);
            worst = std::max(worst, error);
            CAPTURE(trial);
            CAPTURE(t);
            CHECK(error < 1e-9);
            CHECK(pose.lookAt == b);
        }
    }
    MESSAGE("largest angle error with a shared look-at point: " << worst << " rad");
}

TEST_CASE("lookAt view interpolation: view direction and look-at point are C1 in time across keys") {
    std::mt19937_64 rng(1802);
    for (int trial = 0; trial < 40; ++trial) {
        const bool closed = trial % 2 == 1;
        campath::Document doc = testing::randomDocument(rng, 5, lookAtSettings(closed, campath::TangentMode::CatmullRom));
        const campath::CameraPath path(doc);
        for (std::size_t k = 1; k + 1 < path.keyframeCount(); ++k) {
            const double t = path.keyframeTime(k);
            // One-sided difference quotients at two step sizes: the first-order error shrinks with
            // h, a jump in the derivative would not.
            const auto derivatives = [&](double h) {
                const campath::CameraPose at = path.evaluate(t), before = path.evaluate(t - h), after = path.evaluate(t + h);
                return std::pair{glm::length((after.frame.forward - at.frame.forward) / h - (at.frame.forward - before.frame.forward) / h),
                                 glm::length((after.lookAt - at.lookAt) / h - (at.lookAt - before.lookAt) / h)};
            };
            const auto coarse = derivatives(1e-5), fine = derivatives(1e-6);
            CAPTURE(trial);
            CAPTURE(k);
            // Second-order: a C1 curve's jump in difference quotients is O(h) (10x smaller at 10x
            // smaller h); a kink keeps it constant.
            CHECK(fine.first < 0.2 * coarse.first + 1e-4);
            CHECK(fine.second < 0.2 * coarse.second + 1e-4);
        }
    }
}

TEST_CASE("lookAt view interpolation: passes through the keys' look-at points and directions, roll applied") {
    const struct {
        double roll0, roll1, roll2;
    } cases[] = {{0.0, 0.0, 0.0}, {30.0, -20.0, 45.0}, {90.0, 90.0, 90.0}, {-170.0, 10.0, 0.0}};
    for (const auto& c : cases) {
        CAPTURE(c.roll1);
        const campath::Document doc = testing::documentOf(
            {testing::key({0, 2, 0}, {3, 0, 5}, 2, 3, 60, c.roll0), testing::key({6, 2, 1}, {6, 1, 8}, 2, 3, 50, c.roll1),
             testing::key({12, 3, 0}, {9, 0, -4}, 2, 3, 70, c.roll2)},
            lookAtSettings(false, campath::TangentMode::CatmullRom));
        const campath::CameraPath path(doc);
        for (std::size_t k = 0; k < 3; ++k) {
            const campath::CameraPose pose = path.evaluate(path.keyframeTime(k));
            const campath::Keyframe& key = doc.keyframes.keys()[k];
            CHECK(glm::length(pose.lookAt - key.lookAt) < 1e-12);
            CHECK(angleBetween(pose.frame.forward, key.lookAt - key.position) < 1e-12);
            CHECK(pose.roll == doctest::Approx(key.roll));
        }
        for (int s = 0; s <= 40; ++s) {
            const campath::CameraPose pose = path.evaluate(path.duration() * s / 40.0);
            // The frame is the level frame about the forward direction, turned by the pose's roll.
            const campath::CameraFrame level =
                campath::makeFrame(pose.frame.forward, campath::levelRight(pose.frame.forward), pose.roll);
            CHECK(glm::length(level.right - pose.frame.right) < 1e-9);
            CHECK(glm::length(level.up - pose.frame.up) < 1e-9);
            CHECK(angleBetween(pose.frame.forward, pose.lookAt - pose.position) < 1e-9);
        }
    }
}

TEST_CASE("lookAt view interpolation: a look-at point at the camera falls back to the path direction") {
    // Both keys look at themselves, and the look-at curve (Catmull-Rom tangents (B1 - B0) / 2 =
    // 2.5 X) is the position curve (tangent length 2.5 along X): L(u) == C(u) everywhere, and the
    // view falls back to the path direction, as the keys' own directions do (tangents.h).
    const campath::Document doc = testing::documentOf(
        {testing::key({0, 0, 0}, {0, 0, 0}, 2, 2.5), testing::key({5, 0, 0}, {5, 0, 0}, 2, 2.5)},
        lookAtSettings(false, campath::TangentMode::CatmullRom));
    const campath::CameraPath path(doc);
    for (int s = 0; s <= 20; ++s) {
        const campath::CameraPose pose = path.evaluate(path.duration() * s / 20.0);
        CHECK(testing::finite(pose.frame.forward));
        CHECK(angleBetween(pose.frame.forward, {1, 0, 0}) < 1e-9);
    }
}

TEST_CASE("lookAt view interpolation: editing one key re-bakes the same as a full bake") {
    std::mt19937_64 rng(1803);
    for (int trial = 0; trial < 20; ++trial) {
        campath::Document doc = testing::randomDocument(rng, 12, lookAtSettings(false, campath::TangentMode::CatmullRom));
        campath::CameraPath path(doc);
        std::vector<campath::Keyframe> keys = doc.keyframes.keys();
        const std::size_t k = rng() % keys.size();
        keys[k].lookAt += glm::dvec3(3.0, -2.0, 1.0);
        doc.keyframes = campath::KeyframeList(std::move(keys));
        path.updateKeyframe(doc, k);
        const campath::CameraPath fresh(doc);
        for (int s = 0; s <= 60; ++s) {
            const double t = fresh.duration() * s / 60.0;
            CHECK(glm::length(path.evaluate(t).lookAt - fresh.evaluate(t).lookAt) < 1e-9);
            CHECK(glm::length(path.evaluate(t).frame.forward - fresh.evaluate(t).frame.forward) < 1e-9);
        }
    }
}

// Format-independent parts of the export (core): frame times, camera-to-world matrices,
// quaternions, nerfstudio JSON and CSV built in process.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <sstream>
#include <vector>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "campath/camera_path.h"
#include "campath/export/csv_export.h"
#include "campath/frame_sampling.h"
#include "campath/export/nerfstudio_export.h"
#include "campath/scene_file.h"
#include "campath/export/gltf_export.h"

namespace {

campath::CameraPath pathFrom(const std::string& json) {
    const campath::LoadResult r = campath::parseScene(json, "test.json");
    REQUIRE(r.document.has_value());
    return campath::CameraPath(*r.document);
}

const char* kTwoKeys = R"({"version": 1, "keyframes": [
  {"position": [0, 0, 0], "lookAt": [0, 0, -1], "velocity": 1, "tangentLength": 1},
  {"position": [0, 0, -3], "lookAt": [0, 0, -4], "velocity": 1, "tangentLength": 1}]})";

// The camera turns from looking forward to straight up and over, with roll and a fov change.
const char* kUpAndOver = R"({"version": 1, "keyframes": [
  {"position": [0, 0, 0], "lookAt": [0, 0, -5], "velocity": 2, "tangentLength": 2, "fov": 40},
  {"position": [0, 1, -2], "lookAt": [0, 6, -2], "velocity": 2, "tangentLength": 2, "fov": 60, "roll": 30},
  {"position": [0, 2, -4], "lookAt": [0, 2, 1], "velocity": 2, "tangentLength": 2, "fov": 80}]})";

void checkRotatesFrame(const glm::dquat& q, const campath::CameraFrame& f) {
    CHECK(std::abs(glm::length(q) - 1.0) < 1e-12);
    const glm::dvec3 fwd = q * glm::dvec3(0.0, 0.0, -1.0);
    const glm::dvec3 up = q * glm::dvec3(0.0, 1.0, 0.0);
    const glm::dvec3 right = q * glm::dvec3(1.0, 0.0, 0.0);
    CHECK(glm::length(fwd - f.forward) < 1e-12);
    CHECK(glm::length(up - f.up) < 1e-12);
    CHECK(glm::length(right - f.right) < 1e-12);
}

}  // namespace

TEST_CASE("frame times: k/fps while t <= duration then the duration once") {
    const campath::CameraPath path = pathFrom(kTwoKeys);
    REQUIRE(path.duration() > 0.0);
    for (const double fps : {1.0, 7.5, 24.0, 30.0, 1000.0}) {
        const std::vector<double> t = campath::frameTimes(path, fps);
        REQUIRE(t.size() >= 2);
        for (std::size_t k = 0; k + 1 < t.size(); ++k) CHECK(t[k] == static_cast<double>(k) / fps);
        CHECK(t.back() == path.duration());
        CHECK(t[t.size() - 2] < t.back());
        CHECK(t.size() <= *campath::estimatedFrameCount(path, fps));
    }
    // A duration on the grid is not repeated: 3 units at speed 1 is 3 s.
    CHECK(path.duration() == doctest::Approx(3.0).epsilon(1e-12));
    const campath::CameraPath none = pathFrom(R"({"version": 1, "keyframes": []})");
    CHECK(campath::frameTimes(none, 30.0).empty());
    const campath::CameraPath one = pathFrom(
        R"({"version": 1, "keyframes": [{"position": [1,2,3], "lookAt": [1,2,4], "velocity": 1, "tangentLength": 1}]})");
    CHECK(campath::frameTimes(one, 30.0) == std::vector<double>{0.0});
    CHECK_FALSE(campath::estimatedFrameCount(path, 1e300).has_value());
    CHECK_FALSE(campath::estimatedFrameCount(path, 0.0).has_value());
}

TEST_CASE("camera-to-world has columns right up -forward position - the quaternion is that rotation") {
    const campath::CameraPath path = pathFrom(kUpAndOver);
    const std::vector<campath::FrameSample> frames = campath::sampleFrames(path, 60.0);
    const std::vector<glm::dquat> q = campath::continuousRotations(frames);
    REQUIRE(q.size() == frames.size());
    CHECK(q.front().w >= 0.0);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const campath::CameraPose& p = frames[i].pose;
        const glm::dmat4 m = campath::cameraToWorld(p.frame, p.position);
        CHECK(glm::length(glm::dvec3(m[0]) - p.frame.right) == 0.0);
        CHECK(glm::length(glm::dvec3(m[1]) - p.frame.up) == 0.0);
        CHECK(glm::length(glm::dvec3(m[2]) + p.frame.forward) == 0.0);
        CHECK(glm::length(glm::dvec3(m[3]) - p.position) == 0.0);
        CHECK(m[3][3] == 1.0);
        checkRotatesFrame(q[i], p.frame);
        if (i > 0) CHECK(glm::dot(q[i], q[i - 1]) >= 0.0);
    }
    // The identity frame (looking down -Z, up +Y) is the identity rotation.
    const glm::dquat id = campath::cameraRotation(campath::CameraFrame{});
    CHECK(std::abs(std::abs(id.w) - 1.0) < 1e-15);
}

TEST_CASE("nerfstudio JSON in process: row-major matrices - keyframe transitions add up to key times") {
    const campath::CameraPath path = pathFrom(kUpAndOver);
    const std::vector<campath::FrameSample> frames = campath::nerfstudioFrames(path, 24.0);
    const nlohmann::json j = campath::nerfstudioCameraPath(path, frames, {24.0, 640, 480});
    REQUIRE(j["camera_path"].size() == frames.size());
    const std::vector<double> m = j["camera_path"][3]["camera_to_world"].get<std::vector<double>>();
    const campath::CameraPose& p = frames[3].pose;
    REQUIRE(m.size() == 16);
    // Row r holds (right[r], up[r], -forward[r], position[r]).
    for (int r = 0; r < 3; ++r) {
        CHECK(m[4 * r + 0] == p.frame.right[r]);
        CHECK(m[4 * r + 1] == p.frame.up[r]);
        CHECK(m[4 * r + 2] == -p.frame.forward[r]);
        CHECK(m[4 * r + 3] == p.position[r]);
    }
    CHECK(m[12] == 0.0);
    CHECK(m[15] == 1.0);
    REQUIRE(j["keyframes"].size() == 3);
    double t = 0.0;
    for (std::size_t i = 1; i < 3; ++i) {
        CHECK(j["keyframes"][i]["override_transition_enabled"] == true);
        t += j["keyframes"][i]["override_transition_sec"].get<double>();
        CHECK(t == doctest::Approx(path.keyframeTime(i)).epsilon(1e-12));
    }
    CHECK(j["keyframes"][0]["fov"] == 40.0);
    CHECK(j["keyframes"][2]["fov"] == 80.0);
    CHECK(j["seconds"].get<double>() == path.duration());
    CHECK(frames.size() == static_cast<std::size_t>(std::floor(path.duration() * 24.0)));
}

TEST_CASE("CSV in process: header and one row per frame") {
    const campath::CameraPath path = pathFrom(kTwoKeys);
    const std::vector<campath::FrameSample> frames = campath::sampleFrames(path, 2.0);
    const std::string csv = campath::csvFrames(frames);
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    CHECK(line == campath::kCsvFramesHeader);
    std::size_t rows = 0;
    while (std::getline(in, line)) ++rows;
    CHECK(rows == frames.size());
    CHECK(rows == 7);  // 0, 0.5, ..., 3
}

TEST_CASE("gltf bytes: a last frame within float precision of the previous one replaces it") {
    const campath::CameraPath path = pathFrom(kUpAndOver);
    std::vector<campath::FrameSample> frames;
    for (const double t : {0.0, 1.0, 1.0 + 1e-9}) frames.push_back({t, path.evaluate(t)});
    frames.back().pose.position = glm::dvec3(7.0, 8.0, 9.0);  // marks the frame that must survive
    const std::string text = campath::gltfBytes(frames, campath::GltfCameraSettings{}, false);
    const nlohmann::json j = nlohmann::json::parse(text);
    REQUIRE(j["accessors"].size() >= 3);
    CHECK(j["accessors"][0]["count"] == 2);
    CHECK(j["accessors"][0]["max"][0] == 1.0);
    const std::string glb = campath::gltfBytes(frames, campath::GltfCameraSettings{}, true);
    CHECK(glb.compare(0, 4, "glTF") == 0);
    CHECK(glb.size() % 4 == 0);
    CHECK(campath::isGlbPath("a/b.GLB"));
    CHECK_FALSE(campath::isGlbPath("a/b.gltf"));
    CHECK_FALSE(campath::isGlbPath("-"));
}

TEST_CASE("CSV rows: to_chars writes the same bytes as printf(\"%.17g\") for every kind of double") {
    // Random bit patterns (every exponent, subnormals, signed zeros), integers, and the values a
    // path produces; NaN and infinity cannot occur in a baked pose and are left out.
    std::mt19937_64 random(20261216);
    std::vector<double> values = {0.0, -0.0, 1.0, -1.0, 0.1, 1e-300, 5e-324, 1.7976931348623157e308, 123456789.0,
                                  1e16, 1e17, 0.30000000000000004, 2.5, 1e-5, 9.999999999999999e22};
    for (int i = 0; i < 200000; ++i) {
        const std::uint64_t bits = random();
        double v = 0.0;
        std::memcpy(&v, &bits, sizeof v);
        if (std::isfinite(v)) values.push_back(v);
        values.push_back(std::ldexp(static_cast<double>(random() % 1000000), static_cast<int>(random() % 40) - 20));
    }
    for (std::size_t i = 0; i + 7 <= values.size(); i += 7) {
        campath::FrameSample f;
        f.time = values[i];
        f.pose.position = {values[i + 1], values[i + 2], values[i + 3]};
        f.pose.lookAt = {values[i + 4], values[i + 5], values[i + 6]};
        std::string row;
        campath::appendCsvRow(row, f, campath::CsvColumns::PositionLookAt);
        char expected[512];
        std::snprintf(expected, sizeof expected, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", values[i], values[i + 1],
                      values[i + 2], values[i + 3], values[i + 4], values[i + 5], values[i + 6]);
        REQUIRE(row == expected);
    }
}

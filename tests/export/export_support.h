// Helpers of the export tests: run the real binary, scene files, read glTF back with tinygltf,
// compare every frame with `camera-editor sample` and CameraPath::evaluate, run the validator.
#pragma once
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "campath/camera_path.h"
#include "campath/scene_file.h"
#include "run_program.h"

namespace exporttest {

namespace fs = std::filesystem;

inline constexpr double kTol = 1e-6;
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;

using testsupport::readFile;
using testsupport::Run;
using testsupport::runProgram;

inline fs::path tempDir() { return testsupport::freshTempDir("export-test"); }

inline Run run(const std::vector<std::string>& args) { return runProgram(CAMERA_EDITOR_BINARY, args); }

inline std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

inline std::vector<double> fields(const std::string& line) {
    std::vector<double> out;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) out.push_back(std::stod(f));
    return out;
}

// A scene file in a temporary folder that lives as long as the object.
struct Scene {
    fs::path dir = tempDir();
    fs::path file;
    explicit Scene(const std::string& json, const std::string& name = "scene.json") : file(dir / name) {
        std::ofstream(file) << json;
    }
    ~Scene() { fs::remove_all(dir); }
    std::string path() const { return file.string(); }
    fs::path out(const std::string& name) const { return dir / name; }
};

inline const std::string kDemo = std::string(CAMERA_EDITOR_ASSETS) + "/demo.json";

// Every fov 50: no yfov animation, so no extension.
inline constexpr const char* kConstantFov = R"({"version": 1, "keyframes": [
  {"position": [0, 1, 5], "lookAt": [0, 1, 0], "velocity": 2, "tangentLength": 3, "fov": 50},
  {"position": [4, 2, 0], "lookAt": [0, 1, 0], "velocity": 3, "tangentLength": 3, "fov": 50},
  {"position": [0, 3, -5], "lookAt": [0, 1, 0], "velocity": 1, "tangentLength": 3, "fov": 50}]})";

// Straight up and over, with roll and fov changes: the frame passes the pole.
inline constexpr const char* kUpAndOver = R"({"version": 1, "settings": {"viewInterpolation": "smooth"}, "keyframes": [
  {"position": [0, 0, 0], "lookAt": [0, 0, -5], "velocity": 2, "tangentLength": 2, "fov": 40},
  {"position": [0, 1, -2], "lookAt": [0, 6, -2], "velocity": 2, "tangentLength": 2, "fov": 60, "roll": 30},
  {"position": [0, 2, -4], "lookAt": [0, 2, 1], "velocity": 2, "tangentLength": 2, "fov": 80, "roll": -20}]})";

inline constexpr const char* kOneKey =
    R"({"version": 1, "keyframes": [{"position": [1, 2, 3], "lookAt": [1, 2, 4], "velocity": 1, "tangentLength": 1, "fov": 45}]})";
inline constexpr const char* kNoKeys = R"({"version": 1, "keyframes": []})";

inline campath::CameraPath loadPath(const std::string& file) {
    const campath::LoadResult r = campath::loadSceneFile(file);
    REQUIRE(r.document.has_value());
    return campath::CameraPath(*r.document);
}

// `camera-editor sample FILE --fps N` as rows of numbers (time, position, look-at).
inline std::vector<std::vector<double>> sampleRows(const std::string& file, const std::string& fps) {
    const Run r = run({"sample", file, "--fps", fps});
    REQUIRE(r.exitCode == 0);
    const std::vector<std::string> l = lines(r.out);
    REQUIRE(!l.empty());
    std::vector<std::vector<double>> rows;
    for (std::size_t i = 1; i < l.size(); ++i) rows.push_back(fields(l[i]));
    return rows;
}

inline bool near(double a, double b, double tol = kTol) { return std::abs(a - b) <= tol * std::max(1.0, std::abs(b)); }
inline bool nearVec(const glm::dvec3& a, const glm::dvec3& b, double tol = kTol) {
    return near(a.x, b.x, tol) && near(a.y, b.y, tol) && near(a.z, b.z, tol);
}

// ---------------------------------------------------------------------------------------------
// glTF reading: tinygltf 2.7's loader requires a channel target "node", which a
// KHR_animation_pointer channel must not have; the reader moves such channels aside (into
// `pointerChannels`) before loading the rest with tinygltf.

struct Gltf {
    tinygltf::Model model;
    nlohmann::json json;                 // the JSON as written
    nlohmann::json pointerChannels = nlohmann::json::array();
};

inline std::uint32_t u32(const std::string& s, std::size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, s.data() + at, 4);  // little-endian host
    return v;
}

inline void putU32(std::string& s, std::uint32_t v) {
    char b[4];
    std::memcpy(b, &v, 4);
    s.append(b, 4);
}

inline nlohmann::json withoutPointerChannels(nlohmann::json j, nlohmann::json& moved) {
    if (j.contains("animations"))
        for (nlohmann::json& a : j["animations"]) {
            nlohmann::json kept = nlohmann::json::array();
            for (nlohmann::json& c : a["channels"]) {
                if (c["target"].value("path", "") == "pointer")
                    moved.push_back(c);
                else
                    kept.push_back(c);
            }
            a["channels"] = kept;
        }
    return j;
}

inline Gltf readGltf(const fs::path& file) {
    Gltf g;
    const std::string bytes = readFile(file);
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    bool ok = false;
    if (bytes.compare(0, 4, "glTF") == 0) {
        REQUIRE(bytes.size() >= 20);
        CHECK(u32(bytes, 4) == 2);
        CHECK(u32(bytes, 8) == bytes.size());
        const std::uint32_t jsonLength = u32(bytes, 12);
        REQUIRE(u32(bytes, 16) == 0x4E4F534Au);
        CHECK(jsonLength % 4 == 0);
        g.json = nlohmann::json::parse(bytes.substr(20, jsonLength));
        std::string json = withoutPointerChannels(g.json, g.pointerChannels).dump();
        while (json.size() % 4) json.push_back(' ');
        std::string glb = "glTF";
        putU32(glb, 2);
        const std::string rest = bytes.substr(20 + jsonLength);
        putU32(glb, static_cast<std::uint32_t>(20 + json.size() + rest.size()));
        putU32(glb, static_cast<std::uint32_t>(json.size()));
        putU32(glb, 0x4E4F534Au);
        glb += json + rest;
        ok = loader.LoadBinaryFromMemory(&g.model, &err, &warn, reinterpret_cast<const unsigned char*>(glb.data()),
                                         static_cast<unsigned int>(glb.size()));
    } else {
        g.json = nlohmann::json::parse(bytes);
        const std::string json = withoutPointerChannels(g.json, g.pointerChannels).dump();
        ok = loader.LoadASCIIFromString(&g.model, &err, &warn, json.c_str(), static_cast<unsigned int>(json.size()), "");
    }
    INFO("tinygltf: " << err << warn);
    REQUIRE(ok);
    CHECK(err.empty());
    return g;
}

// The floats of accessor `index` (tightly packed FLOAT data, as the exporter writes).
inline std::vector<float> floats(const tinygltf::Model& m, int index, int components) {
    const tinygltf::Accessor& a = m.accessors.at(static_cast<std::size_t>(index));
    REQUIRE(a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT);
    const tinygltf::BufferView& v = m.bufferViews.at(static_cast<std::size_t>(a.bufferView));
    CHECK(v.byteStride == 0);
    const tinygltf::Buffer& b = m.buffers.at(static_cast<std::size_t>(v.buffer));
    const std::size_t n = a.count * static_cast<std::size_t>(components);
    REQUIRE(v.byteOffset + a.byteOffset + n * sizeof(float) <= b.data.size());
    REQUIRE(n * sizeof(float) <= v.byteLength);
    std::vector<float> out(n);
    std::memcpy(out.data(), b.data.data() + v.byteOffset + a.byteOffset, n * sizeof(float));
    return out;
}

// Checks a glTF export of `scene` at `fps`, `width` x `height` against `sample` and
// CameraPath::evaluate at every frame. The glTF holds floats: positions and times within a
// relative 1e-6 (float32 keeps ~6e-8), directions within 1e-6.
inline void checkGltf(const std::string& scene, const fs::path& out, const std::string& fps, int width, int height) {
    const campath::CameraPath path = loadPath(scene);
    const std::vector<std::vector<double>> rows = sampleRows(scene, fps);
    const Gltf g = readGltf(out);
    const tinygltf::Model& m = g.model;

    CHECK(m.asset.version == "2.0");
    REQUIRE(m.cameras.size() == 1);
    const tinygltf::PerspectiveCamera& cam = m.cameras[0].perspective;
    CHECK(m.cameras[0].type == "perspective");
    CHECK(near(cam.aspectRatio, static_cast<double>(width) / height, 1e-12));
    CHECK(cam.znear > 0.0);
    CHECK(cam.zfar > cam.znear);
    REQUIRE(m.nodes.size() == 1);
    CHECK(m.nodes[0].camera == 0);
    REQUIRE(m.scenes.size() == 1);
    CHECK(m.scenes[0].nodes == std::vector<int>{0});
    CHECK(m.defaultScene == 0);
    CHECK(g.json.value("extensionsRequired", nlohmann::json::array()).empty());

    if (rows.empty()) {  // no keyframes: the camera only
        CHECK(m.animations.empty());
        CHECK(g.json.value("extensionsUsed", nlohmann::json::array()).empty());
        return;
    }
    const campath::CameraPose first = path.evaluate(0.0);
    CHECK(near(cam.yfov * kRadToDeg, first.fov, 1e-12));
    REQUIRE(m.nodes[0].translation.size() == 3);
    CHECK(nearVec({m.nodes[0].translation[0], m.nodes[0].translation[1], m.nodes[0].translation[2]}, first.position, 1e-12));

    REQUIRE(m.animations.size() == 1);
    const tinygltf::Animation& anim = m.animations[0];
    REQUIRE(anim.channels.size() == 2);
    int translationSampler = -1, rotationSampler = -1;
    for (const tinygltf::AnimationChannel& c : anim.channels) {
        CHECK(c.target_node == 0);
        if (c.target_path == "translation") translationSampler = c.sampler;
        if (c.target_path == "rotation") rotationSampler = c.sampler;
    }
    REQUIRE(translationSampler >= 0);
    REQUIRE(rotationSampler >= 0);
    for (const tinygltf::AnimationSampler& s : anim.samplers) CHECK(s.interpolation == "LINEAR");
    const tinygltf::AnimationSampler& ts = anim.samplers[static_cast<std::size_t>(translationSampler)];
    const tinygltf::AnimationSampler& rs = anim.samplers[static_cast<std::size_t>(rotationSampler)];
    CHECK(ts.input == rs.input);

    // Frame count: one per `sample` row.
    const std::vector<float> times = floats(m, ts.input, 1);
    const std::vector<float> pos = floats(m, ts.output, 3);
    const std::vector<float> rot = floats(m, rs.output, 4);
    REQUIRE(times.size() == rows.size());
    REQUIRE(pos.size() == 3 * rows.size());
    REQUIRE(rot.size() == 4 * rows.size());
    // min and max on the time input, equal to the stored first and last time.
    const tinygltf::Accessor& input = m.accessors[static_cast<std::size_t>(ts.input)];
    REQUIRE(input.minValues.size() == 1);
    REQUIRE(input.maxValues.size() == 1);
    CHECK(input.minValues[0] == static_cast<double>(times.front()));
    CHECK(input.maxValues[0] == static_cast<double>(times.back()));

    for (std::size_t k = 0; k < rows.size(); ++k) {
        const double t = rows[k][0];
        const campath::CameraPose p = path.evaluate(t);
        INFO("frame " << k << " t = " << t);
        CHECK(static_cast<double>(times[k]) == static_cast<double>(static_cast<float>(t)));
        if (k > 0) CHECK(times[k] > times[k - 1]);
        const glm::dvec3 gp(pos[3 * k], pos[3 * k + 1], pos[3 * k + 2]);
        CHECK(nearVec(gp, {rows[k][1], rows[k][2], rows[k][3]}));  // sample's position
        CHECK(nearVec(gp, p.position));
        const glm::dquat q(rot[4 * k + 3], rot[4 * k], rot[4 * k + 1], rot[4 * k + 2]);  // glTF order x, y, z, w
        CHECK(std::abs(glm::length(q) - 1.0) < kTol);
        const glm::dvec3 forward = q * glm::dvec3(0.0, 0.0, -1.0);
        const glm::dvec3 up = q * glm::dvec3(0.0, 1.0, 0.0);
        CHECK(glm::length(forward - p.frame.forward) < kTol);
        CHECK(glm::length(up - p.frame.up) < kTol);
        // The camera looks at sample's look-at point.
        const glm::dvec3 lookAt(rows[k][4], rows[k][5], rows[k][6]);
        if (glm::length(lookAt - p.position) > 1e-3)
            CHECK(glm::length(forward - glm::normalize(lookAt - gp)) < 1e-5);
        if (k > 0) {
            const glm::dquat prev(rot[4 * k - 1], rot[4 * k - 4], rot[4 * k - 3], rot[4 * k - 2]);
            CHECK(glm::dot(q, prev) >= 0.0);  // sign-continuous
        }
    }

    // yfov through KHR_animation_pointer exactly when the fov changes.
    bool fovChanges = false;
    for (const auto& r : rows) fovChanges = fovChanges || std::abs(path.evaluate(r[0]).fov - first.fov) > 1e-9;
    const nlohmann::json used = g.json.value("extensionsUsed", nlohmann::json::array());
    if (!fovChanges) {
        CHECK(g.pointerChannels.empty());
        CHECK(used.empty());
        return;
    }
    CHECK(used == nlohmann::json::array({"KHR_animation_pointer"}));
    REQUIRE(g.pointerChannels.size() == 1);
    const nlohmann::json& target = g.pointerChannels[0]["target"];
    CHECK_FALSE(target.contains("node"));
    CHECK(target["extensions"]["KHR_animation_pointer"]["pointer"] == "/cameras/0/perspective/yfov");
    const tinygltf::AnimationSampler& ys = anim.samplers.at(g.pointerChannels[0]["sampler"].get<std::size_t>());
    CHECK(ys.input == ts.input);
    CHECK(ys.interpolation == "LINEAR");
    const std::vector<float> yfov = floats(m, ys.output, 1);
    REQUIRE(yfov.size() == rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k)
        CHECK(near(yfov[k] * kRadToDeg, path.evaluate(rows[k][0]).fov));
}

// Runs the Khronos validator on `files`; returns its report.
inline Run validate(const std::vector<std::string>& files) {
    const std::string node = NODE_EXECUTABLE;
    REQUIRE_MESSAGE(!node.empty(), "node (Node.js) not found: the validator cannot run");
    std::vector<std::string> args{GLTF_VALIDATE_SCRIPT};
    args.insert(args.end(), files.begin(), files.end());
    return runProgram(node, args);
}

}  // namespace exporttest

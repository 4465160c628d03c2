// Import: round trips export -> import -> the same path (nerfstudio keyframes, baked nerfstudio
// frames, glTF .gltf/.glb, CSV), Blender-style glTF written here with tinygltf (CUBICSPLINE, a
// parent transform, an animated yfov) against poses computed independently, hostile inputs
// giving one structured diagnostic, the .chan golden file with hand-derived angles, and the
// CLI's import command.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "export_support.h"

#include <limits>
#include <random>

#include "campath/document_validation.h"
#include "campath/export/chan_export.h"
#include "campath/export/csv_export.h"
#include "campath/export/gltf_export.h"
#include "campath/export/nerfstudio_export.h"
#include "campath/export/path_import.h"
#include "campath/frame_sampling.h"

namespace {

using namespace exporttest;
using campath::CameraPath;
using campath::CameraPose;
using campath::Document;
using campath::ImportFormat;
using campath::ImportOptions;
using campath::ImportResult;

Document documentFrom(const std::string& json) {
    const campath::LoadResult r = campath::parseScene(json, "test.json");
    REQUIRE(r.document.has_value());
    return *r.document;
}

double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * kRadToDeg;
}

ImportResult importBytes(const std::string& bytes, const std::string& name, std::optional<ImportFormat> format = {},
                         const std::string& camera = "") {
    ImportOptions options;
    options.format = format;
    options.camera = camera;
    return campath::importPathBytes(bytes, name, ".", options);
}

// A closed catmullRom loop with tension, roll and a changing fov.
constexpr const char* kLoop = R"({"version": 1, "settings": {"tangentMode": "catmullRom", "tension": 0.3, "closed": true}, "keyframes": [
  {"position": [5, 1, 0], "lookAt": [0, 0, 0], "velocity": 2, "tangentLength": 4, "fov": 50},
  {"position": [0, 2, 5], "lookAt": [0, 0, 0], "velocity": 3, "tangentLength": 4, "fov": 60, "roll": 15},
  {"position": [-5, 1, 0], "lookAt": [0, 0, 0], "velocity": 2, "tangentLength": 4, "fov": 70, "roll": -10},
  {"position": [0, 0.5, -5], "lookAt": [0, 0, 0], "velocity": 1, "tangentLength": 4, "fov": 60}]})";

struct Source {
    std::string name;
    Document document;
};

std::vector<Source> sources() {
    return {{"demo", campath::loadSceneFile(kDemo).document.value()},
            {"up and over", documentFrom(kUpAndOver)},
            {"closed loop", documentFrom(kLoop)},
            {"constant fov", documentFrom(kConstantFov)}};
}

// The imported document's path against the original at `times`: every pose within the fit's
// tolerances plus `slack` (the float storage of glTF).
void checkSamePath(const CameraPath& original, const Document& imported, const std::vector<double>& times,
                   double positionTolerance, double slack) {
    const CameraPath path(imported);
    REQUIRE_FALSE(campath::hasErrors(path.diagnostics()));
    CHECK(path.duration() == doctest::Approx(original.duration()).epsilon(1e-6));
    double worstP = 0.0, worstD = 0.0, worstU = 0.0, worstF = 0.0;
    for (const double t : times) {
        const CameraPose a = original.evaluate(t), b = path.evaluate(t);
        worstP = std::max(worstP, glm::length(a.position - b.position));
        worstD = std::max(worstD, angleDeg(a.frame.forward, b.frame.forward));
        worstU = std::max(worstU, angleDeg(a.frame.up, b.frame.up));
        worstF = std::max(worstF, std::abs(a.fov - b.fov));
    }
    INFO("position " << worstP << " view " << worstD << " up " << worstU << " fov " << worstF);
    CHECK(worstP <= positionTolerance + slack);
    CHECK(worstD <= 0.1 + 1e3 * slack);
    CHECK(worstU <= 0.1 + 1e3 * slack);
    CHECK(worstF <= 0.1 + 1e3 * slack);
}

double polylineLength(const CameraPath& path, const std::vector<double>& times) {
    double length = 0.0;
    for (std::size_t i = 1; i < times.size(); ++i)
        length += glm::length(path.evaluate(times[i]).position - path.evaluate(times[i - 1]).position);
    return length;
}

}  // namespace

TEST_CASE("import nerfstudio keyframes[]: export -> import gives the same keys (1e-9) and the exact durations") {
    for (const Source& s : sources()) {
        INFO(s.name);
        const CameraPath original(s.document);
        const nlohmann::json j = campath::nerfstudioCameraPath(original, campath::nerfstudioFrames(original, 30.0), {30.0, 1920, 1080});
        const ImportResult r = importBytes(j.dump(), "camera_path.json");
        INFO((r.diagnostics.empty() ? "" : r.diagnostics.front().text()));
        REQUIRE(r.document.has_value());
        CHECK_FALSE(r.fit.has_value());
        const Document& doc = *r.document;
        const std::size_t n = original.keyframeCount();
        REQUIRE(doc.keyframes.size() == n);
        CHECK(doc.settings.closed == s.document.settings.closed);
        CHECK(doc.settings.tangentMode == campath::TangentMode::CatmullRom);
        if (s.document.settings.tangentMode == campath::TangentMode::CatmullRom)
            CHECK(doc.settings.tension == s.document.settings.tension);
        const CameraPath imported(doc);
        REQUIRE_FALSE(campath::hasErrors(imported.diagnostics()));
        for (std::size_t i = 0; i < n; ++i) {
            INFO("key " << i);
            const CameraPose a = original.evaluate(original.keyframeTime(i));
            const campath::Keyframe& k = doc.keyframes[i];
            CHECK(glm::length(k.position - a.position) <= 1e-9 * std::max(1.0, glm::length(a.position)));
            CHECK(angleDeg(glm::normalize(k.lookAt - k.position), a.frame.forward) <= 1e-9 * kRadToDeg);
            CHECK(std::abs(k.fov - a.fov) <= 1e-9);
            // The key's pose in the imported path: same view and roll (up vector).
            const CameraPose b = imported.evaluate(imported.keyframeTime(i));
            CHECK(angleDeg(b.frame.up, a.frame.up) <= 1e-9 * kRadToDeg);
            // Durations: exactly the transition seconds the file says.
            // A closed loop with every segment pinned is singular for an even key count: the
            // import releases the closing segment's pin (a warning) and keeps the others.
            const std::size_t into = (i + 1) % n;
            const bool released = doc.settings.closed && n % 2 == 0 && i + 1 == n;
            if (i + 1 < n || (doc.settings.closed && !released)) {
                REQUIRE(k.duration.has_value());
                CHECK(*k.duration == j["keyframes"][into]["override_transition_sec"].get<double>());
            }
            if (released) CHECK_FALSE(k.duration.has_value());
            CHECK(imported.keyframeTime(i) == doctest::Approx(original.keyframeTime(i)).epsilon(1e-9));
        }
        if (s.document.settings.closed) {
            REQUIRE(r.diagnostics.size() == 1);
            CHECK(r.diagnostics[0].severity == campath::Diagnostic::Severity::Warning);
            CHECK(r.diagnostics[0].text() == "camera_path.json: keyframes: the pinned durations of keys 3 cannot all hold with "
                                             "this editor's speed ramps (velocities >= 0); those segments' durations follow "
                                             "the velocities instead");
        } else {
            CHECK(imported.duration() == doctest::Approx(original.duration()).epsilon(1e-9));
        }
    }
}

TEST_CASE("import baked frames: nerfstudio camera_path[] only - glTF .gltf and .glb - CSV -> the same path within the tolerance") {
    for (const Source& s : sources()) {
        INFO(s.name);
        const CameraPath original(s.document);
        const double fps = 30.0;
        const std::vector<campath::FrameSample> frames = campath::sampleFrames(original, fps);
        std::vector<double> times;
        for (const campath::FrameSample& f : frames) times.push_back(f.time);
        const double tol = 1e-3 * polylineLength(original, times);

        // nerfstudio without keyframes: the viewer's frame times (i * seconds / N, no end frame).
        nlohmann::json ns = campath::nerfstudioCameraPath(original, campath::nerfstudioFrames(original, fps), {fps, 640, 480});
        ns.erase("keyframes");
        struct Case {
            const char* format;
            std::string bytes, name;
            double slack;                // storage error on top of the fit's tolerance
            std::vector<double> times;   // the times the file has a pose for
        };
        const std::vector<campath::FrameSample> nsFrames = campath::nerfstudioFrames(original, fps);
        std::vector<double> nsTimes;
        for (const campath::FrameSample& f : nsFrames) nsTimes.push_back(f.time);
        const std::vector<Case> cases = {
            {"nerfstudio frames", ns.dump(), "path.json", 1e-9, nsTimes},
            {"gltf text", campath::gltfBytes(frames, {}, false), "path.gltf", 2e-5, times},
            {"glb", campath::gltfBytes(frames, {}, true), "path.glb", 2e-5, times},
            {"csv", campath::csvFrames(frames), "path.csv", 1e-9, times},
        };
        for (const Case& c : cases) {
            INFO(c.format);
            const ImportResult r = importBytes(c.bytes, c.name);
            INFO((r.diagnostics.empty() ? "" : r.diagnostics.front().text()));
            REQUIRE(r.document.has_value());
            REQUIRE(r.fit.has_value());
            CHECK(r.fit->met);
            CHECK(r.fit->keyframes < r.fit->samples);  // a fit, not a copy of every pose
            if (s.name == "demo") CHECK(r.fit->keyframes * 5 < frames.size());
            const std::vector<double>& inFile = c.times;
            const CameraPath imported(*r.document);
            CHECK(imported.duration() == doctest::Approx(c.times.back()).epsilon(1e-6));
            // Compare over the times the file covers.
            const CameraPath path(*r.document);
            double worstP = 0.0, worstD = 0.0, worstF = 0.0;
            for (const double t : inFile) {
                const CameraPose a = original.evaluate(t), b = path.evaluate(t);
                worstP = std::max(worstP, glm::length(a.position - b.position));
                worstD = std::max({worstD, angleDeg(a.frame.forward, b.frame.forward), angleDeg(a.frame.up, b.frame.up)});
                worstF = std::max(worstF, std::abs(a.fov - b.fov));
            }
            INFO("position " << worstP << " (tolerance " << tol << ") view " << worstD << " fov " << worstF);
            CHECK(worstP <= tol + c.slack * 10.0 * std::max(1.0, tol));
            CHECK(worstD <= 0.1 + 1e3 * c.slack);
            CHECK(worstF <= 0.1 + 1e3 * c.slack);
        }
    }
}

TEST_CASE("import a tighter --tolerance takes more keys and meets it") {
    const CameraPath original(campath::loadSceneFile(kDemo).document.value());
    const std::vector<campath::FrameSample> frames = campath::sampleFrames(original, 30.0);
    const std::string csv = campath::csvFrames(frames);
    std::size_t previousKeys = 0;
    for (const double tol : {1e-1, 1e-2, 1e-3}) {
        ImportOptions options;
        options.tolerance.position = tol;
        const ImportResult r = campath::importPathBytes(csv, "demo.csv", ".", options);
        REQUIRE(r.document.has_value());
        REQUIRE(r.fit.has_value());
        INFO("tolerance " << tol << ": " << r.fit->keyframes << " keys, error " << r.fit->maxPositionError);
        CHECK(r.fit->met);
        CHECK(r.fit->maxPositionError <= tol);
        CHECK(r.fit->keyframes + 10 >= previousKeys);  // greedy: roughly more keys for less error
        previousKeys = r.fit->keyframes;
        // Independently: the imported path at every frame time.
        const CameraPath path(*r.document);
        for (const campath::FrameSample& f : frames)
            REQUIRE(glm::length(path.evaluate(f.time).position - f.pose.position) <= tol * (1 + 1e-9));
    }
}

namespace {

// A Blender-style asset written with tinygltf: node 0 "Rig" (translation, rotation 90 deg about
// Y, uniform scale 2) with child node 1 "Camera" whose translation is CUBICSPLINE, rotation
// LINEAR and whose yfov is animated (KHR_animation_pointer, LINEAR). A second camera "Still"
// without animation comes first in the node list, so "the first animated camera" must skip it.
struct BlenderAsset {
    std::vector<float> times{0.0f, 1.0f, 2.5f};
    // CUBICSPLINE translation: (in-tangent, value, out-tangent) per key.
    std::vector<glm::dvec3> in{{0, 0, 0}, {1, 0, -1}, {0, 2, 0}}, value{{0, 0, 0}, {2, 1, 0}, {3, 3, 1}},
        out{{2, 0, 0}, {1, 1, 0}, {0, 0, 0}};
    std::vector<glm::dquat> rotation{glm::angleAxis(0.0, glm::dvec3(0, 1, 0)), glm::angleAxis(0.6, glm::normalize(glm::dvec3(0, 1, 0.3))),
                                     glm::angleAxis(-0.4, glm::normalize(glm::dvec3(1, 0.2, 0)))};
    std::vector<float> yfov{0.7f, 0.9f, 0.5f};
    glm::dvec3 rigTranslation{1, 2, 3};
    glm::dquat rigRotation = glm::angleAxis(std::numbers::pi / 2, glm::dvec3(0, 1, 0));
    double rigScale = 2.0;

    static int addFloats(tinygltf::Model& m, const std::vector<float>& v, int type) {
        tinygltf::Buffer& b = m.buffers[0];
        const std::size_t offset = b.data.size();
        b.data.resize(offset + v.size() * 4);
        std::memcpy(b.data.data() + offset, v.data(), v.size() * 4);
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = offset;
        view.byteLength = v.size() * 4;
        m.bufferViews.push_back(view);
        tinygltf::Accessor a;
        a.bufferView = static_cast<int>(m.bufferViews.size() - 1);
        a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        a.type = type;
        const std::size_t components = type == TINYGLTF_TYPE_SCALAR ? 1 : type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
        a.count = v.size() / components;
        if (type == TINYGLTF_TYPE_SCALAR) {
            a.minValues = {*std::min_element(v.begin(), v.end())};
            a.maxValues = {*std::max_element(v.begin(), v.end())};
        }
        m.accessors.push_back(a);
        return static_cast<int>(m.accessors.size() - 1);
    }

    std::string bytes(bool binary) const {
        tinygltf::Model m;
        m.asset.version = "2.0";
        m.buffers.emplace_back();
        for (const char* name : {"Still", "Lens"}) {
            tinygltf::Camera c;
            c.name = name;
            c.type = "perspective";
            c.perspective.yfov = 0.8;
            c.perspective.znear = 0.1;
            c.perspective.aspectRatio = 1.5;
            m.cameras.push_back(c);
        }
        tinygltf::Node still, rig, cam;
        still.name = "Still";
        still.camera = 0;
        rig.name = "Rig";
        rig.translation = {rigTranslation.x, rigTranslation.y, rigTranslation.z};
        rig.rotation = {rigRotation.x, rigRotation.y, rigRotation.z, rigRotation.w};
        rig.scale = {rigScale, rigScale, rigScale};
        rig.children = {2};
        cam.name = "Camera";
        cam.camera = 1;
        m.nodes = {still, rig, cam};
        m.scenes.push_back({});
        m.scenes[0].nodes = {0, 1};
        const int input = addFloats(m, times, TINYGLTF_TYPE_SCALAR);
        std::vector<float> t, r;
        for (std::size_t k = 0; k < times.size(); ++k) {
            for (const glm::dvec3& v : {in[k], value[k], out[k]})
                for (int c = 0; c < 3; ++c) t.push_back(static_cast<float>(v[c]));
            for (const double c : {rotation[k].x, rotation[k].y, rotation[k].z, rotation[k].w}) r.push_back(static_cast<float>(c));
        }
        const int translation = addFloats(m, t, TINYGLTF_TYPE_VEC3);
        const int rot = addFloats(m, r, TINYGLTF_TYPE_VEC4);
        const int fov = addFloats(m, yfov, TINYGLTF_TYPE_SCALAR);
        tinygltf::Animation a;
        a.name = "Fly";
        for (const auto& [output, interpolation] : {std::pair{translation, "CUBICSPLINE"}, std::pair{rot, "LINEAR"}, std::pair{fov, "LINEAR"}}) {
            tinygltf::AnimationSampler s;
            s.input = input;
            s.output = output;
            s.interpolation = interpolation;
            a.samplers.push_back(s);
        }
        for (int k = 0; k < 3; ++k) {
            tinygltf::AnimationChannel ch;
            ch.sampler = k;
            ch.target_node = k < 2 ? 2 : -1;
            ch.target_path = k == 0 ? "translation" : k == 1 ? "rotation" : "pointer";
            if (k == 2) {
                tinygltf::Value::Object p;
                p["pointer"] = tinygltf::Value(std::string("/cameras/1/perspective/yfov"));
                ch.target_extensions["KHR_animation_pointer"] = tinygltf::Value(p);
            }
            a.channels.push_back(ch);
        }
        m.animations.push_back(a);
        m.extensionsUsed.push_back("KHR_animation_pointer");
        tinygltf::TinyGLTF writer;
        std::ostringstream stream;
        REQUIRE(writer.WriteGltfSceneToStream(&m, stream, !binary, binary));
        return stream.str();
    }

    // The camera's world pose at t, computed here from the glTF spec's formulas (float-rounded
    // key data, as stored).
    CameraPose expected(double tt) const {
        const auto f = [](double x) { return static_cast<double>(static_cast<float>(x)); };
        std::size_t k = 0;
        while (k + 2 < times.size() && tt >= times[k + 1]) ++k;
        const double t0 = times[k], t1 = times[k + 1], td = t1 - t0, s = std::clamp((tt - t0) / td, 0.0, 1.0);
        glm::dvec3 p;
        for (int c = 0; c < 3; ++c)
            p[c] = (2 * s * s * s - 3 * s * s + 1) * f(value[k][c]) + (s * s * s - 2 * s * s + s) * td * f(out[k][c]) +
                   (-2 * s * s * s + 3 * s * s) * f(value[k + 1][c]) + (s * s * s - s * s) * td * f(in[k + 1][c]);
        const auto fq = [&](const glm::dquat& q) { return glm::normalize(glm::dquat(f(q.w), f(q.x), f(q.y), f(q.z))); };
        const glm::dquat q = glm::slerp(fq(rotation[k]), fq(rotation[k + 1]), s);
        const double yf = f(yfov[k]) + (f(yfov[k + 1]) - f(yfov[k])) * s;
        // world = T_rig R_rig S_rig * T_cam R_cam.
        CameraPose pose;
        pose.position = rigTranslation + rigRotation * (rigScale * p);
        const glm::dquat world = rigRotation * q;
        pose.frame.forward = world * glm::dvec3(0, 0, -1);
        pose.frame.up = world * glm::dvec3(0, 1, 0);
        pose.fov = yf * kRadToDeg;
        return pose;
    }
};

}  // namespace

TEST_CASE("import Blender-style glTF: CUBICSPLINE - a scaled and turned parent - animated yfov - a still camera first") {
    const BlenderAsset asset;
    for (const bool binary : {false, true}) {
        for (const std::string camera : {"", "Camera", "Lens"}) {
            INFO((binary ? "glb" : "gltf") << " camera '" << camera << "'");
            const ImportResult r = importBytes(asset.bytes(binary), binary ? "blender.glb" : "blender.gltf", {}, camera);
            INFO((r.diagnostics.empty() ? "" : r.diagnostics.front().text()));
            REQUIRE(r.document.has_value());
            REQUIRE(r.fit.has_value());
            CHECK(r.fit->met);
            const CameraPath path(*r.document);
            CHECK(path.duration() == doctest::Approx(2.5).epsilon(1e-6));
            double length = 0.0;
            for (int i = 1; i <= 500; ++i)
                length += glm::length(asset.expected(2.5 * i / 500.0).position - asset.expected(2.5 * (i - 1) / 500.0).position);
            double worstP = 0.0, worstD = 0.0, worstF = 0.0;
            for (int i = 0; i <= 500; ++i) {
                const double t = 2.5 * i / 500.0;
                const CameraPose e = asset.expected(t), b = path.evaluate(t);
                worstP = std::max(worstP, glm::length(e.position - b.position));
                worstD = std::max({worstD, angleDeg(e.frame.forward, b.frame.forward), angleDeg(e.frame.up, b.frame.up)});
                worstF = std::max(worstF, std::abs(e.fov - b.fov));
            }
            INFO("keys " << r.fit->keyframes << ": position " << worstP << " of " << 1e-3 * length << ", view " << worstD
                         << " deg, fov " << worstF << " deg");
            // Between the 60-per-second samples the fit is free: allow twice the tolerance there.
            CHECK(worstP <= 2e-3 * length);
            CHECK(worstD <= 0.2);
            CHECK(worstF <= 0.2);
        }
    }
    // The still camera by name has no animation.
    const ImportResult still = importBytes(asset.bytes(true), "blender.glb", {}, "Still");
    REQUIRE_FALSE(still.document.has_value());
    REQUIRE_FALSE(still.diagnostics.empty());
    CHECK(still.diagnostics.front().text().find("no animation moves the camera nodes[0]") != std::string::npos);
}

TEST_CASE("import CSV: the `sample` columns (look-at - no up - no fov) and columns in any order") {
    const CameraPath original(documentFrom(kConstantFov));
    const std::vector<campath::FrameSample> frames = campath::sampleFrames(original, 30.0);
    std::string sample = "time,px,py,pz,lx,ly,lz\n", shuffled = "fov,pz,py,px,time,fz,fy,fx\n";
    for (const campath::FrameSample& f : frames) {
        campath::appendCsvRow(sample, f, campath::CsvColumns::PositionLookAt);
        const CameraPose& p = f.pose;
        char line[512];
        std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\r\n", p.fov, p.position.z,
                      p.position.y, p.position.x, f.time, p.frame.forward.z, p.frame.forward.y, p.frame.forward.x);
        shuffled += line;
    }
    for (const std::string& text : {sample, shuffled}) {
        const ImportResult r = importBytes(text, "frames.csv");
        INFO((r.diagnostics.empty() ? "" : r.diagnostics.front().text()));
        REQUIRE(r.document.has_value());
        // Without a fov column every key has the default 60; with one, the file's 50.
        for (const campath::Keyframe& k : r.document->keyframes.keys()) CHECK(k.fov == doctest::Approx(text == sample ? 60.0 : 50.0).epsilon(1e-12));
        if (text == sample) continue;
        std::vector<double> times;
        for (const campath::FrameSample& f : frames) times.push_back(f.time);
        // No up column: the level up, which is what this path (no roll) has.
        checkSamePath(original, *r.document, times, 1e-3 * polylineLength(original, times), 1e-9);
    }
}

namespace {

std::string nerfstudioKeys(const std::string& keyframes, const std::string& extra = "") {
    return R"({"default_transition_sec": 1.0, )" + extra + R"("keyframes": [)" + keyframes + "]}";
}
const std::string kMatrix = "[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]";
std::string key(const std::string& matrix = kMatrix, const std::string& fov = "50") {
    return R"({"matrix": )" + matrix + R"(, "fov": )" + fov + R"(, "aspect": 1.5})";
}
std::string moved(double x) {
    return "[1,0,0," + std::to_string(x) + ", 0,1,0,0, 0,0,1,0, 0,0,0,1]";
}

}  // namespace

TEST_CASE("import hostile input: one structured error naming the place - no document") {
    std::string many = R"({"keyframes": [)";
    for (int i = 0; i < 100000; ++i) many += i ? ",{}" : "{}";
    many += "]}";
    const std::string glb = campath::gltfBytes(campath::sampleFrames(CameraPath(documentFrom(kConstantFov)), 10.0), {}, true);
    std::string nanGlb = glb;  // the first float of the BIN chunk (the first key time) set to NaN
    {
        const std::size_t jsonLength = static_cast<unsigned char>(glb[12]) | static_cast<unsigned char>(glb[13]) << 8 |
                                       static_cast<unsigned char>(glb[14]) << 16;
        const float nan = std::numeric_limits<float>::quiet_NaN();
        std::memcpy(nanGlb.data() + 20 + jsonLength + 8, &nan, 4);
    }
    const std::string gltfText = campath::gltfBytes(campath::sampleFrames(CameraPath(documentFrom(kConstantFov)), 10.0), {}, false);
    nlohmann::json bigCount = nlohmann::json::parse(gltfText);
    bigCount["accessors"][0]["count"] = 900000;
    nlohmann::json noAnimation = nlohmann::json::parse(gltfText);
    noAnimation.erase("animations");
    nlohmann::json noCamera = nlohmann::json::parse(gltfText);
    noCamera["nodes"][0].erase("camera");
    nlohmann::json ortho = nlohmann::json::parse(gltfText);
    ortho["cameras"][0] = {{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}};
    nlohmann::json badChannel = nlohmann::json::parse(gltfText);
    badChannel["animations"][0]["channels"][1]["sampler"] = 7;

    struct Case {
        const char* what;
        std::string bytes, name;
        campath::Diagnostic::Code code;
        std::string expected;
    };
    using C = campath::Diagnostic::Code;
    const std::vector<Case> cases = {
        {"nerfstudio truncated", nerfstudioKeys(key() + "," + key(moved(1))).substr(0, 40), "a.json", C::MalformedJson, "a.json:1:"},
        {"not an object", "[1, 2]", "a.json", C::WrongType, "not a nerfstudio camera path"},
        {"keyframes not an array", R"({"keyframes": 3})", "a.json", C::WrongType, "a.json: keyframes: must be an array"},
        {"15 numbers", nerfstudioKeys(key() + "," + key() + "," + key() + "," + key("[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0]")),
         "camera_path.json", C::WrongType, "camera_path.json: keyframes[3].matrix: expected 16 numbers"},
        {"a string in the matrix", nerfstudioKeys(key(R"([1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,"1"])")), "a.json", C::WrongType,
         "keyframes[0].matrix: expected 16 numbers"},
        {"scaled: not rigid", nerfstudioKeys(key() + "," + key() + "," + key() + "," + key() + "," + key("[2,0,0,0, 0,2,0,0, 0,0,2,0, 0,0,0,1]")),
         "camera_path.json", C::Invalid, "camera_path.json: keyframes[4].matrix: not a rigid transform"},
        {"mirrored: not rigid", nerfstudioKeys(key("[-1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]")), "a.json", C::Invalid,
         "keyframes[0].matrix: not a rigid transform"},
        {"number overflow", nerfstudioKeys(key("[1e999,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]")), "a.json", C::MalformedJson, "a.json"},
        {"fov 0", nerfstudioKeys(key(kMatrix, "0")), "a.json", C::OutOfRange, "keyframes[0].fov: must be in (0, 180)"},
        {"fov missing", nerfstudioKeys(R"({"matrix": )" + kMatrix + "}"), "a.json", C::Missing, "keyframes[0].fov: missing"},
        {"matrix missing", nerfstudioKeys(R"({"fov": 50})"), "a.json", C::Missing, "keyframes[0].matrix: missing"},
        {"negative transition", nerfstudioKeys(key() + R"(,{"matrix": )" + moved(1) +
                                                    R"(, "fov": 50, "override_transition_enabled": true, "override_transition_sec": -1})"),
         "a.json", C::OutOfRange, "keyframes[1].override_transition_sec"},
        {"100,000 keyframes", many, "a.json", C::TooMany, "a.json: keyframes: has 100000 entries; at most 10000"},
        {"frames without seconds", R"({"camera_path": [{"camera_to_world": )" + kMatrix + R"(, "fov": 50}]})", "a.json", C::Missing,
         "a.json: seconds: missing"},
        {"frames, a bad matrix", R"({"seconds": 2, "camera_path": [{"camera_to_world": )" + kMatrix + R"(, "fov": 50}, {"camera_to_world": [1], "fov": 50}]})",
         "a.json", C::WrongType, "camera_path[1].camera_to_world: expected 16 numbers"},
        {"neither keyframes nor frames", R"({"seconds": 2})", "a.json", C::Missing, "camera_path: missing"},
        {"empty frames", R"({"seconds": 2, "camera_path": []})", "a.json", C::Missing, "camera_path: is empty"},
        {"glb truncated", glb.substr(0, glb.size() / 2), "a.glb", C::Invalid, "a.glb: truncated GLB"},
        {"glb header only", glb.substr(0, 10), "a.glb", C::Invalid, "truncated GLB header"},
        {"glb NaN key time", nanGlb, "a.glb", C::NotFinite, "a.glb: accessors[0]: element 0 is not finite"},
        {"gltf not JSON", "hello", "a.gltf", C::MalformedJson, "a.gltf: not glTF"},
        {"gltf no asset", R"({"nodes": []})", "a.gltf", C::Missing, "a.gltf: asset: missing"},
        {"gltf count beyond its view", bigCount.dump(), "a.gltf", C::OutOfRange, "a.gltf: accessors[0].count: 900000 elements do not fit"},
        {"gltf no animation", noAnimation.dump(), "a.gltf", C::Missing, "a.gltf: animations: no animation moves a camera"},
        {"gltf no camera", noCamera.dump(), "a.gltf", C::Missing, "a.gltf: cameras: no node has a camera"},
        {"gltf orthographic", ortho.dump(), "a.gltf", C::Invalid, "cameras[0].type: only perspective cameras"},
        {"gltf channel's sampler", badChannel.dump(), "a.gltf", C::OutOfRange, "animations[0].channels[1].sampler: index 7 out of range"},
        {"csv empty", "", "a.csv", C::Missing, "a.csv: empty"},
        {"csv no px", "time,py,pz,fx,fy,fz\n0,0,0,0,0,-1\n", "a.csv", C::Missing, "a.csv:1:1: px: the header has no column 'px'"},
        {"csv no view", "time,px,py,pz\n0,0,0,0\n", "a.csv", C::Missing, "needs fx,fy,fz"},
        {"csv not a number", "time,px,py,pz,lx,ly,lz\n0,0,0,0,0,0,-1\n1,0,zero,0,0,0,-1\n", "a.csv", C::WrongType, "a.csv:3:3: py: not a number"},
        {"csv short row", "time,px,py,pz,lx,ly,lz\n0,0,0,0,0,0,-1\n1,0,0\n", "a.csv", C::Missing, "a.csv:3:3: has 3 of the header's 7 columns"},
        {"csv NaN", "time,px,py,pz,fx,fy,fz\n0,nan,0,0,0,0,-1\n", "a.csv", C::NotFinite, "a.csv: rows[0].position: must be finite"},
        {"csv time backwards", "time,px,py,pz,lx,ly,lz\n0,0,0,0,0,0,-1\n1,1,0,0,1,0,-1\n0.5,2,0,0,2,0,-1\n", "a.csv", C::OutOfRange,
         "a.csv: rows[2].time: must be later"},
        {"csv look-at at the position", "time,px,py,pz,lx,ly,lz\n0,1,1,1,1,1,1\n", "a.csv", C::Invalid, "a.csv:2:1: no view direction"},
        {"unknown format", "just text", "a.txt", C::UnknownValue, "a.txt: unknown format"},
    };
    for (const Case& c : cases) {
        INFO(c.what);
        const ImportResult r = importBytes(c.bytes, c.name);
        CHECK_FALSE(r.document.has_value());
        const campath::Diagnostic* e = campath::firstError(r.diagnostics);
        REQUIRE(e != nullptr);
        INFO(e->text());
        CHECK(e->code == c.code);
        CHECK(e->text().find(c.expected) != std::string::npos);
        CHECK(e->file == c.name);
    }
}

TEST_CASE("import survives every truncation and random byte changes of each format (an error or a valid document)") {
    const CameraPath original(documentFrom(kUpAndOver));
    const std::vector<campath::FrameSample> frames = campath::sampleFrames(original, 5.0);
    const std::vector<std::pair<std::string, std::string>> files = {
        {"a.glb", campath::gltfBytes(frames, {}, true)},
        {"a.gltf", campath::gltfBytes(frames, {}, false)},
        {"a.json", campath::nerfstudioCameraPath(original, campath::nerfstudioFrames(original, 5.0), {5.0, 64, 48}).dump()},
        {"a.csv", campath::csvFrames(frames)},
    };
    std::mt19937 rng(17);
    for (const auto& [name, bytes] : files) {
        INFO(name);
        const std::size_t step = std::max<std::size_t>(1, bytes.size() / 300);
        for (std::size_t n = 0; n < bytes.size(); n += step) {
            const ImportResult r = importBytes(bytes.substr(0, n), name);
            CHECK((r.document.has_value() != campath::hasErrors(r.diagnostics)));
        }
        for (int k = 0; k < 300; ++k) {
            std::string m = bytes;
            for (int j = 0; j < 4; ++j) m[rng() % m.size()] = static_cast<char>(rng() & 0xFF);
            const ImportResult r = importBytes(m, name);
            CHECK((r.document.has_value() != campath::hasErrors(r.diagnostics)));
            if (r.document) CHECK(campath::validateDocument(*r.document).empty());
        }
    }
}

TEST_CASE("chan: golden lines of tiny paths - angles derived by hand (Blender's XYZ Euler - degrees)") {
    // Hand derivation, R = Rz(z) Ry(y) Rx(x) applied to the camera looking down -Z with +Y up:
    // - pitch down 45 deg then yaw left 30 deg: R = Ry(30) Rx(-45), forward
    //   Ry(30) (0, -sin 45, -cos 45) = (-sin 30 cos 45, -sin 45, -cos 30 cos 45); euler (-45, 30, 0).
    // - roll 30 (up turns towards right): up = (sin 30, cos 30, 0) = Rz(-30) (0, 1, 0); euler (0, 0, -30).
    struct Case {
        const char* what;
        std::string json;
        double fps;
        std::vector<std::vector<double>> lines;
    };
    const double s45 = std::sqrt(0.5), s30 = 0.5, c30 = std::sqrt(3.0) / 2.0;
    const glm::dvec3 f(-s30 * s45, -s45, -c30 * s45);
    char look0[128], look1[128];
    std::snprintf(look0, sizeof look0, "[%.17g, %.17g, %.17g]", 1 + f.x, 2 + f.y, 3 + f.z);
    std::snprintf(look1, sizeof look1, "[%.17g, %.17g, %.17g]", 4 + f.x, 2 + f.y, 3 + f.z);
    const std::vector<Case> cases = {
        {"still camera with roll 30", R"({"version": 1, "keyframes": [{"position": [0, 0, 0], "lookAt": [0, 0, -2], "velocity": 1, "tangentLength": 1, "fov": 40, "roll": 30}]})",
         24.0, {{1, 0, 0, 0, 0, 0, -30, 40}}},
        {"straight line, pitch -45 yaw 30, 1 unit/s for 3 s at 1 fps",
         std::string(R"({"version": 1, "settings": {"tangentMode": "catmullRom"}, "keyframes": [{"position": [1, 2, 3], "lookAt": )") + look0 +
             R"(, "velocity": 1, "tangentLength": 1.5, "fov": 50}, {"position": [4, 2, 3], "lookAt": )" + look1 +
             R"(, "velocity": 1, "tangentLength": 1.5, "fov": 50}]})",
         1.0,
         {{1, 1, 2, 3, -45, 30, 0, 50}, {2, 2, 2, 3, -45, 30, 0, 50}, {3, 3, 2, 3, -45, 30, 0, 50}, {4, 4, 2, 3, -45, 30, 0, 50}}},
    };
    for (const Case& c : cases) {
        INFO(c.what);
        const CameraPath path(documentFrom(c.json));
        const std::string text = campath::chanText(path, c.fps);
        INFO(text);
        const std::vector<std::string> got = lines(text);
        REQUIRE(got.size() == c.lines.size());
        for (std::size_t i = 0; i < got.size(); ++i) {
            std::istringstream in(got[i]);
            std::vector<double> v;
            for (double x; in >> x;) v.push_back(x);
            REQUIRE(v.size() == 8);
            CHECK(v[0] == c.lines[i][0]);  // whole frame numbers from 1
            for (std::size_t k = 1; k < 8; ++k) CHECK(v[k] == doctest::Approx(c.lines[i][k]).epsilon(1e-9).scale(1.0));
        }
    }
    // The Euler angles rebuild the camera's rotation along a general path (up and over, rolls).
    const CameraPath path(documentFrom(kUpAndOver));
    for (const campath::FrameSample& fs : campath::sampleFrames(path, 10.0)) {
        const glm::dvec3 e = campath::eulerXyzDegrees(fs.pose.frame) * (std::numbers::pi / 180.0);
        const glm::dquat q = glm::angleAxis(e.z, glm::dvec3(0, 0, 1)) * glm::angleAxis(e.y, glm::dvec3(0, 1, 0)) *
                             glm::angleAxis(e.x, glm::dvec3(1, 0, 0));
        CHECK(glm::length(q * glm::dvec3(0, 0, -1) - fs.pose.frame.forward) < 1e-9);
        CHECK(glm::length(q * glm::dvec3(0, 1, 0) - fs.pose.frame.up) < 1e-9);
    }
}

TEST_CASE("cli import: nerfstudio and glb exports of the demo back to a document  bad usage 2  bad input 1 - nothing written") {
    Scene s("{}");
    const fs::path ns = s.out("camera_path.json"), glb = s.out("demo.glb"), chan = s.out("demo.chan");
    REQUIRE(run({"export", kDemo, "--format", "nerfstudio", "--fps", "30", "-o", ns.string()}).exitCode == 0);
    REQUIRE(run({"export", kDemo, "--format", "gltf", "--fps", "30", "-o", glb.string()}).exitCode == 0);
    const Run c = run({"export", kDemo, "--format", "chan", "--fps", "30", "-o", chan.string()});
    CHECK(c.exitCode == 0);
    const CameraPath demo = loadPath(kDemo);
    CHECK(lines(readFile(chan)).size() == static_cast<std::size_t>(std::floor(demo.duration() * 30.0)) + 1);
    for (const fs::path& in : {ns, glb}) {
        const fs::path out = s.out(in.filename().string() + ".imported.json");
        const Run r = run({"import", in.string(), "-o", out.string()});
        INFO(r.err);
        CHECK(r.exitCode == 0);
        CHECK(r.err.find("imported ") == 0);
        const CameraPath imported = loadPath(out.string());
        CHECK(imported.duration() == doctest::Approx(demo.duration()).epsilon(1e-6));
        CHECK(glm::length(imported.evaluate(0).position - demo.evaluate(0).position) < 1e-5);
    }
    const fs::path out = s.out("never.json");
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"import"}, {"import", ns.string()}, {"import", ns.string(), "-o", out.string(), "--format", "obj"},
             {"import", ns.string(), "-o", out.string(), "--tolerance", "0"},
             {"import", ns.string(), "-o", out.string(), "--tolerance", "nan"},
             {"import", ns.string(), "-o", out.string(), "--camera"}}) {
        const Run r = run(args);
        CHECK(r.exitCode == 2);
        CHECK(r.err.find("usage: camera-editor import") != std::string::npos);
    }
    Scene bad(nerfstudioKeys(key() + "," + key("[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0]")), "camera_path.json");
    for (const auto& [args, expected] : std::vector<std::pair<std::vector<std::string>, std::string>>{
             {{"import", bad.path(), "-o", out.string()}, "camera_path.json: keyframes[1].matrix: expected 16 numbers"},
             {{"import", s.out("missing.json").string(), "-o", out.string()}, "missing.json: cannot open"},
             {{"import", "/dev/zero", "--format", "csv", "-o", out.string()}, "/dev/zero: not a regular file"},
             {{"import", glb.string(), "--camera", "Nobody", "-o", out.string()}, "no camera node named 'Nobody'"}}) {
        const Run r = run(args);
        INFO(r.err);
        CHECK(r.exitCode == 1);
        CHECK(lines(r.err).size() == 1);
        CHECK(r.err.find(expected) != std::string::npos);
    }
    CHECK_FALSE(fs::exists(out));
}

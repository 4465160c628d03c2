// `camera-editor export` through the real binary: every format read back by an independent
// reader and compared with `camera-editor sample` and CameraPath::evaluate at every frame.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "export_support.h"

using namespace exporttest;

TEST_CASE("gltf: .gltf with an embedded buffer equals sample and evaluate at every frame") {
    Scene s("{}");
    for (const std::string fps : {"24", "7.5"}) {
        const fs::path out = s.out("demo-" + fps + ".gltf");
        const Run r = run({"export", kDemo, "--format", "gltf", "--fps", fps, "-o", out.string()});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        const std::string text = readFile(out);
        CHECK(text.front() == '{');
        CHECK(text.find("data:application/octet-stream;base64,") != std::string::npos);
        checkGltf(kDemo, out, fps, 1920, 1080);
    }
}

TEST_CASE("gltf: .glb by extension with --size giving the aspect ratio") {
    Scene s("{}");
    const fs::path out = s.out("demo.glb");
    const Run r = run({"export", kDemo, "--format", "gltf", "--fps", "30", "--size", "1280x960", "-o", out.string()});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(readFile(out).compare(0, 4, "glTF") == 0);
    checkGltf(kDemo, out, "30", 1280, 960);
}

TEST_CASE("gltf: constant fov needs no extension - up and over with roll - one key - no keys") {
    for (const char* json : {kConstantFov, kUpAndOver, kOneKey, kNoKeys}) {
        Scene s(json);
        for (const char* name : {"out.gltf", "out.glb"}) {
            const fs::path out = s.out(name);
            const Run r = run({"export", s.path(), "--format", "gltf", "--fps", "25", "-o", out.string()});
            INFO(json << "\n" << r.err);
            REQUIRE(r.exitCode == 0);
            checkGltf(s.path(), out, "25", 1920, 1080);
        }
    }
}

TEST_CASE("nerfstudio: the fields its renderer and viewer read - poses equal sample and evaluate") {
    Scene s("{}");
    for (const std::string fps : {"24", "7.5"}) {
        const fs::path out = s.out("camera_path.json");
        const Run r = run({"export", kDemo, "--format", "nerfstudio", "--fps", fps, "--size", "800x600", "-o", out.string()});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        const nlohmann::json j = nlohmann::json::parse(readFile(out));
        const campath::CameraPath path = loadPath(kDemo);
        const double n = std::stod(fps);

        CHECK(j["camera_type"] == "perspective");
        CHECK(j["render_width"] == 800);
        CHECK(j["render_height"] == 600);
        CHECK(j["fps"].get<double>() == n);
        // The viewer's writer: floor(duration x fps) frames at i x duration / frames, "seconds" the
        // duration; ns-render plays len(camera_path) / seconds frames per second, so frame i shows
        // at exactly its time and the video lasts the path's duration.
        const std::size_t frames = static_cast<std::size_t>(std::floor(path.duration() * n));
        REQUIRE(j["camera_path"].size() == frames);
        CHECK(j["seconds"].get<double>() == path.duration());
        CHECK(j["camera_path"].size() / j["seconds"].get<double>() <= n);
        CHECK(j["camera_path"].size() / j["seconds"].get<double>() > n * (1.0 - 1.0 / static_cast<double>(frames)));
        CHECK(j["is_cycle"] == false);
        for (std::size_t k = 0; k < frames; ++k) {
            const nlohmann::json& c = j["camera_path"][k];
            const std::vector<double> m = c["camera_to_world"].get<std::vector<double>>();
            REQUIRE(m.size() == 16);
            const double t = static_cast<double>(k) * path.duration() / static_cast<double>(frames);
            const campath::CameraPose p = path.evaluate(t);
            INFO("frame " << k);
            // Row-major: translation in elements 3, 7, 11; last row 0 0 0 1.
            const glm::dvec3 position(m[3], m[7], m[11]);
            CHECK(nearVec(position, p.position));
            CHECK((m[12] == 0.0 && m[13] == 0.0 && m[14] == 0.0 && m[15] == 1.0));
            const glm::dvec3 right(m[0], m[4], m[8]), up(m[1], m[5], m[9]), back(m[2], m[6], m[10]);
            CHECK(glm::length(-back - p.frame.forward) < kTol);  // looks down -Z
            CHECK(glm::length(up - p.frame.up) < kTol);          // +Y up
            CHECK(std::abs(glm::dot(glm::cross(right, up), back) - 1.0) < kTol);  // right-handed rotation
            CHECK(std::abs(glm::dot(right, up)) < kTol);
            CHECK(glm::length(-back - glm::normalize(p.lookAt - position)) < kTol);
            CHECK(near(c["fov"].get<double>(), p.fov));
            CHECK(c["aspect"].get<double>() == doctest::Approx(800.0 / 600.0).epsilon(1e-15));
        }
        REQUIRE(j["keyframes"].size() == path.keyframeCount());
        double t = 0.0;
        for (std::size_t i = 0; i < path.keyframeCount(); ++i) {
            const nlohmann::json& key = j["keyframes"][i];
            const std::vector<double> m = key["matrix"].get<std::vector<double>>();
            REQUIRE(m.size() == 16);
            const campath::CameraPose p = path.evaluate(path.keyframeTime(i));
            CHECK(nearVec({m[3], m[7], m[11]}, p.position));
            CHECK(near(key["fov"].get<double>(), p.fov));
            CHECK(key["aspect"].get<double>() == doctest::Approx(800.0 / 600.0));
            CHECK(key.contains("override_transition_enabled"));
            CHECK(key.contains("override_transition_sec"));
            if (i > 0) {
                t += key["override_transition_sec"].get<double>();
                CHECK(t == doctest::Approx(path.keyframeTime(i)).epsilon(1e-9));
            }
        }
        // The viewer's Load Path enables a key's fov override only when its fov differs from
        // default_fov by more than 1e-3: every key must differ, so each keeps its fov.
        for (const nlohmann::json& key : j["keyframes"])
            CHECK(std::abs(key["fov"].get<double>() - j["default_fov"].get<double>()) > 1e-3);
        CHECK(j.contains("default_transition_sec"));
    }
}

TEST_CASE("csv: time position look-at forward up fov per frame - equal to sample and evaluate") {
    Scene s(kUpAndOver);
    for (const auto& [scene, fps] : std::vector<std::pair<std::string, std::string>>{
             {kDemo, "24"}, {kDemo, "7.5"}, {s.path(), "60"}}) {
        const fs::path out = s.out("frames.csv");
        const Run r = run({"export", scene, "--format", "csv", "--fps", fps, "-o", out.string()});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        const std::vector<std::string> l = lines(readFile(out));
        const std::vector<std::vector<double>> rows = sampleRows(scene, fps);
        const campath::CameraPath path = loadPath(scene);
        REQUIRE(!l.empty());
        CHECK(l[0] == "time,px,py,pz,lx,ly,lz,fx,fy,fz,ux,uy,uz,fov");
        REQUIRE(l.size() - 1 == rows.size());
        for (std::size_t k = 0; k < rows.size(); ++k) {
            const std::vector<double> f = fields(l[k + 1]);
            REQUIRE(f.size() == 14);
            INFO("frame " << k);
            for (int c = 0; c < 7; ++c) CHECK(f[c] == rows[k][c]);  // same numbers as sample, 17 digits
            const campath::CameraPose p = path.evaluate(f[0]);
            CHECK(glm::dvec3(f[7], f[8], f[9]) == p.frame.forward);
            CHECK(glm::dvec3(f[10], f[11], f[12]) == p.frame.up);
            CHECK(f[13] == p.fov);
            CHECK(std::abs(glm::length(glm::dvec3(f[7], f[8], f[9])) - 1.0) < 1e-12);
        }
    }
    // -o - writes to stdout.
    const Run r = run({"export", kDemo, "--format", "csv", "--fps", "5", "-o", "-"});
    REQUIRE(r.exitCode == 0);
    CHECK(lines(r.out).size() == sampleRows(kDemo, "5").size() + 1);
}

TEST_CASE("bad usage exits 2 with the help - bad input exits 1 with one line on stderr") {
    Scene s("{}");
    const std::string out = s.out("x.gltf").string();
    const std::vector<std::vector<std::string>> usage = {
        {"export"},
        {"export", kDemo, "--fps", "24", "-o", out},
        {"export", kDemo, "--format", "obj", "--fps", "24", "-o", out},
        {"export", kDemo, "--format", "gltf", "-o", out},
        {"export", kDemo, "--format", "gltf", "--fps", "0", "-o", out},
        {"export", kDemo, "--format", "gltf", "--fps", "-3", "-o", out},
        {"export", kDemo, "--format", "gltf", "--fps", "nan", "-o", out},
        {"export", kDemo, "--format", "gltf", "--fps", "24"},
        {"export", kDemo, "--format", "gltf", "--fps", "24", "-o"},
        {"export", kDemo, "--format", "gltf", "--fps", "24", "--size", "0x100", "-o", out},
        {"export", kDemo, "--format", "gltf", "--fps", "24", "--size", "1920", "-o", out},
        {"export", kDemo, "--format", "gltf", "--fps", "24", "--size", "axb", "-o", out},
        {"export", kDemo, "--format", "gltf", "--fps", "24", "--size", "99999x10", "-o", out},
        {"export", kDemo, "--format", "gltf", "--fps", "24", "--bogus", "-o", out},
        {"export", kDemo, kDemo, "--format", "gltf", "--fps", "24", "-o", out},
    };
    for (const auto& args : usage) {
        const Run r = run(args);
        std::string joined;
        for (const auto& a : args) joined += a + " ";
        INFO(joined);
        CHECK(r.exitCode == 2);
        CHECK(r.err.find("usage: camera-editor export") != std::string::npos);
        CHECK(r.out.empty());
    }
    CHECK_FALSE(fs::exists(out));

    Scene invalid(R"({"version": 1, "keyframes": [{"position": [0, 0, 0], "lookAt": [0, 0, 1], "velocity": "fast", "tangentLength": 1}]})");
    Scene stuck(R"({"version": 1, "keyframes": [
      {"position": [0, 0, 0], "lookAt": [0, 0, 1], "velocity": 0, "tangentLength": 1},
      {"position": [1, 0, 0], "lookAt": [1, 0, 1], "velocity": 0, "tangentLength": 1}]})");
    struct Case {
        std::vector<std::string> args;
        std::string expected;
    };
    const std::vector<Case> bad = {
        {{"export", s.out("missing.json").string(), "--format", "csv", "--fps", "24", "-o", out}, "missing.json"},
        {{"export", invalid.path(), "--format", "csv", "--fps", "24", "-o", out}, "keyframes[0].velocity"},
        {{"export", stuck.path(), "--format", "gltf", "--fps", "24", "-o", out}, "segments[0]"},
        {{"export", kDemo, "--format", "gltf", "--fps", "24", "-o", (s.dir / "no" / "such" / "dir.gltf").string()}, "dir.gltf"},
        {{"export", kDemo, "--format", "nerfstudio", "--fps", "1e300", "-o", out}, "too many frames"},
    };
    for (const Case& c : bad) {
        const Run r = run(c.args);
        INFO(c.expected << ": " << r.err);
        CHECK(r.exitCode == 1);
        CHECK(lines(r.err).size() == 1);
        CHECK(r.err.find(c.expected) != std::string::npos);
    }
    CHECK_FALSE(fs::exists(out));

    const Run help = run({"export", "--help"});
    CHECK(help.exitCode == 0);
    CHECK(help.out.find("usage: camera-editor export FILE --format gltf|nerfstudio|csv|chan --fps N") != std::string::npos);
    const Run top = run({"--help"});
    CHECK(top.out.find("camera-editor export FILE") != std::string::npos);
}

TEST_CASE("a failed export leaves no partial file and replaces an existing one only on success") {
    Scene s("{}");
    const fs::path out = s.out("keep.csv");
    std::ofstream(out) << "old";
    Scene invalid(R"({"version": 1, "keyframes": [{"position": [0, 0, 0]}]})");
    Run r = run({"export", invalid.path(), "--format", "csv", "--fps", "24", "-o", out.string()});
    CHECK(r.exitCode == 1);
    CHECK(readFile(out) == "old");
    r = run({"export", kDemo, "--format", "csv", "--fps", "24", "-o", out.string()});
    CHECK(r.exitCode == 0);
    CHECK(readFile(out).rfind("time,", 0) == 0);
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(s.dir)) ++files;
    CHECK(files == 2);  // scene.json and keep.csv: no temporary file left
}

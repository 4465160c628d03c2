#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campath/camera_path.h"
#include "campath/scene_file.h"
#include "run_program.h"

namespace {

namespace fs = std::filesystem;

using testsupport::readFile;
using testsupport::Run;

// Runs camera-editor with `args`, capturing stdout and stderr.
Run run(const std::vector<std::string>& args) { return testsupport::runProgram(CAMERA_EDITOR_BINARY, args); }

fs::path writeTemp(const std::string& name, const std::string& text) {
    const fs::path p = fs::temp_directory_path() / ("cli-" + std::to_string(::getpid()) + "-" + name);
    std::ofstream(p) << text;
    return p;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

std::vector<double> fields(const std::string& line) {
    std::vector<double> out;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) out.push_back(std::stod(f));
    return out;
}

const std::string kDemo = std::string(CAMERA_EDITOR_ASSETS) + "/demo.json";

}  // namespace

TEST_CASE("info prints duration and per-segment length and duration as JSON") {
    const Run r = run({"info", kDemo});
    REQUIRE(r.exitCode == 0);
    const auto j = nlohmann::json::parse(r.out);
    const campath::CameraPath path(*campath::loadSceneFile(kDemo).document);
    REQUIRE(j["segments"].size() == path.segmentCount());
    double sum = 0.0;
    for (std::size_t i = 0; i < path.segmentCount(); ++i) {
        CHECK(j["segments"][i]["length"].get<double>() == path.segment(i).length);
        CHECK(j["segments"][i]["duration"].get<double>() == path.segment(i).duration);
        CHECK(j["segments"][i]["pinned"].get<bool>() == path.segment(i).pinned);
        CHECK(j["segments"][i]["v0"].get<double>() == path.segment(i).v0);
        CHECK(j["segments"][i]["v1"].get<double>() == path.segment(i).v1);
        sum += j["segments"][i]["duration"].get<double>();
    }
    CHECK(j["duration"].get<double>() == doctest::Approx(sum).epsilon(1e-13));
    CHECK(j["duration"].get<double>() == path.duration());
    CHECK(j["holds"].is_array());  // the demo has no holds
    CHECK(j["holds"].empty());
}

TEST_CASE("sample prints t = k/N rows, then t = duration, with the library's poses to 17 digits") {
    const campath::CameraPath path(*campath::loadSceneFile(kDemo).document);
    for (const char* fps : {"24", "7.5"}) {
        const Run r = run({"sample", kDemo, "--fps", fps});
        REQUIRE(r.exitCode == 0);
        const auto rows = lines(r.out);
        REQUIRE(rows.size() > 2);
        CHECK(rows[0] == "time,px,py,pz,lx,ly,lz");
        const double n = std::stod(fps);
        const std::size_t expectedRows = static_cast<std::size_t>(std::floor(path.duration() * n)) + 1;
        const bool endOnGrid = std::floor(path.duration() * n) / n == path.duration();
        CHECK(rows.size() - 1 == expectedRows + (endOnGrid ? 0 : 1));
        for (std::size_t k = 1; k < rows.size(); ++k) {
            const std::vector<double> f = fields(rows[k]);
            REQUIRE(f.size() == 7);
            const double t = k + 1 == rows.size() ? path.duration() : static_cast<double>(k - 1) / n;
            CHECK(f[0] == t);
            const campath::CameraPose p = path.evaluate(t);
            CHECK(f[1] == p.position.x);
            CHECK(f[2] == p.position.y);
            CHECK(f[3] == p.position.z);
            CHECK(f[4] == p.lookAt.x);
            CHECK(f[5] == p.lookAt.y);
            CHECK(f[6] == p.lookAt.z);
        }
    }
}

TEST_CASE("sample and info on 0 and 1 keyframes") {
    const fs::path none = writeTemp("none.json", R"({"version": 1, "keyframes": []})");
    const fs::path one = writeTemp("one.json",
        R"({"version": 1, "keyframes": [{"position": [1,2,3], "lookAt": [1,2,4], "velocity": 1, "tangentLength": 1}]})");
    Run r = run({"info", none.string()});
    CHECK(r.exitCode == 0);
    CHECK(nlohmann::json::parse(r.out) == nlohmann::json::parse(R"({"duration": 0.0, "segments": [], "holds": []})"));
    r = run({"sample", none.string(), "--fps", "30"});
    CHECK(r.exitCode == 0);
    CHECK(r.out == "time,px,py,pz,lx,ly,lz\n");
    r = run({"sample", one.string(), "--fps", "30"});
    CHECK(r.exitCode == 0);
    CHECK(r.out == "time,px,py,pz,lx,ly,lz\n0,1,2,3,1,2,4\n");
    fs::remove(none);
    fs::remove(one);
}

TEST_CASE("bad input: non-zero exit and one clear line on stderr naming the place") {
    struct Case {
        std::string scene;
        std::string expectedInError;
    };
    const Case cases[] = {
        {"{\"version\": 1, \"keyframes\": [", ":1:30: malformed JSON: syntax error while parsing value - unexpected end of input"},
        {R"({"version": 1, "keyframes": [{"position": [0,0,0], "lookAt": [0,0,1], "velocity": -2, "tangentLength": 1}]})",
         ": keyframes[0].velocity: must be >= 0"},
        {R"({"version": 1, "settings": {"viewInterpolation": "spline"}, "keyframes": []})",
         ": settings.viewInterpolation: unknown value \"spline\""},
        {R"({"version": 1, "keyframes": [{"position": [0,0,0], "lookAt": [0,0,1], "velocity": 0, "tangentLength": 1},
                                          {"position": [5,0,0], "lookAt": [6,0,1], "velocity": 0, "tangentLength": 1}]})",
         ": segments[0]: keyframes 0 and 1 both have velocity 0: the camera would never arrive"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.scene);
        const fs::path p = writeTemp("bad.json", c.scene);
        for (const std::vector<std::string>& args : {std::vector<std::string>{"info", p.string()},
                                                     std::vector<std::string>{"sample", p.string(), "--fps", "10"}}) {
            const Run r = run(args);
            CHECK(r.exitCode == 1);
            CHECK(r.out.empty());
            const auto errLines = lines(r.err);
            REQUIRE(errLines.size() == 1);
            CHECK(errLines[0].rfind("error: " + p.string(), 0) == 0);
            CHECK(errLines[0].find(c.expectedInError) != std::string::npos);
        }
        fs::remove(p);
    }
    const Run missing = run({"info", "/nonexistent/scene.json"});
    CHECK(missing.exitCode == 1);
    CHECK(missing.err.find("/nonexistent/scene.json: cannot open") != std::string::npos);
}

TEST_CASE("usage errors exit 2, --help exits 0 everywhere") {
    struct Case {
        std::vector<std::string> args;
        int exitCode;
        std::string inOutput;
    };
    const Case cases[] = {
        {{"--help"}, 0, "usage: camera-editor"},
        {{"info", "--help"}, 0, "usage: camera-editor info FILE"},
        {{"sample", "--help"}, 0, "usage: camera-editor sample FILE --fps N"},
        {{"info"}, 2, "info takes exactly one FILE"},
        {{"sample", kDemo}, 2, "sample needs --fps N"},
        {{"sample", kDemo, "--fps", "0"}, 2, "--fps must be a positive number"},
        {{"sample", kDemo, "--fps", "abc"}, 2, "--fps must be a positive number"},
        {{"sample", kDemo, "--fps", "30", "--bogus"}, 2, "unexpected argument '--bogus'"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.args[0]);
        const Run r = run(c.args);
        CHECK(r.exitCode == c.exitCode);
        CHECK((r.out + r.err).find(c.inOutput) != std::string::npos);
    }
}

TEST_CASE("warnings (unknown keys) go to stderr and do not fail the command") {
    const fs::path p = writeTemp("warn.json", R"({"version": 1, "extra": 1, "keyframes": []})");
    const Run r = run({"info", p.string()});
    CHECK(r.exitCode == 0);
    CHECK(r.err.find("warning: " + p.string() + ": extra: unknown key, ignored") != std::string::npos);
    fs::remove(p);
}

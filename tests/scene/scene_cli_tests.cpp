#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model_files.h"
#include "run_program.h"

namespace {

namespace fs = std::filesystem;
using namespace scenetest;

using testsupport::readFile;
using testsupport::Run;

// Runs camera-editor with `args`, capturing stdout and stderr.
Run run(const std::vector<std::string>& args) { return testsupport::runProgram(CAMERA_EDITOR_BINARY, args); }

struct TempDir {
    fs::path dir = fs::temp_directory_path() / ("scene-cli-test-" + std::to_string(::getpid()));
    TempDir() { fs::create_directories(dir); }
    ~TempDir() { fs::remove_all(dir); }
    std::string operator/(const std::string& name) const { return (dir / name).string(); }
};

}  // namespace

TEST_CASE("scene-info prints counts and bounds after node transforms as JSON") {
    TempDir t;
    GltfSpec s;
    s.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    s.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    s.indices = {0, 1, 2, 0, 2, 3};
    s.translation = {10, 0, -1};
    s.scale = {2, 3, 4};
    s.embeddedPng = pngBytes(2, 2, {255, 0, 0, 255});
    writeGlb(t / "quad.glb", s);
    const Run r = run({"scene-info", t / "quad.glb"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.err.empty());
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["file"] == t / "quad.glb");
    CHECK(j["meshes"] == 1);
    CHECK(j["triangles"] == 2);
    CHECK(j["points"] == 0);
    CHECK(j["textures"] == 1);
    CHECK(j["bounds"]["min"] == nlohmann::json({10.0, 0.0, -1.0}));
    CHECK(j["bounds"]["max"] == nlohmann::json({12.0, 3.0, -1.0}));

    writeSplatPly(t / "s.ply", {{{0, 0, 0}, {0, 0, 0}, 5.0f}, {{1, -2, 3}, {0, 0, 0}, 5.0f}});
    const Run p = run({"scene-info", t / "s.ply"});
    REQUIRE(p.exitCode == 0);
    const auto k = nlohmann::json::parse(p.out);
    CHECK(k["points"] == 2);
    CHECK(k["triangles"] == 0);
    CHECK(k["bounds"]["min"] == nlohmann::json({0.0, -2.0, 0.0}));
}

TEST_CASE("scene-info: bad files exit 1 with one line; bad usage exits 2; --help 0") {
    TempDir t;
    writeText(t / "empty.glb", "");
    fs::create_directories(t / "folder.obj");
    for (const std::string& bad : {t / "empty.glb", t / "folder.obj", t / "missing.ply"}) {
        CAPTURE(bad);
        const Run r = run({"scene-info", bad});
        CHECK(r.exitCode == 1);
        CHECK(r.out.empty());
        CHECK(r.err.rfind("error: " + bad + ": ", 0) == 0);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
    CHECK(run({"scene-info"}).exitCode == 2);
    CHECK(run({"scene-info", "a.glb", "b.glb"}).exitCode == 2);
    const Run help = run({"scene-info", "--help"});
    CHECK(help.exitCode == 0);
    CHECK(help.out.rfind("usage: camera-editor scene-info MODEL", 0) == 0);
    CHECK(run({"--help"}).out.find("scene-info MODEL") != std::string::npos);
}

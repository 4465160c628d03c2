// The "scene" field of the scene file (campath): read, written, validated; a missing model is a warning.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "campath/scene_file.h"
#include "campath/scene_reference.h"

namespace {

namespace fs = std::filesystem;

std::string withScene(const std::string& scene) {
    return R"({"version": 1, "keyframes": [], "scene": )" + scene + "}";
}

}  // namespace

TEST_CASE("scene field: read with defaults, written back, round trip") {
    const auto r = campath::parseScene(withScene(R"({"file": "model.glb"})"), "a.json");
    REQUIRE(r.document);
    REQUIRE(r.document->scene);
    CHECK(r.document->scene->file == "model.glb");
    CHECK(r.document->scene->upAxis == campath::SceneReference::UpAxis::Y);
    CHECK(r.document->scene->scale == 1.0);
    CHECK(r.document->scene->translate == glm::dvec3(0.0));

    const auto full = campath::parseScene(
        withScene(R"({"file": "sub/m.ply", "upAxis": "z", "scale": 0.01, "translate": [1, 2, 3]})"), "a.json");
    REQUIRE(full.document);
    CHECK(full.diagnostics.empty());
    const campath::SceneReference& s = *full.document->scene;
    CHECK(s.upAxis == campath::SceneReference::UpAxis::Z);
    CHECK(s.scale == 0.01);
    CHECK(s.translate == glm::dvec3(1, 2, 3));
    const auto again = campath::parseScene(campath::serializeScene(*full.document), "b.json");
    REQUIRE(again.document);
    CHECK(*again.document == *full.document);

    const auto none = campath::parseScene(R"({"version": 1, "keyframes": []})", "c.json");
    REQUIRE(none.document);
    CHECK_FALSE(none.document->scene);
    CHECK(campath::serializeScene(*none.document).find("\"scene\"") == std::string::npos);
}

TEST_CASE("scene field: bad values are errors naming the field") {
    struct Case {
        const char* scene;
        const char* field;
        bool error;
    };
    const std::vector<Case> cases = {
        {R"("model.glb")", "scene", true},
        {R"({})", "scene.file", true},
        {R"({"file": ""})", "scene.file", true},
        {R"({"file": 3})", "scene.file", true},
        {R"({"file": "m.glb", "upAxis": "x"})", "scene.upAxis", true},
        {R"({"file": "m.glb", "upAxis": 1})", "scene.upAxis", true},
        {R"({"file": "m.glb", "scale": 0})", "scene.scale", true},
        {R"({"file": "m.glb", "scale": -2})", "scene.scale", true},
        {R"({"file": "m.glb", "scale": "big"})", "scene.scale", true},
        {R"({"file": "m.glb", "translate": [1, 2]})", "scene.translate", true},
        {R"({"file": "m.glb", "translate": [1, 2, "x"]})", "scene.translate[2]", true},
        {R"({"file": "m.glb", "colour": "red"})", "scene.colour", false},  // unknown key: a warning
    };
    for (const Case& c : cases) {
        CAPTURE(std::string(c.scene));
        const auto r = campath::parseScene(withScene(c.scene), "a.json");
        CHECK(r.document.has_value() == !c.error);
        REQUIRE_FALSE(r.diagnostics.empty());
        CHECK(r.diagnostics[0].field == c.field);
        CHECK((r.diagnostics[0].severity == campath::Diagnostic::Severity::Error) == c.error);
    }
}

TEST_CASE("a missing model is a warning: the document still loads") {
    const fs::path dir = fs::temp_directory_path() / ("scene-doc-test-" + std::to_string(::getpid()));
    fs::create_directories(dir / "models");
    const std::string json = (dir / "path.json").string();
    std::ofstream(json) << withScene(R"({"file": "models/gone.glb"})");
    const auto r = campath::loadSceneFile(json);
    REQUIRE(r.document);
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].severity == campath::Diagnostic::Severity::Warning);
    CHECK(r.diagnostics[0].code == campath::Diagnostic::Code::FileUnreadable);
    CHECK(r.diagnostics[0].text().find("gone.glb") != std::string::npos);
    CHECK(r.diagnostics[0].text().rfind(json + ": scene.file: ", 0) == 0);

    std::ofstream((dir / "models" / "here.glb").string()) << "x";
    std::ofstream(json) << withScene(R"({"file": "models/here.glb"})");
    const auto ok = campath::loadSceneFile(json);
    REQUIRE(ok.document);
    CHECK(ok.diagnostics.empty());
    fs::remove_all(dir);
}

TEST_CASE("scene paths: relative to the JSON file when below it, else absolute") {
    CHECK(campath::storedScenePath("/data/shots/path.json", "/data/shots/models/m.glb") == "models/m.glb");
    CHECK(campath::storedScenePath("/data/shots/path.json", "/data/shots/m.glb") == "m.glb");
    CHECK(campath::storedScenePath("/data/shots/path.json", "/data/other/m.glb") == "/data/other/m.glb");
    CHECK(campath::storedScenePath("/data/shots/path.json", "/data/shots/../other/m.glb") == "/data/other/m.glb");
    CHECK(campath::storedScenePath("", "/m.glb") == "/m.glb");
    CHECK(campath::resolveScenePath("/data/shots/path.json", "models/m.glb") == "/data/shots/models/m.glb");
    CHECK(campath::resolveScenePath("/data/shots/path.json", "/abs/m.glb") == "/abs/m.glb");
    CHECK(campath::resolveScenePath("/data/shots/path.json", "../m.glb") == "/data/m.glb");
    CHECK(campath::parseUpAxis("z") == campath::SceneReference::UpAxis::Z);
    CHECK_FALSE(campath::parseUpAxis("Y"));
    CHECK(std::string(campath::upAxisName(campath::SceneReference::UpAxis::Y)) == "y");
}

// The glTF of `camera-editor export` checked by the Khronos glTF validator (npm package
// gltf-validator, installed by the "export: install gltf-validator" fixture).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "export_support.h"

using namespace exporttest;

TEST_CASE("gltf: the Khronos validator reports 0 errors and 0 warnings") {
    std::vector<std::string> files;
    std::vector<std::unique_ptr<Scene>> scenes;
    const auto exportBoth = [&](const std::string& scene, const fs::path& dir, const std::string& fps) {
        for (const char* ext : {".gltf", ".glb"}) {
            const fs::path out = dir / ("validate-" + fps + ext);
            const Run r = run({"export", scene, "--format", "gltf", "--fps", fps, "-o", out.string()});
            INFO(r.err);
            REQUIRE(r.exitCode == 0);
            files.push_back(out.string());
        }
    };
    for (const char* json : {kConstantFov, kUpAndOver, kOneKey, kNoKeys}) {
        scenes.push_back(std::make_unique<Scene>(json));
        exportBoth(scenes.back()->path(), scenes.back()->dir, "24");
    }
    scenes.push_back(std::make_unique<Scene>("{}"));
    exportBoth(kDemo, scenes.back()->dir, "24");
    exportBoth(kDemo, scenes.back()->dir, "7.5");
    const Run v = validate(files);
    MESSAGE(v.out << v.err);
    CHECK(v.exitCode == 0);
    const std::vector<std::string> report = lines(v.out);
    std::size_t summaries = 0;
    for (const std::string& line : report) {
        if (line.find(": validator ") == std::string::npos) continue;
        ++summaries;
        CHECK_MESSAGE(line.find(" 0 errors, 0 warnings,") != std::string::npos, line);
    }
    CHECK(summaries == files.size());
    // The only issue allowed: KHR_animation_pointer's validation is marked incomplete (an info).
    for (const std::string& line : report)
        if (line.rfind("  ", 0) == 0) CHECK_MESSAGE(line.rfind("  info INCOMPLETE_EXTENSION_SUPPORT", 0) == 0, line);
}

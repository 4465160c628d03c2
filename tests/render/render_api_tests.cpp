// app::renderPath as the editor calls it: progress per frame, Cancel, the caller's GL context kept.
// Runs under xvfb-run (see CMakeLists.txt).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "campath/frame_sampling.h"
#include "campath/scene_file.h"
#include "render/ffmpeg_pipe.h"
#include "render/flythrough.h"

namespace fs = std::filesystem;

namespace {

campath::CameraPath demoPath() {
    const campath::LoadResult loaded = campath::loadSceneFile(RENDER_SCENE);
    REQUIRE(loaded.document);
    return campath::CameraPath(*loaded.document);
}

fs::path freshFolder(const std::string& name) {
    const fs::path folder = fs::path(RENDER_WORK) / name;
    fs::remove_all(folder);
    fs::create_directories(folder);
    return folder;
}

std::size_t countFiles(const fs::path& folder) {
    std::size_t n = 0;
    for (const auto& entry : fs::directory_iterator(folder)) n += entry.is_regular_file() ? 1 : 0;
    return n;
}

// GLFW and a hidden window standing in for the editor's: its context is current around renderPath.
struct CallerContext {
    GLFWwindow* window = nullptr;
    CallerContext() {
        REQUIRE(glfwInit());
        glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        window = glfwCreateWindow(32, 32, "caller", nullptr, nullptr);
        glfwDefaultWindowHints();
        REQUIRE(window);
        glfwMakeContextCurrent(window);
    }
    ~CallerContext() {
        glfwDestroyWindow(window);
        glfwTerminate();
    }
};

}  // namespace

TEST_CASE("progress once per frame with the caller's context current; frames = frameTimes") {
    CallerContext caller;
    const campath::CameraPath path = demoPath();
    const fs::path folder = freshFolder("progress");
    const std::size_t n = campath::frameTimes(path, 1.0).size();
    std::size_t calls = 0;
    bool contextOk = true;
    const app::RenderResult r = app::renderPath(path, {1.0, 64, 36, {}}, folder.string(),
                                                [&](std::size_t done, std::size_t total, double secondsLeft) {
                                                    ++calls;
                                                    CHECK(done == calls);
                                                    CHECK(total == n);
                                                    CHECK(secondsLeft >= 0.0);
                                                    contextOk = contextOk && glfwGetCurrentContext() == caller.window;
                                                    return true;
                                                });
    CHECK_MESSAGE(r.ok, r.message);
    CHECK(r.frames == n);
    CHECK(calls == n);
    CHECK(contextOk);
    CHECK(glfwGetCurrentContext() == caller.window);
    CHECK(countFiles(folder) == n);
}

TEST_CASE("Cancel stops after the frame it answered, keeping the PNGs written") {
    CallerContext caller;
    const fs::path folder = freshFolder("cancel");
    // A symlink planted at the old, predictable frame temporary name (issue 13): left alone, its
    // target unchanged (frames now go through writeFileAtomically's random temporaries).
    const fs::path victim = fs::path(RENDER_WORK) / "victim.txt";
    { std::ofstream(victim) << "precious\n"; }
    fs::create_symlink(victim, folder / "frame_000000.png.tmp");
    const app::RenderResult r = app::renderPath(demoPath(), {1.0, 64, 36, {}}, folder.string(),
                                                [](std::size_t done, std::size_t, double) { return done < 3; });
    CHECK_FALSE(r.ok);
    CHECK(r.cancelled);
    CHECK(r.frames == 3);
    CHECK(countFiles(folder) == 3 + 1);  // + the planted link (to a regular file)
    CHECK(fs::exists(folder / "frame_000002.png"));
    std::ifstream in(victim);
    std::string text;
    std::getline(in, text);
    CHECK(text == "precious");
    CHECK(fs::is_symlink(folder / "frame_000000.png.tmp"));
    CHECK(fs::is_regular_file(fs::symlink_status(folder / "frame_000000.png")));
    CHECK(glfwGetCurrentContext() == caller.window);
}

TEST_CASE("a cancelled or refused video leaves no file") {
    CallerContext caller;
    const fs::path folder = freshFolder("video");
    const fs::path out = folder / "cancelled.mp4";
    if (!app::findFfmpeg().empty()) {
        const app::RenderResult r = app::renderPath(demoPath(), {1.0, 64, 36, {}}, out.string(),
                                                    [](std::size_t done, std::size_t, double) { return done < 2; });
        CHECK(r.cancelled);
        CHECK(r.frames == 2);
    }
    const app::RenderResult odd = app::renderPath(demoPath(), {1.0, 63, 36, {}}, (folder / "odd.mp4").string());
    CHECK_FALSE(odd.ok);
    CHECK(odd.message.find("even width and height") != std::string::npos);
    CHECK(countFiles(folder) == 0);
    CHECK(glfwGetCurrentContext() == caller.window);
}

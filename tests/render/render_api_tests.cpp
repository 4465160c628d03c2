// app::renderPath as the editor calls it: progress per frame, Cancel, the caller's GL context kept.
// Runs under xvfb-run (see CMakeLists.txt).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <stb/stb_image.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "campath/frame_sampling.h"
#include "campath/scene_file.h"
#include "render/ffmpeg_pipe.h"
#include "render/flythrough.h"
#include "render/offscreen_renderer.h"

namespace fs = std::filesystem;

namespace {

campath::CameraPath demoPath() {
    const campath::LoadResult loaded = campath::loadSceneFile(RENDER_SCENE);
    REQUIRE(loaded.document);
    return campath::CameraPath(*loaded.document);
}

// Render options of a w x h render at 1 frame per second, the rest default.
app::RenderOptions atOneFps(int w, int h) {
    app::RenderOptions options;
    options.fps = 1.0;
    options.width = w;
    options.height = h;
    return options;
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
    const app::RenderResult r = app::renderPath(path, atOneFps(64, 36), folder.string(),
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
    const app::RenderResult r = app::renderPath(demoPath(), atOneFps(64, 36), folder.string(),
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
        const app::RenderResult r = app::renderPath(demoPath(), atOneFps(64, 36), out.string(),
                                                    [](std::size_t done, std::size_t, double) { return done < 2; });
        CHECK(r.cancelled);
        CHECK(r.frames == 2);
    }
    const app::RenderResult odd = app::renderPath(demoPath(), atOneFps(63, 36), (folder / "odd.mp4").string());
    CHECK_FALSE(odd.ok);
    CHECK(odd.message.find("even width and height") != std::string::npos);
    CHECK(countFiles(folder) == 0);
    CHECK(glfwGetCurrentContext() == caller.window);
}

TEST_CASE("every PNG frame holds exactly the framebuffer's pixels (decoded by stb_image), at levels 0, 1 and 9") {
    CallerContext caller;
    const campath::CameraPath path = demoPath();
    const std::vector<double> times = campath::frameTimes(path, 1.0);
    const int w = 96, h = 54;
    // The framebuffer of each frame, read back by the offscreen renderer itself (bottom row first, RGBA).
    app::OffscreenRenderer renderer;
    std::string error;
    REQUIRE_MESSAGE(renderer.open(app::makeDemoScene(), w, h, error), error);
    std::vector<std::vector<unsigned char>> framebuffers(times.size());
    renderer.makeCurrent();
    for (std::size_t k = 0; k < times.size(); ++k) {
        renderer.draw(path.evaluate(times[k]));
        renderer.read(GL_RGBA, framebuffers[k]);
    }
    renderer.restoreCaller();
    renderer.close();
    for (int level : {0, 1, 9}) {
        CAPTURE(level);
        const fs::path folder = freshFolder("pixels-" + std::to_string(level));
        app::RenderOptions options = atOneFps(w, h);
        options.pngLevel = level;
        const app::RenderResult r = app::renderPath(path, options, folder.string());
        REQUIRE_MESSAGE(r.ok, r.message);
        REQUIRE(r.frames == times.size());
        std::size_t differing = 0;
        for (std::size_t k = 0; k < times.size(); ++k) {
            char name[32];
            std::snprintf(name, sizeof name, "frame_%06zu.png", k);
            int dw = 0, dh = 0, n = 0;
            std::unique_ptr<unsigned char, void (*)(void*)> png(stbi_load((folder / name).c_str(), &dw, &dh, &n, 3),
                                                                stbi_image_free);
            REQUIRE(png);
            REQUIRE(dw == w);
            REQUIRE(dh == h);
            const std::vector<unsigned char>& fb = framebuffers[k];
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    for (int c = 0; c < 3; ++c)
                        differing += png.get()[(static_cast<std::size_t>(y) * w + x) * 3 + c] !=
                                     fb[(static_cast<std::size_t>(h - 1 - y) * w + x) * 4 + c];
        }
        CHECK(differing == 0);
    }
    // The check can fail: frames of different poses differ from each other.
    CHECK(framebuffers.front() != framebuffers[times.size() / 2]);
    CHECK(glfwGetCurrentContext() == caller.window);
}

TEST_CASE("a frame range renders those frames only, numbered as in the whole render; bad ranges are refused") {
    CallerContext caller;
    const campath::CameraPath path = demoPath();
    const std::size_t n = campath::frameTimes(path, 1.0).size();
    const fs::path folder = freshFolder("range");
    app::RenderOptions options = atOneFps(64, 36);
    options.frames = {5, 9};
    std::size_t calls = 0;
    const app::RenderResult r = app::renderPath(path, options, folder.string(), [&](std::size_t done, std::size_t total, double) {
        CHECK(done == ++calls);
        CHECK(total == 4);
        return true;
    });
    REQUIRE_MESSAGE(r.ok, r.message);
    CHECK(r.frames == 4);
    CHECK(countFiles(folder) == 4);
    for (const char* name : {"frame_000005.png", "frame_000006.png", "frame_000007.png", "frame_000008.png"})
        CHECK(fs::exists(folder / name));
    struct Bad { std::size_t first, end; };
    for (const Bad bad : {Bad{n, static_cast<std::size_t>(-1)}, Bad{3, 3}, Bad{0, n + 1}, Bad{9, 5}}) {
        options.frames = {bad.first, bad.end};
        const app::RenderResult refused = app::renderPath(path, options, folder.string());
        CHECK_FALSE(refused.ok);
        CHECK(refused.message.find("are not within the path's " + std::to_string(n) + " frames") != std::string::npos);
    }
    CHECK(countFiles(folder) == 4);
}

TEST_CASE("pipelined readback (two pixel-pack buffers) gives each frame the bytes of a direct read") {
    CallerContext caller;
    const campath::CameraPath path = demoPath();
    const std::vector<double> times = campath::frameTimes(path, 2.0);
    app::OffscreenRenderer renderer;
    std::string error;
    REQUIRE_MESSAGE(renderer.open(app::makeDemoScene(), 80, 46, error), error);
    renderer.makeCurrent();
    std::vector<unsigned char> none;
    CHECK_FALSE(renderer.finishRead(none));  // nothing queued
    CHECK(renderer.pendingReads() == 0);
    for (GLenum format : {GLenum(GL_RGBA), GLenum(GL_RGB)}) {
        CAPTURE(format);
        std::vector<std::vector<unsigned char>> direct(times.size()), piped;
        for (std::size_t k = 0; k < times.size(); ++k) {
            renderer.draw(path.evaluate(times[k]));
            renderer.read(format, direct[k]);
        }
        // Frame k is read while frame k + 1 draws, as the render does.
        std::size_t drawn = 0;
        while (piped.size() < times.size()) {
            while (drawn < times.size() && renderer.pendingReads() < app::OffscreenRenderer::kReadBuffers) {
                renderer.draw(path.evaluate(times[drawn++]), false);
                renderer.startRead(format);
            }
            piped.emplace_back(1, 0xAB);  // stale contents are overwritten
            REQUIRE(renderer.finishRead(piped.back()));
        }
        CHECK(renderer.pendingReads() == 0);
        std::size_t differing = 0;
        for (std::size_t k = 0; k < times.size(); ++k) differing += piped[k] != direct[k];
        CHECK(differing == 0);
        CHECK(direct[0].size() == 80u * 46u * (format == GL_RGBA ? 4u : 3u));
        // Frames differ from each other (the camera moves): the comparison can fail.
        CHECK(direct.front() != direct.back());
    }
    renderer.restoreCaller();
    renderer.close();
    CHECK(glfwGetCurrentContext() == caller.window);
}

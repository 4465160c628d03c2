// camera-editor: the keyframed camera-path editor and its headless commands.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "model/autosave.h"
#include "cli/cli.h"
#include "model/document_edits.h"
#include "ui/editor_frame.h"
#include "model/editor_options.h"
#include "model/editor_state.h"
#include "ui/editor_window.h"
#include "ui/dialogs/file_actions.h"
#include "model/frame_stats.h"
#include "ui/panels/panel_layout.h"
#include "ui/dialogs/render_dialog.h"
#include "gfx/screenshot.h"
#include "model/view_framing.h"
#include "gfx/viewport_renderer.h"

namespace {

// Size of the window of screenshot and benchmark runs.
constexpr int kAutomatedWidth = 1280;
constexpr int kAutomatedHeight = 720;
// The benchmark turns the view a little every frame so nothing can be cached between frames.
constexpr double kBenchDegreesPerFrame = 0.5;

// Open the options' file (or start untitled) and place the free camera.
bool startDocument(app::EditorState& state, const app::EditorOptions& options) {
    app::replaceDocument(state, campath::Document{}, "");
    if (!options.file.empty() && !app::openFileNow(state, options.file)) {
        if (state.automated) {
            std::cerr << "camera-editor: " << state.files.errorMessage << "\n";
            return false;
        }
    }
    if (options.overview || state.document.keyframes.empty()) app::frameWholePath(state);
    else app::viewFromCurrentKeyframe(state);
    state.playback.time = options.time;
    // What `camera-editor render` draws at t = options.time: the path camera's view, no overlay.
    if (options.lookThrough) state.view = app::ViewToggles{false, false, false, false, false, true};
    return true;
}

// CPU time of the whole process (every thread, including the GL driver's) in milliseconds.
double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// Where the 3D view is in the window (ImGui display coordinates; empty when hidden).
void sceneRect(const app::EditorState& state, ImVec2& min, ImVec2& max) {
    const app::ViewportFrame& v = state.viewport;
    min = ImVec2(v.origin.x, v.origin.y);
    max = v.visible ? ImVec2(v.origin.x + v.size.x, v.origin.y + v.size.y) : min;
}

// True while something moves or the user is interacting: render continuously, else wait for input.
bool isBusy(const app::EditorState& state, const app::EditorWindow& window) {
    const ImGuiIO& io = ImGui::GetIO();
    bool mouseDown = false;
    for (bool down : io.MouseDown) mouseDown = mouseDown || down;
    const bool flying = ImGui::IsKeyDown(ImGuiKey_W) || ImGui::IsKeyDown(ImGuiKey_A) || ImGui::IsKeyDown(ImGuiKey_S) ||
                        ImGui::IsKeyDown(ImGuiKey_D) || ImGui::IsKeyDown(ImGuiKey_Q) || ImGui::IsKeyDown(ImGuiKey_E);
    return state.playback.playing || mouseDown || flying || glfwGetTime() - window.lastInputTime() < 0.5;
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
        std::cout << app::usage();
        return 0;
    }
    if (app::isCommand(args)) return app::runCommand(args);
    std::string error;
    const auto options = app::parseEditorOptions(args, error);
    if (!options) {
        std::cerr << "camera-editor: " << error << "\n" << app::usage();
        return 2;
    }

    // --- init
    app::EditorState state;
    state.automated = options->automated();
    state.config = state.automated ? app::EditorConfig{} : app::loadConfig();
    const int width = state.automated ? kAutomatedWidth : state.config.windowWidth;
    const int height = state.automated ? kAutomatedHeight : state.config.windowHeight;
    app::EditorWindow window;
    if (!window.open(state, width, height, !state.automated, error)) {
        std::cerr << "camera-editor: " << error << "\n";
        return 1;
    }
    app::ViewportRenderer renderer;
    if (!renderer.init(state.scene, error)) {
        std::cerr << "camera-editor: OpenGL setup failed: " << error << "\n";
        window.close();
        return 1;
    }
    if (!startDocument(state, *options)) {
        renderer.destroy();
        window.close();
        return 1;
    }
    if (!state.automated) app::startAutosave(state, options->autosaveSeconds, glfwGetTime());

    // --- loop
    const int framesToRender = options->benchFrames > 0 ? options->benchFrames : options->frames;
    std::vector<double> frameMs, frameCpuMs;  // wall time and process CPU time (all threads) per frame
    int frame = 0;
    int exitCode = 0;
    auto previous = std::chrono::steady_clock::now();
    while (!state.quit) {
        window.pollEvents(!state.automated && !isBusy(state, window));
        if (window.takeCloseRequest()) app::requestQuit(state);
        const auto start = std::chrono::steady_clock::now();
        const double cpuStart = processCpuMs();
        const double seconds = std::chrono::duration<double>(start - previous).count();
        previous = start;

        if (options->benchFrames > 0) app::orbitAroundPath(state, kBenchDegreesPerFrame);
        window.beginFrame();
        app::buildEditorFrame(state, seconds);
        ImGui::Render();
        int fbWidth = 0, fbHeight = 0, winWidth = 0, winHeight = 0;
        window.framebufferSize(fbWidth, fbHeight);
        window.windowSize(winWidth, winHeight);
        glViewport(0, 0, fbWidth, fbHeight);
        glClearColor(app::kPanelBackground[0], app::kPanelBackground[1], app::kPanelBackground[2], 1.0f);
        // With the stencil: one plain fill per buffer (depth alone keeps stencil bits, slower in software GL).
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        renderer.render(state, winWidth > 0 ? float(fbWidth) / winWidth : 1.0f,
                        winHeight > 0 ? float(fbHeight) / winHeight : 1.0f, fbHeight);
        glViewport(0, 0, fbWidth, fbHeight);
        ImVec2 sceneMin, sceneMax;
        sceneRect(state, sceneMin, sceneMax);
        window.renderGui(sceneMin, sceneMax);
        ++frame;
        if (!options->screenshotPath.empty() && frame >= framesToRender) {
            if (!app::writeScreenshot(options->screenshotPath, fbWidth, fbHeight, error)) {
                std::cerr << "camera-editor: " << error << "\n";
                exitCode = 1;
            }
            if (options->lookThrough)  // where the 3D view is in the screenshot (window pixels, top left)
                std::printf("viewport %g %g %g %g\n", state.viewport.origin.x, state.viewport.origin.y,
                            state.viewport.size.x, state.viewport.size.y);
            state.quit = true;
        }
        window.swapBuffers();
        window.setTitle(app::windowTitle(state));
        app::autosaveTick(state, glfwGetTime());
        if (state.renderDialog.startRequested) {
            // File > Render: renderPath runs here on the main thread and calls back once per frame;
            // each call draws one editor frame with the dialog's progress bar and Cancel.
            bool closeRequested = false;
            app::runPendingRender(state, [&] {
                window.pollEvents(false);
                if (window.takeCloseRequest()) state.renderDialog.cancel = closeRequested = true;
                state.keyPresses.clear();  // no shortcuts (edits, other dialogs) while rendering
                window.beginFrame();
                app::buildEditorFrame(state, 0.0);
                ImGui::Render();
                int fbW = 0, fbH = 0, winW = 0, winH = 0;
                window.framebufferSize(fbW, fbH);
                window.windowSize(winW, winH);
                glViewport(0, 0, fbW, fbH);
                glClearColor(app::kPanelBackground[0], app::kPanelBackground[1], app::kPanelBackground[2], 1.0f);
                glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
                renderer.render(state, winW > 0 ? float(fbW) / winW : 1.0f, winH > 0 ? float(fbH) / winH : 1.0f, fbH);
                glViewport(0, 0, fbW, fbH);
                ImVec2 sceneMin, sceneMax;
                sceneRect(state, sceneMin, sceneMax);
                window.renderGui(sceneMin, sceneMax);
                window.swapBuffers();
            });
            if (closeRequested) app::requestQuit(state);
            previous = std::chrono::steady_clock::now();
        }
        if (options->benchFrames > 0) {
            glFinish();
            frameMs.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
            frameCpuMs.push_back(processCpuMs() - cpuStart);
            if (frame >= framesToRender) state.quit = true;
        }
    }

    // --- shutdown
    app::stopAutosave(state);  // a clean exit leaves no recovery copy
    if (options->benchFrames > 0) {
        const app::FrameStats stats = app::summarizeFrameTimes(frameMs);
        const app::FrameStats cpu = app::summarizeFrameTimes(frameCpuMs);
        std::printf("frames %d  keyframes %zu  median %.3f ms  p95 %.3f ms  min %.3f ms  max %.3f ms  "
                    "(CPU time of all threads per frame: median %.3f ms, p95 %.3f ms)\n",
                    stats.frames, state.document.keyframes.size(), stats.medianMs, stats.p95Ms, stats.minMs, stats.maxMs,
                    cpu.medianMs, cpu.p95Ms);
    }
    if (!state.automated) {
        window.windowSize(state.config.windowWidth, state.config.windowHeight);
        app::saveConfig(state.config);
    }
    renderer.destroy();
    window.close();
    return exitCode;
}

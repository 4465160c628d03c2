// camera-editor: the keyframed camera-path editor and its headless commands.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <future>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "model/autosave.h"
#include "model/bench_edit.h"
#include "cli/cli.h"
#include "model/document_edits.h"
#include "ui/editor_frame.h"
#include "ui/editor_ui.h"
#include "model/editor_options.h"
#include "model/editor_state.h"
#include "ui/editor_window.h"
#include "ui/dialogs/file_actions.h"
#include "ui/dock_layout.h"
#include "model/frame_stats.h"
#include "model/loaded_document.h"
#include "ui/panels/scene_panel.h"
#include "model/user_scene.h"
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

// The parts of the running editor, from init to shutdown (the window keeps a pointer to the state:
// never moved).
struct Editor {
    app::EditorState state;
    app::EditorUi ui;
    app::EditorWindow window;
    app::ViewportRenderer renderer;
};

// Measured per frame by a benchmark run (--bench-frames), in milliseconds.
struct FrameTimes {
    std::vector<double> wallMs;
    std::vector<double> cpuMs;  // process CPU time (every thread, including the GL driver's)
};

// CPU time of the whole process (every thread, including the GL driver's) in milliseconds.
double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// True while something moves or the user is interacting: render continuously, else wait for input.
bool isBusy(const app::EditorState& state, const app::EditorWindow& window, const app::ViewportRenderer& renderer) {
    const ImGuiIO& io = ImGui::GetIO();
    bool mouseDown = false;
    for (bool down : io.MouseDown) mouseDown = mouseDown || down;
    const bool flying = ImGui::IsKeyDown(ImGuiKey_W) || ImGui::IsKeyDown(ImGuiKey_A) || ImGui::IsKeyDown(ImGuiKey_S) ||
                        ImGui::IsKeyDown(ImGuiKey_D) || ImGui::IsKeyDown(ImGuiKey_Q) || ImGui::IsKeyDown(ImGuiKey_E);
    // redrawPending: the view drew its simplified scene while moving; full detail once it rests.
    return state.playback.playing || renderer.redrawPending() || mouseDown || flying || glfwGetTime() - window.lastInputTime() < 0.5;
}

// --- the phases of main()

// --help, a headless command, or the editor's options into `options`. Returns the exit code when
// main is done (help printed, command run, bad usage), nullopt to start the editor.
std::optional<int> parseOptions(const std::vector<std::string>& args, app::EditorOptions& options) {
    if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
        std::cout << app::usage();
        return 0;
    }
    if (app::isCommand(args)) return app::runCommand(args);
    std::string error;
    const std::optional<app::EditorOptions> parsed = app::parseEditorOptions(args, error);
    if (!parsed) {
        std::cerr << "camera-editor: " << error << "\n" << app::usage();
        return 2;
    }
    options = *parsed;
    return std::nullopt;
}

// Read the config, open the window and set up GL. False (after saying why) when that fails.
bool initWindow(Editor& e, const app::EditorOptions& options) {
    e.state.automated = options.automated();
    e.state.config = e.state.automated ? app::EditorConfig{} : app::loadConfig();
    if (options.splatsAsPoints) e.state.config.splatsAsPoints = true;
    const int width = e.state.automated ? kAutomatedWidth : e.state.config.windowWidth;
    const int height = e.state.automated ? kAutomatedHeight : e.state.config.windowHeight;
    std::string error;
    if (!e.window.open(e.state, width, height, !e.state.automated, error)) {
        std::cerr << "camera-editor: " << error << "\n";
        return false;
    }
    if (!e.renderer.init(e.state.scene, error)) {
        std::cerr << "camera-editor: OpenGL setup failed: " << error << "\n";
        e.renderer.destroy();
        e.window.close();
        return false;
    }
    // The viewport window's draw callback draws the 3D view straight into the window (the Editor
    // is never moved: the pointers stay valid).
    e.state.viewport.draw = [&e](const app::PixelRect& view, const app::PixelRect& clip) {
        e.renderer.draw(e.state, view, clip);
    };
    e.renderer.setSimplifyWhileMoving(!options.fullDetail && options.screenshotPath.empty());
    e.renderer.setExactSplatOrder(!options.screenshotPath.empty());  // deterministic screenshots
    // The docking layout of the last run; none (first start) or automated: the default layout.
    if (!e.state.automated) app::loadLayout();
    return true;
}

// The options' file read and baked on a worker thread (started before the window opens, so the
// two overlap); no future without a file. The worker owns what it builds until loadDocument takes it.
std::future<app::LoadedDocument> startLoading(const app::EditorOptions& options) {
    if (options.file.empty()) return {};
    return std::async(std::launch::async, app::loadAndBake, options.file);
}

// Open the options' file (`opening`, from startLoading: waited for here) or start untitled, place
// the free camera and start autosaving. False when a screenshot or benchmark run cannot open its file.
bool loadDocument(Editor& e, const app::EditorOptions& options, std::future<app::LoadedDocument>& opening) {
    app::EditorState& state = e.state;
    app::replaceDocument(state, campath::Document{}, "");
    if (opening.valid() && !app::openLoadedFile(state, e.ui.files, opening.get()) && state.automated) {
        std::cerr << "camera-editor: " << e.ui.files.errorMessage << "\n";
        return false;
    }
    state.userScene.overridePath = options.scenePath;
    // The document's scene (or --scene): screenshots and benchmarks wait for it, the editor loads it
    // in the background. A missing or unreadable model is a warning in the status bar, not a refusal.
    if (state.automated) {
        app::waitForUserScene(state, e.ui.sceneLoader);
        if (!state.userScene.problem.empty()) std::cerr << "camera-editor: warning: " << state.userScene.problem << "\n";
    } else {
        app::syncUserScene(state, e.ui.sceneLoader);
    }
    if (options.overview || state.document.keyframes.empty()) app::frameWholePath(state);
    else app::viewFromCurrentKeyframe(state);
    state.playback.time = options.time;
    // What `camera-editor render` draws at t = options.time: the path camera's view, no overlay.
    if (options.lookThrough) state.view = app::ViewToggles{false, false, false, false, false, true};
    if (!state.automated) app::startAutosave(e.ui.autosave, options.autosaveSeconds, glfwGetTime());
    return true;
}

// Build and draw one editor frame into the back buffer: the GUI, this frame's uploads for the 3D
// view (its camera and size the GUI just set), then the GUI over the cleared back buffer; the
// viewport window's draw callback draws the 3D view into its rectangle on the way (no copy).
// `seconds` is the wall time the editor's clock advances by.
void drawFrame(Editor& e, double seconds) {
    e.window.beginFrame();
    app::buildEditorFrame(e.state, e.ui, seconds);
    ImGui::Render();
    e.renderer.prepare(e.state);
    if (!e.renderer.splatError().empty()) e.state.statusMessage = e.renderer.splatError();
    int fbWidth = 0, fbHeight = 0;
    e.window.framebufferSize(fbWidth, fbHeight);
    glViewport(0, 0, fbWidth, fbHeight);
    glClearColor(app::kPanelBackground[0], app::kPanelBackground[1], app::kPanelBackground[2], 1.0f);
    // With the stencil: one plain fill per buffer (depth alone keeps stencil bits, slower in
    // software GL). The depth and stencil the 3D view starts from (ViewportRenderer::draw).
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    e.window.renderGui();
}

// --screenshot: write the back buffer to the PNG (and the 3D view's place for --look-through).
// False after printing why it could not be written.
bool takeScreenshot(const Editor& e, const app::EditorOptions& options) {
    int fbWidth = 0, fbHeight = 0;
    e.window.framebufferSize(fbWidth, fbHeight);
    std::string error;
    const bool written = app::writeScreenshot(options.screenshotPath, fbWidth, fbHeight, error);
    if (!written) std::cerr << "camera-editor: " << error << "\n";
    if (options.lookThrough)  // where the 3D view is in the screenshot (window pixels, top left)
        std::printf("viewport %g %g %g %g\n", e.state.viewport.origin.x, e.state.viewport.origin.y,
                    e.state.viewport.size.x, e.state.viewport.size.y);
    return written;
}

// The main loop: one editor frame per pass (and one frame of a File > Render in progress) until
// the editor quits. Returns the exit code.
int runLoop(Editor& e, const app::EditorOptions& options, FrameTimes& times) {
    app::EditorState& state = e.state;
    app::RenderDialog& render = e.ui.renderDialog;
    const int framesToRender = options.benchFrames > 0 ? options.benchFrames : options.frames;
    int frame = 0;
    int exitCode = 0;
    bool quitAfterRender = false;  // the window was closed while rendering: quit once the render stopped
    auto previous = std::chrono::steady_clock::now();
    const glm::dvec3 benchCentre = options.benchFrames > 0 ? app::keyframeCentre(state) : glm::dvec3(0.0);
    while (!state.quit) {
        const bool rendering = app::renderInProgress(render);
        e.window.pollEvents(!state.automated && !rendering && !isBusy(state, e.window, e.renderer));
        if (e.window.takeCloseRequest()) {
            if (rendering) render.cancel = quitAfterRender = true;
            else app::requestQuit(state, e.ui.files);
        }
        const auto start = std::chrono::steady_clock::now();
        const double cpuStart = processCpuMs();
        const double seconds = std::chrono::duration<double>(start - previous).count();
        previous = start;

        if (rendering) state.keyPresses.clear();  // no shortcuts (edits, other dialogs) while rendering
        if (!rendering) {
            for (const std::string& dropped : state.droppedFiles) app::openDroppedFile(state, e.ui, dropped);
            state.droppedFiles.clear();
        }
        // A finished background load of the user's scene: installed here, uploaded by the renderer.
        // With no keys yet the view frames the newly loaded scene.
        if (app::syncUserScene(state, e.ui.sceneLoader) && state.userScene.model && state.document.keyframes.empty())
            app::frameWholePath(state);
        if (options.benchFrames > 0) {
            app::orbitAroundPath(state, benchCentre, kBenchDegreesPerFrame);
            app::benchEditFrame(state, options.benchEdit, frame);
        }
        drawFrame(e, rendering ? 0.0 : seconds);  // the editor's clock stands still while rendering
        ++frame;
        if (!options.screenshotPath.empty() && frame >= framesToRender) {
            if (!takeScreenshot(e, options)) exitCode = 1;
            state.quit = true;
        }
        e.window.swapBuffers();
        e.window.setTitle(app::windowTitle(state));
        if (const std::string failed = app::autosaveTick(e.ui.autosave, state, glfwGetTime()); !failed.empty())
            state.statusMessage = failed;
        if (std::string failed; !state.automated && !app::saveLayoutIfWanted(false, failed)) state.statusMessage = failed;
        app::stepRender(state, render);
        if (quitAfterRender && !app::renderInProgress(render)) {
            quitAfterRender = false;
            app::requestQuit(state, e.ui.files);
        }
        if (options.benchFrames > 0) {
            glFinish();
            times.wallMs.push_back(
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
            times.cpuMs.push_back(processCpuMs() - cpuStart);
            if (frame >= framesToRender) state.quit = true;
        }
    }
    return exitCode;
}

// Clean exit: no recovery copy left, the benchmark's numbers, the window size kept, GL released.
void shutdown(Editor& e, const app::EditorOptions& options, const FrameTimes& times) {
    app::stopAutosave(e.ui.autosave);
    if (options.benchFrames > 0) {
        app::endBenchEdit(e.state);
        const app::FrameStats stats = app::summarizeFrameTimes(times.wallMs);
        const app::FrameStats cpu = app::summarizeFrameTimes(times.cpuMs);
        std::printf("frames %d  keyframes %zu  median %.3f ms  p95 %.3f ms  min %.3f ms  max %.3f ms  "
                    "(CPU time of all threads per frame: median %.3f ms, p95 %.3f ms)\n",
                    stats.frames, e.state.document.keyframes.size(), stats.medianMs, stats.p95Ms, stats.minMs,
                    stats.maxMs, cpu.medianMs, cpu.p95Ms);
    }
    if (!e.state.automated) {
        e.window.windowSize(e.state.config.windowWidth, e.state.config.windowHeight);
        app::saveConfig(e.state.config);
        std::string failed;
        if (!app::saveLayoutIfWanted(true, failed)) std::cerr << "camera-editor: " << failed << "\n";
    }
    e.ui.renderDialog.job.cancel();  // a render still running needs GLFW: stop it before the window goes
    e.renderer.destroy();
    e.window.close();
}

}  // namespace

int main(int argc, char** argv) {
    app::EditorOptions options;
    if (const std::optional<int> exitCode = parseOptions({argv + 1, argv + argc}, options)) return *exitCode;
    std::future<app::LoadedDocument> opening = startLoading(options);
    Editor editor;
    if (!initWindow(editor, options)) return 1;
    if (!loadDocument(editor, options, opening)) {
        editor.renderer.destroy();
        editor.window.close();
        return 1;
    }
    FrameTimes times;
    const int exitCode = runLoop(editor, options, times);
    shutdown(editor, options, times);
    return exitCode;
}

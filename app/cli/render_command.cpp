#include "cli/render_command.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include <unistd.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "campath/scene_file.h"
#include "cli/command_line.h"
#include "scene/scene_load.h"
#include "scene/scene_placement.h"
#include "scene/scene_raycast.h"
#include "render/ffmpeg_pipe.h"
#include "render/flythrough.h"

namespace app {
namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kRenderHelp =
    "usage: camera-editor render FILE --fps N --size WxH [--scene MODEL] -o DIR|OUT.mp4\n"
    "Renders the flythrough along the path of FILE offscreen (needs a display; use xvfb-run\n"
    "without one): of the model FILE's \"scene\" names (or --scene MODEL, placed as FILE's scene\n"
    "says), over the ground grid, else of the test scene. A model that cannot be read is a\n"
    "warning: the grid alone is drawn. Frame k shows the camera at t = k/N, plus a last frame at the\n"
    "path's end: the poses `camera-editor sample FILE --fps N` prints, one frame per row.\n"
    "  -o DIR       numbered PNGs DIR/frame_000000.png, frame_000001.png, ... (DIR is created)\n"
    "  -o OUT.mp4   a video encoded by ffmpeg (libx264, else mpeg4; .mkv and .mov work too);\n"
    "               W and H must be even\n"
    "Options: --fps N (> 0, may be fractional), --size WxH (default 1280x720). Progress goes to\n"
    "stderr. Exit 0 on success, 1 on bad input or a failed render, 2 on bad usage.\n";

// Bad usage of this command: the message and the help, exit 2.
int usageError(const std::string& message) { return app::usageError(message, kRenderHelp); }

// The scene FILE names (or `override`), loaded in the foreground, into `scene`. A model that cannot
// be read is a warning (the grid alone is drawn), as in the editor. False only when FILE itself
// cannot be read again.
bool loadRenderScene(const std::string& file, const std::string& override, RenderScene& scene) {
    const campath::LoadResult loaded = campath::loadSceneFile(file);
    if (!loaded.document) return false;  // loadPathForCommand said why
    const std::optional<campath::SceneReference>& ref = loaded.document->scene;
    if (!ref && override.empty()) return true;  // the test scene
    SceneLoadOptions placement;
    if (ref) {
        placement.upAxis = ref->upAxis == campath::SceneReference::UpAxis::Z ? SceneUpAxis::Z : SceneUpAxis::Y;
        placement.scale = ref->scale;
        placement.translate = ref->translate;
    }
    const std::string model = override.empty() ? campath::resolveScenePath(file, ref->file) : override;
    scene.user = true;
    scene.placement = glm::mat4(placementMatrix(placement));
    SceneLoadResult r = loadScene(model);
    for (const campath::Diagnostic& d : r.diagnostics)
        if (d.severity == campath::Diagnostic::Severity::Warning) std::cerr << "warning: " << d.text() << "\n";
    if (!r.ok()) {
        std::cerr << "warning: " << r.errorText() << " (the scene is left out: the grid alone is drawn)\n";
        return true;
    }
    const SceneBounds b = placeBounds(r.model->bounds, glm::dmat4(scene.placement));
    double extent = 0.0;
    if (!b.empty()) extent = std::max({std::abs(b.min.x), std::abs(b.max.x), std::abs(b.min.z), std::abs(b.max.z)});
    scene.groundHalfSize = static_cast<float>(std::max(30.0, 1.25 * extent));
    scene.model = std::make_shared<const SceneModel>(std::move(*r.model));
    return true;
}

}  // namespace

const char* renderHelp() { return kRenderHelp; }

int runRenderCommand(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::cout << kRenderHelp;
        return 0;
    }
    std::string file, out, sceneOverride;
    RenderOptions options;
    std::optional<double> fps;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        const bool takesValue = a == "--fps" || a == "--size" || a == "-o" || a == "--output" || a == "--scene";
        if (takesValue && i + 1 >= args.size()) return usageError(a + " needs a value");
        if (a == "--fps") {
            fps = parsePositiveNumber(args[++i]);
            if (!fps) return usageError("--fps must be a positive number, got '" + args[i] + "'");
        } else if (a == "--size") {
            const std::string& v = args[++i];
            const auto size = parseImageSize(v, kMaxRenderSize);
            if (!size)
                return usageError("--size must be WxH with 1 <= W, H <= " + std::to_string(kMaxRenderSize) + ", got '" + v + "'");
            options.width = size->width;
            options.height = size->height;
        } else if (a == "--scene") {
            sceneOverride = args[++i];
            if (sceneOverride.empty()) return usageError("--scene needs a model file");
        } else if (a == "-o" || a == "--output") {
            out = args[++i];
            if (out.empty()) return usageError("-o needs a folder or a video file name");
        } else if (file.empty() && (a.empty() || a[0] != '-')) {
            file = a;
        } else {
            return usageError("unexpected argument '" + a + "'");
        }
    }
    if (file.empty()) return usageError("render needs a FILE");
    if (!fps) return usageError("render needs --fps N");
    if (out.empty()) return usageError("render needs -o DIR or -o OUT.mp4");
    options.fps = *fps;
    if (isVideoOutput(out) && (options.width % 2 != 0 || options.height % 2 != 0))
        return usageError("a video needs an even width and height (yuv420p), got " + std::to_string(options.width) + "x" +
                          std::to_string(options.height));

    const auto path = loadPathForCommand(file);
    if (!path) return 1;
    if (path->keyframeCount() == 0) {
        std::cerr << "error: " << file << ": no keyframes, nothing to render\n";
        return 1;
    }
    if (isVideoOutput(out) && findFfmpeg().empty()) {
        std::cerr << "error: cannot encode " << out
                  << ": ffmpeg is not on PATH (Debian: apt-get install ffmpeg), or render PNG frames with -o DIR\n";
        return 1;
    }
    if (!loadRenderScene(file, sceneOverride, options.scene)) return 1;
    if (!glfwInit()) {
        std::cerr << "error: cannot start GLFW (is there a display? try xvfb-run)\n";
        return 1;
    }
    const bool tty = isatty(STDERR_FILENO) != 0;
    auto lastPrint = Clock::now() - std::chrono::hours(1);
    const RenderProgress report = [&](std::size_t done, std::size_t total, double secondsLeft) {
        const auto now = Clock::now();
        if (done == total || now - lastPrint >= std::chrono::milliseconds(500)) {
            lastPrint = now;
            std::fprintf(stderr, "%sframe %zu of %zu, time left ~%.0fs%s", tty ? "\r" : "", done, total, secondsLeft,
                         tty ? (done == total ? "\n" : "   ") : "\n");
            std::fflush(stderr);
        }
        return true;
    };
    const RenderResult result = renderPath(*path, options, out, report);
    glfwTerminate();
    if (!result.ok) {
        std::cerr << "error: " << result.message << "\n";
        return 1;
    }
    const double n = static_cast<double>(std::max<std::size_t>(result.frames, 1));
    std::fprintf(stderr,
                 "rendered %zu frames of %dx%d to %s in %.1f s: %.1f ms per frame in all, of which %.1f ms drawing and "
                 "reading back, %.1f ms waiting for %s\n",
                 result.frames, options.width, options.height, out.c_str(), result.totalSeconds,
                 1e3 * result.totalSeconds / n, 1e3 * result.renderSeconds / n, 1e3 * result.encodeSeconds / n,
                 isVideoOutput(out) ? "ffmpeg" : "the PNG encoders");
    return 0;
}

}  // namespace app

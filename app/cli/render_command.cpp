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
#include "campath/frame_sampling.h"
#include "cli/command_line.h"
#include "scene/scene_load.h"
#include "scene/scene_placement.h"
#include "scene/scene_raycast.h"
#include "render/ffmpeg_pipe.h"
#include "render/flythrough.h"
#include "render/png_encoder.h"

namespace app {
namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kRenderHelp =
    "usage: camera-editor render FILE --fps N [--size WxH] [--scene MODEL] [--frames A:B] [--png-level L]\n"
    "                            [--preset P] [--crf Q] -o DIR|OUT.mp4\n"
    "Renders the flythrough along the path of FILE offscreen (needs a display; use xvfb-run\n"
    "without one): of the model FILE's \"scene\" names (or --scene MODEL, placed as FILE's scene\n"
    "says), over the ground grid, else of the test scene. A model that cannot be read is a\n"
    "warning: the grid alone is drawn. Frame k shows the camera at t = k/N, plus a last frame at the\n"
    "path's end: the poses `camera-editor sample FILE --fps N` prints, one frame per row.\n"
    "  -o DIR       numbered PNGs DIR/frame_000000.png, frame_000001.png, ... (DIR is created)\n"
    "  -o OUT.mp4   a video encoded by ffmpeg (libx264, else mpeg4; .mkv and .mov work too);\n"
    "               W and H must be even\n"
    "Options: --fps N (> 0, may be fractional), --size WxH (default 1280x720),\n"
    "  --frames A:B  only frames A .. B-1 (A: to the end, :B from the start), numbered as in the\n"
    "                whole render and byte for byte the same: chunks for a render farm\n"
    "  --png-level L PNG compression 0 (none) .. 12 (smallest, slowest); default 1 (fastest)\n"
    "  --preset P    x264 preset, ultrafast .. veryslow (default veryfast); --crf Q 0 .. 51 (default 20,\n"
    "                lower is better quality and larger; together the quality of x264's medium at 23)\n"
    "Progress goes to stderr. Exit 0 on success, 1 on bad input or a failed render, 2 on bad usage.\n";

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
    // Until the model loads: the grid alone, with the editor's ground and planes for it.
    scene.world = viewWorld({}, scene.ground, loaded.document->keyframes);
    SceneLoadResult r = loadScene(model);
    for (const campath::Diagnostic& d : r.diagnostics)
        if (d.severity == campath::Diagnostic::Severity::Warning) std::cerr << "warning: " << d.text() << "\n";
    if (!r.ok()) {
        std::cerr << "warning: " << r.errorText() << " (the scene is left out: the grid alone is drawn)\n";
        return true;
    }
    const SceneBounds b = placeBounds(r.model->bounds, glm::dmat4(scene.placement));
    scene.ground = groundUnder(b);
    scene.world = viewWorld(b, scene.ground, loaded.document->keyframes);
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
        const bool takesValue = a == "--fps" || a == "--size" || a == "-o" || a == "--output" || a == "--scene" ||
                                a == "--frames" || a == "--png-level" || a == "--preset" || a == "--crf";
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
        } else if (a == "--png-level") {
            const auto level = parseWholeNumber(args[++i], kMinPngLevel, kMaxPngLevel);
            if (!level) return usageError("--png-level must be 0 .. 12, got '" + args[i] + "'");
            options.pngLevel = static_cast<int>(*level);
        } else if (a == "--preset") {
            options.preset = args[++i];
            if (!isVideoPreset(options.preset))
                return usageError("--preset must be an x264 preset (ultrafast, superfast, veryfast, faster, fast, medium, "
                                  "slow, slower, veryslow), got '" + options.preset + "'");
        } else if (a == "--crf") {
            const auto crf = parseWholeNumber(args[++i], 0, 51);
            if (!crf) return usageError("--crf must be 0 .. 51, got '" + args[i] + "'");
            options.crf = static_cast<int>(*crf);
        } else if (a == "--frames") {
            const std::string& v = args[++i];
            const std::size_t colon = v.find(':');
            constexpr long long kMax = static_cast<long long>(campath::kMaxExportFrames);
            const std::string first = colon == std::string::npos ? "" : v.substr(0, colon);
            const std::string end = colon == std::string::npos ? "" : v.substr(colon + 1);
            const auto a0 = first.empty() ? std::optional<long long>(0) : parseWholeNumber(first, 0, kMax);
            const auto b0 = end.empty() ? std::optional<long long>(-1) : parseWholeNumber(end, 1, kMax);
            if (colon == std::string::npos || !a0 || !b0 || (*b0 >= 0 && *b0 <= *a0))
                return usageError("--frames must be A:B with 0 <= A < B (A: or :B for an open end), got '" + v + "'");
            options.frames.first = static_cast<std::size_t>(*a0);
            if (*b0 >= 0) options.frames.end = static_cast<std::size_t>(*b0);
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
    if (const std::string refused = renderRefusal(*path, options, isVideoOutput(out)); !refused.empty()) {
        std::cerr << "error: " << file << ": " << refused << "\n";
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

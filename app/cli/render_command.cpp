#include "cli/render_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include <unistd.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "cli/command_line.h"
#include "render/ffmpeg_pipe.h"
#include "render/flythrough.h"

namespace app {
namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kRenderHelp =
    "usage: camera-editor render FILE --fps N --size WxH -o DIR|OUT.mp4\n"
    "Renders the flythrough of the test scene along the path of FILE offscreen (needs a display;\n"
    "use xvfb-run without one). Frame k shows the camera at t = k/N, plus a last frame at the\n"
    "path's end: the poses `camera-editor sample FILE --fps N` prints, one frame per row.\n"
    "  -o DIR       numbered PNGs DIR/frame_000000.png, frame_000001.png, ... (DIR is created)\n"
    "  -o OUT.mp4   a video encoded by ffmpeg (libx264, else mpeg4; .mkv and .mov work too);\n"
    "               W and H must be even\n"
    "Options: --fps N (> 0, may be fractional), --size WxH (default 1280x720). Progress goes to\n"
    "stderr. Exit 0 on success, 1 on bad input or a failed render, 2 on bad usage.\n";

// Bad usage of this command: the message and the help, exit 2.
int usageError(const std::string& message) { return app::usageError(message, kRenderHelp); }

}  // namespace

const char* renderHelp() { return kRenderHelp; }

int runRenderCommand(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::cout << kRenderHelp;
        return 0;
    }
    std::string file, out;
    RenderOptions options;
    std::optional<double> fps;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        const bool takesValue = a == "--fps" || a == "--size" || a == "-o" || a == "--output";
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

#include "render_command.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <deque>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <future>
#include <iostream>
#include <optional>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <stb/stb_image_write.h>

#include "command_line.h"
#include "campath/frame_sampling.h"
#include "campath/scene_file.h"
#include "offscreen_renderer.h"
#include "test_scene.h"

extern char** environ;

namespace app {
namespace {

namespace fs = std::filesystem;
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

int usageError(const std::string& message) {
    std::cerr << "camera-editor: " << message << "\n" << kRenderHelp;
    return 2;
}

std::string frameName(std::size_t k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06zu.png", k);
    return name;
}

std::string formatNumber(double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

bool isExecutable(const std::string& file) { return access(file.c_str(), X_OK) == 0 && !fs::is_directory(file); }

// Runs `argv` with its stdout captured into `output` (stderr discarded); false if it cannot start.
bool captureOutput(const std::vector<std::string>& argv, std::string& output) {
    int fds[2];
    if (pipe(fds) != 0) return false;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[1]);
    if (rc != 0) {
        close(fds[0]);
        return false;
    }
    char buffer[4096];
    for (;;) {
        const ssize_t n = read(fds[0], buffer, sizeof buffer);
        if (n > 0) output.append(buffer, static_cast<std::size_t>(n));
        else if (n == 0 || errno != EINTR) break;
    }
    close(fds[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    return true;
}

// ffmpeg reading raw frames from a pipe (its stdin).
class FfmpegPipe {
public:
    ~FfmpegPipe() { finish(); }

    bool start(const std::vector<std::string>& argv, std::string& error) {
        int fds[2];
        if (pipe(fds) != 0) {
            error = std::string("cannot make a pipe: ") + std::strerror(errno);
            return false;
        }
        fcntl(fds[1], F_SETFD, FD_CLOEXEC);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
        posix_spawn_file_actions_addclose(&actions, fds[0]);
        std::vector<char*> args;
        for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        const int rc = posix_spawn(&pid_, argv[0].c_str(), &actions, nullptr, args.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        close(fds[0]);
        if (rc != 0) {
            close(fds[1]);
            pid_ = -1;
            error = "cannot start " + argv[0] + ": " + std::strerror(rc);
            return false;
        }
        fd_ = fds[1];
        return true;
    }

    // False when ffmpeg stopped reading (it exited: see finish()).
    bool write(const unsigned char* data, std::size_t size) {
        while (size > 0) {
            const ssize_t n = ::write(fd_, data, size);
            if (n < 0) {
                if (errno == EINTR) continue;
                return false;
            }
            data += n;
            size -= static_cast<std::size_t>(n);
        }
        return true;
    }

    // Close the pipe and wait: ffmpeg's exit status (-1 when it died by a signal or never ran).
    int finish() {
        if (fd_ >= 0) close(fd_);
        fd_ = -1;
        if (pid_ < 0) return -1;
        int status = 0;
        while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {}
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

private:
    pid_t pid_ = -1;
    int fd_ = -1;
};

// Ignores SIGPIPE for its lifetime (a dead ffmpeg makes write() fail with EPIPE instead).
class IgnoreSigpipe {
public:
    IgnoreSigpipe() {
        struct sigaction ignore {};
        ignore.sa_handler = SIG_IGN;
        sigemptyset(&ignore.sa_mask);
        sigaction(SIGPIPE, &ignore, &previous_);
    }
    ~IgnoreSigpipe() { sigaction(SIGPIPE, &previous_, nullptr); }

private:
    struct sigaction previous_ {};
};

bool writePng(const fs::path& file, int width, int height, const std::vector<unsigned char>& bottomUp,
              std::string& error) {
    const std::size_t row = static_cast<std::size_t>(width) * 3;
    std::vector<unsigned char> scratch(bottomUp.size());
    for (int y = 0; y < height; ++y)
        std::memcpy(&scratch[static_cast<std::size_t>(y) * row], &bottomUp[static_cast<std::size_t>(height - 1 - y) * row], row);
    fs::path temporary = file;
    temporary += ".tmp";
    if (!stbi_write_png(temporary.c_str(), width, height, 3, scratch.data(), static_cast<int>(row))) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        error = "cannot write " + file.string();
        return false;
    }
    std::error_code ec;
    fs::rename(temporary, file, ec);
    if (ec) {
        fs::remove(temporary, ec);
        error = "cannot write " + file.string() + ": " + ec.message();
        return false;
    }
    return true;
}

std::string lowercase(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

bool isVideoOutput(const std::string& out) {
    const std::string ext = lowercase(fs::path(out).extension().string());
    return ext == ".mp4" || ext == ".mkv" || ext == ".mov";
}

std::string findFfmpeg() {
    const char* pathVariable = std::getenv("PATH");
    if (!pathVariable) return {};
    const std::string dirs = pathVariable;
    std::size_t start = 0;
    while (start <= dirs.size()) {
        const std::size_t end = std::min(dirs.find(':', start), dirs.size());
        const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
        const std::string candidate = dir + "/ffmpeg";
        if (isExecutable(candidate)) return candidate;
        start = end + 1;
    }
    return {};
}

RenderResult renderPath(const campath::CameraPath& path, const RenderOptions& options, const std::string& out,
                        const RenderProgress& progress) {
    RenderResult result;
    if (!(std::isfinite(options.fps) && options.fps > 0.0)) {
        result.message = "the frame rate must be a positive number";
        return result;
    }
    if (options.width < 1 || options.height < 1 || options.width > kMaxRenderSize || options.height > kMaxRenderSize) {
        result.message = "the size must be between 1x1 and " + std::to_string(kMaxRenderSize) + "x" +
                         std::to_string(kMaxRenderSize);
        return result;
    }
    if (path.keyframeCount() == 0) {
        result.message = "the path has no keyframes: nothing to render";
        return result;
    }
    if (!campath::estimatedFrameCount(path, options.fps)) {
        result.message = "too many frames (more than " + std::to_string(campath::kMaxExportFrames) + ")";
        return result;
    }
    const bool video = isVideoOutput(out);
    const std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
    if (video && (options.width % 2 != 0 || options.height % 2 != 0)) {
        result.message = "a video needs an even width and height (yuv420p), got " + size + ": try " +
                         std::to_string(options.width + options.width % 2) + "x" +
                         std::to_string(options.height + options.height % 2);
        return result;
    }

    // Where the output goes, before any GL work.
    const fs::path target(out);
    fs::path temporaryVideo;
    std::string ffmpeg;
    std::error_code ec;
    if (video) {
        ffmpeg = findFfmpeg();
        if (ffmpeg.empty()) {
            result.message = "cannot encode " + out +
                             ": ffmpeg is not on PATH (Debian: apt-get install ffmpeg), or render PNG frames with -o DIR";
            return result;
        }
        const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
        if (!fs::is_directory(folder, ec)) {
            result.message = "cannot write " + out + ": no folder " + folder.string();
            return result;
        }
        temporaryVideo = folder / ("." + target.stem().string() + ".partial-" + std::to_string(getpid()) +
                                   target.extension().string());
    } else {
        fs::create_directories(target, ec);
        if (!fs::is_directory(target)) {
            result.message = "cannot make the folder " + out;
            if (ec) result.message += ": " + ec.message();
            return result;
        }
    }

    const std::vector<double> times = campath::frameTimes(path, options.fps);
    OffscreenRenderer renderer;
    if (!renderer.open(makeTestScene(), options.width, options.height, result.message)) return result;

    std::optional<IgnoreSigpipe> sigpipe;
    FfmpegPipe encoder;
    if (video) {
        std::string encoders;
        captureOutput({ffmpeg, "-hide_banner", "-encoders"}, encoders);
        const bool x264 = encoders.find(" libx264 ") != std::string::npos;
        std::vector<std::string> argv = {ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
                                         "-pix_fmt", "rgba", "-s", size, "-r", formatNumber(options.fps), "-i", "-",
                                         "-vf", "vflip", "-pix_fmt", "yuv420p"};
        if (x264) argv.insert(argv.end(), {"-c:v", "libx264"});
        else argv.insert(argv.end(), {"-c:v", "mpeg4", "-q:v", "3"});
        argv.push_back(temporaryVideo.string());
        sigpipe.emplace();
        if (!encoder.start(argv, result.message)) return result;
    }
    const auto failVideo = [&](const std::string& message) {
        encoder.finish();
        fs::remove(temporaryVideo, ec);
        result.message = message;
        return result;
    };

    // PNG encoding (~100 ms for 1280x720, 6x the drawing on llvmpipe) runs on up to one thread per
    // core, `encoders` frames at a time; a frame is encoded while the next ones are drawn.
    const std::size_t encoders = std::max(1u, std::thread::hardware_concurrency());
    std::deque<std::future<std::string>> writing;  // each: empty, or the error of one frame
    const auto waitForWriter = [&]() {
        const std::string error = writing.front().get();
        writing.pop_front();
        if (!error.empty() && result.message.empty()) result.message = error;
        return error.empty();
    };
    std::vector<unsigned char> pixels;
    const auto start = Clock::now();
    for (std::size_t k = 0; k < times.size(); ++k) {
        const auto t0 = Clock::now();
        renderer.makeCurrent();
        renderer.draw(path.evaluate(times[k]));
        renderer.read(video ? GL_RGBA : GL_RGB, pixels);
        const auto t1 = Clock::now();
        if (video) {
            if (!encoder.write(pixels.data(), pixels.size())) {
                const int status = encoder.finish();
                return failVideo("ffmpeg stopped at frame " + std::to_string(k) + " of " + std::to_string(times.size()) +
                                 " (exit status " + std::to_string(status) + ")");
            }
        } else {
            writing.push_back(std::async(std::launch::async, [file = target / frameName(k), w = options.width,
                                                              h = options.height, frame = std::move(pixels)]() {
                std::string error;
                writePng(file, w, h, frame, error);
                return error;
            }));
            pixels = {};
            bool ok = true;
            while (writing.size() >= encoders) ok = waitForWriter() && ok;
            if (!ok) {
                while (!writing.empty()) waitForWriter();
                return result;
            }
        }
        const auto t2 = Clock::now();
        result.renderSeconds += std::chrono::duration<double>(t1 - t0).count();
        result.encodeSeconds += std::chrono::duration<double>(t2 - t1).count();
        result.frames = k + 1;
        renderer.restoreCaller();
        if (progress) {
            const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
            const double left = elapsed / static_cast<double>(k + 1) * static_cast<double>(times.size() - k - 1);
            if (!progress(k + 1, times.size(), left)) {
                while (!writing.empty()) waitForWriter();
                result.cancelled = true;
                result.message = "cancelled after " + std::to_string(k + 1) + " of " + std::to_string(times.size()) + " frames";
                if (video) return failVideo(result.message);
                return result;
            }
        }
    }
    renderer.close();
    {
        const auto t0 = Clock::now();
        bool ok = true;
        while (!writing.empty()) ok = waitForWriter() && ok;
        result.encodeSeconds += std::chrono::duration<double>(Clock::now() - t0).count();
        if (!ok) return result;
    }

    if (video) {
        const auto t0 = Clock::now();
        const int status = encoder.finish();
        result.encodeSeconds += std::chrono::duration<double>(Clock::now() - t0).count();
        if (status != 0) return failVideo("ffmpeg failed to encode " + out + " (exit status " + std::to_string(status) + ")");
        fs::rename(temporaryVideo, target, ec);
        if (ec) return failVideo("cannot write " + out + ": " + ec.message());
    } else {
        // Frames of an earlier, longer render right after ours would look like part of this one.
        for (std::size_t k = times.size();; ++k) {
            const fs::path stale = target / frameName(k);
            if (!fs::is_regular_file(stale, ec) || !fs::remove(stale, ec)) break;
        }
    }
    result.ok = true;
    result.totalSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
}

const char* renderHelp() { return kRenderHelp; }

int runRenderCommand(const std::vector<std::string>& args) {
    for (const std::string& a : args)
        if (a == "--help" || a == "-h") {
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
            const std::size_t x = v.find_first_of("xX");
            const auto w = x == std::string::npos ? std::nullopt : parseImageSide(v.substr(0, x), kMaxRenderSize);
            const auto h = x == std::string::npos ? std::nullopt : parseImageSide(v.substr(x + 1), kMaxRenderSize);
            if (!w || !h)
                return usageError("--size must be WxH with 1 <= W, H <= " + std::to_string(kMaxRenderSize) + ", got '" + v + "'");
            options.width = *w;
            options.height = *h;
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

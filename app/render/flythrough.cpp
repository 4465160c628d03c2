#include "render/flythrough.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <deque>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <future>
#include <optional>
#include <thread>

#include <fcntl.h>
#include <unistd.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <stb/stb_image_write.h>

#include "campath/atomic_file.h"
#include "campath/frame_sampling.h"
#include "render/ffmpeg_pipe.h"
#include "render/offscreen_renderer.h"
#include "model/demo_scene.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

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


// Encodes the bottom-up RGB `bottomUp` as PNG in memory and writes it with writeFileAtomically
// (a random temporary name created with O_EXCL: a planted symlink is never followed).
bool writePng(const fs::path& file, int width, int height, const std::vector<unsigned char>& bottomUp,
              std::string& error) {
    const std::size_t row = static_cast<std::size_t>(width) * 3;
    std::string png;
    const auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
    };
    // A negative stride walks the rows from the last one up: top row first, no flipped copy.
    const unsigned char* lastRow = bottomUp.data() + static_cast<std::size_t>(height - 1) * row;
    if (!stbi_write_png_to_func(append, &png, width, height, 3, lastRow, -static_cast<int>(row))) {
        error = "cannot encode " + file.string();
        return false;
    }
    const campath::AtomicWriteResult written = campath::writeFileAtomically(file.string(), png);
    if (!written.ok) {
        error = "cannot write " + written.message;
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
    if (!renderer.open(makeDemoScene(), options.width, options.height, result.message)) return result;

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

}  // namespace app

#include "render/flythrough.h"

#include <algorithm>
#include <deque>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <thread>

#include <fcntl.h>
#include <unistd.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "campath/atomic_file.h"
#include "campath/frame_sampling.h"
#include "render/ffmpeg_pipe.h"
#include "render/offscreen_renderer.h"
#include "render/png_encoder.h"
#include "render/png_writer_pool.h"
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


std::string lowercase(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

std::string renderRefusal(const campath::CameraPath& path, const RenderOptions& options, bool video) {
    if (!(std::isfinite(options.fps) && options.fps > 0.0)) return "the frame rate must be a positive number";
    if (options.width < 1 || options.height < 1 || options.width > kMaxRenderSize || options.height > kMaxRenderSize)
        return "the size must be between 1x1 and " + std::to_string(kMaxRenderSize) + "x" +
               std::to_string(kMaxRenderSize);
    if (path.keyframeCount() == 0) return "the path has no keyframes: nothing to render";
    if (!campath::estimatedFrameCount(path, options.fps)) return "too many frames (more than " + std::to_string(campath::kMaxExportFrames) + ")";
    if (options.pngLevel < kMinPngLevel || options.pngLevel > kMaxPngLevel)
        return "the PNG level must be " + std::to_string(kMinPngLevel) + " .. " + std::to_string(kMaxPngLevel) +
               ", got " + std::to_string(options.pngLevel);
    if (!isVideoPreset(options.preset)) return "unknown x264 preset '" + options.preset + "' (ultrafast .. veryslow)";
    if (options.crf < 0 || options.crf > 51) return "the crf must be 0 .. 51, got " + std::to_string(options.crf);
    if (video && (options.width % 2 != 0 || options.height % 2 != 0))
        return "a video needs an even width and height (yuv420p), got " + std::to_string(options.width) + "x" +
               std::to_string(options.height) + ": try " + std::to_string(options.width + options.width % 2) + "x" +
               std::to_string(options.height + options.height % 2);
    const std::size_t count = campath::frameTimes(path, options.fps).size();
    const FrameRange& range = options.frames;
    const bool toEnd = range.end == FrameRange{}.end;
    if (range.first >= (toEnd ? count : range.end) || (!toEnd && range.end > count))
        return "frames " + std::to_string(range.first) + ":" + (toEnd ? std::string() : std::to_string(range.end)) +
               " are not within the path's " + std::to_string(count) + " frames (0:" + std::to_string(count) +
               ") at this frame rate";
    return "";
}

bool isVideoPreset(const std::string& preset) {
    return std::find(std::begin(kVideoPresets), std::end(kVideoPresets), preset) != std::end(kVideoPresets);
}

bool isVideoOutput(const std::string& out) {
    const std::string ext = lowercase(fs::path(out).extension().string());
    return ext == ".mp4" || ext == ".mkv" || ext == ".mov";
}

struct FlythroughJob::Run {
    campath::CameraPath path;
    RenderOptions options;
    std::string out;             // as given
    fs::path target;
    bool video = false;
    std::string ffmpeg;          // the executable (video only)
    fs::path temporaryVideo;     // written by ffmpeg, renamed to `target` at the end
    std::vector<double> times;   // of each frame of the whole render (campath::frameTimes)
    std::size_t first = 0, end = 0;  // the frames wanted, [first, end) of `times`
    std::size_t next = 0;        // the frame the next step draws
    std::deque<std::size_t> reading;  // frames drawn and queued for readback (OffscreenRenderer::startRead), oldest first
    bool opened = false;         // renderer (and ffmpeg) started by the first step
    Clock::time_point start;     // after opening
    OffscreenRenderer renderer;
    std::optional<IgnoreSigpipe> sigpipe;
    FfmpegPipe encoder;
    // PNG encoding runs on one thread per core, a frame encoded while the next ones are drawn.
    std::optional<PngWriterPool> pngs;
    std::vector<unsigned char> pixels;
};

FlythroughJob::FlythroughJob() = default;

FlythroughJob::~FlythroughJob() {
    if (run_) cancel();
}

bool FlythroughJob::start(const campath::CameraPath& path, const RenderOptions& options, const std::string& out) {
    if (run_) cancel();
    result_ = {};
    total_ = 0;
    secondsLeft_ = 0.0;
    auto run = std::make_unique<Run>();
    run->video = isVideoOutput(out);
    result_.message = renderRefusal(path, options, run->video);
    if (!result_.message.empty()) return false;

    run->times = campath::frameTimes(path, options.fps);
    // Where the output goes, before any GL work.
    run->target = fs::path(out);
    std::error_code ec;
    if (run->video) {
        run->ffmpeg = findFfmpeg();
        if (run->ffmpeg.empty()) {
            result_.message = "cannot encode " + out +
                              ": ffmpeg is not on PATH (Debian: apt-get install ffmpeg), or render PNG frames with -o DIR";
            return false;
        }
        const fs::path folder = run->target.has_parent_path() ? run->target.parent_path() : fs::path(".");
        if (!fs::is_directory(folder, ec)) {
            result_.message = "cannot write " + out + ": no folder " + folder.string();
            return false;
        }
        run->temporaryVideo = folder / ("." + run->target.stem().string() + ".partial-" + std::to_string(getpid()) +
                                        run->target.extension().string());
    } else {
        fs::create_directories(run->target, ec);
        if (!fs::is_directory(run->target)) {
            result_.message = "cannot make the folder " + out;
            if (ec) result_.message += ": " + ec.message();
            return false;
        }
    }
    run->path = path;
    run->options = options;
    run->out = out;
    run->first = options.frames.first;
    run->end = std::min(options.frames.end, run->times.size());
    run->next = run->first;
    total_ = run->end - run->first;
    run_ = std::move(run);
    return true;
}

bool FlythroughJob::step() {
    if (!run_) return false;
    if (!run_->opened && !open()) {
        run_.reset();
        return false;
    }
    if (run_->next == run_->end && run_->reading.empty()) {
        finish();
        return false;
    }
    if (!renderFrame()) {
        run_.reset();
        return false;
    }
    return true;
}

void FlythroughJob::cancel() {
    if (!run_) return;
    if (run_->pngs) run_->pngs->drain();
    result_.cancelled = true;
    result_.message = "cancelled after " + std::to_string(result_.frames) + " of " + std::to_string(total_) + " frames";
    if (run_->video) stopVideo(result_.message);
    run_.reset();
}

// The offscreen renderer and, for a video, ffmpeg reading raw RGBA frames from a pipe.
bool FlythroughJob::open() {
    Run& r = *run_;
    r.opened = true;
    if (!r.renderer.open(makeDemoScene(), r.options.width, r.options.height, result_.message, r.options.scene)) return false;
    if (r.video) {
        std::string encoders;
        captureOutput({r.ffmpeg, "-hide_banner", "-encoders"}, encoders);
        const bool x264 = encoders.find(" libx264 ") != std::string::npos;
        const std::string size = std::to_string(r.options.width) + "x" + std::to_string(r.options.height);
        std::vector<std::string> argv = {r.ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
                                         "-pix_fmt", "rgba", "-s", size, "-r", formatNumber(r.options.fps), "-i", "-",
                                         "-vf", "vflip", "-pix_fmt", "yuv420p"};
        if (x264)
            argv.insert(argv.end(), {"-c:v", "libx264", "-preset", r.options.preset, "-crf", std::to_string(r.options.crf)});
        else argv.insert(argv.end(), {"-c:v", "mpeg4", "-q:v", "3"});
        argv.push_back(r.temporaryVideo.string());
        r.sigpipe.emplace();
        if (!r.encoder.start(argv, result_.message)) return false;
    } else {
        const std::size_t threads = std::max(1u, std::thread::hardware_concurrency());
        r.pngs.emplace(threads, r.options.pngLevel, threads + 1);
    }
    r.start = Clock::now();
    return true;
}

// Keep both pixel-pack buffers busy -- draw the next frames and queue their readback -- then hand
// the oldest frame read to ffmpeg or a PNG encoder: one frame per step, and frame k is read back
// while frame k + 1 draws. False (with result_.message) on failure, after which the caller drops
// the run (closing the renderer restores the caller's context).
bool FlythroughJob::renderFrame() {
    Run& r = *run_;
    const auto t0 = Clock::now();
    r.renderer.makeCurrent();
    while (r.next < r.end && r.reading.size() < static_cast<std::size_t>(OffscreenRenderer::kReadBuffers)) {
        r.renderer.draw(r.path.evaluate(r.times[r.next]), false);
        // RGBA: Mesa copies it straight from the framebuffer; the PNG encoder drops the alpha byte.
        r.renderer.startRead(GL_RGBA);
        r.reading.push_back(r.next);
        ++r.next;
    }
    result_.renderSeconds += std::chrono::duration<double>(Clock::now() - t0).count();
    {
        const std::size_t k = r.reading.front();
        r.reading.pop_front();
        const auto t1 = Clock::now();
        if (!r.video) r.pixels = r.pngs->takeBuffer();
        if (!r.renderer.finishRead(r.pixels)) {
            result_.message = "reading frame " + std::to_string(k) + " back from OpenGL failed";
            if (r.pngs) r.pngs->drain();
            if (r.video) stopVideo(result_.message);
            return false;
        }
        const auto t2 = Clock::now();
        if (r.video) {
            if (!r.encoder.write(r.pixels.data(), r.pixels.size())) {
                const int status = r.encoder.finish();
                stopVideo("ffmpeg stopped at frame " + std::to_string(k) + " of " + std::to_string(r.times.size()) +
                          " (exit status " + std::to_string(status) + ")");
                return false;
            }
        } else if (!r.pngs->submit((r.target / frameName(k)).string(), std::move(r.pixels), r.options.width,
                                   r.options.height, 4)) {
            r.pngs->drain();
            result_.message = r.pngs->error();
            return false;
        }
        result_.renderSeconds += std::chrono::duration<double>(t2 - t1).count();
        result_.encodeSeconds += std::chrono::duration<double>(Clock::now() - t2).count();
        result_.frames = k + 1 - r.first;
    }
    r.renderer.restoreCaller();
    const double elapsed = std::chrono::duration<double>(Clock::now() - r.start).count();
    if (result_.frames > 0)
        secondsLeft_ = elapsed / static_cast<double>(result_.frames) * static_cast<double>(r.end - r.first - result_.frames);
    return true;
}

// After the last frame: wait for the encoders, then move the video into place or remove the PNG
// frames of an earlier, longer render.
void FlythroughJob::finish() {
    Run& r = *run_;
    r.renderer.close();
    {
        const auto t0 = Clock::now();
        const bool ok = !r.pngs || r.pngs->drain();
        result_.encodeSeconds += std::chrono::duration<double>(Clock::now() - t0).count();
        if (!ok) {
            result_.message = r.pngs->error();
            run_.reset();
            return;
        }
    }
    std::error_code ec;
    if (r.video) {
        const auto t0 = Clock::now();
        const int status = r.encoder.finish();
        result_.encodeSeconds += std::chrono::duration<double>(Clock::now() - t0).count();
        if (status != 0) {
            stopVideo("ffmpeg failed to encode " + r.out + " (exit status " + std::to_string(status) + ")");
            run_.reset();
            return;
        }
        fs::rename(r.temporaryVideo, r.target, ec);
        if (ec) {
            stopVideo("cannot write " + r.out + ": " + ec.message());
            run_.reset();
            return;
        }
    } else if (r.end == r.times.size()) {
        // Frames of an earlier, longer render right after ours would look like part of this one.
        // (A chunk that stops before the end leaves the frames after it: other chunks' frames.)
        for (std::size_t k = r.times.size();; ++k) {
            const fs::path stale = r.target / frameName(k);
            if (!fs::is_regular_file(stale, ec) || !fs::remove(stale, ec)) break;
        }
    }
    result_.ok = true;
    result_.totalSeconds = std::chrono::duration<double>(Clock::now() - r.start).count();
    run_.reset();
}

// A failed or cancelled video: stop ffmpeg, remove its partial file, report `message`.
void FlythroughJob::stopVideo(const std::string& message) {
    run_->encoder.finish();
    std::error_code ec;
    fs::remove(run_->temporaryVideo, ec);
    result_.message = message;
}

RenderResult renderPath(const campath::CameraPath& path, const RenderOptions& options, const std::string& out,
                        const RenderProgress& progress) {
    FlythroughJob job;
    if (!job.start(path, options, out)) return job.result();
    while (job.step())
        if (progress && !progress(job.done(), job.total(), job.secondsLeft())) job.cancel();
    return job.result();
}

}  // namespace app

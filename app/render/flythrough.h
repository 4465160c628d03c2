#pragma once
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "campath/camera_path.h"
#include "render/offscreen_renderer.h"

namespace app {

// x264's presets, fastest first (`render --preset`); kDefaultVideoPreset is the default.
inline constexpr const char* kVideoPresets[] = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                                "medium",    "slow",      "slower",   "veryslow"};
// Chosen from measurement (README, Benchmarks; 300 demo frames at 1280x720): veryfast at crf 20
// has the SSIM of x264's default (medium, crf 23: 0.9944 against 0.9941) for 0.60x its encoder CPU
// time, in a file 1.33x larger.
inline constexpr const char* kDefaultVideoPreset = "veryfast";
inline constexpr int kDefaultVideoCrf = 20;

// Frames of the render, [first, end) of the path's frames (frameTimes); the default is all of them.
struct FrameRange {
    std::size_t first = 0;
    std::size_t end = static_cast<std::size_t>(-1);  // past the last frame wanted; -1: to the path's end
};

struct RenderOptions {
    double fps = 30.0;   // frames per second, finite and > 0
    int width = 1280;    // frame size in pixels, 1..kMaxRenderSize (even for video)
    int height = 720;
    RenderScene scene;   // the user's scene to draw; default: the test scene
    int pngLevel = 1;    // PNG compression, 0 (none) .. 12 (smallest; app/render/png_encoder.h)
    std::string preset = kDefaultVideoPreset;  // x264 preset, one of kVideoPresets (video with libx264)
    int crf = kDefaultVideoCrf;  // x264 constant rate factor, 0 (lossless) .. 51 (worst); lower is better
    FrameRange frames;   // which frames; numbered as in the whole render (frame_<k>.png)
};

// True when `preset` is one of kVideoPresets.
bool isVideoPreset(const std::string& preset);

// Largest frame side accepted (the GL implementation may allow less; renderPath then fails).
inline constexpr int kMaxRenderSize = 16384;

struct RenderResult {
    bool ok = false;
    bool cancelled = false;
    std::size_t frames = 0;       // frames rendered and written (of options.frames)
    double renderSeconds = 0.0;   // GL draw + read-back, all frames
    double encodeSeconds = 0.0;   // waiting for the PNG encoder threads, or piping to ffmpeg and its finish
    double totalSeconds = 0.0;    // wall time of the whole render (on success)
    std::string message;          // on failure: one line naming the file and what went wrong
};

// Called after each frame with (frames done, frames in all, estimated seconds left); return false
// to cancel. It runs on the calling thread with the caller's GL context current again (the
// renderer's own context is made current only while a frame is drawn).
using RenderProgress = std::function<bool(std::size_t done, std::size_t total, double secondsLeft)>;

// Why `options` cannot render `path` (to a video when `video`): a bad frame rate, size, PNG level,
// preset or crf, no keyframes, too many frames, a frame range outside the path's frames, an odd
// size for a video. Empty when they can. renderPath and FlythroughJob::start check it first.
std::string renderRefusal(const campath::CameraPath& path, const RenderOptions& options, bool video);

// True when `out` names a video file (ends with .mp4, .mkv or .mov, any case) rather than a folder.
bool isVideoOutput(const std::string& out);

// Renders the flythrough of options.scene (default the test scene, makeDemoScene, drawn by SceneRenderer exactly as the
// editor's viewport draws it when looking through the path camera, without the path overlay) at
// options.fps: frame k shows the camera at the k-th time of campath::frameTimes -- t = k / fps,
// plus a last frame at the path's end -- the poses `camera-editor sample` prints.
//
// options.frames picks frames [first, end) of those, numbered as in the whole render: a farm can
// render chunks of one path on many machines and get the frames a single render writes, byte for
// byte (the pose of frame k depends on k and fps only, drawing is deterministic).
//
// `out` is either a folder (created if missing) that receives frame_000000.png, frame_000001.png,
// ... (RGB, top row first; each written to a temporary name and renamed; when the range reaches the
// path's end, frame_NNNNNN.png files numbered right after the last frame, left by an earlier
// longer render, are removed; PNGs are encoded by libdeflate at options.pngLevel on a pool of one
// thread per core while the next frames are drawn, app/render/png_writer_pool.h), or a video
// file (isVideoOutput) encoded by ffmpeg from raw RGBA frames piped to it: H.264 (libx264) when
// ffmpeg has it, with options.preset and options.crf, else MPEG-4 Part 2, yuv420p, so width and
// height must be even. The video is
// written to a temporary file next to `out` and renamed at the end: a failed or cancelled render
// leaves no partial video (PNG frames already written stay).
//
// Drawing happens offscreen in a framebuffer object of a hidden GLFW window (GL 3.3 core), so it
// works under Xvfb. Preconditions: GLFW is initialised (glfwInit) and this is the thread that
// initialised it (the main thread). The caller's current GL context (if any) is current again when
// renderPath returns and while `progress` runs. SIGPIPE is ignored while frames are piped.
RenderResult renderPath(const campath::CameraPath& path, const RenderOptions& options, const std::string& out,
                        const RenderProgress& progress = {});

// The render of renderPath as a job its caller steps, one frame per step(), so an editor can run
// it from its main loop and keep drawing its window (a progress bar, Cancel) between frames;
// renderPath steps one to the end. Same output, thread and GL context rules as renderPath: the
// caller's context is current again after every call. Destroying an unfinished job cancels it.
class FlythroughJob {
public:
    FlythroughJob();
    FlythroughJob(const FlythroughJob&) = delete;
    FlythroughJob& operator=(const FlythroughJob&) = delete;
    ~FlythroughJob();

    // Check the options and prepare the output for rendering a copy of `path` to `out` (see
    // renderPath). False, with result().message, when the render cannot be done; nothing is drawn
    // yet (the first step opens the offscreen renderer and ffmpeg).
    bool start(const campath::CameraPath& path, const RenderOptions& options, const std::string& out);
    // Draw and write the next frame; after the last frame, finish the output (wait for the PNG
    // encoders, or close ffmpeg and rename the video). True while the job runs: call it again.
    bool step();
    // Stop now: PNG frames written so far stay, a video is not written; result().cancelled.
    void cancel();

    // Started and not yet finished, failed or cancelled.
    bool running() const { return run_ != nullptr; }
    // Frames rendered and written, and frames in all (known after start).
    std::size_t done() const { return result_.frames; }
    std::size_t total() const { return total_; }
    // Estimated wall time of the frames left (seconds, >= 0; 0 before the first frame).
    double secondsLeft() const { return secondsLeft_; }
    // How it went: final once running() is false.
    const RenderResult& result() const { return result_; }

private:
    struct Run;  // the output, renderer, encoders of a running render
    bool open();
    bool renderFrame();
    void finish();
    void stopVideo(const std::string& message);

    std::unique_ptr<Run> run_;
    RenderResult result_;
    std::size_t total_ = 0;
    double secondsLeft_ = 0.0;
};


}  // namespace app

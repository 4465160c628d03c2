#pragma once
#include <optional>
#include <string>
#include <vector>

#include "model/bench_edit.h"

namespace app {

// How the editor was started: camera-editor [--scene MODEL] [--screenshot OUT.png] [--frames N]
// [--bench-frames N [--bench-edit velocity|gizmo]] [--full-detail] [--overview] [--splats-as-points] [--look-through [--time T]] [FILE].
struct EditorOptions {
    // Scene to open; empty starts with a new, untitled document.
    std::string file;
    // --scene MODEL: show this model instead of the document's scene (placed by the document's
    // up axis, scale and translate when it names a scene); empty: the document's.
    std::string scenePath;
    // Non-empty: render `frames` frames, write the window to this PNG and exit.
    std::string screenshotPath;
    // Frames rendered before the screenshot (>= 1).
    int frames = 3;
    // > 0: render this many frames, print the median and 95th-percentile frame time, exit.
    int benchFrames = 0;
    // What a benchmark run edits in every frame (model/bench_edit.h); needs benchFrames > 0.
    BenchEdit benchEdit = BenchEdit::None;
    // --full-detail: draw the scene at full detail while the camera moves too (no simplified version;
    // for comparing benchmarks). Screenshots always draw full detail.
    bool fullDetail = false;
    // Start with the free camera framing the whole path instead of at the current keyframe.
    bool overview = false;
    // --splats-as-points: start with View > Splats as points (screenshot runs, which read no
    // config; the editor otherwise takes it from editor.ini).
    bool splatsAsPoints = false;
    // Start looking through the path camera with the path overlay hidden (View > Keyframes,
    // Look-at lines, Path, Tangent handles, Path camera off): the viewport then shows what
    // `camera-editor render` draws for t = time. A screenshot run also prints
    // "viewport X Y W H" (the 3D view's rectangle in window pixels, origin top left) on stdout.
    bool lookThrough = false;
    // Playback time to start at (seconds, >= 0; clamped to the path's duration).
    double time = 0.0;
    // Seconds between recovery copies of unsaved changes (> 0; tests use short intervals).
    double autosaveSeconds = 30.0;
    // Screenshot and benchmark runs: fixed 1280x720 window, no vsync, config neither read nor written.
    bool automated() const { return !screenshotPath.empty() || benchFrames > 0; }
};

// Parses the editor's arguments (argv without the program name). On bad usage returns nullopt
// and writes a one-line reason to `error`.
std::optional<EditorOptions> parseEditorOptions(const std::vector<std::string>& args, std::string& error);

}  // namespace app

#pragma once
#include <vector>

#include <nlohmann/json.hpp>

#include "campath/camera_path.h"
#include "campath/frame_sampling.h"

namespace campath {

// Output size and frame rate of an export.
struct RenderSettings {
    double fps = 30.0;
    int width = 1920;
    int height = 1080;
};

// The frames of a nerfstudio camera_path[], timed as the viewer's own writer times them
// (nerfstudio/viewer/render_panel.py, the Render button): N = floor(duration * fps) frames at
// t_i = i * duration / N, i = 0 .. N - 1 (the end pose t = duration is not a frame), so that
// `ns-render camera-path`, which plays len(camera_path) / seconds frames per second with
// "seconds" = duration, shows frame i at exactly t_i and the video lasts exactly the path's
// duration (N / duration fps: `fps` when duration * fps is whole, else slightly more).
// A path shorter than one frame (or a still camera): one frame at t = 0, "seconds" 1 / fps.
// Empty for an empty path. Precondition: fps finite and > 0, estimatedFrameCount set.
std::vector<FrameSample> nerfstudioFrames(const CameraPath& path, double fps);
// "seconds" of that convention: the duration, or 1 / fps for a one-frame path.
double nerfstudioSeconds(const CameraPath& path, double fps);

// A nerfstudio camera path (the camera_path.json that `ns-render camera-path` reads and the
// viewer's Render tab loads and saves), for `frames` = nerfstudioFrames(path, settings.fps):
// - what the renderer reads (nerfstudio/cameras/camera_paths.py get_path_from_json,
//   scripts/render.py): "camera_type" "perspective", "render_width", "render_height",
//   "seconds" (nerfstudioSeconds), and "camera_path"[] with per frame "camera_to_world" (the
//   4x4 camera-to-world matrix flattened row by row; the camera looks down -Z with +Y up), "fov"
//   (vertical, degrees) and "aspect" (width / height).
// - what the viewer writes besides (render_panel.py): "fps", "is_cycle" (settings.closed),
//   "smoothness_value" (the catmullRom tension clamped to the viewer's [0, 1], else 0),
//   "default_fov", "default_transition_sec", and "keyframes"[], one per keyframe with "matrix"
//   (its camera-to-world matrix, row by row), "fov", "aspect", "override_transition_enabled"
//   true and "override_transition_sec" (the time from the previous key to this one; key 0 holds
//   the closing segment of a closed path), so the viewer's timeline has our keyframe times.
//   The viewer's Load Path turns a key's fov override on only when its fov differs from
//   "default_fov" by more than 1e-3 (and its Default FOV slider starts at 75, not the file's
//   value), so "default_fov" is chosen to differ from every key's fov: each key keeps its fov.
// The extra key "camera_editor" records the path's own duration.
nlohmann::json nerfstudioCameraPath(const CameraPath& path, const std::vector<FrameSample>& frames,
                                    const RenderSettings& settings);

// A "default_fov" that differs from every fov in `fovs` by more than 1e-2 degrees: 75 (the
// viewer's own default) when it does, else one more than the largest (at most 175), else one less
// than the smallest.
double distinctDefaultFov(std::vector<double> fovs);

// A 4x4 matrix as nerfstudio stores it: 16 numbers, row by row.
std::vector<double> rowMajor(const glm::dmat4& m);

}  // namespace campath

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

// A nerfstudio camera path (the camera_path.json that `ns-render camera-path` reads and the
// viewer's Render tab loads and saves), for `frames` = sampleFrames(path, settings.fps):
// - what the renderer reads (nerfstudio/cameras/camera_paths.py get_path_from_json,
//   scripts/render.py): "camera_type" "perspective", "render_width", "render_height",
//   "seconds", and "camera_path"[] with per frame "camera_to_world" (the 4x4 camera-to-world
//   matrix flattened row by row; the camera looks down -Z with +Y up), "fov" (vertical,
//   degrees) and "aspect" (width / height). The renderer plays the video at
//   len(camera_path) / seconds, so "seconds" is frames / fps (not the path's duration): the
//   video then runs at exactly `fps`, and a one-frame still path does not divide by zero.
// - what the viewer writes besides (nerfstudio/viewer/render_panel.py _write_json): "fps",
//   "is_cycle" false, "smoothness_value", "default_fov", "default_transition_sec", and
//   "keyframes"[], one per keyframe with "matrix" (its camera-to-world matrix, flattened row by
//   row like camera_to_world -- the viewer reshapes it with numpy), "fov", "aspect",
//   "override_transition_enabled" and "override_transition_sec" (the time from the previous
//   key to this one, so the viewer's timeline has our keyframe times).
// The extra key "camera_editor" records the path's own duration.
nlohmann::json nerfstudioCameraPath(const CameraPath& path, const std::vector<FrameSample>& frames,
                                    const RenderSettings& settings);

// A 4x4 matrix as nerfstudio stores it: 16 numbers, row by row.
std::vector<double> rowMajor(const glm::dmat4& m);

}  // namespace campath

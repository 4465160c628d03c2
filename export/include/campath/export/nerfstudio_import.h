#pragma once
#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

#include "campath/diagnostic.h"
#include "campath/document.h"
#include "campath/export/keyframe_fit.h"

namespace campath {

// Most nerfstudio keyframes[] imported: the viewer's own paths have tens.
inline constexpr std::size_t kMaxNerfstudioKeyframes = 10'000;

// The editor's keys from the viewer's keyframes[] (nerfstudio/viewer/render_panel.py): one key per
// entry at the position of its row-major camera-to-world `matrix` (a rigid transform, the camera
// looking down -Z with +Y up), looking along -Z (look-at 1 unit ahead), roll from the matrix's up,
// `fov`; catmullRom tangents, tension = `smoothness_value` (the viewer's Kochanek-Bartels tension)
// with tangentLength |P_i+1 - P_i-1| / 2; the segment into key i pinned to its
// `override_transition_sec` when `override_transition_enabled`, else `default_transition_sec`
// (key 0's is the closing segment of a cycle); `closed` from `is_cycle`. Errors placed as
// "keyframes[4].matrix". Precondition: root is an object with a "keyframes" array.
Diagnostics readNerfstudioKeyframes(const nlohmann::json& root, Document& out);

// The baked poses of camera_path[] ("camera_to_world", "fov"), timed as the viewer writes them:
// frame i of N at t = i * seconds / N. Errors placed as "camera_path[3].camera_to_world".
Diagnostics readNerfstudioFrames(const nlohmann::json& root, std::vector<PoseSample>& out);

// Camera frame of a 4x4 camera-to-world matrix given as 16 row-major numbers (looking down -Z):
// false when it is not a rigid transform (columns unit and perpendicular within 1e-6,
// determinant +1, last row 0 0 0 1).
bool poseFromRowMajor(const double m[16], PoseSample& out);

}  // namespace campath

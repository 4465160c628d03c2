#pragma once
#include <string>

#include <glm/vec3.hpp>

#include "campath/camera_path.h"

namespace campath {

// Euler angles (degrees) of a rotation in Blender's "XYZ" order, the default of the "Import-Export:
// Nuke (.chan)" add-on: R = Rz(z) * Ry(y) * Rx(x) (X applied first, all about world axes), as
// mathutils.Euler((x, y, z), 'XYZ').to_matrix(). The rotation is the camera's: local -Z forward,
// +Y up (cameraToWorld). y in [-90, 90]; at y = +-90 (gimbal lock) z is 0.
glm::dvec3 eulerXyzDegrees(const CameraFrame& frame);

// The first frame number of a .chan file (Blender's and Nuke's default frame range starts at 1).
inline constexpr long kChanFirstFrame = 1;

// A Nuke .chan file of `path` at `fps` (finite, > 0): one line per frame
// "FRAME TX TY TZ RX RY RZ FOV" separated by spaces, FRAME = kChanFirstFrame + k for the frames
// t = k / fps, k = 0 .. floor(duration * fps) (whole frames only: .chan has no time column, so
// no off-grid last frame), translation in scene units (Y up, as Nuke; the add-on's default
// "Make Z up" turns it into Blender's Z up), rotation eulerXyzDegrees unwrapped to be continuous,
// vertical fov in degrees; numbers with 17 significant digits. Empty for an empty path.
// Precondition: estimatedFrameCount(path, fps) is set.
std::string chanText(const CameraPath& path, double fps);

}  // namespace campath

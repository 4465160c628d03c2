#pragma once
#include <string>
#include <vector>

#include "campath/frame_sampling.h"

namespace campath {

// The glTF camera of an export.
struct GltfCameraSettings {
    double aspectRatio = 16.0 / 9.0;  // width / height of the render
    double znear = 0.05;
    double zfar = 1000.0;
};

// The JSON pointer KHR_animation_pointer animates when the fov changes along the path.
inline constexpr const char* kYfovPointer = "/cameras/0/perspective/yfov";

// A glTF 2.0 asset (built with tinygltf) of `frames` (campath::sampleFrames): one perspective
// camera on node 0 ("Camera", posed at the first frame), and one animation "CameraPath" with
// LINEAR translation and rotation samplers baked per frame (the glTF camera looks down its local
// -Z with +Y up: rotation = the matrix with columns right, up, -forward; unit, sign-continuous
// quaternions). When the fov is not constant, a third channel animates yfov (radians) through
// KHR_animation_pointer, listed in extensionsUsed only. Frames whose time, in float, does not
// increase (a last frame a few nanoseconds after the previous) are merged, keeping the later.
// No frames (an empty path): the camera without an animation.
// Returns the bytes of a .glb when `binary`, else .gltf JSON text with the buffer embedded as a
// base64 data URI.
std::string gltfBytes(const std::vector<campath::FrameSample>& frames, const GltfCameraSettings& camera, bool binary);

// True when `path` ends with ".glb" (any case): the binary container.
bool isGlbPath(const std::string& path);

}  // namespace campath

#pragma once
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "campath/camera_frame.h"
#include "campath/camera_path.h"

namespace campath {

// Most frames an export bakes (e.g. 10 hours at 240 fps is 8.6 million): beyond it the output
// would not fit in memory, so callers refuse before sampling.
inline constexpr std::size_t kMaxExportFrames = 10'000'000;

// The frame times of a path at `fps` frames per second: t = k / fps for k = 0, 1, ... while
// t <= duration, then t = duration if it is not already the last one -- the rule of
// `camera-editor sample`, `export` and `render` (this is the one place it is written down).
// Empty for a path without keyframes; {0} for a still camera.
// Precondition: fps finite and > 0, and estimatedFrameCount(...) <= kMaxExportFrames.
std::vector<double> frameTimes(const CameraPath& path, double fps);
// floor(duration * fps) + 2, an upper bound of frameTimes(path, fps).size() that is cheap to
// compute before sampling; nullopt when it is not finite or exceeds kMaxExportFrames.
std::optional<std::size_t> estimatedFrameCount(const CameraPath& path, double fps);

// Called with (frame index k, its time t) for each time of frameTimes, in order; return false to stop.
using FrameTimeVisitor = std::function<bool(std::size_t index, double time)>;
// Visits the times of frameTimes(path, fps) one by one without storing them (streaming output).
// Returns false when `visit` stopped early. Same precondition as frameTimes.
bool forEachFrameTime(const CameraPath& path, double fps, const FrameTimeVisitor& visit);

// One baked frame: the time and the camera's pose from CameraPath::evaluate.
struct FrameSample {
    double time = 0.0;
    CameraPose pose;
};
// Called while sampling with (frames done, frames in all), every 256 frames and at the end;
// return false to cancel.
using SampleProgress = std::function<bool(std::size_t done, std::size_t total)>;
// evaluate() at every time of frameTimes(path, fps).
std::vector<FrameSample> sampleFrames(const CameraPath& path, double fps);
// The same with a progress callback; nullopt when `progress` cancelled.
std::optional<std::vector<FrameSample>> sampleFrames(const CameraPath& path, double fps,
                                                     const SampleProgress& progress);

// The camera-to-world matrix of a camera that looks down its local -Z with +Y up (OpenGL, glTF,
// nerfstudio): columns right, up, -forward and position (glm is column-major: m[c][r]).
glm::dmat4 cameraToWorld(const CameraFrame& frame, const glm::dvec3& position);

// The unit rotation of that matrix, the rotation taking local (X, Y, -Z) to (right, up, forward).
glm::dquat cameraRotation(const CameraFrame& frame);

// cameraRotation of every frame, the sign of each quaternion chosen so that consecutive ones
// have a non-negative dot product (q and -q are the same rotation; a linear or spherical
// interpolation between neighbours then takes the short way). The first has w >= 0.
std::vector<glm::dquat> continuousRotations(const std::vector<FrameSample>& frames);

}  // namespace campath

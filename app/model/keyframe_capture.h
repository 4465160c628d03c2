#pragma once
#include <optional>

#include <glm/vec3.hpp>

#include "campath/keyframe.h"

namespace app {

// Velocity and tangent length of a captured keyframe when there is no current keyframe to copy.
inline constexpr double kFirstKeyVelocity = 2.0;
inline constexpr double kFirstKeyTangentLength = 5.0;
// Look distance used when nothing is hit and there is no current keyframe (scene units).
inline constexpr double kDefaultLookDistance = 10.0;

// A capture this close to a key's pose is that key again (Ctrl+N right after opening would
// otherwise duplicate key 1 and make a zero-length segment): positions within
// kSamePosePosition scene units and view directions within kSamePoseDegrees.
inline constexpr double kSamePosePosition = 1e-3;
inline constexpr double kSamePoseDegrees = 0.5;

// True when a camera at `eye` looking along unit `forward` has `key`'s pose within the tolerances
// above. A key whose look-at equals its position has no view direction: only the position counts.
bool hasSamePose(const campath::Keyframe& key, const glm::dvec3& eye, const glm::dvec3& forward);

// The keyframe Ctrl+N inserts (and Ctrl+U's position/lookAt): position = eye; lookAt = eye +
// forward * focus distance, where the focus distance is `hitDistance` (distance to the scene point
// at the screen centre) when given and > 0, else the current key's look distance (when > 0), else
// kDefaultLookDistance. Velocity, tangent length, fov and roll are copied from `current`; without
// one velocity 2 and tangent length 5. `forward` must be unit.
campath::Keyframe captureKeyframe(const glm::dvec3& eye, const glm::dvec3& forward,
                                  std::optional<double> hitDistance, const campath::Keyframe* current);

}  // namespace app

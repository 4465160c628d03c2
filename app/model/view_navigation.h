#pragma once
#include <optional>

#include <glm/vec3.hpp>

#include "model/fly_camera.h"

namespace app {

// Mouse navigation of the free camera that is more than a turn: the wheel's dolly and the orbit's
// pivot. Pure math (the viewport casts the rays).

// A hit farther than this (scene units) counts as "nothing near under the cursor".
inline constexpr double kNearHitDistance = 200.0;
// Fraction of the distance to the point under the cursor one wheel step moves (Blender's habit).
inline constexpr double kDollyFraction = 0.2;

// The orbit's pivot for a press at the pixel whose unit ray from `eye` is `ray`: the scene point
// it hits when one is within kNearHitDistance; else the current key's look-at point when there is
// a key (`currentLookAt`); else the point 10 units along the ray.
glm::dvec3 orbitPivot(const glm::dvec3& eye, const glm::dvec3& ray, std::optional<double> hit,
                      std::optional<glm::dvec3> currentLookAt);

// Wheel dolly by `steps` notches (positive: towards) along the unit `ray` through the cursor:
// each notch moves kDollyFraction of the distance to the hit point when one is within
// kNearHitDistance (never reaching it), else `camera.speed` * 0.5 units. The view direction and
// the fly speed stay.
void dollyCamera(FlyCamera& camera, const glm::dvec3& ray, std::optional<double> hit, double steps);

}  // namespace app

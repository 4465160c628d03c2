#pragma once
#include <optional>

#include <glm/glm.hpp>

#include "scene/scene_model.h"

namespace app {

// Distance t >= 0 along the world ray origin + t * direction (direction need not be unit; t is in
// its units) to the first triangle of `model` placed by `placement` (file -> world, see
// placementMatrix), or to the nearest point of its point cloud that lies within `pointRadius`
// radians of the ray (points have no surface: the cone stands for their drawn size). nullopt when
// nothing is hit, when the direction is zero or not finite. A CPU ray cast over every triangle and
// point: O(triangles + points), a few ms for a million; for clicks and key presses, not per frame.
std::optional<double> castRay(const SceneModel& model, const glm::dmat4& placement, const glm::dvec3& origin,
                              const glm::dvec3& direction, double pointRadius = 0.004);

// The world box of `bounds` (file coordinates) placed by `placement`: the box around its 8 placed
// corners. Empty stays empty.
SceneBounds placeBounds(const SceneBounds& bounds, const glm::dmat4& placement);

}  // namespace app

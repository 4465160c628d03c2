#pragma once
#include <glm/glm.hpp>

#include "scene/scene_load.h"

namespace app {

// The matrix that places file coordinates in the editor's world per `options`:
// translate * scale * up-axis turn. Options must be valid (validSceneLoadOptions).
glm::dmat4 placementMatrix(const SceneLoadOptions& options);

// True when the placement is the identity (file axes and units kept: no pass over the points).
bool isIdentityPlacement(const SceneLoadOptions& options);

// Places `points` in the world by `placement` and returns their bounds (after placing).
SceneBounds placePoints(ScenePoints& points, const glm::dmat4& placement);

}  // namespace app

namespace app {

// Places the Gaussians of splats by `placement` (translate * uniform scale * rotation, as
// placementMatrix makes): scales times the uniform scale, rotations turned by the rotation, and
// shFrame set to its inverse (the SH stay in the file's axes). Positions go through placePoints.
void placeSplats(SceneSplats& splats, const glm::dmat4& placement);

}  // namespace app

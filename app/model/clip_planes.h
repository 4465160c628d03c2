#pragma once
#include <glm/vec3.hpp>

#include "campath/keyframe_list.h"
#include "model/ground_plane.h"
#include "scene/scene_model.h"

namespace app {

// Near and far clip planes of a perspective view (scene units, 0 < nearPlane < farPlane).
struct ClipPlanes {
    double nearPlane = 0.05;
    double farPlane = 2000.0;
};

// Far/near ratio used when the eye is inside the scene's box (24-bit depth keeps coplanar surfaces
// apart up to about this ratio).
inline constexpr double kMaxDepthRatio = 1e4;

// The planes that keep everything in `world` (the scene and its ground, world coordinates) visible
// from `eye`: far just beyond the box's farthest corner; near just before its nearest point, but no
// less than far / kMaxDepthRatio (when the eye is inside or close to the box). So a scene in km and
// one in mm both draw without clipping or z-fighting. An empty `world` or a non-finite eye: the
// defaults (0.05, 2000).
ClipPlanes clipPlanesFor(const glm::dvec3& eye, const SceneBounds& world);

// What the planes must keep in view of a user's scene: its world bounds `scene` (may be empty), its
// ground square and the keys' positions and look-at points (the editor and `render` alike).
SceneBounds viewWorld(const SceneBounds& scene, const GroundPlane& ground, const campath::KeyframeList& keys);

}  // namespace app

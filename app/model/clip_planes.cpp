#include "model/clip_planes.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace app {

ClipPlanes clipPlanesFor(const glm::dvec3& eye, const SceneBounds& world) {
    if (world.empty() || !std::isfinite(eye.x) || !std::isfinite(eye.y) || !std::isfinite(eye.z)) return {};
    // Farthest corner: per axis the farther of min and max.
    const glm::dvec3 far = glm::max(glm::abs(world.min - eye), glm::abs(world.max - eye));
    // Nearest point of the box (0 inside).
    const glm::dvec3 near = glm::max(glm::dvec3(0.0), glm::max(world.min - eye, eye - world.max));
    const double farthest = glm::length(far);
    const double nearest = glm::length(near);
    if (!(farthest > 0.0) || !std::isfinite(farthest)) return {};
    ClipPlanes p;
    p.farPlane = farthest * 1.05;
    p.nearPlane = std::max(nearest * 0.9, p.farPlane / kMaxDepthRatio);
    return p;
}

SceneBounds viewWorld(const SceneBounds& scene, const GroundPlane& g, const campath::KeyframeList& keys) {
    SceneBounds world = scene;
    world.add(glm::dvec3(-g.halfSize, g.y, -g.halfSize));
    world.add(glm::dvec3(g.halfSize, g.y, g.halfSize));
    for (const campath::Keyframe& k : keys.keys()) {
        world.add(k.position);
        world.add(k.lookAt);
    }
    return world;
}

}  // namespace app

#pragma once
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

namespace app {

// One solid object of the test scene: an axis-aligned box (scene units) with a base colour.
struct SceneBox {
    glm::dvec3 min{0.0};
    glm::dvec3 max{1.0};
    glm::vec3 colour{0.7f, 0.7f, 0.7f};  // linear RGB in [0, 1]
};

// The fixed test scene the paths fly through: a ground plane y = 0 over
// [-groundHalfSize, groundHalfSize] in x and z, and boxes standing on it (buildings, pillars, an
// arch made of two legs and a lintel around the origin).
struct DemoScene {
    double groundHalfSize = 30.0;
    std::vector<SceneBox> boxes;
};

// The scene of this editor (same every run).
DemoScene makeDemoScene();

// Distance t >= 0 along the ray origin + t * direction (direction need not be unit; t is in its
// units) to the first hit with a box or the ground square, or nullopt when nothing is hit.
// A ray starting inside a box hits that box's far side.
std::optional<double> castRay(const DemoScene& scene, const glm::dvec3& origin, const glm::dvec3& direction);

}  // namespace app

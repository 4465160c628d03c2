#include "scene/scene_placement.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace app {

glm::dmat4 placementMatrix(const SceneLoadOptions& options) {
    glm::dmat4 up(1.0);
    if (options.upAxis == SceneUpAxis::Z) {
        // Columns: file x -> world x, file y -> world -z, file z -> world y.
        up = glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 0, -1, 0), glm::dvec4(0, 1, 0, 0), glm::dvec4(0, 0, 0, 1));
    }
    return glm::translate(glm::dmat4(1.0), options.translate) * glm::scale(glm::dmat4(1.0), glm::dvec3(options.scale)) * up;
}

bool isIdentityPlacement(const SceneLoadOptions& options) {
    return options.upAxis == SceneUpAxis::Y && options.scale == 1.0 && options.translate == glm::dvec3(0.0);
}

SceneBounds placePoints(ScenePoints& points, const glm::dmat4& placement) {
    SceneBounds b;
    if (points.positions.empty()) return b;
    const glm::mat4 m(placement);
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (glm::vec3& p : points.positions) {
        p = glm::vec3(m * glm::vec4(p, 1.0f));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    b.add(glm::dvec3(lo));
    b.add(glm::dvec3(hi));
    return b;
}

void placeSplats(SceneSplats& splats, const glm::dmat4& placement) {
    const glm::dmat3 linear(placement);
    const double det = glm::determinant(linear);
    if (splats.count() == 0 || !(det > 0.0)) return;
    const double s = std::cbrt(det);
    const glm::dmat3 rotation = linear / s;
    const glm::quat turn = glm::quat_cast(glm::mat3(rotation));
    for (glm::vec3& v : splats.scales) v *= static_cast<float>(s);
    for (glm::quat& q : splats.rotations) q = glm::normalize(turn * q);
    splats.shFrame = glm::mat3(glm::transpose(rotation)) * splats.shFrame;
}

}  // namespace app

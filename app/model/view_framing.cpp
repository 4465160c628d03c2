#include "model/view_framing.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "campath/tangents.h"

namespace app {

void frameWholePath(EditorState& s) {
    const auto& keys = s.document.keyframes.keys();
    glm::dvec3 lo(-20.0, 0.0, -20.0), hi(20.0, 8.0, 20.0);
    // The user's scene when it is shown and loaded (else the test scene's area), and the path.
    const SceneBounds scene = userSceneBounds(s);
    if (!scene.empty()) {
        lo = scene.min;
        hi = scene.max;
    }
    if (!keys.empty()) {
        if (scene.empty()) lo = hi = keys[0].position;
        for (const campath::Keyframe& k : keys) {
            lo = glm::min(lo, glm::min(k.position, k.lookAt));
            hi = glm::max(hi, glm::max(k.position, k.lookAt));
        }
    }
    const glm::dvec3 centre = 0.5 * (lo + hi);
    const double radius = std::max(scene.empty() ? 5.0 : 1e-3, 0.5 * glm::length(hi - lo));
    const double distance = radius / std::tan(s.camera.fovDegrees * 0.5 * 3.14159265358979323846 / 180.0) * 0.9;
    const glm::dvec3 direction = glm::normalize(glm::dvec3(0.35, -0.55, -0.76));  // from behind, above
    s.camera.position = centre - direction * distance;
    lookAlong(s.camera, direction);
    // The fly speed stays the user's (the toolbar and Shift+wheel set it).
}

glm::dvec3 keyframeCentre(const EditorState& s) {
    glm::dvec3 centre(0.0);
    const auto& keys = s.document.keyframes.keys();
    for (const campath::Keyframe& k : keys) centre += k.position / static_cast<double>(keys.size());
    return centre;
}

void orbitAroundPath(EditorState& s, const glm::dvec3& centre, double degrees) {
    // Pivot: the point of the view ray nearest to the centre, so the view keeps its aim.
    const glm::dvec3 forward = cameraForward(s.camera);
    const glm::dvec3 pivot = s.camera.position + forward * std::max(1.0, glm::dot(centre - s.camera.position, forward));
    orbitCamera(s.camera, pivot, degrees, 0.0);
}

void viewFromCurrentKeyframe(EditorState& s) {
    const campath::KeyframeList& keys = s.document.keyframes;
    if (keys.empty()) return;
    const std::size_t i = keys.current();
    s.camera.position = keys[i].position;
    lookAlong(s.camera, campath::viewDirection(keys.keys(), i));
}

}  // namespace app

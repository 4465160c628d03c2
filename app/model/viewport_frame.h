#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace app {

// The 3D view of the current frame: where the viewport is and how it projects. Written by the
// viewport panel while the GUI is built, read by the 3D renderer after it.
struct ViewportFrame {
    // Viewport rectangle in window coordinates (pixels, origin top-left).
    glm::vec2 origin{0.0f};
    glm::vec2 size{1.0f};
    // Eye of this frame (free or path camera).
    glm::dvec3 eye{0.0};
    glm::dvec3 forward{0.0, 0.0, -1.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    double fovDegrees = 60.0;
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    // projection * view.
    glm::mat4 viewProjection{1.0f};
    // False while the viewport has no area (nothing is drawn).
    bool visible = false;
    // The mouse is over the 3D view or its window has the focus (last frame): letter keys (view
    // toggles, W/A/S/D) act only then.
    bool hasKeyboard = false;
};

}  // namespace app

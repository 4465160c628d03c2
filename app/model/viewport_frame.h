#pragma once
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace app {

// The 3D view of the current frame: where the viewport is and how it projects. Written by the
// viewport panel while the GUI is built, read by the 3D renderer after it.
struct ViewportFrame {
    // Rectangle of the 3D image in window coordinates (pixels, origin top-left): the viewport
    // window's content region.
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
    // False while the viewport has no area or its window is closed or hidden (nothing is drawn).
    bool visible = false;
    // The mouse is over the 3D view or its window has the focus (last frame): letter keys (view
    // toggles, W/A/S/D) act only then.
    bool hasKeyboard = false;
    // GL name of the framebuffer the 3D view is drawn into (gfx/viewport_renderer; 0: none yet).
    // The viewport window copies it to the screen; the model only passes the number on.
    std::uint32_t framebuffer = 0;
};

}  // namespace app

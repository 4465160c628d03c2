#pragma once
#include <functional>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace app {

// A rectangle of the window's framebuffer in GL pixels (origin bottom left); empty when width or
// height <= 0.
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
};

// Draws the 3D view into the bound framebuffer at `view` (the whole image), touching only the
// pixels inside `clip`; the depth and stencil of `view` are the frame's clear values.
using DrawView = std::function<void(const PixelRect& view, const PixelRect& clip)>;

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
    // Draws the 3D view straight into the window's framebuffer (gfx/viewport_renderer, set by
    // main; empty: none). Called by the viewport window's draw callback while the GUI is drawn,
    // so the windows over the viewport stay over it; the model only passes it on.
    DrawView draw;
};

}  // namespace app

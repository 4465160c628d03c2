#pragma once
#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "model/viewport_frame.h"

namespace app {

// Where a world point appears in the viewport: a window pixel (origin top-left, x right, y down,
// pixel centres at half-integers as ImGui's mouse reports them), the distance from the eye along
// the view direction (scene units, > 0) and the depth-buffer value GL writes for it with this
// frame's projection (glm::perspective: NDC z in [-1, 1], glDepthRange 0..1, so 0 at the near
// plane and 1 at the far one; a normal, not reversed, depth buffer as gfx/ draws with GL_LESS).
struct ScreenPoint {
    glm::dvec2 pixel{0.0};
    double viewDistance = 0.0;
    double depth = 0.0;
};

// Unit direction from v.eye through window pixel `pixel` (from v.forward, v.up, v.fovDegrees and
// the viewport's aspect; pixels outside the viewport give rays outside the view, still finite).
// v.size must be >= 1 on both axes (ViewportFrame keeps it so).
glm::dvec3 pixelRay(const ViewportFrame& v, glm::dvec2 pixel);

// The point at `distance` (scene units along the ray, >= 0) through `pixel`: v.eye + distance *
// pixelRay(v, pixel). std::nullopt for a negative or non-finite distance.
std::optional<glm::dvec3> pixelPoint(const ViewportFrame& v, glm::dvec2 pixel, double distance);

// World point -> its ScreenPoint through v.viewProjection; std::nullopt when it is not in front
// of the eye (at or behind the eye plane, clip w <= 0) or not finite. Points outside the frustum
// (beyond the far plane, off the sides) still project (depth > 1 or pixels off the viewport).
std::optional<ScreenPoint> worldToScreen(const ViewportFrame& v, const glm::dvec3& world);

// ScreenPoint (pixel and depth-buffer value) -> world point through the inverse of
// v.viewProjection: the inverse of worldToScreen. std::nullopt for depth outside [0, 1) (1 is the
// cleared far plane: the sky, no surface), a non-finite input or a singular matrix.
std::optional<glm::dvec3> screenToWorld(const ViewportFrame& v, glm::dvec2 pixel, double depth);

}  // namespace app

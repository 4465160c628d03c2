#include "model/screen_projection.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

namespace app {
namespace {

bool finite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Normalized device x, y in [-1, 1] of a window pixel (y up).
glm::dvec2 toNdc(const ViewportFrame& v, glm::dvec2 pixel) {
    return {(pixel.x - v.origin.x) / v.size.x * 2.0 - 1.0, 1.0 - (pixel.y - v.origin.y) / v.size.y * 2.0};
}

}  // namespace

glm::dvec3 pixelRay(const ViewportFrame& v, glm::dvec2 pixel) {
    const glm::dvec2 ndc = toNdc(v, pixel);
    const double tanHalf = std::tan(v.fovDegrees * 0.5 * std::numbers::pi / 180.0);
    const double aspect = v.size.x / std::max(1.0f, v.size.y);
    const glm::dvec3 right = glm::normalize(glm::cross(v.forward, v.up));
    return glm::normalize(v.forward + right * (ndc.x * tanHalf * aspect) + v.up * (ndc.y * tanHalf));
}

std::optional<glm::dvec3> pixelPoint(const ViewportFrame& v, glm::dvec2 pixel, double distance) {
    if (!std::isfinite(distance) || distance < 0.0) return std::nullopt;
    const glm::dvec3 p = v.eye + distance * pixelRay(v, pixel);
    if (!finite(p)) return std::nullopt;
    return p;
}

std::optional<ScreenPoint> worldToScreen(const ViewportFrame& v, const glm::dvec3& world) {
    if (!finite(world)) return std::nullopt;
    const glm::dvec4 c = glm::dmat4(v.viewProjection) * glm::dvec4(world, 1.0);
    if (!(c.w > 0.0)) return std::nullopt;
    const glm::dvec3 ndc = glm::dvec3(c) / c.w;
    ScreenPoint out;
    out.pixel = {v.origin.x + (ndc.x * 0.5 + 0.5) * v.size.x, v.origin.y + (0.5 - ndc.y * 0.5) * v.size.y};
    out.viewDistance = glm::dot(world - v.eye, v.forward);
    out.depth = ndc.z * 0.5 + 0.5;
    return out;
}

std::optional<glm::dvec3> screenToWorld(const ViewportFrame& v, glm::dvec2 pixel, double depth) {
    if (!(depth >= 0.0 && depth < 1.0) || !std::isfinite(pixel.x) || !std::isfinite(pixel.y)) return std::nullopt;
    const glm::dmat4 m(v.viewProjection);
    const double det = glm::determinant(m);
    if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return std::nullopt;
    const glm::dvec2 ndc = toNdc(v, pixel);
    const glm::dvec4 h = glm::inverse(m) * glm::dvec4(ndc, depth * 2.0 - 1.0, 1.0);
    if (!(std::abs(h.w) > 0.0)) return std::nullopt;
    const glm::dvec3 p = glm::dvec3(h) / h.w;
    if (!finite(p)) return std::nullopt;
    return p;
}

}  // namespace app

#include "scene/scene_raycast.h"

#include <cmath>
#include <limits>

namespace app {
namespace {

// Moeller-Trumbore in file coordinates (float data, double arithmetic); returns t or a negative value.
double hitTriangle(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& a, const glm::dvec3& b,
                   const glm::dvec3& c) {
    const glm::dvec3 e1 = b - a, e2 = c - a;
    const glm::dvec3 p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-30) return -1.0;
    const double inv = 1.0 / det;
    const glm::dvec3 s = o - a;
    const double u = glm::dot(s, p) * inv;
    if (u < 0.0 || u > 1.0) return -1.0;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(d, q) * inv;
    if (v < 0.0 || u + v > 1.0) return -1.0;
    return glm::dot(e2, q) * inv;
}

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

std::optional<double> castRay(const SceneModel& model, const glm::dmat4& placement, const glm::dvec3& origin,
                              const glm::dvec3& direction, double pointRadius) {
    if (!finite(origin) || !finite(direction) || glm::dot(direction, direction) == 0.0) return std::nullopt;
    // The ray in file coordinates: t keeps its meaning (an affine map preserves the parameter).
    const glm::dmat4 inverse = glm::inverse(placement);
    const glm::dvec3 o = glm::dvec3(inverse * glm::dvec4(origin, 1.0));
    const glm::dvec3 d = glm::dvec3(inverse * glm::dvec4(direction, 0.0));
    double best = std::numeric_limits<double>::infinity();
    for (const SceneMesh& mesh : model.meshes) {
        const auto& p = mesh.positions;
        for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
            const double t = hitTriangle(o, d, glm::dvec3(p[mesh.indices[i]]), glm::dvec3(p[mesh.indices[i + 1]]),
                                         glm::dvec3(p[mesh.indices[i + 2]]));
            if (t >= 0.0 && t < best) best = t;
        }
    }
    if (!model.points.positions.empty() && pointRadius > 0.0) {
        // In world units the cone test is |perpendicular| <= tan(radius) * along; done in file
        // coordinates with the world direction's length, valid for the uniform scale placements use.
        const double dd = glm::dot(d, d);
        const double tanR2 = std::tan(pointRadius) * std::tan(pointRadius);
        for (const glm::vec3& q : model.points.positions) {
            const glm::dvec3 w = glm::dvec3(q) - o;
            const double along = glm::dot(w, d);
            if (along <= 0.0) continue;
            const double t = along / dd;
            if (t >= best) continue;
            const double perp2 = glm::dot(w, w) - along * t;  // |w|^2 - (w.d)^2 / |d|^2
            if (perp2 <= tanR2 * (along * t)) best = t;
        }
    }
    if (!std::isfinite(best)) return std::nullopt;
    return best;
}

SceneBounds placeBounds(const SceneBounds& bounds, const glm::dmat4& placement) {
    SceneBounds out;
    if (bounds.empty()) return out;
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 c((i & 1) ? bounds.max.x : bounds.min.x, (i & 2) ? bounds.max.y : bounds.min.y,
                           (i & 4) ? bounds.max.z : bounds.min.z);
        out.add(glm::dvec3(placement * glm::dvec4(c, 1.0)));
    }
    return out;
}

}  // namespace app

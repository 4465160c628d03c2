#include "model/demo_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace app {
namespace {

void addBox(DemoScene& s, glm::dvec3 min, glm::dvec3 max, glm::vec3 colour) {
    s.boxes.push_back(SceneBox{min, max, colour});
}

// Slab test; returns the entry distance (or exit distance when starting inside).
std::optional<double> hitBox(const SceneBox& b, const glm::dvec3& o, const glm::dvec3& d) {
    double tNear = -std::numeric_limits<double>::infinity();
    double tFar = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-15) {
            if (o[a] < b.min[a] || o[a] > b.max[a]) return std::nullopt;
            continue;
        }
        double t0 = (b.min[a] - o[a]) / d[a];
        double t1 = (b.max[a] - o[a]) / d[a];
        if (t0 > t1) std::swap(t0, t1);
        tNear = std::max(tNear, t0);
        tFar = std::min(tFar, t1);
        if (tNear > tFar) return std::nullopt;
    }
    if (tFar < 0.0) return std::nullopt;
    return tNear >= 0.0 ? tNear : tFar;
}

}  // namespace

DemoScene makeDemoScene() {
    DemoScene s;
    const glm::vec3 stone{0.78f, 0.74f, 0.66f};
    const glm::vec3 brick{0.72f, 0.42f, 0.33f};
    const glm::vec3 slate{0.45f, 0.52f, 0.62f};
    const glm::vec3 sand{0.85f, 0.78f, 0.55f};
    const glm::vec3 pillar{0.88f, 0.88f, 0.90f};
    // Buildings around the loop of assets/demo.json (kept >= 2.5 units clear of its path).
    addBox(s, {-4, 0, -31}, {5, 14, -25}, stone);  // the tower the demo ends looking at
    addBox(s, {-3.5, 14, -30.5}, {4.5, 15.5, -25.5}, brick);
    addBox(s, {18, 0, -16}, {25, 9, -9}, slate);
    addBox(s, {19, 0, 8}, {26, 6, 15}, sand);
    addBox(s, {-24, 0, -19}, {-17, 8, -12}, brick);
    addBox(s, {-25, 0, 6}, {-18, 5, 14}, slate);
    addBox(s, {-8, 0, 15}, {-2, 4, 21}, brick);
    addBox(s, {8, 0, -3}, {11, 3, 1}, sand);
    // Pillars: a row at x = -4 and a colonnade in front of the tower.
    for (double z : {-9.0, -6.0, -3.0, 0.0}) addBox(s, {-4.4, 0, z - 0.4}, {-3.6, 6, z + 0.4}, pillar);
    for (double x : {-1.0, 2.0, 5.0, 8.0}) addBox(s, {x - 0.4, 0, -17.4}, {x + 0.4, 6, -16.6}, pillar);
    // The arch the demo flies through (at x ~ 3.4, y ~ 3, z = 0): two legs and a lintel, opening
    // along z, clear width 4, clear height 5.5.
    addBox(s, {0.2, 0, -0.6}, {1.2, 5.5, 0.6}, stone);
    addBox(s, {5.2, 0, -0.6}, {6.2, 5.5, 0.6}, stone);
    addBox(s, {-0.2, 5.5, -0.8}, {6.6, 6.6, 0.8}, stone);
    return s;
}

std::optional<double> castRay(const DemoScene& scene, const glm::dvec3& origin, const glm::dvec3& direction) {
    std::optional<double> best;
    for (const SceneBox& b : scene.boxes) {
        const auto t = hitBox(b, origin, direction);
        if (t && (!best || *t < *best)) best = t;
    }
    if (std::abs(direction.y) > 1e-15) {
        const double t = -origin.y / direction.y;
        const glm::dvec3 p = origin + t * direction;
        const double h = scene.groundHalfSize;
        if (t >= 0.0 && std::abs(p.x) <= h && std::abs(p.z) <= h && (!best || t < *best)) best = t;
    }
    return best;
}

}  // namespace app

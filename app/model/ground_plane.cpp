#include "model/ground_plane.h"

#include <algorithm>
#include <cmath>

namespace app {

GroundPlane groundUnder(const SceneBounds& world) {
    GroundPlane g;
    if (world.empty()) return g;
    const glm::dvec3 size = world.max - world.min;
    const double extent = std::max({std::abs(world.min.x), std::abs(world.max.x), std::abs(world.min.z), std::abs(world.max.z)});
    const double largest = std::max({size.x, size.y, size.z});
    const double half = std::max(1.25 * extent, 10.0 * largest);
    if (!(half > 0.0) || !std::isfinite(half)) return g;  // a single point at the origin: the test scene's
    g.y = world.min.y;
    g.halfSize = half;
    g.spacing = std::pow(10.0, std::round(std::log10(half / 30.0)));
    return g;
}

}  // namespace app

#include "campath/tangents.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <glm/geometric.hpp>

namespace campath {
namespace {

// normalize(v), or the zero vector when v is too short to have a direction.
glm::dvec3 directionOrZero(const glm::dvec3& v) {
    const double len = glm::length(v);
    if (!(len > 1e-300) || !std::isfinite(len)) return glm::dvec3(0.0);
    return v / len;
}

}  // namespace

double lookDistance(const Keyframe& key) {
    return glm::length(key.lookAt - key.position);
}

glm::dvec3 catmullRomDirection(const std::vector<Keyframe>& keys, std::size_t i, bool closed) {
    assert(i < keys.size());
    const std::size_t n = keys.size();
    const std::size_t prev = i == 0 ? (closed ? n - 1 : 0) : i - 1;
    const std::size_t next = i + 1 < n ? i + 1 : (closed ? 0 : n - 1);
    return directionOrZero(keys[next].position - keys[prev].position);
}

glm::dvec3 viewDirection(const std::vector<Keyframe>& keys, std::size_t i, bool closed) {
    assert(i < keys.size());
    glm::dvec3 d = directionOrZero(keys[i].lookAt - keys[i].position);
    if (d == glm::dvec3(0.0)) d = catmullRomDirection(keys, i, closed);
    if (d == glm::dvec3(0.0)) d = glm::dvec3(0.0, 0.0, -1.0);
    return d;
}

glm::dvec3 reflectedEndDirection(const std::vector<Keyframe>& keys, std::size_t i) {
    const std::size_t n = keys.size();
    assert(i < n && (i == 0 || i + 1 == n));
    if (n < 3) return catmullRomDirection(keys, i);
    const std::size_t j = i == 0 ? 1 : n - 2;
    const glm::dvec3 neighbour = catmullRomDirection(keys, j);
    const glm::dvec3 chord = directionOrZero(keys[j].position - keys[i].position);
    if (neighbour == glm::dvec3(0.0) || chord == glm::dvec3(0.0)) return catmullRomDirection(keys, i);
    // Mirror about the chord's line: keep the part along the chord, negate the rest.
    return directionOrZero(2.0 * glm::dot(neighbour, chord) * chord - neighbour);
}

glm::dvec3 tangent(const std::vector<Keyframe>& keys, std::size_t i, TangentMode mode, double tension, bool closed,
                   EndTangents ends) {
    assert(i < keys.size());
    const double lambda = keys[i].tangentLength;
    if (!(lambda > 0.0) || !std::isfinite(lambda)) return glm::dvec3(0.0);
    if (mode == TangentMode::CatmullRom) {
        const double scale = std::isfinite(tension) ? 1.0 - std::clamp(tension, -1.0, 1.0) : 1.0;
        const bool end = !closed && (i == 0 || i + 1 == keys.size());
        const glm::dvec3 dir = end && ends == EndTangents::Reflected ? reflectedEndDirection(keys, i)
                                                                     : catmullRomDirection(keys, i, closed);
        return (lambda * scale) * dir;
    }
    glm::dvec3 dir = directionOrZero(keys[i].lookAt - keys[i].position);
    if (dir == glm::dvec3(0.0)) dir = catmullRomDirection(keys, i, closed);
    return lambda * dir;
}

}  // namespace campath

#pragma once
// Shared helpers for the core tests: random paths and vector checks.
#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "campath/document.h"

namespace testing {

inline bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// A random path of n keys in a 40-unit box, with view directions roughly along the path so it
// looks like a flythrough, velocities in [0.5, 6] and tangent lengths in [0.5, 8].
inline campath::Document randomDocument(std::mt19937_64& rng, std::size_t n, campath::PathSettings settings = {}) {
    std::uniform_real_distribution<double> pos(-20.0, 20.0), vel(0.5, 6.0), lam(0.5, 8.0), jitter(-5.0, 5.0);
    std::vector<campath::Keyframe> keys(n);
    for (std::size_t i = 0; i < n; ++i) {
        keys[i].position = {pos(rng), 0.5 * pos(rng) + 10.0, pos(rng)};
        keys[i].velocity = vel(rng);
        keys[i].tangentLength = lam(rng);
        keys[i].fov = 40.0 + 0.5 * (pos(rng) + 20.0);
        keys[i].roll = jitter(rng);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 next = i + 1 < n ? keys[i + 1].position : keys[i].position + glm::dvec3(1, 0, 0);
        keys[i].lookAt = next + glm::dvec3(jitter(rng), jitter(rng), jitter(rng));
    }
    campath::Document doc;
    doc.settings = settings;
    doc.keyframes = campath::KeyframeList(std::move(keys));
    return doc;
}

inline campath::Keyframe key(glm::dvec3 p, glm::dvec3 b, double v, double lambda, double fov = 60.0, double roll = 0.0) {
    campath::Keyframe k;
    k.position = p;
    k.lookAt = b;
    k.velocity = v;
    k.tangentLength = lambda;
    k.fov = fov;
    k.roll = roll;
    return k;
}

inline campath::Document documentOf(std::vector<campath::Keyframe> keys, campath::PathSettings settings = {}) {
    campath::Document doc;
    doc.settings = settings;
    doc.keyframes = campath::KeyframeList(std::move(keys));
    return doc;
}

}  // namespace testing

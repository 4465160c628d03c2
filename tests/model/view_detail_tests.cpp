// What the viewport draws from the scene's size and the camera's motion (GUI-free): the simplified
// scene while moving and full detail after a rest (MotionDetail), the clip planes picked from the
// scene's bounds (km and mm scenes alike) and the ground under the scene.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "model/clip_planes.h"
#include "model/ground_plane.h"
#include "model/motion_detail.h"

namespace {

glm::mat4 viewAt(float x) { return glm::translate(glm::mat4(1.0f), glm::vec3(x, 0.0f, 0.0f)); }

app::SceneBounds box(glm::dvec3 lo, glm::dvec3 hi) {
    app::SceneBounds b;
    b.add(lo);
    b.add(hi);
    return b;
}

// Every corner of `b` lies within [near, far] of `eye` as a distance (a corner beyond far would
// be clipped; the nearest point of the box no nearer than near).
void checkPlanesHold(const glm::dvec3& eye, const app::SceneBounds& b, const app::ClipPlanes& p) {
    REQUIRE(p.nearPlane > 0.0);
    REQUIRE(p.farPlane > p.nearPlane);
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 corner((c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y, (c & 4) ? b.max.z : b.min.z);
        REQUIRE(glm::length(corner - eye) <= p.farPlane);
    }
    // The near plane stays before the box's nearest point, unless that would break the depth ratio
    // (the eye inside or right at the box): then it is far / kMaxDepthRatio.
    const glm::dvec3 nearest = glm::clamp(eye, b.min, b.max);
    if (glm::length(nearest - eye) < p.nearPlane * 0.999)
        REQUIRE(p.nearPlane == doctest::Approx(p.farPlane / app::kMaxDepthRatio));
    // Depth precision: the ratio stays within what 24-bit depth resolves.
    REQUIRE(p.farPlane / p.nearPlane <= app::kMaxDepthRatio * 1.0001);
}

}  // namespace

TEST_CASE("MotionDetail: simplified while the view changes and until it rested 0.3 s, then full detail") {
    struct Step {
        double time;
        float x;          // the view's translation (a change moves the camera)
        bool simplified;  // expected
    };
    const std::vector<Step> steps = {
        {0.00, 0.0f, false},  // first frame: still
        {0.02, 0.0f, false},  // unchanged
        {0.04, 1.0f, true},   // moved
        {0.06, 2.0f, true},
        {0.20, 2.0f, true},   // 0.14 s after the last move
        {0.35, 2.0f, true},   // 0.29 s
        {0.37, 2.0f, false},  // 0.31 s: full detail again
        {0.50, 2.0f, false},
        {0.52, 1.5f, true},   // moves again
        {0.90, 1.5f, false},
    };
    app::MotionDetail m;
    for (const Step& s : steps) {
        CAPTURE(s.time);
        CHECK(m.simplified(viewAt(s.x), s.time) == s.simplified);
        CHECK(m.redrawPending() == s.simplified);  // a simplified frame owes a full one
    }
}

TEST_CASE("MotionDetail: an idle time of 0 simplifies only the frames that move") {
    app::MotionDetail m(0.0);
    CHECK_FALSE(m.simplified(viewAt(0), 0.0));
    CHECK_FALSE(m.simplified(viewAt(1), 1.0));  // moved, but 0 s of rest is already enough
    CHECK_FALSE(m.redrawPending());
}

TEST_CASE("clipPlanesFor: the whole scene stays between the planes, from km to mm (random boxes and eyes)") {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (double scale : {1e-3, 1e-2, 1.0, 50.0, 5e3, 1e5}) {
        for (int trial = 0; trial < 200; ++trial) {
            const glm::dvec3 centre = scale * glm::dvec3(unit(rng), unit(rng), unit(rng)) * 3.0;
            const glm::dvec3 half = scale * glm::abs(glm::dvec3(unit(rng), unit(rng), unit(rng))) + scale * 1e-3;
            const app::SceneBounds b = box(centre - half, centre + half);
            // Eyes inside, near and far outside the box.
            const double reach = std::pow(10.0, 2.0 * unit(rng));
            const glm::dvec3 eye = centre + reach * scale * glm::dvec3(unit(rng), unit(rng), unit(rng));
            CAPTURE(scale);
            checkPlanesHold(eye, b, app::clipPlanesFor(eye, b));
        }
    }
}

TEST_CASE("clipPlanesFor: the planes follow the scene's units (table)") {
    struct Row {
        glm::dvec3 lo, hi, eye;
        double nearAtMost, farAtLeast, farAtMost;
    };
    const Row rows[] = {
        // a 4 km city seen from 1 km away: far beyond 5 km, not the fixed 2000
        {{-2000, 0, -2000}, {2000, 300, 2000}, {0, 500, 3000}, 1000.0, 5408.0, 6000.0},
        // a 5 mm part seen from 2 cm: near well below 2 cm, far a few cm (not 0.05 .. 2000)
        {{-0.0025, 0, -0.0025}, {0.0025, 0.004, 0.0025}, {0, 0.002, 0.02}, 0.02, 0.0225, 0.03},
        // inside a room: near is far / kMaxDepthRatio
        {{-5, 0, -5}, {5, 3, 5}, {0, 1.6, 0}, 1.1e-3, 7.2, 8.0},
    };
    for (const Row& r : rows) {
        const app::ClipPlanes p = app::clipPlanesFor(r.eye, box(r.lo, r.hi));
        CAPTURE(r.eye.z);
        CHECK(p.nearPlane <= r.nearAtMost);
        CHECK(p.farPlane >= r.farAtLeast);
        CHECK(p.farPlane <= r.farAtMost);
        checkPlanesHold(r.eye, box(r.lo, r.hi), p);
    }
}

TEST_CASE("clipPlanesFor: no scene or a non-finite eye gives the fixed defaults") {
    const app::ClipPlanes d;
    const app::ClipPlanes a = app::clipPlanesFor({0, 1, 2}, app::SceneBounds{});
    CHECK(a.nearPlane == d.nearPlane);
    CHECK(a.farPlane == d.farPlane);
    const app::ClipPlanes b = app::clipPlanesFor({NAN, 0, 0}, box({0, 0, 0}, {1, 1, 1}));
    CHECK(b.farPlane == d.farPlane);
}

TEST_CASE("viewWorld: the scene, its ground square and the keys") {
    campath::KeyframeList keys;
    campath::Keyframe k;
    k.position = {0, 50, 0};
    k.lookAt = {0, 0, -70};
    keys.insert(k);
    const app::GroundPlane g{-1.0, 12.0, 1.0};
    const app::SceneBounds w = app::viewWorld(box({-1, -1, -1}, {1, 1, 1}), g, keys);
    CHECK(w.min.x == -12.0);
    CHECK(w.max.y == 50.0);
    CHECK(w.min.z == -70.0);
    CHECK(w.min.y == -1.0);
}

TEST_CASE("groundUnder: at the bottom of the scene, around it, grid lines a power of ten apart") {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int trial = 0; trial < 300; ++trial) {
        const double scale = std::pow(10.0, 4.0 * unit(rng));
        const glm::dvec3 lo = scale * glm::dvec3(unit(rng), unit(rng), unit(rng));
        const glm::dvec3 hi = lo + scale * glm::abs(glm::dvec3(unit(rng), unit(rng), unit(rng))) + 1e-6 * scale;
        const app::GroundPlane g = app::groundUnder(box(lo, hi));
        CAPTURE(scale);
        CHECK(g.y == lo.y);  // nothing of the model below the grid
        CHECK(g.halfSize >= std::max({std::abs(lo.x), std::abs(hi.x), std::abs(lo.z), std::abs(hi.z)}));
        const double exponent = std::log10(g.spacing);
        CHECK(std::abs(exponent - std::round(exponent)) < 1e-9);
        // 30 minor lines per half side, within a factor of sqrt(10)
        CHECK(g.halfSize / g.spacing >= 30.0 / 3.17);
        CHECK(g.halfSize / g.spacing <= 30.0 * 3.17);
    }
    const app::GroundPlane none = app::groundUnder(app::SceneBounds{});
    CHECK(none.y == 0.0);
    CHECK(none.halfSize == 30.0);
    CHECK(none.spacing == 1.0);
}

// "Pick in scene" (model/point_pick.h), the viewport's pixel <-> world mapping it rests on
// (model/screen_projection.h), and the axes refit after every key is replaced (document_edits.h).
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "campath/camera_path.h"
#include "model/document_edits.h"
#include "model/editor_state.h"
#include "model/fly_camera.h"
#include "model/orbit_edits.h"
#include "model/point_pick.h"
#include "model/screen_projection.h"
#include "model/selection_edits.h"
#include "model_fixtures.h"

using app::PickTarget;
using app::ViewportFrame;

namespace {

// A viewport as the panel sets it up (updateViewportCamera): rectangle, eye, basis, matrices.
ViewportFrame frameOf(glm::dvec3 eye, glm::dvec3 forward, double fov, glm::vec2 origin, glm::vec2 size,
                      double nearPlane = 0.05, double farPlane = 2000.0) {
    ViewportFrame v;
    v.origin = origin;
    v.size = size;
    v.eye = eye;
    v.forward = glm::normalize(forward);
    const glm::dvec3 right = glm::normalize(glm::cross(v.forward, glm::dvec3(0, 1, 0)));
    v.up = glm::cross(right, v.forward);
    v.fovDegrees = fov;
    v.view = app::viewMatrix(v.eye, v.forward, v.up);
    v.projection = app::projectionMatrix(fov, static_cast<double>(size.x) / size.y, nearPlane, farPlane);
    v.viewProjection = v.projection * v.view;
    v.visible = true;
    return v;
}

// An editor on the test scene (no user scene) looking through `v`.
app::EditorState editorLooking(const ViewportFrame& v) {
    campath::Keyframe k;
    k.position = {0, 5, 10};
    k.lookAt = {0, 0, 0};
    k.velocity = 1;
    k.tangentLength = 1;
    app::EditorState s = model_test::editorWith(model_test::documentOf({k, k}));
    s.viewport = v;
    return s;
}

}  // namespace

TEST_CASE("screen projection: world -> pixel and depth -> world round trips, table-driven") {
    const struct {
        const char* name;
        glm::dvec3 eye, forward;
        double fov;
        glm::vec2 origin, size;
        double nearPlane, farPlane;
    } views[] = {
        {"level, square", {0, 2, 10}, {0, 0, -1}, 60, {0, 0}, {800, 800}, 0.05, 2000},
        {"looking down, wide, offset viewport", {3, 20, -4}, {0.3, -1, 0.2}, 45, {250, 40}, {1030, 480}, 0.05, 2000},
        {"narrow fov, tall", {-50, 1, 0}, {1, 0.05, 0.1}, 10, {12, 300}, {300, 900}, 0.5, 5000},
        {"km scene (clip planes scaled)", {1000, 800, 1000}, {-1, -0.6, -1}, 70, {0, 22}, {1280, 600}, 1.0, 20000},
    };
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (const auto& c : views) {
        CAPTURE(std::string(c.name));
        const ViewportFrame v = frameOf(c.eye, c.forward, c.fov, c.origin, c.size, c.nearPlane, c.farPlane);
        for (int i = 0; i < 50; ++i) {
            const glm::dvec2 pixel(c.origin.x + u(rng) * c.size.x, c.origin.y + u(rng) * c.size.y);
            const double distance = c.nearPlane * 2.0 + u(rng) * (c.farPlane * 0.5);
            // pixel + distance along its ray -> world -> the same pixel, in front of the eye.
            const auto world = app::pixelPoint(v, pixel, distance);
            REQUIRE(world);
            const auto back = app::worldToScreen(v, *world);
            REQUIRE(back);
            const double scale = std::max(1.0, distance / c.nearPlane * 1e-4);
            CHECK(glm::length(back->pixel - pixel) < 2e-3 * scale);
            CHECK(back->viewDistance == doctest::Approx(glm::dot(*world - v.eye, v.forward)).epsilon(1e-12));
            // Normal depth: in (0, 1) between the planes, growing with the distance.
            CHECK(back->depth > 0.0);
            CHECK(back->depth < 1.0);
            // pixel + depth-buffer value -> the same world point (the float matrices limit it).
            const auto again = app::screenToWorld(v, back->pixel, back->depth);
            REQUIRE(again);
            CHECK(glm::length(*again - *world) < 1e-3 * distance * std::max(1.0, distance / 200.0));
        }
        // The near plane is depth 0, the far plane depth 1 (glm::perspective, glDepthRange 0..1),
        // within the float matrices' precision (the view matrix holds the eye's coordinates).
        const glm::dvec2 centre(c.origin.x + c.size.x / 2.0, c.origin.y + c.size.y / 2.0);
        const auto nearPoint = app::worldToScreen(v, v.eye + c.nearPlane * v.forward);
        const auto farPoint = app::worldToScreen(v, v.eye + c.farPlane * v.forward);
        REQUIRE(nearPoint);
        REQUIRE(farPoint);
        CHECK(std::abs(nearPoint->depth) < 1e-3);
        CHECK(std::abs(farPoint->depth - 1.0) < 1e-3);
        CHECK(glm::length(nearPoint->pixel - centre) < 0.05);
        // The ray through the centre pixel is the view direction.
        CHECK(glm::length(app::pixelRay(v, centre) - v.forward) < 1e-12);
    }
}

TEST_CASE("screen projection: edge cases (behind the eye, the sky, bad input)") {
    const ViewportFrame v = frameOf({0, 2, 10}, {0, 0, -1}, 60, {0, 0}, {640, 480});
    const struct {
        const char* name;
        glm::dvec3 world;
        bool projects;
    } points[] = {
        {"in front", {0, 2, 0}, true},
        {"behind the eye", {0, 2, 20}, false},
        {"in the eye plane", {5, 2, 10}, false},
        {"the eye itself", {0, 2, 10}, false},
        {"beyond the far plane (still projects, depth > 1)", {0, 2, -5000}, true},
        {"off to the side (pixel outside the viewport)", {-500, 2, 9}, true},
        {"NaN", {std::numeric_limits<double>::quiet_NaN(), 0, 0}, false},
        {"infinite", {0, std::numeric_limits<double>::infinity(), 0}, false},
    };
    for (const auto& p : points) {
        CAPTURE(std::string(p.name));
        CHECK(app::worldToScreen(v, p.world).has_value() == p.projects);
    }
    CHECK(app::worldToScreen(v, {0, 2, -5000})->depth > 1.0);
    CHECK(app::worldToScreen(v, {-500, 2, 9})->pixel.x < 0.0);
    const glm::dvec2 centre(320, 240);
    // Depth 1 is the cleared far plane: the sky, no point. Outside [0, 1) or not finite: none.
    for (double depth : {1.0, 1.5, -0.01, std::numeric_limits<double>::quiet_NaN()}) {
        CAPTURE(depth);
        CHECK_FALSE(app::screenToWorld(v, centre, depth));
    }
    CHECK(app::screenToWorld(v, centre, 0.0));
    CHECK_FALSE(app::screenToWorld(v, {std::numeric_limits<double>::infinity(), 0}, 0.5));
    ViewportFrame singular = v;
    singular.viewProjection = glm::mat4(0.0f);
    CHECK_FALSE(app::screenToWorld(singular, centre, 0.5));
    CHECK_FALSE(app::pixelPoint(v, centre, -1.0));
    CHECK_FALSE(app::pixelPoint(v, centre, std::numeric_limits<double>::infinity()));
    CHECK(*app::pixelPoint(v, centre, 0.0) == v.eye);
}

TEST_CASE("point pick: the scene under the pixel, the ground's plane beyond it, nothing in the sky") {
    // Test scene: boxes on a ground square of half side 30 at y = 0.
    const app::DemoScene scene = app::makeDemoScene();
    REQUIRE(!scene.boxes.empty());
    const struct {
        const char* name;
        glm::dvec3 eye, target;  // look from eye at target; the pick is at the viewport's centre
        std::optional<app::PickedPoint::Surface> surface;
    } cases[] = {
        {"ground square, looking down", {2, 10, 2}, {2.5, 0, 2.0}, app::PickedPoint::Surface::Scene},
        {"ground's plane beyond the square", {0, 3, 100}, {0, 0, 80}, app::PickedPoint::Surface::Ground},
        {"level: the sky", {0, 3, 200}, {0, 3, 300}, std::nullopt},
        {"upwards: the sky", {0, 3, 100}, {0, 50, 101}, std::nullopt},
        {"below the ground looking up", {0, -5, 100}, {0, 0, 120}, std::nullopt},
    };
    for (const auto& c : cases) {
        CAPTURE(std::string(c.name));
        const ViewportFrame v = frameOf(c.eye, c.target - c.eye, 60, {10, 30}, {640, 480});
        app::EditorState s = editorLooking(v);
        const glm::dvec2 centre(10 + 320, 30 + 240);
        const auto hit = app::pickPoint(s, centre);
        REQUIRE(hit.has_value() == c.surface.has_value());
        if (!hit) continue;
        CHECK(hit->surface == *c.surface);
        // On the ray through the pixel, at its distance, and it projects back to the pixel.
        CHECK(glm::length(hit->point - (v.eye + hit->distance * v.forward)) < 1e-9 * std::max(1.0, hit->distance));
        CHECK(glm::length(app::worldToScreen(v, hit->point)->pixel - centre) < 1e-2);
        // Where nothing stands in the way, the ground: y = 0 exactly on the plane.
        if (c.surface == app::PickedPoint::Surface::Ground) CHECK(hit->point.y == 0.0);
        else CHECK(std::abs(hit->point.y) < 1e-9);
    }
    // A box under the pixel is hit before the ground: aim at the top of the last box (the arch's
    // lintel, nothing above it).
    const app::SceneBox& box = scene.boxes.back();
    const glm::dvec3 top((box.min.x + box.max.x) / 2.0, box.max.y, (box.min.z + box.max.z) / 2.0);
    const ViewportFrame v = frameOf(top + glm::dvec3(0.01, 20, 0.02), top - (top + glm::dvec3(0.01, 20, 0.02)), 60, {0, 0}, {400, 400});
    app::EditorState s = editorLooking(v);
    const auto hit = app::pickPoint(s, {200, 200});
    REQUIRE(hit);
    CHECK(hit->surface == app::PickedPoint::Surface::Scene);
    CHECK(glm::length(hit->point - top) < 1e-6);
}

TEST_CASE("point pick: click, result taken once per target, sky keeps waiting, cancel, gizmo pivot") {
    const ViewportFrame v = frameOf({2, 10, 2}, {0.5, -10, 0}, 60, {0, 0}, {640, 480});
    app::EditorState s = editorLooking(v);
    const glm::dvec2 centre(320, 240);
    CHECK_FALSE(app::clickPointPick(s, centre));  // nothing waiting: the click is the viewport's
    app::beginPointPick(s, PickTarget::OrbitCentre);
    CHECK(s.pick.waiting == PickTarget::OrbitCentre);
    CHECK(s.statusMessage.find("Esc cancels") != std::string::npos);
    REQUIRE(app::clickPointPick(s, centre));
    CHECK(s.pick.waiting == PickTarget::None);
    const auto expected = app::pickPoint(s, centre);
    REQUIRE(expected);
    CHECK(s.statusMessage.find("picked the orbit's centre (") == 0);
    CHECK_FALSE(app::takePickedPoint(s, PickTarget::LookAtPoint));  // another target's: not taken
    const auto taken = app::takePickedPoint(s, PickTarget::OrbitCentre);
    REQUIRE(taken);
    CHECK(*taken == expected->point);
    CHECK_FALSE(app::takePickedPoint(s, PickTarget::OrbitCentre));  // once

    // The sky: the click is the pick's, and it keeps waiting.
    app::EditorState sky = editorLooking(frameOf({0, 3, 100}, {0, 1, 0.2}, 60, {0, 0}, {640, 480}));
    app::beginPointPick(sky, PickTarget::LookAtPoint);
    CHECK(app::clickPointPick(sky, centre));
    CHECK(sky.pick.waiting == PickTarget::LookAtPoint);
    CHECK(sky.statusMessage.find("sky") != std::string::npos);
    app::cancelPointPick(sky);
    CHECK(sky.pick.waiting == PickTarget::None);
    CHECK(sky.statusMessage.find("cancelled") != std::string::npos);
    CHECK_FALSE(app::takePickedPoint(sky, PickTarget::LookAtPoint));

    // The gizmo's pivot is set at once (TransformPivot::Point), nothing waits to be taken.
    app::beginPointPick(s, PickTarget::GizmoPivot);
    REQUIRE(app::clickPointPick(s, {100, 400}));
    const auto pivot = app::pickPoint(s, {100, 400});
    REQUIRE(pivot);
    CHECK(s.transform.pivot == app::TransformPivot::Point);
    CHECK(s.transform.pivotPoint == pivot->point);
    CHECK_FALSE(app::takePickedPoint(s, PickTarget::GizmoPivot));
    // The document is not touched by picking.
    CHECK(s.history.undoCount() == 0);
}

TEST_CASE("axes refit: New orbit (every key replaced) refits the timeline and velocity axes; small edits do not") {
    std::vector<campath::Keyframe> keys(5);
    for (std::size_t i = 0; i < keys.size(); ++i) {
        keys[i].position = {4.0 * static_cast<double>(i), 1.0, 0.0};
        keys[i].lookAt = keys[i].position + glm::dvec3(0, 0, -5);
        keys[i].velocity = 2.0;
        keys[i].tangentLength = 2.0;
    }
    app::EditorState s = model_test::editorWith(model_test::documentOf(keys));
    const auto settle = [&] {  // the panels fitted (what their next frame does)
        app::fitTimeline(s.timeline, s.path.duration());
        s.timeline.fitRequested = false;
        s.velocityView.fitRequested = false;
    };
    settle();
    // Deleting a key: the path still fits the visible range, no refit.
    app::selectKeyframes(s, {2}, false);
    app::deleteSelection(s);
    REQUIRE(s.document.keyframes.size() == 4);
    CHECK_FALSE(s.timeline.fitRequested);
    CHECK_FALSE(s.velocityView.fitRequested);
    // Duplicating every key makes the path run past the visible end: refit to show the copies.
    const double before = s.path.duration();
    app::selectAllKeyframes(s);
    app::duplicateSelection(s);
    REQUIRE(s.path.duration() > 1.5 * before);
    CHECK(s.timeline.fitRequested);
    CHECK(s.velocityView.fitRequested);
    settle();
    // Zoomed in on the start (the path's end out of view already): a structural edit keeps the zoom.
    s.timeline.t0 = 0.0;
    s.timeline.t1 = 0.2 * s.path.duration();
    app::selectKeyframes(s, {1}, false);
    app::duplicateSelection(s);
    CHECK_FALSE(s.timeline.fitRequested);
    CHECK_FALSE(s.velocityView.fitRequested);
    // New orbit: every key replaced: both axes refit, whatever the zoom.
    app::OrbitSpec spec;
    spec.duration = 120.0;
    REQUIRE(!app::applyOrbit(s, spec));
    CHECK(s.timeline.fitRequested);
    CHECK(s.velocityView.fitRequested);
    settle();
    CHECK(s.timeline.t1 > 120.0);
    // Undo of the orbit: back to the short path, which would fill a sliver of the view: refit.
    REQUIRE(app::undoEdit(s));
    REQUIRE(s.path.duration() < 0.25 * (s.timeline.t1 - s.timeline.t0));
    CHECK(s.timeline.fitRequested);
    CHECK(s.velocityView.fitRequested);
    settle();
    // Redo: the orbit runs past the view again: refit.
    REQUIRE(app::redoEdit(s));
    CHECK(s.timeline.fitRequested);
    settle();
    // Undo and redo of a value edit that keeps the duration: the zoom is kept.
    s.timeline.t0 = 0.0, s.timeline.t1 = 10.0;
    campath::Keyframe k = s.document.keyframes[0];
    k.fov += 5.0;
    app::setKeyframe(s, 0, k);
    s.timeline.fitRequested = s.velocityView.fitRequested = false;
    REQUIRE(app::undoEdit(s));
    CHECK_FALSE(s.timeline.fitRequested);
    REQUIRE(app::redoEdit(s));
    CHECK_FALSE(s.timeline.fitRequested);
    settle();
    // The same keys and settings again change nothing: no undo step, no refit.
    const std::size_t steps = s.history.undoCount();
    app::replaceKeyframes(s, s.document.keyframes.keys(), s.document.settings, "same");
    CHECK(s.history.undoCount() == steps);
    CHECK_FALSE(s.timeline.fitRequested);
}

// Path > New orbit... and "look at one point" (model/orbit_edits.h).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "campath/camera_path.h"
#include "campath/frame_sampling.h"
#include "model/document_edits.h"
#include "model/editor_state.h"
#include "model/orbit_edits.h"

using app::OrbitSpec;

namespace {

struct OrbitError {
    double radius = 0.0;   // largest |horizontal distance to the axis - r| (scene units), inner segments
    double endRadius = 0.0;  // the same over an open orbit's first and last segments
    double height = 0.0;   // largest |camera height - expected height| (scene units)
    double degrees = 0.0;  // largest angle between the view and the direction to the centre
    std::size_t frames = 0;
};

// The orbit's errors over every frame at `fps`, the whole duration.
OrbitError measure(const OrbitSpec& spec, double fps) {
    campath::Document doc;
    const app::OrbitPath orbit = app::makeOrbit(spec);
    doc.keyframes = campath::KeyframeList(orbit.keys);
    doc.settings = orbit.settings;
    const campath::CameraPath path(doc);
    OrbitError e;
    for (double t : campath::frameTimes(path, fps)) {
        const campath::CameraPose pose = path.evaluate(t);
        const glm::dvec3 d = pose.position - spec.centre;
        const double off = std::abs(std::hypot(d.x, d.z) - spec.radius);
        const bool end = !spec.closed && (pose.segment == 0 || pose.segment + 1 == path.segmentCount());
        (end ? e.endRadius : e.radius) = std::max(end ? e.endRadius : e.radius, off);
        if (spec.rise == 0.0) e.height = std::max(e.height, std::abs(d.y - spec.height));
        const glm::dvec3 towards = spec.centre - pose.position;
        const double angle = std::atan2(glm::length(glm::cross(pose.frame.forward, towards)), glm::dot(pose.frame.forward, towards));
        e.degrees = std::max(e.degrees, angle * 180.0 / std::numbers::pi);
        ++e.frames;
    }
    return e;
}

}  // namespace

TEST_CASE("orbit: stays at the radius within 1e-3 and looks at the centre within 0.01 deg at every frame") {
    const struct {
        std::size_t keys;
        bool closed;
        double radius, turns;
    } cases[] = {
        {4, true, 3.0, 1.0},   {8, true, 5.0, 1.0},   {16, true, 20.0, 1.0},  {64, true, 100.0, 1.0},
        {8, true, 3.0, 2.0},   {16, true, 5.0, 3.0},  {64, true, 5.0, 1.0},   {64, true, 1000.0, 1.0},
        {4, false, 1.0, 0.25}, {8, false, 3.0, 0.5}, {16, false, 5.0, 1.0}, {64, false, 20.0, 1.0},
    };
    for (const auto& c : cases) {
        for (double fps : {24.0, 30.0, 60.0}) {
            OrbitSpec spec;
            spec.centre = {3.0, 1.5, -2.0};
            spec.radius = c.radius;
            spec.height = 2.5;
            spec.keyCount = c.keys;
            spec.turns = c.turns;
            spec.closed = c.closed;
            spec.duration = 12.0;
            REQUIRE(!app::checkOrbit(spec));
            const OrbitError e = measure(spec, fps);
            CAPTURE(c.keys);
            CAPTURE(c.closed);
            CAPTURE(c.radius);
            CAPTURE(c.turns);
            CAPTURE(fps);
            CHECK(e.frames >= static_cast<std::size_t>(12.0 * fps));
            // Open orbits' first and last segments too (endTangents reflected).
            CHECK(e.radius < 1e-3);
            CHECK(e.endRadius < 1e-3);
            CHECK(e.height < 1e-9);
            CHECK(e.degrees < 0.01);
            if (fps == 30.0)
                MESSAGE("orbit " << c.keys << " keys " << (c.closed ? std::string("closed") : std::string("open")) << " r " << c.radius << " turns "
                                 << c.turns << ": radius error " << e.radius << " (relative " << e.radius / c.radius
                                 << "), open end segments " << e.endRadius << ", view error " << e.degrees << " deg");
        }
    }
}

TEST_CASE("orbit: a helix (open, rising) keeps the radius and the view on the centre") {
    OrbitSpec spec;
    spec.radius = 4.0;
    spec.keyCount = 32;
    spec.turns = 2.0;
    spec.rise = 3.0;
    spec.closed = false;
    const OrbitError e = measure(spec, 30.0);
    CHECK(e.radius < 1e-3);
    CHECK(e.endRadius < 1e-3);
    CHECK(e.degrees < 0.01);
    MESSAGE("helix radius error " << e.radius << ", open end segments " << e.endRadius);
}

TEST_CASE("orbit: constant speed over the whole duration") {
    for (bool closed : {true, false}) {
        OrbitSpec spec;
        spec.keyCount = 16;
        spec.closed = closed;
        spec.duration = 7.5;
        campath::Document doc;
        const app::OrbitPath orbit = app::makeOrbit(spec);
        doc.keyframes = campath::KeyframeList(orbit.keys);
        doc.settings = orbit.settings;
        const campath::CameraPath path(doc);
        CHECK(path.duration() == doctest::Approx(7.5).epsilon(1e-9));
        const double v = path.speedAt(0.1);
        for (int k = 0; k <= 100; ++k) CHECK(path.speedAt(7.5 * k / 100.0) == doctest::Approx(v).epsilon(1e-9));
    }
}

TEST_CASE("orbit: an unusable spec is an error naming the field, and nothing changes") {
    const auto with = [](auto change) {
        OrbitSpec s;
        change(s);
        return s;
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const struct {
        OrbitSpec spec;
        const char* field;
    } cases[] = {
        {with([](OrbitSpec& s) { s.radius = 0.0; }), "radius"},
        {with([&](OrbitSpec& s) { s.radius = nan; }), "radius"},
        {with([](OrbitSpec& s) { s.keyCount = 2; }), "keyCount"},
        {with([](OrbitSpec& s) { s.keyCount = 1, s.closed = false; }), "keyCount"},
        {with([](OrbitSpec& s) { s.keyCount = 10001; }), "keyCount"},
        {with([](OrbitSpec& s) { s.turns = 0.0; }), "turns"},
        {with([](OrbitSpec& s) { s.rise = 1.0; }), "rise"},
        {with([](OrbitSpec& s) { s.turns = 1.5; }), "turns"},  // closed: whole turns only
        {with([](OrbitSpec& s) { s.duration = -1.0; }), "duration"},
        {with([&](OrbitSpec& s) { s.centre.y = nan; }), "centre"},
        {with([](OrbitSpec& s) { s.centre.x = 1e9; }), "centre"},
        {with([&](OrbitSpec& s) { s.height = nan; }), "height"},
        {with([](OrbitSpec& s) { s.fov = 180.0; }), "fov"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.field);
        const auto error = app::checkOrbit(c.spec);
        REQUIRE(error);
        CHECK(error->field == c.field);
        CHECK(error->text().find(c.field) != std::string::npos);
        app::EditorState s;
        s.automated = true;
        const campath::Document before = s.document;
        CHECK(app::applyOrbit(s, c.spec));
        CHECK(s.document == before);
        CHECK(!s.history.canUndo());
    }
}

TEST_CASE("orbit: applying it replaces the keys and settings in one undo step") {
    app::EditorState s;
    s.automated = true;
    campath::Document start;
    start.keyframes = campath::KeyframeList({campath::Keyframe{}, campath::Keyframe{}});
    start.settings.easeFraction = 0.1;
    app::replaceDocument(s, start, "");
    OrbitSpec spec;
    spec.keyCount = 12;
    REQUIRE(!app::applyOrbit(s, spec));
    CHECK(s.document.keyframes.size() == 12);
    CHECK(s.document.settings.viewInterpolation == campath::ViewInterpolation::LookAt);
    CHECK(s.document.settings.closed);
    CHECK(s.document.settings.easeFraction == 0.1);  // other settings kept
    CHECK(s.document.keyframes.current() == 0);
    CHECK(s.path.keyframeCount() == 12);
    CHECK(s.history.undoCount() == 1);
    REQUIRE(app::undoEdit(s));
    CHECK(s.document == start);
    CHECK(s.path.keyframeCount() == 2);
}

TEST_CASE("look at one point: every selected key, one undo step, bad input refused") {
    app::EditorState s;
    s.automated = true;
    std::vector<campath::Keyframe> keys(6);
    for (std::size_t i = 0; i < keys.size(); ++i) {
        keys[i].position = {3.0 * static_cast<double>(i), 1.0, 0.0};
        keys[i].lookAt = {3.0 * static_cast<double>(i), 1.0, 5.0};
        keys[i].velocity = 2.0;
        keys[i].tangentLength = 2.0;
    }
    campath::Document doc;
    doc.keyframes = campath::KeyframeList(keys);
    app::replaceDocument(s, doc, "");
    const struct {
        std::vector<std::size_t> selected;
    } cases[] = {{{1, 3, 4}}, {{0}}, {{0, 1, 2, 3, 4, 5}}};
    for (const auto& c : cases) {
        app::replaceDocument(s, doc, "");
        app::selectKeyframes(s, c.selected);
        const glm::dvec3 point(7.0, -1.0, 2.5);
        REQUIRE(!app::lookAtOnePoint(s, point));
        for (std::size_t i = 0; i < keys.size(); ++i) {
            const bool selected = std::find(c.selected.begin(), c.selected.end(), i) != c.selected.end();
            CHECK(s.document.keyframes[i].lookAt == (selected ? point : keys[i].lookAt));
            CHECK(s.document.keyframes[i].position == keys[i].position);
        }
        CHECK(s.history.undoCount() == 1);
        REQUIRE(app::undoEdit(s));
        CHECK(s.document.keyframes.keys() == doc.keyframes.keys());
    }
    app::selectKeyframes(s, {2});
    CHECK(app::lookAtOnePoint(s, {std::numeric_limits<double>::infinity(), 0, 0}));
    CHECK(app::lookAtOnePoint(s, {0, 2e9, 0}));
    CHECK(!s.history.canUndo());
    app::EditorState empty;
    empty.automated = true;
    const auto none = app::lookAtOnePoint(empty, {0, 0, 0});
    REQUIRE(none);
    CHECK(none->field == "keyframes");
}

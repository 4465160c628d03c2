// Transform of the selection (model/transform_edits.h): the maths (table-driven and properties
// over random transforms) and the drag / dialog edits (one undo step, no drift).
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "model/bench_edit.h"
#include "model/document_edits.h"
#include "model/editor_options.h"
#include "model/editor_state.h"
#include "model/transform_edits.h"
#include "model_fixtures.h"

using app::KeyTransform;
using campath::Document;
using campath::Keyframe;
using Indices = std::vector<std::size_t>;

namespace {

constexpr double kEps = 1e-9;

bool near(const glm::dvec3& a, const glm::dvec3& b, double eps = kEps) { return glm::length(a - b) <= eps; }

Document wavyPath(int n) {
    std::vector<Keyframe> keys;
    for (int i = 0; i < n; ++i) {
        Keyframe k;
        k.position = {3.0 * i, 1.0 + std::sin(i), 0.5 * (i % 4)};
        k.lookAt = {3.0 * i + 1.0, 0.5, -2.0};
        k.velocity = 2.0;
        k.tangentLength = 1.0 + 0.25 * i;
        k.fov = 50.0 + i;
        k.roll = 3.0 * i;
        keys.push_back(k);
    }
    return model_test::documentOf(std::move(keys));
}

app::EditorState stateWith(int n) { return model_test::editorWith(wavyPath(n)); }

KeyTransform randomTransform(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-10.0, 10.0), scale(0.1, 5.0);
    KeyTransform t;
    t.offset = {u(rng), u(rng), u(rng)};
    t.axis = {u(rng), u(rng), u(rng)};
    if (glm::length(t.axis) < 1e-3) t.axis = {0, 0, 1};
    t.angleDegrees = u(rng) * 36.0;
    t.scale = scale(rng);
    return t;
}

}  // namespace

TEST_CASE("transformPoint: translate, rotate, scale about a pivot (table)") {
    struct Row {
        const char* what;
        KeyTransform t;
        glm::dvec3 pivot, p, expected;
    };
    const Row rows[] = {
        {"identity", {}, {1, 2, 3}, {4, 5, 6}, {4, 5, 6}},
        {"offset", {{1, -2, 0.5}, {0, 1, 0}, 0.0, 1.0}, {9, 9, 9}, {1, 1, 1}, {2, -1, 1.5}},
        {"90 about +z at origin", {{0, 0, 0}, {0, 0, 1}, 90.0, 1.0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
        {"90 about +z at pivot", {{0, 0, 0}, {0, 0, 2}, 90.0, 1.0}, {1, 1, 0}, {2, 1, 5}, {1, 2, 5}},
        {"-90 about +y", {{0, 0, 0}, {0, 1, 0}, -90.0, 1.0}, {0, 0, 0}, {1, 0, 0}, {0, 0, 1}},
        {"180 about x", {{0, 0, 0}, {1, 0, 0}, 180.0, 1.0}, {0, 0, 0}, {0, 1, 1}, {0, -1, -1}},
        {"scale 2 about pivot", {{0, 0, 0}, {0, 1, 0}, 0.0, 2.0}, {1, 1, 1}, {2, 3, 1}, {3, 5, 1}},
        {"scale, rotate, then offset", {{10, 0, 0}, {0, 0, 1}, 90.0, 2.0}, {0, 0, 0}, {1, 0, 0}, {10, 2, 0}},
        {"pivot stays", {{0, 0, 0}, {1, 1, 1}, 33.0, 3.0}, {4, -2, 7}, {4, -2, 7}, {4, -2, 7}},
    };
    for (const Row& r : rows) {
        CAPTURE(r.what);
        CHECK(near(app::transformPoint(r.t, r.pivot, r.p), r.expected, 1e-12));
    }
}

TEST_CASE("checkTransform refuses unusable values, naming the field (table)") {
    struct Row {
        KeyTransform t;
        const char* field;  // nullptr: accepted
    };
    const double inf = INFINITY, nan = NAN;
    const Row rows[] = {
        {{}, nullptr},
        {{{0, 0, 0}, {0, 0, 0}, 0.0, 1.0}, nullptr},  // no angle: the axis does not matter
        {{{0, 0, 0}, {0, 0, 0}, 10.0, 1.0}, "transform.axis"},
        {{{0, nan, 0}, {0, 1, 0}, 0.0, 1.0}, "transform.offset[1]"},
        {{{0, 0, 0}, {0, inf, 0}, 0.0, 1.0}, "transform.axis"},
        {{{0, 0, 0}, {0, 1, 0}, inf, 1.0}, "transform.angle"},
        {{{0, 0, 0}, {0, 1, 0}, 0.0, 0.0}, "transform.scale"},
        {{{0, 0, 0}, {0, 1, 0}, 0.0, -1.0}, "transform.scale"},
        {{{0, 0, 0}, {0, 1, 0}, 0.0, 2e6}, "transform.scale"},
        {{{0, 0, 0}, {0, 1, 0}, 0.0, nan}, "transform.scale"},
        {{{0, 0, 0}, {0, 1, 0}, 0.0, 1e6}, nullptr},
    };
    for (const Row& r : rows) {
        const auto d = app::checkTransform(r.t);
        CAPTURE(r.field ? r.field : "accepted");
        REQUIRE(d.has_value() == (r.field != nullptr));
        if (d) {
            CHECK(d->field == r.field);
            CHECK(d->message.find(r.field) != std::string::npos);
        }
    }
}

TEST_CASE("snapTransform: grid step, 15 degrees, 0.1 (table)") {
    struct Row {
        KeyTransform in;
        app::SnapSteps steps;
        KeyTransform expected;
    };
    const Row rows[] = {
        {{{0.4, 0.6, -1.6}, {0, 1, 0}, 7.0, 1.04}, {}, {{0, 1, -2}, {0, 1, 0}, 0.0, 1.0}},
        {{{0.0, 0.0, 0.0}, {0, 1, 0}, 8.0, 1.06}, {}, {{0, 0, 0}, {0, 1, 0}, 15.0, 1.1}},
        {{{0.26, 0.0, 0.0}, {0, 1, 0}, -52.0, 0.01}, {0.25, 45.0, 0.5}, {{0.25, 0, 0}, {0, 1, 0}, -45.0, 0.5}},
        {{{0.3, 0.0, 0.0}, {0, 1, 0}, 3.0, 1.23}, {0.0, -1.0, NAN}, {{0.3, 0, 0}, {0, 1, 0}, 3.0, 1.23}},
    };
    for (const Row& r : rows) {
        const KeyTransform s = app::snapTransform(r.in, r.steps);
        CHECK(near(s.offset, r.expected.offset, 1e-12));
        CHECK(s.angleDegrees == doctest::Approx(r.expected.angleDegrees));
        CHECK(s.scale == doctest::Approx(r.expected.scale));
    }
}

TEST_CASE("property: rigid transforms keep distances, scale multiplies them, the pivot is fixed") {
    std::mt19937 rng(18);
    std::uniform_real_distribution<double> u(-50.0, 50.0);
    for (int trial = 0; trial < 500; ++trial) {
        KeyTransform t = randomTransform(rng);
        const glm::dvec3 pivot{u(rng), u(rng), u(rng)}, a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)};
        const glm::dvec3 ta = app::transformPoint(t, pivot, a), tb = app::transformPoint(t, pivot, b);
        CHECK(glm::length(ta - tb) == doctest::Approx(t.scale * glm::length(a - b)).epsilon(1e-9));
        CHECK(near(app::transformPoint(t, pivot, pivot), pivot + t.offset, 1e-9));
        // The inverse (undo by hand) brings the point back.
        KeyTransform inv;
        inv.axis = t.axis;
        inv.angleDegrees = -t.angleDegrees;
        inv.scale = 1.0 / t.scale;
        const glm::dvec3 back = app::transformPoint(inv, pivot, ta - t.offset);
        CHECK(near(back, a, 1e-8));
    }
}

TEST_CASE("property: transformKey moves look-at points with the key unless keepLookAt, scales tangents") {
    std::mt19937 rng(7);
    const Document d = wavyPath(12);
    for (int trial = 0; trial < 200; ++trial) {
        const KeyTransform t = randomTransform(rng);
        const glm::dvec3 pivot = app::selectionCentre(d.keyframes, Indices{0, 3, 5});
        for (std::size_t i = 0; i < d.keyframes.size(); ++i) {
            const Keyframe& k = d.keyframes[i];
            const Keyframe moved = app::transformKey(k, t, pivot, false);
            const Keyframe kept = app::transformKey(k, t, pivot, true);
            CHECK(near(moved.position, app::transformPoint(t, pivot, k.position)));
            CHECK(near(moved.lookAt, app::transformPoint(t, pivot, k.lookAt)));
            // The view distance scales with the key.
            CHECK(glm::length(moved.lookAt - moved.position) ==
                  doctest::Approx(t.scale * glm::length(k.lookAt - k.position)).epsilon(1e-9));
            CHECK(kept.position == moved.position);
            CHECK(kept.lookAt == k.lookAt);
            CHECK(moved.tangentLength == doctest::Approx(k.tangentLength * t.scale));
            CHECK(moved.velocity == k.velocity);
            CHECK(moved.fov == k.fov);
            CHECK(moved.roll == k.roll);
        }
    }
}

TEST_CASE("selectionCentre and pivotPosition") {
    const Document d = wavyPath(4);
    const auto& keys = d.keyframes;
    const Indices sel{1, 3, 99};  // 99 is skipped
    const glm::dvec3 centre = (keys[1].position + keys[3].position) / 2.0;
    CHECK(near(app::selectionCentre(keys, sel), centre));
    CHECK(near(app::selectionCentre(keys, Indices{}), glm::dvec3(0.0)));
    CHECK(near(app::pivotPosition(keys, sel, app::TransformPivot::SelectionCentre, {}), centre));
    CHECK(near(app::pivotPosition(keys, sel, app::TransformPivot::CurrentKey, {}), keys[keys.current()].position));
    CHECK(near(app::pivotPosition(keys, sel, app::TransformPivot::Point, {7, 8, 9}), {7, 8, 9}));
    CHECK(near(app::pivotPosition(campath::KeyframeList{}, sel, app::TransformPivot::CurrentKey, {}), {0, 0, 0}));
}

TEST_CASE("a gizmo drag is one undo step computed from its start: no drift, only the selection moves") {
    app::EditorState s = stateWith(10);
    const Document before = s.document;
    app::selectKeyframes(s, Indices{2, 4, 5});
    s.transform.pivot = app::TransformPivot::SelectionCentre;
    REQUIRE(app::beginTransformDrag(s));
    KeyTransform t;
    // Many small frames of a drag; each is the whole transform since the start.
    for (int f = 1; f <= 50; ++f) {
        t.offset = {0.1 * f, -0.05 * f, 0.0};
        t.axis = {0, 1, 0};
        t.angleDegrees = 0.9 * f;
        app::dragTransform(s, t);
    }
    app::endTransformDrag(s);
    const glm::dvec3 pivot = app::selectionCentre(before.keyframes, Indices{2, 4, 5});
    for (std::size_t i = 0; i < before.keyframes.size(); ++i) {
        const bool selected = i == 2 || i == 4 || i == 5;
        const Keyframe expected = selected ? app::transformKey(before.keyframes[i], t, pivot, false) : before.keyframes[i];
        CAPTURE(i);
        CHECK(near(s.document.keyframes[i].position, expected.position, 1e-12));
        CHECK(near(s.document.keyframes[i].lookAt, expected.lookAt, 1e-12));
    }
    CHECK(app::undoEdit(s));
    CHECK(s.document.keyframes.keys() == before.keyframes.keys());
    CHECK_FALSE(app::undoEdit(s));  // exactly one step
    CHECK(app::redoEdit(s));
    CHECK(near(s.document.keyframes[4].position, app::transformKey(before.keyframes[4], t, pivot, false).position, 1e-12));
}

TEST_CASE("drag with keepLookAt, drag of the look-at handle, an empty drag records nothing") {
    app::EditorState s = stateWith(6);
    const Document before = s.document;
    app::selectKeyframes(s, Indices{0, 1, 2, 3, 4, 5});
    s.transform.keepLookAt = true;
    KeyTransform t;
    t.offset = {0, 3, 0};
    REQUIRE(app::beginTransformDrag(s));
    app::dragTransform(s, t);
    app::endTransformDrag(s);
    for (std::size_t i = 0; i < 6; ++i) {
        CHECK(near(s.document.keyframes[i].position, before.keyframes[i].position + t.offset));
        CHECK(s.document.keyframes[i].lookAt == before.keyframes[i].lookAt);
    }
    // The look-at handle of the current key: only its look-at moves.
    const Document mid = s.document;
    const std::size_t cur = s.document.keyframes.current();
    REQUIRE(app::beginTransformDrag(s, true));
    app::dragTransform(s, t);
    app::endTransformDrag(s);
    CHECK(near(s.document.keyframes[cur].lookAt, mid.keyframes[cur].lookAt + t.offset));
    CHECK(s.document.keyframes[cur].position == mid.keyframes[cur].position);
    for (std::size_t i = 0; i < 6; ++i)
        if (i != cur) CHECK(s.document.keyframes[i] == mid.keyframes[i]);
    // A drag that moved nothing: no step (undo goes back to before the look-at drag).
    REQUIRE(app::beginTransformDrag(s));
    app::endTransformDrag(s);
    CHECK(app::undoEdit(s));
    CHECK(s.document.keyframes.keys() == mid.keyframes.keys());
}

TEST_CASE("applyTransform (the dialog): one undo step, refuses bad input, acts on the current key alone") {
    app::EditorState s = stateWith(5);
    const Document before = s.document;
    KeyTransform bad;
    bad.scale = 0.0;
    const auto problem = app::applyTransform(s, bad);
    REQUIRE(problem.has_value());
    CHECK(problem->field == "transform.scale");
    CHECK(s.document.keyframes.keys() == before.keyframes.keys());
    CHECK_FALSE(app::undoEdit(s));

    // Nothing selected: the current key alone, about itself when the pivot is the current key.
    app::selectKeyframe(s, 3);
    s.transform.pivot = app::TransformPivot::CurrentKey;
    KeyTransform grow;
    grow.scale = 2.0;
    CHECK_FALSE(app::applyTransform(s, grow).has_value());
    CHECK(s.document.keyframes[3].position == before.keyframes[3].position);
    CHECK(near(s.document.keyframes[3].lookAt - s.document.keyframes[3].position,
               2.0 * (before.keyframes[3].lookAt - before.keyframes[3].position)));
    CHECK(s.document.keyframes[3].tangentLength == doctest::Approx(2.0 * before.keyframes[3].tangentLength));
    CHECK(app::undoEdit(s));
    CHECK(s.document.keyframes.keys() == before.keyframes.keys());
}

TEST_CASE("bench edit gizmo: selects every key, moves them all by one offset per frame, one undo step") {
    std::string error;
    const auto o = app::parseEditorOptions({"--bench-frames", "5", "--bench-edit", "gizmo", "f.json"}, error);
    REQUIRE(o.has_value());
    CHECK(o->benchEdit == app::BenchEdit::Gizmo);
    app::EditorState s = stateWith(8);
    const Document before = s.document;
    glm::dvec3 previous(0.0);
    for (int frame = 0; frame < 5; ++frame) {
        app::benchEditFrame(s, app::BenchEdit::Gizmo, frame);
        REQUIRE(s.transform.dragging);
        CHECK(s.selection.size() == 8);
        const glm::dvec3 offset = s.document.keyframes[0].position - before.keyframes[0].position;
        CHECK(glm::length(offset - previous) > 1e-6);  // a new offset every frame
        previous = offset;
        for (std::size_t i = 0; i < 8; ++i)
            CHECK(near(s.document.keyframes[i].position - before.keyframes[i].position, offset, 1e-12));
    }
    app::endBenchEdit(s);
    CHECK_FALSE(s.transform.dragging);
    CHECK(app::undoEdit(s));
    CHECK(s.document.keyframes.keys() == before.keyframes.keys());
    CHECK_FALSE(app::undoEdit(s));
}

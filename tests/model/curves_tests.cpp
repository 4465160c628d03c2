// The GUI-free parts of the velocity curves and the keyframe list: which key points are drawn
// (thinning), dragging a key's velocity (one undo step, clamped, locked keys), the cached curve
// samples, typing a value into the list, and the velocity-edit benchmark mode.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "model/bench_edit.h"
#include "model/document_edits.h"
#include "model/editor_options.h"
#include "model/editor_state.h"
#include "model/key_markers.h"
#include "model/keyframe_field.h"
#include "model/velocity_drag.h"
#include "model/velocity_samples.h"

using campath::Document;
using campath::Keyframe;

namespace {

constexpr std::size_t npos = static_cast<std::size_t>(-1);

Document straightPath(int n, double velocity = 2.0) {
    std::vector<Keyframe> keys;
    for (int i = 0; i < n; ++i) {
        Keyframe k;
        k.position = {4.0 * i, 2.0, 0.1 * (i % 3)};
        k.lookAt = {4.0 * i + 1.0, 2.0, 0.0};
        k.velocity = velocity + 0.5 * (i % 2);
        k.tangentLength = 3.0;
        keys.push_back(k);
    }
    Document d;
    d.keyframes = campath::KeyframeList(keys);
    return d;
}

}  // namespace

TEST_CASE("key markers: thinning keeps keys at least a distance apart, in view, and the current one") {
    struct Case {
        const char* what;
        std::vector<double> times;
        double t0, t1, pixelsPerSecond, minPixels;
        std::size_t keep;
        std::vector<std::size_t> expected;
    };
    const std::vector<Case> cases = {
        {"far apart: all", {0, 1, 2, 3}, 0, 3, 100, 6, npos, {0, 1, 2, 3}},
        {"a key every pixel, 3 px apart: every third", {0, .01, .02, .03, .04, .05, .06}, 0, 1, 100, 3, npos, {0, 3, 6}},
        {"out of view: skipped", {0, 1, 2, 3, 4}, 1.5, 3.5, 100, 6, npos, {2, 3}},
        {"the current key wins over a close neighbour", {0, .01, .02, .03, .04, .05, .06}, 0, 1, 100, 3, 4, {0, 4}},
        {"the current key out of view: ignored", {0, 1, 2}, 0, 1.5, 100, 6, 2, {0, 1}},
        {"equal times: one", {1, 1, 1}, 0, 2, 100, 6, npos, {0}},
        {"no width: none", {0, 1}, 0, 1, 0, 6, npos, {}},
        {"empty range reversed: none", {0, 1}, 1, 0, 100, 6, npos, {}},
        {"no keys", {}, 0, 1, 100, 6, npos, {}},
        {"minPixels 0: every key in view", {0, 0, 1}, 0, 1, 100, 0, npos, {0, 1, 2}},
    };
    for (const Case& c : cases) {
        CAPTURE(c.what);
        std::vector<std::size_t> out = {99};
        app::thinKeyMarkers(c.times, c.t0, c.t1, c.pixelsPerSecond, c.minPixels, c.keep, out);
        CHECK(out == c.expected);
    }
}

TEST_CASE("key markers: over random paths, kept points are in view, apart, few, and cover every key") {
    std::mt19937 rng(14);
    std::uniform_real_distribution<double> step(0.0, 0.05), unit(0.0, 1.0);
    for (int round = 0; round < 200; ++round) {
        std::vector<double> times(1 + rng() % 3000);
        double t = 0.0;
        for (double& x : times) x = t += (rng() % 5 == 0 ? 0.0 : step(rng));
        const double t0 = unit(rng) * t * 0.5, t1 = t0 + unit(rng) * t;
        const double width = 50.0 + unit(rng) * 1500.0, minPixels = 1.0 + unit(rng) * 8.0;
        const double pps = t1 > t0 ? width / (t1 - t0) : 1.0;
        const std::size_t keep = rng() % (times.size() + 1);  // size: none
        std::vector<std::size_t> out;
        app::thinKeyMarkers(times, t0, t1, pps, minPixels, keep, out);
        CAPTURE(round);
        const double gap = minPixels / pps;
        for (std::size_t j = 0; j < out.size(); ++j) {
            REQUIRE(out[j] < times.size());
            CHECK(times[out[j]] >= t0);
            CHECK(times[out[j]] <= t1);
            if (j > 0) {
                CHECK(out[j] > out[j - 1]);
                CHECK(times[out[j]] - times[out[j - 1]] >= gap * (1 - 1e-12));
            }
        }
        CHECK(static_cast<double>(out.size()) <= (t1 - t0) / gap + 2.0);
        const bool keepInView = keep < times.size() && times[keep] >= t0 && times[keep] <= t1;
        if (keepInView) CHECK(std::find(out.begin(), out.end(), keep) != out.end());
        // Every key in view has a kept point within two gaps (nothing is left unmarked).
        for (std::size_t i = 0; i < times.size(); i += 7) {
            if (times[i] < t0 || times[i] > t1) continue;
            const bool near = std::any_of(out.begin(), out.end(),
                                          [&](std::size_t k) { return std::abs(times[k] - times[i]) < 2.0 * gap + 1e-12; });
            CHECK(near);
        }
    }
}

TEST_CASE("velocity drag: one drag of many moves is one undo step, and undo restores the velocity") {
    app::EditorState s;
    app::replaceDocument(s, straightPath(5), "");
    const double before = s.document.keyframes[2].velocity;
    REQUIRE(app::beginVelocityDrag(s, 2));
    CHECK(s.document.keyframes.current() == 2);
    CHECK_FALSE(app::beginVelocityDrag(s, 3));  // one drag at a time
    for (int i = 1; i <= 30; ++i) CHECK(app::dragVelocity(s, before + 0.1 * i) == doctest::Approx(before + 0.1 * i));
    CHECK(s.path.solvedVelocity(2) == doctest::Approx(before + 3.0));  // re-baked live
    CHECK(s.history.undoCount() == 0);
    CHECK(hasUnsavedChanges(s));
    app::endVelocityDrag(s);
    CHECK(s.history.undoCount() == 1);
    CHECK_FALSE(s.velocityView.dragging);
    CHECK(app::undoEdit(s));
    CHECK(s.document.keyframes[2].velocity == before);
    CHECK(s.history.undoCount() == 0);
}

TEST_CASE("velocity drag: the value is clamped to [0, kMaxVelocity], NaN is ignored, no change no step") {
    struct Case {
        double asked, expected;
    };
    const Case cases[] = {{-3.0, 0.0}, {-0.0, 0.0}, {0.0, 0.0}, {1.5, 1.5}, {1e12, campath::kMaxVelocity},
                          {INFINITY, campath::kMaxVelocity}, {-INFINITY, 0.0}};
    for (const Case& c : cases) {
        CAPTURE(c.asked);
        app::EditorState s;
        app::replaceDocument(s, straightPath(4), "");
        REQUIRE(app::beginVelocityDrag(s, 1));
        CHECK(app::dragVelocity(s, c.asked) == c.expected);
        CHECK(s.document.keyframes[1].velocity == c.expected);
        app::endVelocityDrag(s);
    }
    app::EditorState s;
    app::replaceDocument(s, straightPath(4), "");
    const double v = s.document.keyframes[1].velocity;
    CHECK(app::dragVelocity(s, 7.0) == 0.0);  // no drag: nothing
    CHECK(s.document.keyframes[1].velocity == v);
    REQUIRE(app::beginVelocityDrag(s, 1));
    CHECK(app::dragVelocity(s, NAN) == v);
    CHECK(app::dragVelocity(s, v) == v);
    app::endVelocityDrag(s);
    CHECK(s.history.undoCount() == 0);
}

TEST_CASE("velocity drag: keys whose velocity the path solves do not drag, and say why") {
    struct Case {
        const char* what;
        void (*edit)(Document&);
        std::size_t key;
        const char* reason;  // a part of the reason; "" when the key drags
    };
    const Case cases[] = {
        {"a free key drags", [](Document&) {}, 2, ""},
        {"a hold", [](Document& d) { auto k = d.keyframes[2]; k.hold = 1.0; d.keyframes.set(2, k); }, 2, "hold"},
        {"a pinned segment after", [](Document& d) { auto k = d.keyframes[2]; k.duration = 9.0; d.keyframes.set(2, k); },
         2, "segment 3-4 has a pinned duration"},
        {"a pinned segment before", [](Document& d) { auto k = d.keyframes[1]; k.duration = 9.0; d.keyframes.set(1, k); },
         2, "segment 2-3 has a pinned duration"},
        {"the key beyond the pin drags", [](Document& d) { auto k = d.keyframes[0]; k.duration = 9.0; d.keyframes.set(0, k); },
         3, ""},
        {"the total duration", [](Document& d) { d.settings.duration = 100.0; }, 2, "total duration"},
        {"out of range", [](Document&) {}, 9, "no such keyframe"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.what);
        Document d = straightPath(5);
        c.edit(d);
        app::EditorState s;
        app::replaceDocument(s, d, "");
        const std::string reason = app::velocityLockReason(s, c.key);
        if (*c.reason == '\0') {
            CHECK(reason == "");
            CHECK(app::beginVelocityDrag(s, c.key));
            app::endVelocityDrag(s);
        } else {
            CHECK(reason.find(c.reason) != std::string::npos);
            const Document before = s.document;
            CHECK_FALSE(app::beginVelocityDrag(s, c.key));
            CHECK_FALSE(s.velocityView.dragging);
            CHECK(s.document == before);
        }
    }
}

TEST_CASE("velocity samples: v(t) at evenly spaced times of the visible range, s(t) integrates it") {
    app::EditorState s;
    app::replaceDocument(s, straightPath(6), "");
    app::VelocityPlotSamples& p = s.velocityView.samples;
    const double duration = s.path.duration();
    app::refreshVelocitySamples(p, s.path, s.pathRevision, -5.0, duration + 5.0, 400, true);
    REQUIRE(p.times.size() == 400);
    CHECK(p.times.front() == 0.0);  // clamped to the path
    CHECK(p.times.back() == duration);
    double length = 0.0;
    for (std::size_t i = 0; i < s.path.segmentCount(); ++i) length += s.path.segment(i).length;
    CHECK(p.distances.front() == 0.0);
    CHECK(p.distances.back() == doctest::Approx(length).epsilon(1e-3));
    for (std::size_t j = 0; j < p.times.size(); j += 37) CHECK(p.speeds[j] == s.path.speedAt(p.times[j]));
    REQUIRE(p.segmentLengths.size() == 5);
    double travelled = 0.0;
    for (std::size_t i = 0; i < 6; ++i) {
        CHECK(app::distanceAt(p, s.path, s.path.keyframeTime(i)) == doctest::Approx(travelled));
        if (i < 5) travelled += s.path.segment(i).length;
    }
    // A zoomed range starts at s(t0), not at 0.
    const double t0 = duration * 0.4, t1 = duration * 0.6;
    app::refreshVelocitySamples(p, s.path, s.pathRevision, t0, t1, 50, true);
    CHECK(p.times.front() == t0);
    CHECK(p.distances.front() == doctest::Approx(app::distanceAt(p, s.path, t0)));
    CHECK(p.distances.front() > 0.0);
    // Unchanged inputs keep the samples; an edit takes them again.
    const std::uint64_t taken = p.curveRevision;
    app::refreshVelocitySamples(p, s.path, s.pathRevision, t0, t1, 50, true);
    CHECK(p.curveRevision == taken);
    Keyframe k = s.document.keyframes[3];
    k.velocity = 9.0;
    app::setKeyframe(s, 3, k);
    app::refreshVelocitySamples(p, s.path, s.pathRevision, t0, t1, 50, true);
    CHECK(p.curveRevision != taken);
    for (std::size_t i = 0; i < 5; ++i) CHECK(p.segmentLengths.value(i) == s.path.segment(i).length);
    for (std::size_t j = 0; j < p.times.size(); j += 7) CHECK(p.speeds[j] == s.path.speedAt(p.times[j]));
    // Without distances none are kept; too few keys: no samples.
    app::refreshVelocitySamples(p, s.path, s.pathRevision, t0, t1, 50, false);
    CHECK(p.distances.empty());
    app::replaceDocument(s, straightPath(1), "");
    app::refreshVelocitySamples(p, s.path, s.pathRevision, 0, 1, 50, true);
    CHECK(p.times.empty());
}

TEST_CASE("keyframe list: a typed value is one undo step, clamped to the field's range, NaN refused") {
    struct Case {
        app::KeyField field;
        std::vector<double> typed;
        std::vector<double> stored;
        const char* message;  // "" when nothing changes
    };
    const Case cases[] = {
        {app::KeyField::Velocity, {3.25}, {3.25}, "velocity of key 2 set to 3.25"},
        {app::KeyField::Velocity, {-1.0}, {0.0}, "velocity of key 2 set to 0 (clamped to 0 u/s)"},
        {app::KeyField::Fov, {200.0}, {179.0}, "fov of key 2 set to 179 (clamped to 179 deg)"},
        {app::KeyField::TangentLength, {5.0}, {5.0}, "tangent length of key 2 set to 5"},
        {app::KeyField::Roll, {-45.0}, {-45.0}, "roll of key 2 set to -45"},
        {app::KeyField::Position, {1.0, 2.0, 3.0}, {1.0, 2.0, 3.0}, "position of key 2 set to (1, 2, 3)"},
        {app::KeyField::LookAt, {0.0, 2e5, 1.0}, {0.0, 1e5, 1.0}, "look at of key 2 set to (0, 100000, 1) (clamped to 100000)"},
    };
    for (const Case& c : cases) {
        CAPTURE(app::keyFieldName(c.field));
        app::EditorState s;
        app::replaceDocument(s, straightPath(3), "");
        const Document before = s.document;
        CHECK(app::applyKeyField(s, 1, c.field, c.typed.data()) == c.message);
        double stored[3];
        app::readKeyField(s.document.keyframes[1], c.field, stored);
        for (std::size_t i = 0; i < c.stored.size(); ++i) CHECK(stored[i] == c.stored[i]);
        CHECK(s.history.undoCount() == 1);
        CHECK(app::undoEdit(s));
        CHECK(s.document == before);
    }
    app::EditorState s;
    app::replaceDocument(s, straightPath(3), "");
    const Document before = s.document;
    const double nan[3] = {NAN, 0, 0};
    CHECK(app::applyKeyField(s, 1, app::KeyField::Velocity, nan) == "velocity of key 2: not a number, unchanged");
    const double same[1] = {before.keyframes[1].velocity};
    CHECK(app::applyKeyField(s, 1, app::KeyField::Velocity, same) == "");
    CHECK(app::applyKeyField(s, 7, app::KeyField::Velocity, same) == "");
    CHECK(s.document == before);
    CHECK(s.history.undoCount() == 0);
}

TEST_CASE("bench edit: --bench-edit velocity drags a key's velocity every frame, one undo step in all") {
    std::string error;
    const auto o = app::parseEditorOptions({"--bench-frames", "5", "--bench-edit", "velocity", "f.json"}, error);
    REQUIRE(o);
    CHECK(o->benchEdit == app::BenchEdit::Velocity);
    CHECK_FALSE(app::parseEditorOptions({"--bench-frames", "5", "--bench-edit", "fov"}, error));
    CHECK(error == "--bench-edit needs what to edit: velocity or gizmo");
    CHECK_FALSE(app::parseEditorOptions({"--bench-edit", "velocity"}, error));
    CHECK(error == "--bench-edit needs --bench-frames N");

    app::EditorState s;
    app::replaceDocument(s, straightPath(9), "");
    double previous = -1.0;
    for (int frame = 0; frame < 40; ++frame) {
        const std::uint64_t revision = s.pathRevision.current();
        app::benchEditFrame(s, app::BenchEdit::Velocity, frame);
        REQUIRE(s.velocityView.dragging);
        CHECK(s.pathRevision.current() != revision);
        const double v = s.document.keyframes[s.velocityView.dragKey].velocity;
        CHECK(v != previous);
        CHECK(v >= 0.0);
        previous = v;
    }
    CHECK(s.velocityView.dragKey == 4);
    app::endBenchEdit(s);
    CHECK(s.history.undoCount() == 1);
    // No draggable key from the middle on: nothing happens.
    Document held = straightPath(4);
    for (std::size_t i = 2; i < 4; ++i) {
        Keyframe k = held.keyframes[i];
        k.hold = 1.0;
        held.keyframes.set(i, k);
    }
    app::replaceDocument(s, held, "");
    app::benchEditFrame(s, app::BenchEdit::Velocity, 0);
    CHECK_FALSE(s.velocityView.dragging);
    CHECK(s.history.undoCount() == 0);
}

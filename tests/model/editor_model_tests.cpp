// Unit tests of the editor's GUI-free parts: undo history, edits through document_edits, capture,
// playback clock, frame statistics, ray casts against the test scene, config text, fly camera.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>

#include "model/document_edits.h"
#include "model/editor_config.h"
#include "model/editor_options.h"
#include "model/editor_state.h"
#include "model/fly_camera.h"
#include "model/frame_stats.h"
#include "model/keyframe_capture.h"
#include "model/playback.h"
#include "model/demo_scene.h"
#include "model/undo_history.h"

using campath::Document;
using campath::Keyframe;

namespace {

Keyframe key(double x, double velocity = 2.0) {
    Keyframe k;
    k.position = {x, 2.0, 0.0};
    k.lookAt = {x + 1.0, 2.0, 0.0};
    k.velocity = velocity;
    k.tangentLength = 3.0;
    return k;
}

Document documentWith(int n) {
    std::vector<Keyframe> keys;
    for (int i = 0; i < n; ++i) keys.push_back(key(4.0 * i));
    Document d;
    d.keyframes = campath::KeyframeList(keys);
    return d;
}

}  // namespace

TEST_CASE("undo history: record, undo, redo restore documents and revisions") {
    app::UndoHistory h;
    Document a = documentWith(2), b = documentWith(3);
    const auto r0 = h.revision();
    Document live = b;
    h.record(a);
    const auto r1 = h.revision();
    CHECK(r1 != r0);
    CHECK(h.undo(live));
    CHECK(live == a);
    CHECK(h.revision() == r0);
    CHECK(h.redo(live));
    CHECK(live == b);
    CHECK(h.revision() == r1);
    CHECK_FALSE(h.redo(live));
}

TEST_CASE("undo history: a new edit drops the redo steps; the limit drops the oldest") {
    app::UndoHistory h(2);
    Document live = documentWith(1);
    for (int i = 2; i <= 4; ++i) {
        const Document before = live;
        live = documentWith(i);
        h.record(before);
    }
    CHECK(h.undoCount() == 2);
    CHECK(h.undo(live));
    CHECK(h.canRedo());
    const Document before = live;
    live = documentWith(9);
    h.record(before);
    CHECK_FALSE(h.canRedo());
}

TEST_CASE("edits: insert from view goes after the current key, undo and redo it, dirty mark follows") {
    app::EditorState s;
    app::replaceDocument(s, documentWith(3), "x.json");
    CHECK_FALSE(app::hasUnsavedChanges(s));
    s.camera.position = {100.0, 5.0, 100.0};  // outside the scene: nothing is hit
    app::lookAlong(s.camera, {0.0, 0.0, -1.0});
    app::insertKeyframeFromView(s);
    REQUIRE(s.document.keyframes.size() == 4);
    CHECK(s.document.keyframes.current() == 1);
    const Keyframe& k = s.document.keyframes[1];
    CHECK(k.position == glm::dvec3(100.0, 5.0, 100.0));
    CHECK(k.velocity == 2.0);
    CHECK(k.tangentLength == 3.0);
    CHECK(glm::length(k.lookAt - k.position) == doctest::Approx(1.0));  // current key's look distance
    CHECK(s.path.keyframeCount() == 4);
    CHECK(app::hasUnsavedChanges(s));
    CHECK(app::undoEdit(s));
    CHECK(s.document.keyframes.size() == 3);
    CHECK(s.path.keyframeCount() == 3);
    CHECK_FALSE(app::hasUnsavedChanges(s));
    CHECK(app::redoEdit(s));
    CHECK(s.document.keyframes.size() == 4);
}

TEST_CASE("edits: an import replaces the document as a new untitled one in one undo step") {
    app::EditorState s;
    app::replaceDocument(s, documentWith(3), "x.json");
    const Document before = s.document;
    Document imported = documentWith(5);
    imported.settings.tangentMode = campath::TangentMode::CatmullRom;
    app::importDocument(s, imported);
    CHECK(s.document == imported);
    CHECK(s.path.keyframeCount() == 5);
    CHECK(s.filePath.empty());  // never saved over x.json
    CHECK(app::hasUnsavedChanges(s));
    CHECK(app::undoEdit(s));
    CHECK(s.document == before);
    CHECK(s.path.keyframeCount() == 3);
    CHECK_FALSE(app::undoEdit(s));  // one step: nothing before it
    CHECK(app::redoEdit(s));
    CHECK(s.document == imported);
}

TEST_CASE("edits: one widget edit with many changes is one undo step") {
    app::EditorState s;
    app::replaceDocument(s, documentWith(5), "");
    const Document original = s.document;
    app::beginWidgetEdit(s);
    for (int i = 1; i <= 20; ++i) {
        Keyframe k = s.document.keyframes[2];
        k.tangentLength = 3.0 + 0.1 * i;
        app::setKeyframe(s, 2, k);
    }
    app::endWidgetEdit(s);
    CHECK(s.history.undoCount() == 1);
    CHECK(glm::length(s.path.keyTangent(2)) == doctest::Approx(5.0));
    CHECK(app::undoEdit(s));
    CHECK(s.document == original);
}

TEST_CASE("path revision: a key update is TimingOnly exactly when only velocity, hold or duration changed") {
    const Keyframe base = documentWith(3).keyframes[1];
    struct Case {
        const char* what;
        void (*change)(Keyframe&);
        app::KeyChange expected;
    };
    const Case cases[] = {
        {"nothing", [](Keyframe&) {}, app::KeyChange::Geometry},
        {"velocity", [](Keyframe& k) { k.velocity += 0.5; }, app::KeyChange::TimingOnly},
        {"hold", [](Keyframe& k) { k.hold = 2.0; }, app::KeyChange::TimingOnly},
        {"duration", [](Keyframe& k) { k.duration = 3.0; }, app::KeyChange::TimingOnly},
        {"velocity and hold", [](Keyframe& k) { k.velocity += 1.0; k.hold = 1.0; }, app::KeyChange::TimingOnly},
        {"position", [](Keyframe& k) { k.position.x += 1.0; }, app::KeyChange::Geometry},
        {"lookAt", [](Keyframe& k) { k.lookAt.y += 1.0; }, app::KeyChange::Geometry},
        {"tangent length", [](Keyframe& k) { k.tangentLength += 1.0; }, app::KeyChange::Geometry},
        {"fov", [](Keyframe& k) { k.fov += 5.0; }, app::KeyChange::Geometry},
        {"roll", [](Keyframe& k) { k.roll += 5.0; }, app::KeyChange::Geometry},
        {"velocity and position", [](Keyframe& k) { k.velocity += 1.0; k.position.z += 1.0; }, app::KeyChange::Geometry},
    };
    for (const Case& c : cases) {
        CAPTURE(c.what);
        Keyframe after = base;
        c.change(after);
        CHECK(app::classifyKeyChange(base, after) == c.expected);
    }
}

TEST_CASE("path revision: after a velocity edit the geometry is unchanged, after a position edit it changed") {
    app::EditorState s;
    app::replaceDocument(s, documentWith(12), "");  // 2 of 12 keys: updated one by one, not re-baked
    const std::uint64_t seen = s.pathRevision.current();
    CHECK_FALSE(s.pathRevision.geometryChangedSince(seen));
    Keyframe k = s.document.keyframes[2];
    k.velocity += 1.0;
    app::setKeyframe(s, 2, k);
    CHECK(s.pathRevision.current() > seen);
    CHECK_FALSE(s.pathRevision.geometryChangedSince(seen));
    REQUIRE(s.pathRevision.keysChangedSince(seen));  // the timing consumers still see key 2
    CHECK(s.pathRevision.keysChangedSince(seen)->first == 2);
    std::vector<std::size_t> indices = {1, 3};
    std::vector<Keyframe> keys = {s.document.keyframes[1], s.document.keyframes[3]};
    keys[0].hold = 1.0;
    keys[1].velocity += 2.0;
    app::setKeyframes(s, indices, keys);
    CHECK_FALSE(s.pathRevision.geometryChangedSince(seen));
    keys[1].position.y += 1.0;
    app::setKeyframes(s, indices, keys);
    CHECK(s.pathRevision.geometryChangedSince(seen));
    const std::uint64_t moved = s.pathRevision.current();
    k = s.document.keyframes[4];
    k.position.x += 1.0;
    app::setKeyframe(s, 4, k);
    CHECK(s.pathRevision.geometryChangedSince(moved));
}

TEST_CASE("path revision: each consumer sees the keys changed since the revision it last used") {
    app::PathRevision r;
    CHECK(r.rebuiltSince(0));
    r.markAll(10);
    const std::uint64_t uploaded = r.current();
    CHECK_FALSE(r.rebuiltSince(uploaded));
    CHECK_FALSE(r.keysChangedSince(uploaded));
    r.markKey(7);
    const std::uint64_t afterSeven = r.current();
    r.markKey(3);
    const std::optional<app::KeyRange> sinceUpload = r.keysChangedSince(uploaded);
    REQUIRE(sinceUpload);
    CHECK(sinceUpload->first == 3);
    CHECK(sinceUpload->last == 7);
    const std::optional<app::KeyRange> sinceSeven = r.keysChangedSince(afterSeven);
    REQUIRE(sinceSeven);
    CHECK(sinceSeven->first == 3);
    CHECK(sinceSeven->last == 3);
    r.markAll(4);
    CHECK(r.rebuiltSince(afterSeven));
}

TEST_CASE("edits: a settings change is one undo step, or part of the widget edit it happens in") {
    app::EditorState s;
    app::replaceDocument(s, documentWith(4), "");
    const Document original = s.document;
    campath::PathSettings settings = s.document.settings;
    settings.tangentMode = campath::TangentMode::CatmullRom;
    app::setPathSettings(s, settings);
    CHECK(s.history.undoCount() == 1);
    CHECK(s.path.settings() == settings);
    app::beginWidgetEdit(s);
    for (int i = 1; i <= 10; ++i) {
        settings.easeFraction = 0.02 * i;
        app::setPathSettings(s, settings);
    }
    app::endWidgetEdit(s);
    CHECK(s.history.undoCount() == 2);
    CHECK(s.path.settings().easeFraction == doctest::Approx(0.2));
    app::setPathSettings(s, settings);  // no change
    CHECK(s.history.undoCount() == 2);
    CHECK(app::undoEdit(s));
    CHECK(app::undoEdit(s));
    CHECK(s.document == original);
}

TEST_CASE("edits: navigation moves the current key within the list, records nothing") {
    app::EditorState s;
    app::replaceDocument(s, documentWith(3), "");
    app::stepSelection(s, app::KeyStep::Last);
    CHECK(s.document.keyframes.current() == 2);
    app::stepSelection(s, app::KeyStep::Next);
    CHECK(s.document.keyframes.current() == 2);
    app::stepSelection(s, app::KeyStep::Previous);
    CHECK(s.document.keyframes.current() == 1);
    app::stepSelection(s, app::KeyStep::First);
    CHECK(s.document.keyframes.current() == 0);
    app::stepSelection(s, app::KeyStep::Previous);
    CHECK(s.document.keyframes.current() == 0);
    CHECK(s.history.undoCount() == 0);
    CHECK_FALSE(app::hasUnsavedChanges(s));
}

TEST_CASE("edits: every change of the baked path counts up pathRevision, selection does not") {
    app::EditorState s;
    app::replaceDocument(s, documentWith(4), "");
    std::uint64_t revision = s.pathRevision.current();
    Keyframe k = s.document.keyframes[1];
    k.velocity = 3.5;
    app::setKeyframe(s, 1, k);  // incremental update of the path
    CHECK(s.pathRevision.current() > revision);
    revision = s.pathRevision.current();
    app::setKeyframe(s, 1, k);  // no change
    CHECK(s.pathRevision.current() == revision);
    app::selectKeyframe(s, 2);
    CHECK(s.pathRevision.current() == revision);
    app::insertEmptyKeyframe(s);
    CHECK(s.pathRevision.current() > revision);
    revision = s.pathRevision.current();
    CHECK(app::undoEdit(s));
    CHECK(s.pathRevision.current() > revision);
    revision = s.pathRevision.current();
    app::replaceDocument(s, documentWith(2), "");
    CHECK(s.pathRevision.current() > revision);
}

TEST_CASE("edits: a widget edit without changes records nothing") {
    app::EditorState s;
    app::replaceDocument(s, documentWith(2), "");
    app::beginWidgetEdit(s);
    app::endWidgetEdit(s);
    CHECK(s.history.undoCount() == 0);
}

TEST_CASE("edits: an empty keyframe keeps the path finite") {
    app::EditorState s;
    app::replaceDocument(s, documentWith(3), "");
    app::insertEmptyKeyframe(s);
    REQUIRE(s.document.keyframes.size() == 4);
    for (int i = 0; i <= 20; ++i) {
        const campath::CameraPose p = s.path.evaluate(s.path.duration() * i / 20.0);
        CHECK(std::isfinite(p.position.x));
        CHECK(std::isfinite(p.frame.forward.y));
    }
}

TEST_CASE("capture: focus distance from the hit, else the current key, else the default") {
    const glm::dvec3 eye(0, 2, 10), fwd(0, 0, -1);
    Keyframe cur = key(0.0, 7.0);
    cur.lookAt = cur.position + glm::dvec3(0, 0, 4);
    Keyframe k = app::captureKeyframe(eye, fwd, 3.0, &cur);
    CHECK(k.lookAt.z == doctest::Approx(7.0));
    CHECK(k.velocity == 7.0);
    k = app::captureKeyframe(eye, fwd, std::nullopt, &cur);
    CHECK(k.lookAt.z == doctest::Approx(6.0));
    k = app::captureKeyframe(eye, fwd, std::nullopt, nullptr);
    CHECK(k.velocity == app::kFirstKeyVelocity);
    CHECK(k.tangentLength == app::kFirstKeyTangentLength);
    CHECK(k.lookAt.z == doctest::Approx(10.0 - app::kDefaultLookDistance));
}

TEST_CASE("scene: rays hit the ground, boxes, and miss the sky") {
    const app::DemoScene scene = app::makeDemoScene();
    const auto ground = app::castRay(scene, {20, 10, 20}, {0, -1, 0});
    REQUIRE(ground);
    CHECK(*ground == doctest::Approx(10.0));
    CHECK_FALSE(app::castRay(scene, {-12, 2, 2}, {0, 1, 0}));
    // The arch's left leg spans x 0.2..1.2 at z in -0.6..0.6.
    const auto leg = app::castRay(scene, {-10, 1, 0}, {1, 0, 0});
    REQUIRE(leg);
    CHECK(*leg <= 10.2 + 1e-9);
}

TEST_CASE("playback: loops, stops at the end, clamps") {
    app::Playback p;
    app::togglePlay(p, 10.0);
    app::advancePlayback(p, 12.0, 10.0);
    CHECK(p.time == doctest::Approx(2.0));
    p.loop = false;
    app::advancePlayback(p, 20.0, 10.0);
    CHECK(p.time == 10.0);
    CHECK_FALSE(p.playing);
    app::advancePlayback(p, 0.0, 4.0);
    CHECK(p.time == 4.0);
    app::stopPlayback(p);
    CHECK(p.time == 0.0);
}

TEST_CASE("frame stats: median and 95th percentile") {
    std::vector<double> ms;
    for (int i = 1; i <= 100; ++i) ms.push_back(i);
    const app::FrameStats s = app::summarizeFrameTimes(ms);
    CHECK(s.medianMs == doctest::Approx(50.5));
    CHECK(s.p95Ms == 95.0);
    CHECK(app::summarizeFrameTimes({}).frames == 0);
}

TEST_CASE("config: text round trip, bad lines ignored") {
    app::EditorConfig c;
    c.windowWidth = 1000;
    app::rememberRecentFile(c, "/a.json");
    app::rememberRecentFile(c, "/b.json");
    app::rememberRecentFile(c, "/a.json");
    const app::EditorConfig back = app::parseConfig(app::formatConfig(c) + "garbage\nwindowHeight=oops\n");
    CHECK(back.windowWidth == 1000);
    CHECK(back.windowHeight == 720);
    REQUIRE(back.recentFiles.size() == 2);
    CHECK(back.recentFiles[0] == "/a.json");
}

TEST_CASE("config: every panel's visibility round-trips alone; bad values keep the default") {
    // Each panel closed on its own: exactly that one comes back closed.
    bool app::PanelVisibility::*flags[] = {&app::PanelVisibility::viewport, &app::PanelVisibility::sheet,
                                           &app::PanelVisibility::keyframes, &app::PanelVisibility::velocity,
                                           &app::PanelVisibility::settings};
    for (auto closed : flags) {
        app::EditorConfig c;
        c.panels.*closed = false;
        const app::EditorConfig back = app::parseConfig(app::formatConfig(c));
        for (auto flag : flags) CHECK(back.panels.*flag == (flag != closed));
    }
    struct Row {
        const char* line;
        bool sheet;  // panels.sheet after parsing it
    } rows[] = {{"panel.sheet=0", false}, {"panel.sheet=1", true}, {"panel.sheet=yes", true},
                {"panel.sheet=", true},   {"panel.sheet=00", true}, {"panel.sheets=0", true}};
    for (const Row& r : rows) {
        CAPTURE(r.line);
        CHECK(app::parseConfig(std::string(r.line) + "\n").panels.sheet == r.sheet);
    }
}

TEST_CASE("config: an editor.ini of the splitter layout still reads, its panel sizes ignored") {
    const char* old = "# camera-editor settings, rewritten on exit\nwindowWidth=1500\nwindowHeight=900\n"
                      "sheetWidth=440\nvelocityHeight=210\nsliderStripWidth=380\nrecent=/x.json\n";
    const app::EditorConfig c = app::parseConfig(old);
    CHECK(c.windowWidth == 1500);
    CHECK(c.windowHeight == 900);
    REQUIRE(c.recentFiles.size() == 1);
    CHECK(c.recentFiles[0] == "/x.json");
    CHECK(app::formatConfig(c).find("sheetWidth") == std::string::npos);
    CHECK(c.panels.viewport);
    CHECK(c.panels.settings);
}

TEST_CASE("config and options: View > Splats as points round-trips, --splats-as-points sets it") {
    struct Row {
        const char* text;  // editor.ini text
        bool asPoints;     // splatsAsPoints after parsing it
    } rows[] = {{"", false}, {"view.splatsAsPoints=1\n", true}, {"view.splatsAsPoints=0\n", false},
                {"view.splatsAsPoints=yes\n", false}, {"view.splatsAsPoint=1\n", false}};
    for (const Row& r : rows) {
        CAPTURE(r.text);
        const app::EditorConfig c = app::parseConfig(r.text);
        CHECK(c.splatsAsPoints == r.asPoints);
        CHECK(app::parseConfig(app::formatConfig(c)).splatsAsPoints == r.asPoints);
    }
    std::string error;
    const auto with = app::parseEditorOptions({"--screenshot", "a.png", "--splats-as-points", "f.json"}, error);
    REQUIRE(with);
    CHECK(with->splatsAsPoints);
    CHECK(with->file == "f.json");
    const auto without = app::parseEditorOptions({"--screenshot", "a.png", "f.json"}, error);
    REQUIRE(without);
    CHECK_FALSE(without->splatsAsPoints);
}

TEST_CASE("options: screenshot, frames, bench, file") {
    std::string error;
    auto o = app::parseEditorOptions({"--screenshot", "x.png", "--frames", "5", "scene.json"}, error);
    REQUIRE(o);
    CHECK(o->screenshotPath == "x.png");
    CHECK(o->frames == 5);
    CHECK(o->file == "scene.json");
    CHECK(o->automated());
    CHECK_FALSE(app::parseEditorOptions({"--frames", "0"}, error));
    CHECK_FALSE(app::parseEditorOptions({"a.json", "b.json"}, error));
}

TEST_CASE("fly camera: forward, orbit keeps the distance") {
    app::FlyCamera c;
    app::lookAlong(c, {1, 0, 0});
    CHECK(app::cameraForward(c).x == doctest::Approx(1.0));
    c.position = {0, 0, 0};
    app::flyCamera(c, {0, 0, 1}, 2.0);
    CHECK(c.position.x == doctest::Approx(2.0 * c.speed));
    const glm::dvec3 pivot = c.position + app::cameraForward(c) * 5.0;
    app::orbitCamera(c, pivot, 30.0, 10.0);
    CHECK(glm::length(pivot - c.position) == doctest::Approx(5.0));
}

TEST_CASE("edits: dragging a tangent length on a 1000-key path stays fast (incremental re-bake)") {
    app::EditorState s;
    std::vector<Keyframe> keys;
    for (int i = 0; i < 1000; ++i) {
        Keyframe k = key(0.0);
        k.position = {14.0 * std::cos(i * 0.157), 2.0 + 0.004 * i, 14.0 * std::sin(i * 0.157)};
        k.lookAt = {0.0, 2.0, 0.0};
        keys.push_back(k);
    }
    Document d;
    d.keyframes = campath::KeyframeList(keys);
    app::replaceDocument(s, d, "");
    const std::uint64_t beforeDrag = s.pathRevision.current();
    app::beginWidgetEdit(s);
    const auto start = std::chrono::steady_clock::now();
    const int steps = 200;  // a drag of 200 frames
    for (int i = 0; i < steps; ++i) {
        Keyframe k = s.document.keyframes[500];
        k.tangentLength = 2.5 + 0.01 * i;
        app::setKeyframe(s, 500, k);
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / steps;
    app::endWidgetEdit(s);
    // Reported, not asserted: speed targets are benchmarks. The drag re-bakes incrementally and
    // the result equals a full bake.
    MESSAGE("one tangent-length drag step on 1000 keys: " << ms << " ms");
    const campath::CameraPath full(s.document);
    CHECK(full.duration() == doctest::Approx(s.path.duration()).epsilon(1e-12));
    CHECK(s.history.undoCount() == 1);
    // Only key 500 changed: the renderer re-uploads the geometry around it, not the whole path.
    CHECK_FALSE(s.pathRevision.rebuiltSince(beforeDrag));
    const std::optional<app::KeyRange> changed = s.pathRevision.keysChangedSince(beforeDrag);
    REQUIRE(changed);
    CHECK(changed->first == 500);
    CHECK(changed->last == 500);
}

TEST_CASE("edits: a pinned duration and a hold through setKeyframe; undo restores them") {
    app::EditorState s;
    app::replaceDocument(s, documentWith(4), "");
    const Document original = s.document;
    REQUIRE(s.path.segment(1).duration != doctest::Approx(7.5));
    Keyframe k = s.document.keyframes[1];
    k.duration = 7.5;
    app::setKeyframe(s, 1, k);
    CHECK(s.path.segment(1).pinned);
    CHECK(s.path.segment(1).duration == doctest::Approx(7.5).epsilon(1e-12));
    CHECK((s.path.velocitySolved(1) || s.path.velocitySolved(2)));
    CHECK(s.diagnostics.empty());
    // One drag of the hold field: one undo step; the path rests at key 3 with speed 0.
    app::beginWidgetEdit(s);
    for (int i = 1; i <= 10; ++i) {
        k = s.document.keyframes[2];
        k.hold = 0.1 * i;
        app::setKeyframe(s, 2, k);
    }
    app::endWidgetEdit(s);
    CHECK(s.history.undoCount() == 2);
    CHECK(s.path.keyframeHold(2) == doctest::Approx(1.0));
    CHECK(s.path.solvedVelocity(2) == 0.0);
    CHECK(s.path.segment(1).duration == doctest::Approx(7.5).epsilon(1e-12));
    const double arrival = s.path.keyframeTime(2);
    for (double f : {0.01, 0.5, 0.99}) CHECK(s.path.speedAt(arrival + f * 1.0) == 0.0);
    CHECK(s.path.speedAt(arrival + 1.5) > 0.0);
    CHECK(app::undoEdit(s));
    CHECK(s.document.keyframes[2].hold == 0.0);
    CHECK(s.document.keyframes[1].duration == 7.5);
    CHECK(app::undoEdit(s));
    CHECK(s.document == original);
    CHECK_FALSE(s.document.keyframes[1].duration);
    CHECK_FALSE(s.path.segment(1).pinned);
    CHECK_FALSE(s.path.velocitySolved(1));
    CHECK(app::redoEdit(s));
    CHECK(s.path.segment(1).duration == doctest::Approx(7.5).epsilon(1e-12));
}

TEST_CASE("edits: total duration, closed and tension through setPathSettings; undo restores them") {
    app::EditorState s;
    app::replaceDocument(s, documentWith(4), "");
    const Document original = s.document;
    campath::PathSettings settings = s.document.settings;
    settings.closed = true;
    app::setPathSettings(s, settings);
    CHECK(s.path.segmentCount() == 4);
    settings.duration = 20.0;
    app::setPathSettings(s, settings);
    CHECK(s.path.duration() == doctest::Approx(20.0).epsilon(1e-12));
    settings.tangentMode = campath::TangentMode::CatmullRom;
    app::setPathSettings(s, settings);
    // One drag of the tension slider: one undo step.
    app::beginWidgetEdit(s);
    for (int i = 1; i <= 5; ++i) {
        settings.tension = 0.1 * i;
        app::setPathSettings(s, settings);
    }
    app::endWidgetEdit(s);
    CHECK(s.history.undoCount() == 4);
    CHECK(s.path.settings().tension == doctest::Approx(0.5));
    CHECK(app::undoEdit(s));
    CHECK(s.document.settings.tension == 0.0);
    CHECK(app::undoEdit(s));
    CHECK(app::undoEdit(s));
    CHECK_FALSE(s.document.settings.duration);
    CHECK(s.document.settings.closed);
    CHECK(app::undoEdit(s));
    CHECK(s.document == original);
    CHECK(s.path.segmentCount() == 3);
}

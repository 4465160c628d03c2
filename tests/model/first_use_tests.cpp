// What a first-time user tripped over (issue 14, items 2-8), tested on the GUI-free model:
// Insert puts the key on the path, a capture at the current key's pose is refused, the editor and
// the CLI agree on what is valid, undo names its step, plurals, overlays in look-through, the
// orbit pivot and the wheel dolly.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <fcntl.h>
#include <unistd.h>

#include "campath/document_check.h"
#include "campath/scene_file.h"
#include "cli/cli.h"
#include "model/count_text.h"
#include "model/document_edits.h"
#include "model/edit_description.h"
#include "model/editor_state.h"
#include "model/keyframe_capture.h"
#include "model/path_insertion.h"
#include "model/view_navigation.h"
#include "model/view_toggles.h"

using campath::Document;
using campath::Keyframe;

namespace {

Keyframe key(glm::dvec3 p, glm::dvec3 look, double velocity = 2.0, double tangent = 3.0) {
    Keyframe k;
    k.position = p;
    k.lookAt = look;
    k.velocity = velocity;
    k.tangentLength = tangent;
    return k;
}

Document line(int n, double velocity = 2.0) {
    std::vector<Keyframe> keys;
    for (int i = 0; i < n; ++i) keys.push_back(key({4.0 * i, 2.0, 0.0}, {4.0 * i + 1.0, 2.0, -1.0}, velocity));
    Document d;
    d.keyframes = campath::KeyframeList(keys);
    return d;
}

// A random path: 2-7 keys, random poses, speeds, tangents, fov, roll; random tangent mode, view
// interpolation and closed flag; a random current key.
Document randomDocument(std::mt19937& rng) {
    std::uniform_real_distribution<double> coord(-20.0, 20.0), speed(0.5, 6.0), tangent(0.5, 8.0), fov(30.0, 100.0),
        roll(-40.0, 40.0), look(2.0, 15.0);
    const int n = std::uniform_int_distribution<int>(2, 7)(rng);
    std::vector<Keyframe> keys;
    for (int i = 0; i < n; ++i) {
        Keyframe k = key({coord(rng), coord(rng) * 0.3, coord(rng)}, {0, 0, 0}, speed(rng), tangent(rng));
        glm::dvec3 dir(coord(rng), coord(rng) * 0.2, coord(rng));
        if (glm::length(dir) < 1e-3) dir = {1, 0, 0};
        k.lookAt = k.position + glm::normalize(dir) * look(rng);
        k.fov = fov(rng);
        k.roll = roll(rng);
        keys.push_back(k);
    }
    Document d;
    d.keyframes = campath::KeyframeList(keys);
    d.settings.tangentMode = rng() % 2 ? campath::TangentMode::View : campath::TangentMode::CatmullRom;
    d.settings.viewInterpolation = rng() % 2 ? campath::ViewInterpolation::Slerp : campath::ViewInterpolation::Smooth;
    d.settings.closed = rng() % 3 == 0;
    d.keyframes.setCurrent(std::uniform_int_distribution<std::size_t>(0, keys.size() - 1)(rng));
    return d;
}

// Distance from p to segment i of `path`: a coarse scan of u, then golden-section refinement.
double distanceToSegment(const campath::CameraPath& path, std::size_t i, const glm::dvec3& p) {
    const auto at = [&](double u) { return glm::length(path.curvePoint(i, u) - p); };
    double best = 0.0, bestDistance = at(0.0);
    for (int j = 1; j <= 2000; ++j) {
        const double u = j / 2000.0;
        if (at(u) < bestDistance) bestDistance = at(best = u);
    }
    double lo = std::max(0.0, best - 1.0 / 2000.0), hi = std::min(1.0, best + 1.0 / 2000.0);
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int it = 0; it < 200; ++it) {
        const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
        if (at(a) < at(b)) hi = b;
        else lo = a;
    }
    return std::min(bestDistance, at(0.5 * (lo + hi)));
}

}  // namespace

TEST_CASE("insert on path: the new key lies on the old path, the new path still passes the old keys (random paths)") {
    std::mt19937 rng(1405);
    for (int trial = 0; trial < 60; ++trial) {
        CAPTURE(trial);
        app::EditorState s;
        const Document original = randomDocument(rng);
        app::replaceDocument(s, original, "");
        s.document.keyframes.setCurrent(original.keyframes.current());
        if (campath::hasErrors(s.diagnostics)) continue;
        const campath::CameraPath old(s.document);
        const auto insertion = app::keyframeOnPath(s.document, s.path);
        REQUIRE(insertion);
        const std::size_t seg = insertion->segment;
        const campath::SegmentInfo info = old.segment(seg);
        // Halfway in time: the old path's pose at the segment's middle.
        const campath::CameraPose mid = old.evaluate(info.startTime + 0.5 * info.duration);
        const Keyframe& k = insertion->key;
        CHECK(glm::length(k.position - mid.position) <= 1e-9);
        CHECK(distanceToSegment(old, seg, k.position) <= 1e-9);  // on the old curve, found independently
        CHECK(glm::length(glm::normalize(k.lookAt - k.position) - mid.frame.forward) <= 1e-9);
        CHECK(k.velocity == doctest::Approx(old.speedAt(info.startTime + 0.5 * info.duration)).epsilon(1e-12));
        CHECK(k.fov == doctest::Approx(mid.fov));
        CHECK(k.roll == doctest::Approx(mid.roll));
        CHECK(k.tangentLength > 0.0);

        const std::size_t undoBefore = s.history.undoCount();
        REQUIRE(app::insertKeyframeOnPath(s));
        CHECK(s.history.undoCount() == undoBefore + 1);  // one undo step
        REQUIRE(s.document.keyframes.size() == original.keyframes.size() + 1);
        CHECK(s.document.keyframes.current() == insertion->index);
        // The new path passes through every old key and the new one, at their key times.
        for (std::size_t j = 0; j < s.document.keyframes.size(); ++j) {
            const glm::dvec3 want = s.document.keyframes[j].position;
            const glm::dvec3 got = s.path.positionAt(s.path.keyframeTime(j));
            CHECK(glm::length(got - want) <= 1e-9);
        }
        for (std::size_t j = 0; j < original.keyframes.size(); ++j) {
            const std::size_t now = j < insertion->index ? j : j + 1;
            CHECK(glm::length(s.document.keyframes[now].position - original.keyframes[j].position) == 0.0);
        }
        CHECK(s.statusMessage.find("halfway (in time)") != std::string::npos);
        REQUIRE(app::undoEdit(s));
        CHECK(s.document.keyframes.keys() == original.keyframes.keys());
    }
}

TEST_CASE("insert on path: the last key of an open path splits the segment before it, fewer than 2 keys refuse") {
    app::EditorState s;
    app::replaceDocument(s, line(3), "");
    s.document.keyframes.last();
    REQUIRE(app::insertKeyframeOnPath(s));
    CHECK(s.document.keyframes.size() == 4);
    CHECK(s.document.keyframes.current() == 2);
    CHECK(s.document.keyframes[2].position.x == doctest::Approx(6.0).epsilon(1e-6));  // between x = 4 and 8

    app::replaceDocument(s, line(1), "");
    CHECK_FALSE(app::insertKeyframeOnPath(s));
    CHECK(s.document.keyframes.size() == 1);
    CHECK(s.statusMessage.find("two keys") != std::string::npos);
    CHECK_FALSE(s.history.canUndo());
}

TEST_CASE("insert on path: a pinned duration is shared by the two halves, the split segment keeps its time") {
    app::EditorState s;
    Document d = line(3);
    Keyframe k0 = d.keyframes[0];
    k0.duration = 4.0;
    d.keyframes.set(0, k0);
    app::replaceDocument(s, d, "");
    REQUIRE(s.path.segment(0).pinned);
    REQUIRE(app::insertKeyframeOnPath(s));
    REQUIRE(s.document.keyframes[0].duration);
    REQUIRE(s.document.keyframes[1].duration);
    CHECK(*s.document.keyframes[0].duration == 2.0);
    CHECK(*s.document.keyframes[1].duration == 2.0);
    CHECK(s.path.segment(0).pinned);
    CHECK(s.path.segment(1).pinned);
    CHECK(s.path.segment(0).duration + s.path.segment(1).duration == doctest::Approx(4.0).epsilon(1e-9));
}

TEST_CASE("insert empty: the all-zero key is flagged by a warning while it is degenerate") {
    app::EditorState s;
    app::replaceDocument(s, line(3), "");
    const auto flagged = [&](std::size_t i) {
        for (const campath::Diagnostic& d : s.diagnostics)
            if (d.severity == campath::Diagnostic::Severity::Warning && d.keyframe == i && !d.segment) return true;
        return false;
    };
    CHECK_FALSE(flagged(1));
    app::insertEmptyKeyframe(s);
    REQUIRE(s.document.keyframes.size() == 4);
    CHECK(flagged(1));
    CHECK(s.keyProblems[1] != app::KeyProblem::None);
    Keyframe k = s.document.keyframes[1];
    k.position = {2, 2, 0};
    k.lookAt = {2, 2, -5};
    app::setKeyframe(s, 1, k);
    CHECK_FALSE(flagged(1));
    // Editor warnings never count as errors: the CLI's verdict is unchanged by them.
    CHECK(campath::hasErrors(app::editorWarnings(s.document)) == false);
}

TEST_CASE("capture: Ctrl+N at the current key's pose is refused with a message naming the key") {
    struct Row {
        double offset;   // camera distance from key 2's position (scene units)
        double degrees;  // camera view turned from key 2's view direction
        bool inserted;
    };
    const Row rows[] = {
        {0.0, 0.0, false},   {5e-4, 0.0, false},  {0.0, 0.3, false},  {5e-4, 0.3, false},
        {2e-3, 0.0, true},   {0.0, 1.0, true},    {1.0, 0.0, true},   {0.0, 90.0, true},
    };
    for (const Row& r : rows) {
        CAPTURE(r.offset);
        CAPTURE(r.degrees);
        app::EditorState s;
        app::replaceDocument(s, line(3), "");
        s.document.keyframes.setCurrent(1);
        const Keyframe& cur = s.document.keyframes[1];
        const glm::dvec3 view = glm::normalize(cur.lookAt - cur.position);
        const double a = r.degrees * 3.14159265358979323846 / 180.0;
        const glm::dvec3 side = glm::normalize(glm::cross(view, glm::dvec3(0, 1, 0)));
        const glm::dvec3 forward = std::cos(a) * view + std::sin(a) * side;
        s.camera.position = cur.position + glm::dvec3(r.offset, 0, 0);
        app::lookAlong(s.camera, forward);
        // lookAlong clamps the pitch; the test's views are level enough for that not to matter.
        const bool inserted = app::insertKeyframeFromView(s);
        CHECK(inserted == r.inserted);
        CHECK(s.document.keyframes.size() == (r.inserted ? 4u : 3u));
        if (!r.inserted) {
            CHECK(s.statusMessage.find("key 2") != std::string::npos);
            CHECK_FALSE(s.history.canUndo());
        }
    }
}

TEST_CASE("validation: the editor's check and the CLI's agree on every document (table of bad documents)") {
    struct Row {
        const char* what;
        Document document;
    };
    std::vector<Row> rows;
    rows.push_back({"a good path", line(3)});
    rows.push_back({"two adjacent zero velocities", line(3)});
    {
        Keyframe a = rows.back().document.keyframes[0], b = rows.back().document.keyframes[1];
        a.velocity = b.velocity = 0.0;
        rows.back().document.keyframes.set(0, a);
        rows.back().document.keyframes.set(1, b);
    }
    rows.push_back({"zero velocity next to a hold", line(3)});
    {
        Keyframe a = rows.back().document.keyframes[1], b = rows.back().document.keyframes[2];
        a.hold = 1.0;
        b.velocity = 0.0;
        rows.back().document.keyframes.set(1, a);
        rows.back().document.keyframes.set(2, b);
    }
    rows.push_back({"a pin on a zero-length segment", line(2)});
    {
        Keyframe b = rows.back().document.keyframes[0];
        b.duration = 2.0;
        rows.back().document.keyframes.set(0, b);
        Keyframe c = rows.back().document.keyframes[1];
        c.position = b.position;
        rows.back().document.keyframes.set(1, c);
    }
    rows.push_back({"a total duration the pins and holds exceed", line(3)});
    {
        Keyframe a = rows.back().document.keyframes[1];
        a.hold = 10.0;
        rows.back().document.keyframes.set(1, a);
        rows.back().document.settings.duration = 1.0;
    }
    rows.push_back({"a negative velocity", line(3, -1.0)});
    rows.push_back({"fov 180", line(2)});
    {
        Keyframe a = rows.back().document.keyframes[0];
        a.fov = 180.0;
        rows.back().document.keyframes.set(0, a);
    }
    rows.push_back({"ease fraction 0.7", line(2)});
    rows.back().document.settings.easeFraction = 0.7;
    rows.push_back({"a view turning 180 degrees (a warning only)", line(2)});
    {
        Keyframe b = rows.back().document.keyframes[1];
        b.lookAt = b.position - (rows.back().document.keyframes[0].lookAt - rows.back().document.keyframes[0].position);
        rows.back().document.keyframes.set(1, b);
    }
    rows.push_back({"an empty key from Insert empty (an editor warning only)", line(3)});
    rows.back().document.keyframes.setCurrent(0);
    rows.back().document.keyframes.insertEmpty();

    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("first_use_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    int errorsSeen = 0, validSeen = 0;
    for (const Row& r : rows) {
        CAPTURE(r.what);
        const std::string file = (dir / "doc.json").string();
        REQUIRE(campath::saveSceneFile(file, r.document).ok);
        // The editor: the document as the editor holds it, judged as the status bar and Save do.
        app::EditorState s;
        app::replaceDocument(s, r.document, file);
        const campath::Diagnostic* editorError = campath::firstError(s.diagnostics);
        // The CLI: `camera-editor info FILE`, its exit status and its stderr.
        std::ostringstream err;
        std::streambuf* old = std::cerr.rdbuf(err.rdbuf());
        std::fflush(stdout);
        const int savedOut = ::dup(1);  // the JSON on stdout is not looked at
        const int devNull = ::open("/dev/null", O_WRONLY);
        ::dup2(devNull, 1);
        const int status = app::runCommand({"info", file});
        std::fflush(stdout);
        ::dup2(savedOut, 1);
        ::close(savedOut);
        ::close(devNull);
        std::cerr.rdbuf(old);
        CHECK((status == 1) == (editorError != nullptr));
        CHECK((status == 0) == !campath::hasErrors(s.diagnostics));
        if (editorError) {
            ++errorsSeen;
            const std::string cli = err.str();
            const std::string lineStart = cli.substr(cli.find("error: "));
            const std::string want = editorError->text();
            CAPTURE(cli);
            CAPTURE(want);
            CHECK(lineStart.find(want) != std::string::npos);
        } else {
            ++validSeen;
        }
        // One check for both: the core's checkDocument on the loaded file gives the editor's errors.
        const campath::LoadResult loaded = campath::loadSceneFile(file);
        if (loaded.document) {
            campath::Diagnostics cliErrors, editorErrors;
            for (const auto& d : campath::checkDocument(*loaded.document, campath::CameraPath(*loaded.document)))
                if (d.severity == campath::Diagnostic::Severity::Error) cliErrors.push_back(d);
            for (const auto& d : s.diagnostics)
                if (d.severity == campath::Diagnostic::Severity::Error) editorErrors.push_back(d);
            CHECK(cliErrors == editorErrors);
        }
    }
    std::filesystem::remove_all(dir);
    CHECK(errorsSeen >= 6);
    CHECK(validSeen >= 3);
}

TEST_CASE("undo: the status names the step undone and redone") {
    struct Row {
        const char* what;
        void (*edit)(app::EditorState&);
        const char* label;
    };
    const Row rows[] = {
        {"velocity", [](app::EditorState& s) { Keyframe k = s.document.keyframes[1]; k.velocity = 5; app::setKeyframe(s, 1, k); },
         "velocity of key 2"},
        {"position and look-at",
         [](app::EditorState& s) {
             Keyframe k = s.document.keyframes[2];
             k.position.x += 1;
             k.lookAt.x += 1;
             app::setKeyframe(s, 2, k);
         },
         "position and look-at of key 3"},
        {"delete", [](app::EditorState& s) { s.document.keyframes.setCurrent(3); app::deleteCurrentKeyframe(s); }, "delete key 4"},
        {"insert on path", [](app::EditorState& s) { app::insertKeyframeOnPath(s); }, "insert key 2"},
        {"settings",
         [](app::EditorState& s) {
             campath::PathSettings p = s.document.settings;
             p.easeFraction = 0.1;
             app::setPathSettings(s, p);
         },
         "ease fraction"},
    };
    for (const Row& r : rows) {
        CAPTURE(r.what);
        app::EditorState s;
        app::replaceDocument(s, line(4), "");
        r.edit(s);
        REQUIRE(app::undoEdit(s));
        CHECK(s.statusMessage == std::string("undid \"") + r.label + "\"");
        REQUIRE(app::redoEdit(s));
        CHECK(s.statusMessage == std::string("redid \"") + r.label + "\"");
    }
    app::EditorState s;
    app::replaceDocument(s, line(4), "");
    s.document.keyframes.setCurrent(3);
    app::deleteCurrentKeyframe(s);
    CHECK(s.statusMessage == "deleted key 4");
    CHECK_FALSE(app::redoEdit(s));
    CHECK(s.statusMessage == "nothing to redo");
}

TEST_CASE("text: counts take the noun in the number they need") {
    CHECK(app::countText(0, "keyframe") == "0 keyframes");
    CHECK(app::countText(1, "keyframe") == "1 keyframe");
    CHECK(app::countText(2, "keyframe") == "2 keyframes");
    CHECK(app::countText(1, "recovery copy", "recovery copies") == "1 recovery copy");
    CHECK(app::countText(3, "recovery copy", "recovery copies") == "3 recovery copies");
    CHECK(app::describeChange(line(3), line(5)) == "insert 2 keys");
    CHECK(app::describeChange(line(3), line(2)) == "delete key 3");
}

TEST_CASE("look-through: overlays hidden unless asked for, free flight shows what is set") {
    app::ViewToggles v;
    CHECK(app::shownOverlays(v).path);
    v.lookThroughPathCamera = true;
    const app::ViewToggles hidden = app::shownOverlays(v);
    CHECK_FALSE(hidden.path);
    CHECK_FALSE(hidden.keyframes);
    CHECK_FALSE(hidden.lookAtLines);
    CHECK_FALSE(hidden.tangentHandles);
    CHECK_FALSE(hidden.pathCamera);
    CHECK(hidden.lookThroughPathCamera);
    v.overlaysInLookThrough = true;
    v.lookAtLines = false;
    const app::ViewToggles shown = app::shownOverlays(v);
    CHECK(shown.path);
    CHECK(shown.keyframes);
    CHECK_FALSE(shown.lookAtLines);  // the user's own toggles still count
}

TEST_CASE("navigation: orbit pivot under the cursor, else the current key's look-at, dolly towards the cursor") {
    const glm::dvec3 eye(0, 5, 0), ray(0, 0, -1);
    CHECK(app::orbitPivot(eye, ray, 8.0, glm::dvec3(1, 2, 3)) == glm::dvec3(0, 5, -8));
    CHECK(app::orbitPivot(eye, ray, std::nullopt, glm::dvec3(1, 2, 3)) == glm::dvec3(1, 2, 3));
    CHECK(app::orbitPivot(eye, ray, app::kNearHitDistance * 2, glm::dvec3(1, 2, 3)) == glm::dvec3(1, 2, 3));
    CHECK(app::orbitPivot(eye, ray, std::nullopt, std::nullopt) == glm::dvec3(0, 5, -10));

    app::FlyCamera c;
    c.position = eye;
    const double speed = c.speed;
    app::dollyCamera(c, ray, 10.0, 1.0);
    CHECK(c.position.z == doctest::Approx(-10.0 * app::kDollyFraction));
    app::dollyCamera(c, ray, 10.0 - 10.0 * app::kDollyFraction, -1.0);  // back out: where it was
    CHECK(c.position.z == doctest::Approx(0.0));
    for (int i = 0; i < 50; ++i) app::dollyCamera(c, ray, 10.0 + c.position.z, 1.0);
    CHECK(c.position.z > -10.0);  // never reaches the point
    CHECK(c.speed == speed);      // the fly speed stays
}

// Opening a file read and baked on a worker thread (model/loaded_document.h, the start-up path of
// main.cpp) leaves the editor exactly as opening it on the GUI thread and baking there does.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <string>
#include <vector>

#include "campath/scene_file.h"
#include "model/document_edits.h"
#include "model/editor_state.h"
#include "model/loaded_document.h"
#include "model_fixtures.h"

namespace fs = std::filesystem;
using campath::Keyframe;

namespace {

// A file under the system temp folder holding `text`, removed at the end of the test.
struct TempFile {
    fs::path path;
    explicit TempFile(const std::string& text) {
        static int counter = 0;
        path = fs::temp_directory_path() /
               ("camera-editor-loaded-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".json");
        std::ofstream(path) << text;
    }
    ~TempFile() {
        std::error_code ec;
        fs::remove(path, ec);
    }
};

// `n` keys on a wavy line; key `still` (if < n) looks at its own position (an editor warning).
std::vector<Keyframe> wavyKeys(int n, int still = -1) {
    std::vector<Keyframe> keys;
    for (int i = 0; i < n; ++i) {
        Keyframe k;
        k.position = {i * 2.0, (i % 3) * 0.7, -(i % 2) * 1.3};
        k.lookAt = i == still ? k.position : k.position + glm::dvec3(0.5, -0.2, -4.0);
        k.velocity = 1.0 + 0.25 * (i % 4);
        k.tangentLength = 1.0;
        k.fov = 50.0 + i;
        k.roll = (i % 5) * 3.0;
        keys.push_back(k);
    }
    return keys;
}

// The documents compared: default settings, closed loop, look-at view with a hold and a pinned
// duration, one key, an editor warning, no keys.
std::vector<campath::Document> documents() {
    std::vector<campath::Document> out;
    out.push_back(model_test::documentOf(wavyKeys(12)));
    campath::Document closed = model_test::documentOf(wavyKeys(9));
    closed.settings.closed = true;
    out.push_back(closed);
    std::vector<Keyframe> timed = wavyKeys(7);
    timed[2].hold = 1.5;
    timed[4].duration = 3.0;
    campath::Document lookAt = model_test::documentOf(timed);
    lookAt.settings.viewInterpolation = campath::ViewInterpolation::LookAt;
    out.push_back(lookAt);
    out.push_back(model_test::documentOf(wavyKeys(1)));
    out.push_back(model_test::documentOf(wavyKeys(5, 3)));
    out.push_back(model_test::documentOf({}));
    return out;
}

// Every pose field at `t` of both paths, bit for bit.
void checkSamePose(const campath::CameraPath& a, const campath::CameraPath& b, double t) {
    const campath::CameraPose p = a.evaluate(t), q = b.evaluate(t);
    CHECK(p.position == q.position);
    CHECK(p.lookAt == q.lookAt);
    CHECK(p.frame.forward == q.frame.forward);
    CHECK(p.frame.up == q.frame.up);
    CHECK(p.fov == q.fov);
    CHECK(p.roll == q.roll);
    CHECK(p.speed == q.speed);
}

}  // namespace

TEST_CASE("loaded document: baked on a worker thread and installed equals opening and baking here") {
    for (const campath::Document& document : documents()) {
        const TempFile file(campath::serializeScene(document));
        CAPTURE(document.keyframes.size());
        // Here: read, then replaceDocument bakes on this thread.
        campath::LoadResult here = campath::loadSceneFile(file.path.string());
        REQUIRE(here.document);
        app::EditorState a;
        a.automated = true;
        app::replaceDocument(a, std::move(*here.document), file.path.string());
        // There: read and baked by a worker, handed over through the future.
        app::LoadedDocument there = std::async(std::launch::async, app::loadAndBake, file.path.string()).get();
        CHECK(there.file == file.path.string());
        REQUIRE(there.loaded.document);
        CHECK(there.path.keyframeCount() == there.loaded.document->keyframes.size());
        app::EditorState b;
        b.automated = true;
        app::replaceDocument(b, std::move(*there.loaded.document), std::move(there.path), file.path.string());

        CHECK(a.document == b.document);
        CHECK(a.document == document);
        CHECK(a.diagnostics == b.diagnostics);
        CHECK(a.keyProblems == b.keyProblems);
        CHECK(a.filePath == b.filePath);
        CHECK(a.savedRevision == b.savedRevision);
        CHECK(a.selection.indices() == b.selection.indices());
        CHECK(a.document.keyframes.current() == b.document.keyframes.current());
        CHECK(a.pathRevision.current() == b.pathRevision.current());
        REQUIRE(a.path.keyframeCount() == b.path.keyframeCount());
        CHECK(a.path.duration() == b.path.duration());
        for (std::size_t i = 0; i < a.path.keyframeCount(); ++i) CHECK(a.path.keyframeTime(i) == b.path.keyframeTime(i));
        for (int j = 0; j <= 64; ++j) checkSamePose(a.path, b.path, a.path.duration() * j / 64.0);
        // An edit after the hand-over re-bakes as on a path baked here.
        if (a.document.keyframes.size() > 2) {
            Keyframe moved = a.document.keyframes.keys()[1];
            moved.position.y += 2.5;
            app::setKeyframe(a, 1, moved);
            app::setKeyframe(b, 1, moved);
            for (int j = 0; j <= 64; ++j) checkSamePose(a.path, b.path, a.path.duration() * j / 64.0);
        }
    }
}

TEST_CASE("loaded document: a refused file is not baked and says why, as loadSceneFile does") {
    struct Case {
        const char* name;
        std::string text;  // the file's content; empty: no file at all
    };
    const std::vector<Case> cases = {
        {"missing", ""},
        {"malformed", "{\"version\": 1, \"keyframes\": [ {\"position\": [0, 0, 0]"},
        {"negative velocity", "{\"version\": 1, \"keyframes\": [{\"position\": [0, 0, 0], \"lookAt\": [0, 0, -1], "
                              "\"velocity\": -1, \"tangentLength\": 1}]}"},
        {"not an object", "[1, 2, 3]"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.name);
        const TempFile file(c.text);
        if (c.text.empty()) fs::remove(file.path);
        const campath::LoadResult direct = campath::loadSceneFile(file.path.string());
        REQUIRE(campath::hasErrors(direct.diagnostics));
        const app::LoadedDocument loaded = app::loadAndBake(file.path.string());
        CHECK(loaded.loaded.diagnostics == direct.diagnostics);
        CHECK(loaded.path.keyframeCount() == 0);
    }
}

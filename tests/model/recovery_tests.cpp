// Unit tests of autosave and recovery (recovery files, the autosave clock, restore / discard /
// later), the background job of File > Export, and the 1-based display of core diagnostics.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

#include <unistd.h>

#include "model/autosave.h"
#include "model/background_job.h"
#include "campath/scene_file.h"
#include "model/diagnostic_text.h"
#include "model/document_edits.h"
#include "model/editor_state.h"
#include "model/recovery.h"

namespace fs = std::filesystem;
using campath::Document;
using campath::Keyframe;

namespace {

// A fresh empty folder under the system temp folder, removed at the end of the test.
struct TempFolder {
    fs::path path;
    TempFolder() {
        path = fs::temp_directory_path() /
               ("camera-editor-recovery-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempFolder() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    static int& counter() {
        static int n = 0;
        return n;
    }
};

Document documentWith(int n) {
    std::vector<Keyframe> keys;
    for (int i = 0; i < n; ++i) {
        Keyframe k;
        k.position = {4.0 * i, 2.0, 0.0};
        k.lookAt = {4.0 * i + 1.0, 2.0, 0.0};
        k.velocity = 2.0;
        k.tangentLength = 3.0;
        keys.push_back(k);
    }
    Document d;
    d.keyframes = campath::KeyframeList(keys);
    return d;
}

std::size_t fileCount(const fs::path& folder) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(folder)) ++n;
    return n;
}

// Write a recovery copy as a crashed editor would have left it (lock released).
void leaveCrashedCopy(const std::string& folder, const std::string& id, const Document& d, const std::string& original) {
    app::RecoveryLock lock;
    std::string error;
    REQUIRE(app::writeRecovery(folder, id, d, original, lock, error));
}

void insertKey(app::EditorState& s) {
    app::insertEmptyKeyframe(s);
}

}  // namespace

TEST_CASE("recovery: folder from XDG_STATE_HOME, else HOME/.local/state") {
    const char* oldXdg = std::getenv("XDG_STATE_HOME");
    const std::string savedXdg = oldXdg ? oldXdg : "";
    ::setenv("XDG_STATE_HOME", "/tmp/xdg-state", 1);
    CHECK(app::recoveryFolder() == "/tmp/xdg-state/camera-editor");
    ::unsetenv("XDG_STATE_HOME");
    const char* home = std::getenv("HOME");
    if (home && *home) CHECK(app::recoveryFolder() == std::string(home) + "/.local/state/camera-editor");
    if (oldXdg) ::setenv("XDG_STATE_HOME", savedXdg.c_str(), 1);
    const app::RecoveryFiles f = app::recoveryFiles("/s", "12-34");
    CHECK(f.document == "/s/recovery-12-34.json");
    CHECK(f.info == "/s/recovery-12-34.info.json");
    CHECK(f.lock == "/s/recovery-12-34.lock");
}

TEST_CASE("recovery: a copy is pending only once its owner's lock is free; discard removes every file") {
    TempFolder t;
    const std::string folder = (t.path / "state" / "camera-editor").string();  // created on write
    app::RecoveryLock lock;
    std::string error;
    REQUIRE(app::writeRecovery(folder, "1-100", documentWith(3), "/home/u/scene.json", lock, error));
    CHECK(lock.held());
    CHECK(app::findPendingRecoveries(folder).empty());  // its editor still runs
    REQUIRE(app::writeRecovery(folder, "1-100", documentWith(4), "/home/u/scene.json", lock, error));  // rewrite
    lock.release();
    const auto pending = app::findPendingRecoveries(folder);
    REQUIRE(pending.size() == 1);
    CHECK(pending[0].id == "1-100");
    CHECK(pending[0].originalPath == "/home/u/scene.json");
    CHECK(pending[0].unixTime > 0);
    CHECK(pending[0].savedAt.size() == 19);
    const campath::LoadResult loaded = campath::loadSceneFile(pending[0].documentPath);
    REQUIRE(loaded.document);
    CHECK(*loaded.document == documentWith(4));
    app::discardRecovery(folder, "1-100");
    CHECK(fileCount(folder) == 0);
    CHECK(app::findPendingRecoveries(folder).empty());
    CHECK(app::findPendingRecoveries((t.path / "missing").string()).empty());
}

TEST_CASE("recovery: broken sidecars are skipped, newest copy first") {
    TempFolder t;
    const std::string folder = t.path.string();
    leaveCrashedCopy(folder, "1-1", documentWith(2), "/a.json");
    leaveCrashedCopy(folder, "2-2", documentWith(2), "");
    { std::ofstream(app::recoveryFiles(folder, "2-2").info) << "{\"original\": \"\", \"unixTime\": 99999999999}\n"; }
    leaveCrashedCopy(folder, "3-3", documentWith(2), "/c.json");
    { std::ofstream(app::recoveryFiles(folder, "3-3").info) << "not json"; }
    const auto pending = app::findPendingRecoveries(folder);
    REQUIRE(pending.size() == 2);
    CHECK(pending[0].id == "2-2");
    CHECK(pending[0].originalPath.empty());
    CHECK(pending[1].id == "1-1");
}

TEST_CASE("autosave: a copy every interval while unsaved, removed once saved") {
    TempFolder t;
    const std::string folder = t.path.string();
    app::EditorState s;
    app::Autosave a;
    app::replaceDocument(s, documentWith(3), "/home/u/scene.json");
    app::startAutosave(a, 10.0, 0.0, folder);
    CHECK_FALSE(a.askRestore);
    const std::string copy = app::recoveryFiles(folder, a.id).document;
    app::autosaveTick(a, s, 50.0);  // nothing unsaved: nothing written
    CHECK_FALSE(fs::exists(copy));
    insertKey(s);
    app::autosaveTick(a, s, 55.0);  // unsaved for 5 s
    CHECK_FALSE(fs::exists(copy));
    app::autosaveTick(a, s, 60.0);
    REQUIRE(fs::exists(copy));
    CHECK(campath::loadSceneFile(copy).document->keyframes.size() == 4);
    CHECK(app::findPendingRecoveries(folder).empty());  // ours, and we are running
    insertKey(s);
    app::autosaveTick(a, s, 65.0);
    CHECK(campath::loadSceneFile(copy).document->keyframes.size() == 4);  // not due yet
    app::autosaveTick(a, s, 70.0);
    CHECK(campath::loadSceneFile(copy).document->keyframes.size() == 5);
    s.savedRevision = s.history.revision();  // what a successful save does
    app::autosaveTick(a, s, 71.0);
    CHECK(fileCount(folder) == 0);
    insertKey(s);
    app::autosaveTick(a, s, 90.0);
    CHECK(fs::exists(copy));
    app::stopAutosave(a);  // clean exit
    CHECK(fileCount(folder) == 0);
}

TEST_CASE("autosave: undo back to the saved state removes the copy") {
    TempFolder t;
    app::EditorState s;
    app::Autosave a;
    app::replaceDocument(s, documentWith(2), "");
    app::startAutosave(a, 1.0, 0.0, t.path.string());
    insertKey(s);
    app::autosaveTick(a, s, 2.0);
    CHECK(fileCount(t.path) == 3);  // copy, sidecar, lock
    app::undoEdit(s);
    app::autosaveTick(a, s, 2.1);
    CHECK(fileCount(t.path) == 0);
}

TEST_CASE("recovery: restore loads the copy as unsaved changes of the original file and takes it over") {
    TempFolder t;
    const std::string folder = t.path.string();
    leaveCrashedCopy(folder, "7-7", documentWith(5), "/home/u/scene.json");
    app::EditorState s;
    app::Autosave a;
    app::replaceDocument(s, documentWith(2), "/home/u/scene.json");
    app::startAutosave(a, 30.0, 0.0, folder);
    REQUIRE(a.askRestore);
    REQUIRE(a.pending.size() == 1);
    std::string error;
    REQUIRE(app::restorePendingRecovery(a, s, error));
    CHECK(s.document == documentWith(5));
    CHECK(s.path.keyframeCount() == 5);
    CHECK(s.filePath == "/home/u/scene.json");
    CHECK(app::hasUnsavedChanges(s));
    CHECK(a.pending.empty());
    CHECK_FALSE(fs::exists(app::recoveryFiles(folder, "7-7").document));  // handed over ...
    const std::string ours = app::recoveryFiles(folder, a.id).document;
    REQUIRE(fs::exists(ours));  // ... to this instance's copy
    CHECK(*campath::loadSceneFile(ours).document == documentWith(5));
    app::stopAutosave(a);
    CHECK(fileCount(folder) == 0);
}

TEST_CASE("recovery: discard deletes the copy, later keeps it for the next start") {
    TempFolder t;
    const std::string folder = t.path.string();
    leaveCrashedCopy(folder, "1-1", documentWith(2), "/a.json");
    leaveCrashedCopy(folder, "2-2", documentWith(3), "/b.json");
    app::Autosave a;
    app::startAutosave(a, 30.0, 0.0, folder);
    REQUIRE(a.pending.size() == 2);
    const std::string first = a.pending[0].id, second = a.pending[1].id;
    app::discardPendingRecovery(a);
    CHECK_FALSE(fs::exists(app::recoveryFiles(folder, first).document));
    app::postponePendingRecovery(a);
    CHECK(a.pending.empty());
    CHECK(fs::exists(app::recoveryFiles(folder, second).document));
    app::Autosave nextAutosave;  // the next start offers it again
    app::startAutosave(nextAutosave, 30.0, 0.0, folder);
    REQUIRE(nextAutosave.pending.size() == 1);
    CHECK(nextAutosave.pending[0].id == second);
}

TEST_CASE("recovery: a copy that no longer parses is kept and reported") {
    TempFolder t;
    const std::string folder = t.path.string();
    leaveCrashedCopy(folder, "1-1", documentWith(2), "/a.json");
    { std::ofstream(app::recoveryFiles(folder, "1-1").document) << "{ broken"; }
    app::EditorState s;
    app::Autosave a;
    app::replaceDocument(s, documentWith(3), "/x.json");
    app::startAutosave(a, 30.0, 0.0, folder);
    std::string error;
    CHECK_FALSE(app::restorePendingRecovery(a, s, error));
    CHECK_FALSE(error.empty());
    CHECK(s.document == documentWith(3));
    CHECK(fs::exists(app::recoveryFiles(folder, "1-1").document));
}

TEST_CASE("background job: progress, outcome, cancel") {
    app::BackgroundJob job;
    std::atomic<bool> go{false};
    REQUIRE(job.start([&](const app::JobProgress& progress) {
        while (!go) std::this_thread::yield();
        for (std::size_t i = 0; i <= 10; ++i) progress(i, 10);
        return app::JobOutcome{true, false, "done"};
    }));
    CHECK(job.busy());
    CHECK_FALSE(job.start([](const app::JobProgress&) { return app::JobOutcome{}; }));  // one at a time
    CHECK_FALSE(job.take());
    go = true;
    while (!job.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    CHECK(job.fraction() == 1.0);
    const auto outcome = job.take();
    REQUIRE(outcome);
    CHECK(outcome->ok);
    CHECK(outcome->message == "done");
    CHECK_FALSE(job.busy());

    REQUIRE(job.start([](const app::JobProgress& progress) {
        for (std::size_t i = 0;; ++i)
            if (!progress(i, 1000000000)) return app::JobOutcome{false, true, "cancelled"};
    }));
    job.cancel();
    while (!job.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    CHECK(job.take()->cancelled);

    REQUIRE(job.start([](const app::JobProgress&) -> app::JobOutcome { throw std::runtime_error("disk full"); }));
    while (!job.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    const auto failed = job.take();
    CHECK_FALSE(failed->ok);
    CHECK(failed->message == "disk full");
}

TEST_CASE("diagnostics are shown with keys and segments counted from 1") {
    using campath::Diagnostic;
    using Code = Diagnostic::Code;
    const Diagnostic never = Diagnostic::atSegment(Diagnostic::Severity::Error, Code::SegmentNeverArrives, 2,
                                                   "keyframes 2 and 3 both have velocity 0: the camera would never arrive");
    CHECK(never.text() == "segments[2]: keyframes 2 and 3 both have velocity 0: the camera would never arrive");
    CHECK(app::diagnosticDisplayText(never, 5) ==
          "segment 3 (keys 3-4): keyframes 3 and 4 both have velocity 0: the camera would never arrive");
    const Diagnostic turn = Diagnostic::atSegment(Diagnostic::Severity::Warning, Code::AmbiguousTurn, 0,
                                                  "the view turns 180.0 degrees");
    CHECK(app::diagnosticDisplayText(turn, 5) == "segment 1 (keys 1-2): the view turns 180.0 degrees");
    const Diagnostic field = Diagnostic::atKeyframe(Diagnostic::Severity::Warning, Code::OutOfRange, 9, "velocity",
                                                    "negative, read as 0");
    CHECK(field.text() == "keyframes[9].velocity: negative, read as 0");
    CHECK(app::diagnosticDisplayText(field, 12) == "keyframe 10, velocity: negative, read as 0");
    Diagnostic file = Diagnostic::atFile(Code::MalformedJson, "a.json", "syntax error");
    file.line = 3;
    file.column = 4;
    CHECK(file.text() == "a.json:3:4: syntax error");
    CHECK(app::diagnosticDisplayText(file, 0) == file.text());
    const Diagnostic setting = Diagnostic::atField(Diagnostic::Severity::Error, Code::OutOfRange, "settings.easeFraction", "m");
    CHECK(app::diagnosticDisplayText(setting, 3) == "settings.easeFraction: m");
    const Diagnostic none = Diagnostic::atField(Diagnostic::Severity::Error, Code::Invalid, "", "whole document");
    CHECK(app::diagnosticDisplayText(none, 0) == "whole document");
    // A closed loop of 5 keys: its closing segment 5 runs from key 5 back to key 1.
    const Diagnostic closing = Diagnostic::atSegment(Diagnostic::Severity::Error, Code::SegmentNeverArrives, 4,
                                                     "keyframes 4 and 0 both have velocity 0: the camera would never arrive");
    CHECK(app::diagnosticDisplayText(closing, 5) ==
          "segment 5 (keys 5-1): keyframes 5 and 1 both have velocity 0: the camera would never arrive");
    const Diagnostic turnClosing = Diagnostic::atSegment(Diagnostic::Severity::Warning, Code::AmbiguousTurn, 4, "t");
    CHECK(app::diagnosticDisplayText(turnClosing, 5) == "segment 5 (keys 5-1): t");
    const Diagnostic held = Diagnostic::atSegment(
        Diagnostic::Severity::Error, Code::SegmentBetweenHolds, 1,
        "keyframes 1 and 2 both stop (velocity 0 or a hold): the camera would never arrive");
    CHECK(app::diagnosticDisplayText(held, 4) ==
          "segment 2 (keys 2-3): keyframes 2 and 3 both stop (velocity 0 or a hold): the camera would never arrive");
    // InfeasibleDuration, addressed as the core does (keyframe and segment of the first pin).
    Diagnostic pin = Diagnostic::atKeyframe(Diagnostic::Severity::Error, Code::InfeasibleDuration, 3, "duration",
                                            "cannot hold with velocities >= 0 (...); the keys' velocities are used");
    pin.segment = 3;
    CHECK(app::diagnosticDisplayText(pin, 6) ==
          "keyframe 4, duration: the pinned duration cannot hold with velocities >= 0 (a segment of length 0, or "
          "between two keys with velocity 0 or a hold, has no duration to pin); the keys' velocities are used");
    Diagnostic run = Diagnostic::atKeyframe(
        Diagnostic::Severity::Error, Code::InfeasibleDuration, 4, "duration",
        "conflicts: keyframes[4].duration, keyframes[5].duration and keyframes[0].duration cannot all hold with "
        "velocities >= 0 (...); the keys' velocities are used");
    run.segment = 4;
    run.relatedKeyframes = {4, 5, 0};  // the editor reads the keys from this field, not the message
    CHECK(app::diagnosticDisplayText(run, 6) ==
          "keyframe 5, duration: the pinned durations of keyframes 5, 6 and 1 cannot all hold with velocities >= 0 (a "
          "segment of length 0, or between two keys with velocity 0 or a hold, has no duration to pin); the keys' "
          "velocities are used");
    const Diagnostic total = Diagnostic::atField(Diagnostic::Severity::Error, Code::InfeasibleDuration,
                                                 "settings.duration", "cannot be reached");
    CHECK(app::diagnosticDisplayText(total, 6) == "settings.duration: cannot be reached");
}

TEST_CASE("diagnostics: a path with two velocity-0 keys reads 1-based in the editor") {
    app::EditorState s;
    Document d = documentWith(3);
    std::vector<Keyframe> keys = d.keyframes.keys();
    keys[1].velocity = 0.0;
    keys[2].velocity = 0.0;
    d.keyframes = campath::KeyframeList(keys);
    app::replaceDocument(s, d, "");
    REQUIRE(s.diagnostics.size() >= 1);
    const std::string text = app::diagnosticDisplayText(s.diagnostics.front(), s.document.keyframes.size());
    CHECK(text.find("segment 2 (keys 2-3)") == 0);
    CHECK(text.find("keyframes 2 and 3 both have velocity 0") != std::string::npos);
}

TEST_CASE("diagnostics: a closed loop's closing segment and conflicting pins read 1-based in the editor") {
    app::EditorState s;
    Document d = documentWith(3);
    d.settings.closed = true;
    std::vector<Keyframe> keys = d.keyframes.keys();
    keys[0].velocity = 0.0;
    keys[2].velocity = 0.0;
    d.keyframes = campath::KeyframeList(keys);
    app::replaceDocument(s, d, "");
    REQUIRE(s.diagnostics.size() == 1);
    CHECK(app::diagnosticDisplayText(s.diagnostics.front(), 3) ==
          "segment 3 (keys 3-1): keyframes 3 and 1 both have velocity 0: the camera would never arrive");
    // Its keys are marked in the view, key 1 (index 0) included.
    CHECK(s.keyProblems == std::vector<app::KeyProblem>{app::KeyProblem::Error, app::KeyProblem::None,
                                                        app::KeyProblem::Error});
    // Every segment of a closed loop pinned: the run conflicts, its keys named from 1.
    keys = documentWith(3).keyframes.keys();
    for (Keyframe& k : keys) k.duration = 2.0;
    d.keyframes = campath::KeyframeList(keys);
    app::replaceDocument(s, d, "");
    REQUIRE(s.diagnostics.size() >= 1);
    const std::string text = app::diagnosticDisplayText(s.diagnostics.front(), 3);
    INFO(text);
    CHECK(text.find("keyframe 1, duration: the pinned durations of keyframes 1, 2 and 3 cannot all hold") == 0);
}

// Issue 13, the editor's model: two editors on one file (DiskWatch), recovery copies that are
// private (0600) and written by the one atomic writer, and the start-up clean-up of what an editor
// killed mid-write left behind.
#include <doctest/doctest.h>

#include <cstdlib>
#include <string>

#include "campath/scene_file.h"
#include "hostile_files.h"
#include "model/autosave.h"
#include "model/disk_watch.h"
#include "model/document_edits.h"
#include "model/editor_config.h"
#include "model/editor_state.h"
#include "model/file_identity.h"
#include "model/recovery.h"

namespace {

campath::Document keys(std::size_t n) {
    campath::Document doc;
    std::vector<campath::Keyframe> list;
    for (std::size_t i = 0; i < n; ++i) {
        campath::Keyframe k;
        k.position = {static_cast<double>(i), 0.0, 0.0};
        k.lookAt = {static_cast<double>(i), 0.0, -1.0};
        k.velocity = 1.0;
        k.tangentLength = 1.0;
        list.push_back(k);
    }
    doc.keyframes = campath::KeyframeList(std::move(list));
    return doc;
}

// Sets an environment variable for the scope of the test.
struct ScopedEnv {
    std::string name, old;
    bool had = false;
    ScopedEnv(const std::string& n, const std::string& value) : name(n) {
        if (const char* v = std::getenv(n.c_str())) had = true, old = v;
        ::setenv(n.c_str(), value.c_str(), 1);
    }
    ~ScopedEnv() {
        if (had) ::setenv(name.c_str(), old.c_str(), 1);
        else ::unsetenv(name.c_str());
    }
};

}  // namespace

TEST_CASE("hostile: two editors on one file - B's save is noticed by A before A saves over it") {
    hostile::TempDir dir;
    const std::string file = dir / "shared.json";
    REQUIRE(campath::saveSceneFile(file, keys(5)).ok);
    app::DiskWatch a, b;
    app::watchFile(a, file);  // A opens
    app::watchFile(b, file);  // B opens
    CHECK(app::checkBeforeSave(a, file) == app::SaveCheck::Proceed);
    // A saves 12 keys and watches its own version.
    REQUIRE(app::checkBeforeSave(a, file) == app::SaveCheck::Proceed);
    REQUIRE(campath::saveSceneFile(file, keys(12)).ok);
    app::watchFile(a, file);
    // B (opened earlier) wants to save 9 keys over it: asked, not saved.
    CHECK(app::checkBeforeSave(b, file) == app::SaveCheck::ChangedOnDisk);
    // Another file (Save As elsewhere) or a deleted file is no conflict.
    CHECK(app::checkBeforeSave(b, dir / "elsewhere.json") == app::SaveCheck::Proceed);
    // A's own save does not count as a change for A.
    CHECK(app::checkBeforeSave(a, file) == app::SaveCheck::Proceed);
    // The same size and the same second, rewritten in place: the mtime in ns still differs (the
    // kernel's file clock ticks every few ms, hence the pause).
    const app::FileIdentity before = app::fileIdentity(file);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    hostile::writeText(file, hostile::readAll(file));
    CHECK_FALSE(app::fileIdentity(file) == before);
    std::filesystem::remove(file);
    CHECK(app::checkBeforeSave(b, file) == app::SaveCheck::Proceed);
}

TEST_CASE("hostile: the open file is polled once a second and each new version is offered once") {
    hostile::TempDir dir;
    const std::string file = dir / "watched.json";
    REQUIRE(campath::saveSceneFile(file, keys(3)).ok);
    app::DiskWatch w;
    app::watchFile(w, file);
    CHECK_FALSE(app::pollDiskWatch(w, 0.0));
    REQUIRE(campath::saveSceneFile(file, keys(4)).ok);  // another program saves
    CHECK_FALSE(app::pollDiskWatch(w, 0.5));            // not yet a second since the last look
    CHECK(app::pollDiskWatch(w, 1.0));
    CHECK(w.askReload);
    app::declineReload(w);  // "Keep mine"
    CHECK_FALSE(w.askReload);
    CHECK_FALSE(app::pollDiskWatch(w, 2.0));  // the same version is not offered again
    CHECK(app::checkBeforeSave(w, file) == app::SaveCheck::ChangedOnDisk);  // but a save still asks
    REQUIRE(campath::saveSceneFile(file, keys(6)).ok);  // it changes again
    CHECK(app::pollDiskWatch(w, 3.0));
    // Untitled documents watch nothing.
    app::DiskWatch untitled;
    app::watchFile(untitled, "");
    CHECK_FALSE(app::pollDiskWatch(untitled, 10.0));
    CHECK(app::checkBeforeSave(untitled, file) == app::SaveCheck::Proceed);
}

TEST_CASE("hostile: opening a document (replaceDocument) starts watching its file") {
    hostile::TempDir dir;
    const std::string file = dir / "opened.json";
    REQUIRE(campath::saveSceneFile(file, keys(2)).ok);
    app::EditorState s;
    app::replaceDocument(s, keys(2), file);
    CHECK(s.disk.path == file);
    CHECK(s.disk.known == app::fileIdentity(file));
}

TEST_CASE("hostile: recovery copies and sidecars are 0600 and never follow a planted symlink") {
    hostile::TempDir dir;
    const std::string id = "4242-1700000000";
    const app::RecoveryFiles files = app::recoveryFiles(dir.path.string(), id);
    hostile::writeText(dir / "victim", "precious");
    // The old writer's fixed temporary name of the sidecar.
    hostile::fs::create_symlink(dir / "victim", files.info + ".tmp");
    app::RecoveryLock lock;
    std::string error;
    REQUIRE_MESSAGE(app::writeRecovery(dir.path.string(), id, keys(3), "/x/original.json", lock, error), error);
    CHECK(hostile::modeOf(files.document) == 0600u);
    CHECK(hostile::modeOf(files.info) == 0600u);
    CHECK(hostile::readAll(dir / "victim") == "precious");
    CHECK(hostile::isSymlink(files.info + ".tmp"));
}

TEST_CASE("hostile: the editor config is written atomically and never through a planted symlink") {
    hostile::TempDir dir;
    ScopedEnv env("XDG_CONFIG_HOME", dir.path.string());
    const std::string folder = app::configFolder();
    hostile::fs::create_directories(folder);
    hostile::writeText(dir / "victim", "precious");
    hostile::fs::create_symlink(dir / "victim", folder + "/editor.ini.tmp");  // the old fixed name
    app::EditorConfig c;
    c.windowWidth = 999;
    REQUIRE(app::saveConfig(c));
    CHECK(hostile::readAll(dir / "victim") == "precious");
    CHECK(app::loadConfig().windowWidth == 999);
}

TEST_CASE("hostile: start-up removes a killed editor's temporaries and orphan locks, keeps live and pending ones") {
    hostile::TempDir dir;
    const std::string folder = dir.path.string();
    const std::string dead = std::to_string(hostile::deadPid());
    // An editor killed during autosave: the atomic writer's temporary of its copy, an old-style
    // sidecar temporary, its free lock, and no copy.
    const std::string deadId = dead + "-1700000000";
    const app::RecoveryFiles gone = app::recoveryFiles(folder, deadId);
    const std::string tmpCopy = dir / (".recovery-" + deadId + ".json.tmp-" + dead + "-AbC123");
    hostile::writeText(tmpCopy, std::string(1000, 'x'));
    hostile::writeText(gone.info + ".tmp", "{");
    hostile::writeText(gone.lock, "");
    // A crashed editor whose copy is complete: pending, kept for the restore prompt.
    const std::string pendingId = dead + "-1700000001";
    {
        app::RecoveryLock l;
        std::string error;
        REQUIRE(app::writeRecovery(folder, pendingId, keys(2), "", l, error));
    }  // lock released: its owner is "gone"
    // A running editor (this process holds the lock) in the middle of a write.
    const std::string liveId = std::to_string(::getpid()) + "-1700000002";
    app::RecoveryLock live;
    std::string error;
    REQUIRE(app::writeRecovery(folder, liveId, keys(2), "", live, error));
    const std::string liveTmp = dir / (".recovery-" + liveId + ".json.tmp-" + std::to_string(::getpid()) + "-QwE456");
    hostile::writeText(liveTmp, "partial");
    const std::string liveOldTmp = app::recoveryFiles(folder, liveId).info + ".tmp";
    hostile::writeText(liveOldTmp, "partial");

    const std::vector<std::string> removed = app::removeStaleRecoveryFiles(folder);
    CHECK(removed.size() == 3);
    CHECK_FALSE(hostile::fs::exists(tmpCopy));
    CHECK_FALSE(hostile::fs::exists(gone.info + ".tmp"));
    CHECK_FALSE(hostile::fs::exists(gone.lock));
    CHECK(hostile::fs::exists(liveTmp));
    CHECK(hostile::fs::exists(liveOldTmp));
    CHECK(hostile::fs::exists(app::recoveryFiles(folder, liveId).lock));
    const std::vector<app::RecoveryEntry> pending = app::findPendingRecoveries(folder);
    REQUIRE(pending.size() == 1);
    CHECK(pending[0].id == pendingId);

    // startAutosave runs the same clean-up.
    hostile::writeText(tmpCopy, "again");
    app::Autosave autosave;
    app::startAutosave(autosave, 30.0, 0.0, folder);
    CHECK_FALSE(hostile::fs::exists(tmpCopy));
    CHECK(autosave.pending.size() == 1);
}

#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "campath/document.h"

namespace app {

// Recovery copies on disk (no GUI). Each editor instance has an id; its recovery copy is
// FOLDER/recovery-ID.json (a scene file written with campath::saveSceneFile) plus a sidecar
// FOLDER/recovery-ID.info.json naming the original file and the time of the copy. While the
// instance runs it holds an flock on FOLDER/recovery-ID.lock, so a copy whose lock can be taken
// belongs to an editor that has ended without cleaning up (a crash): a pending recovery.

// $XDG_STATE_HOME/camera-editor, else $HOME/.local/state/camera-editor; empty when neither is set.
std::string recoveryFolder();

// A fresh id for this process: "PID-UNIXSECONDS".
std::string newRecoveryId();

// The files of recovery `id` in `folder`.
struct RecoveryFiles {
    std::string document;  // the recovery copy (scene JSON)
    std::string info;      // the sidecar (JSON: original path, time)
    std::string lock;      // held while the owning editor runs
};
RecoveryFiles recoveryFiles(const std::string& folder, const std::string& id);

// A recovery copy left behind by an editor that did not exit cleanly.
struct RecoveryEntry {
    std::string id;
    std::string documentPath;  // the recovery copy to load
    std::string originalPath;  // the file it was a copy of; empty for an untitled document
    std::string savedAt;       // local time of the copy, "YYYY-MM-DD HH:MM:SS"
    std::int64_t unixTime = 0; // seconds since 1970 of the copy
};

// An exclusive flock on an instance's lock file, released when destroyed or moved from.
class RecoveryLock {
public:
    RecoveryLock() = default;
    RecoveryLock(RecoveryLock&& other) noexcept;
    RecoveryLock& operator=(RecoveryLock&& other) noexcept;
    RecoveryLock(const RecoveryLock&) = delete;
    RecoveryLock& operator=(const RecoveryLock&) = delete;
    ~RecoveryLock() { release(); }

    // Create `path` if needed and lock it without waiting; false when another process holds it.
    bool acquire(const std::string& path);
    void release();
    bool held() const { return fd_ >= 0; }

private:
    int fd_ = -1;
};

// Write `document` as recovery `id` in `folder` (created if missing) with a sidecar naming
// `originalPath`, and hold `lock` on the id's lock file. Atomic: a crash mid-write leaves the
// previous copy. False with `error` set on failure.
bool writeRecovery(const std::string& folder, const std::string& id, const campath::Document& document,
                   const std::string& originalPath, RecoveryLock& lock, std::string& error);

// Recovery copies in `folder` whose owner is gone (lock free), newest first. Entries whose sidecar
// or copy is missing or unreadable are skipped.
std::vector<RecoveryEntry> findPendingRecoveries(const std::string& folder);

// Removes what editors killed mid-write left in `folder`, only where the owner is gone:
// temporaries of writeFileAtomically whose PID no longer runs (".recovery-ID.json.tmp-PID-XXXXXX",
// "...info.json.tmp-PID-XXXXXX"), the older writer's fixed "recovery-ID.*.tmp" of an id whose lock
// is free, and lock files whose lock is free and whose id has no recovery copy. Pending copies
// (a copy with a free lock) are kept for the restore prompt. Returns the paths removed.
std::vector<std::string> removeStaleRecoveryFiles(const std::string& folder);

// Remove every file of recovery `id` (copy, its .bak, sidecar, lock) and release `lock` if given.
void discardRecovery(const std::string& folder, const std::string& id, RecoveryLock* lock = nullptr);

}  // namespace app

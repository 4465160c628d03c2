#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "model/recovery.h"

namespace app {

struct EditorState;

// Autosave of this editor instance and the recovery copies found at start (GUI-free; the prompt
// is recovery_prompt.h). The copy is written every `intervalSeconds` while the document has
// unsaved changes and removed once it has none (saved, undone to the saved state, replaced by
// New / Open) and on a clean exit.
struct Autosave {
    bool enabled = false;           // off for screenshot and benchmark runs
    double intervalSeconds = 30.0;  // > 0
    std::string folder;             // recoveryFolder() at start
    std::string id;                 // this instance's recovery id
    RecoveryLock lock;              // held while this instance has a copy on disk
    bool written = false;           // a copy of this instance is on disk
    std::uint64_t writtenRevision = 0;  // history revision of that copy
    std::string writtenPath;        // original path recorded in it
    double lastWrite = 0.0;         // clock of the last write (or of the start)
    bool writeNow = false;          // write at the next tick regardless of the interval
    std::string lastError;          // the last failed write ("" after a success)

    // Copies left by editors that crashed, newest first; the front one is being offered.
    std::vector<RecoveryEntry> pending;
    bool askRestore = false;        // open the recovery prompt this frame
};

// Start autosaving in recoveryFolder() (or `folder` when given) and look for pending copies;
// `now` is the clock (seconds) autosaveTick is called with.
void startAutosave(Autosave& autosave, double intervalSeconds, double now, const std::string& folder = "");
// Once per frame: write a copy of state's document when it is due, remove it when there is nothing
// unsaved. Returns the line for the status bar when a write failed with a new error, else "".
std::string autosaveTick(Autosave& autosave, const EditorState& state, double now);
// Clean exit: remove this instance's copy.
void stopAutosave(Autosave& autosave);

// The front pending copy: Restore loads it as unsaved changes of its original file (the copy is
// handed over to this instance: written again as ours, the old one removed). False with `error`
// when it cannot be loaded (the entry is kept on disk). Discard deletes it; Later keeps it on disk
// for the next start. Each drops the entry from `pending`.
bool restorePendingRecovery(Autosave& autosave, EditorState& state, std::string& error);
void discardPendingRecovery(Autosave& autosave);
void postponePendingRecovery(Autosave& autosave);

}  // namespace app

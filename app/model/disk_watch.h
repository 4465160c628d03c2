#pragma once
#include <string>

#include "model/file_identity.h"

namespace app {

// Watches the open document's file for changes by another program (a second editor, git, a
// script), GUI-free: the prompts are app/ui/dialogs/file_change_prompt.h. The identity taken when
// the file was opened or last saved by this editor is compared with the file on disk before each
// save and, once a second, while the document is open.
struct DiskWatch {
    std::string path;             // the watched file (absolute); empty for an untitled document
    FileIdentity known;           // as this editor last read or wrote it
    FileIdentity offered;         // the changed version the user was last told about
    double lastPoll = -1e300;     // clock (seconds) of the last poll
    double pollSeconds = 1.0;     // > 0: how often pollDiskWatch looks at the disk
    // Questions for the UI to ask: a save found the file changed on disk (Overwrite / Save As /
    // Reload); a poll found it changed (Reload / Keep mine).
    bool askSaveConflict = false;
    bool askReload = false;
};

// After this editor opened or saved `path` (absolute; "" for untitled): watch it from now on.
void watchFile(DiskWatch& watch, const std::string& path);

// What a save to `path` should do.
enum class SaveCheck {
    Proceed,        // the file is as this editor last saw it (or new, or another file)
    ChangedOnDisk,  // another program changed or replaced it since: ask before overwriting
};
// Before saving to `path`: ChangedOnDisk when `path` is the watched file and its identity
// differs from `known` (a file deleted on disk is not a conflict: saving restores it).
SaveCheck checkBeforeSave(const DiskWatch& watch, const std::string& path);

// Once per frame with the clock `now` (seconds): at most every `pollSeconds`, compare the watched
// file with `known`; true (and askReload set) the first time a given changed version is seen.
// A version the user already declined to reload is not offered again until it changes again.
bool pollDiskWatch(DiskWatch& watch, double now);

// The user kept this editor's version of a changed file: stop offering that version.
void declineReload(DiskWatch& watch);

}  // namespace app

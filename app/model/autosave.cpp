#include "model/autosave.h"

#include "campath/scene_file.h"
#include "model/document_edits.h"
#include "model/editor_state.h"

namespace app {
namespace {

void removeOwnCopy(Autosave& a) {
    if (!a.written) return;
    discardRecovery(a.folder, a.id, &a.lock);
    a.written = false;
    a.writtenRevision = 0;
    a.writtenPath.clear();
}

}  // namespace

void startAutosave(Autosave& a, double intervalSeconds, double now, const std::string& folder) {
    a.enabled = true;
    a.intervalSeconds = intervalSeconds > 0.0 ? intervalSeconds : 30.0;
    a.folder = folder.empty() ? recoveryFolder() : folder;
    a.id = newRecoveryId();
    a.lastWrite = now;
    removeStaleRecoveryFiles(a.folder);  // what editors killed mid-write left behind
    a.pending = findPendingRecoveries(a.folder);
    a.askRestore = !a.pending.empty();
}

std::string autosaveTick(Autosave& a, const EditorState& s, double now) {
    if (!a.enabled) return "";
    if (!hasUnsavedChanges(s)) {
        removeOwnCopy(a);
        a.lastWrite = now;  // the first copy comes one interval after the changes begin
        return "";
    }
    const bool changed = !a.written || a.writtenRevision != s.history.revision() || a.writtenPath != s.filePath ||
                         (s.editBefore && s.editChanged);
    if (!changed || (!a.writeNow && now - a.lastWrite < a.intervalSeconds)) return "";
    a.lastWrite = now;
    a.writeNow = false;
    std::string error;
    if (writeRecovery(a.folder, a.id, s.document, s.filePath, a.lock, error)) {
        a.written = true;
        a.writtenRevision = s.history.revision();
        a.writtenPath = s.filePath;
        a.lastError.clear();
    } else if (error != a.lastError) {
        a.lastError = error;
        return "Autosave failed: " + error;
    }
    return "";
}

void stopAutosave(Autosave& a) {
    removeOwnCopy(a);
    a.enabled = false;
}

bool restorePendingRecovery(Autosave& a, EditorState& s, std::string& error) {
    if (a.pending.empty()) return false;
    const RecoveryEntry entry = a.pending.front();
    a.pending.erase(a.pending.begin());
    const campath::LoadResult loaded = campath::loadSceneFile(entry.documentPath);
    if (const campath::Diagnostic* e = campath::firstError(loaded.diagnostics); e || !loaded.document) {
        error = e ? e->text() : std::string("unknown error");
        return false;
    }
    restoreDocument(s, *loaded.document, entry.originalPath);
    s.statusMessage = "Restored unsaved changes of " + (entry.originalPath.empty() ? "an untitled document" : entry.originalPath) +
                      " from " + entry.savedAt + " (not saved yet)";
    // Hand the copy over: write it again as this instance's, then remove the old one.
    a.writeNow = true;
    if (const std::string failed = autosaveTick(a, s, a.lastWrite); !failed.empty()) s.statusMessage = failed;
    if (a.written) discardRecovery(a.folder, entry.id);
    return true;
}

void discardPendingRecovery(Autosave& a) {
    if (a.pending.empty()) return;
    discardRecovery(a.folder, a.pending.front().id);
    a.pending.erase(a.pending.begin());
}

void postponePendingRecovery(Autosave& a) {
    if (!a.pending.empty()) a.pending.erase(a.pending.begin());
}

}  // namespace app

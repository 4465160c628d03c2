#include "model/disk_watch.h"

namespace app {

void watchFile(DiskWatch& w, const std::string& path) {
    w.path = path;
    w.known = fileIdentity(path);
    w.offered = w.known;
    w.askSaveConflict = false;
    w.askReload = false;
}

SaveCheck checkBeforeSave(const DiskWatch& w, const std::string& path) {
    if (w.path.empty() || path != w.path) return SaveCheck::Proceed;
    const FileIdentity now = fileIdentity(path);
    if (!now.exists) return SaveCheck::Proceed;
    return now == w.known ? SaveCheck::Proceed : SaveCheck::ChangedOnDisk;
}

bool pollDiskWatch(DiskWatch& w, double now) {
    if (w.path.empty() || now - w.lastPoll < w.pollSeconds) return false;
    w.lastPoll = now;
    const FileIdentity current = fileIdentity(w.path);
    if (!current.exists || current == w.known || current == w.offered) return false;
    w.offered = current;
    w.askReload = true;
    return true;
}

void declineReload(DiskWatch& w) { w.askReload = false; }

}  // namespace app

#include "model/recovery.h"

#include <fcntl.h>
#include <cerrno>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "campath/atomic_file.h"
#include "campath/scene_file.h"
#include "campath/stale_temporaries.h"

namespace app {
namespace fs = std::filesystem;
namespace {

const char* kPrefix = "recovery-";
const char* kInfoSuffix = ".info.json";

std::string localTime(std::int64_t unixTime) {
    const std::time_t t = static_cast<std::time_t>(unixTime);
    std::tm tm{};
    localtime_r(&t, &tm);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &tm);
    return text;
}

// Recovery copies are private (0600): they may hold work that was never saved anywhere else.
campath::AtomicWriteOptions privateCopy() {
    campath::AtomicWriteOptions options;
    options.newFileMode = 0600;
    return options;
}

// True when nobody holds the flock on `lockPath` (or the file does not exist). Never creates it.
bool lockIsFree(const std::string& lockPath) {
    const int fd = ::open(lockPath.c_str(), O_RDWR | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) return errno == ENOENT;
    const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
    ::close(fd);  // releases the probe's lock
    return free;
}

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string recoveryFolder() {
    if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg && *xdg)
        return (fs::path(xdg) / "camera-editor").string();
    if (const char* home = std::getenv("HOME"); home && *home)
        return (fs::path(home) / ".local" / "state" / "camera-editor").string();
    return {};
}

std::string newRecoveryId() {
    const auto now = std::chrono::system_clock::now().time_since_epoch();
    return std::to_string(::getpid()) + "-" + std::to_string(std::chrono::duration_cast<std::chrono::seconds>(now).count());
}

RecoveryFiles recoveryFiles(const std::string& folder, const std::string& id) {
    const fs::path base = fs::path(folder) / (kPrefix + id);
    return {base.string() + ".json", base.string() + kInfoSuffix, base.string() + ".lock"};
}

RecoveryLock::RecoveryLock(RecoveryLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

RecoveryLock& RecoveryLock::operator=(RecoveryLock&& other) noexcept {
    if (this != &other) {
        release();
        fd_ = other.fd_;
        other.fd_ = -1;
    }
    return *this;
}

bool RecoveryLock::acquire(const std::string& path) {
    release();
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
    if (fd < 0) return false;
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        ::close(fd);
        return false;
    }
    fd_ = fd;
    return true;
}

void RecoveryLock::release() {
    if (fd_ < 0) return;
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
    fd_ = -1;
}

bool writeRecovery(const std::string& folder, const std::string& id, const campath::Document& document,
                   const std::string& originalPath, RecoveryLock& lock, std::string& error) {
    if (folder.empty()) {
        error = "no folder for recovery copies (neither XDG_STATE_HOME nor HOME is set)";
        return false;
    }
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) {
        error = "cannot create " + folder + ": " + ec.message();
        return false;
    }
    const RecoveryFiles files = recoveryFiles(folder, id);
    if (!lock.held() && !lock.acquire(files.lock)) {
        error = "cannot lock " + files.lock;
        return false;
    }
    const campath::AtomicWriteResult saved =
        campath::writeFileAtomically(files.document, campath::serializeScene(document), privateCopy());
    if (!saved.ok) {
        error = saved.message;
        return false;
    }
    const std::int64_t now =
        std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count();
    const nlohmann::json info = {{"original", originalPath}, {"savedAt", localTime(now)}, {"unixTime", now},
                                 {"pid", static_cast<long long>(::getpid())}};
    const campath::AtomicWriteResult sidecar = campath::writeFileAtomically(files.info, info.dump(2) + "\n", privateCopy());
    if (!sidecar.ok) error = sidecar.message;
    return sidecar.ok;
}

std::vector<RecoveryEntry> findPendingRecoveries(const std::string& folder) {
    std::vector<RecoveryEntry> found;
    std::error_code ec;
    if (folder.empty() || !fs::is_directory(folder, ec)) return found;
    const std::string prefix = kPrefix, suffix = kInfoSuffix;
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
        const std::string name = e.path().filename().string();
        if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
            continue;
        RecoveryEntry entry;
        entry.id = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
        const RecoveryFiles files = recoveryFiles(folder, entry.id);
        if (!fs::is_regular_file(files.document, ec) || !fs::is_regular_file(files.info, ec)) continue;
        RecoveryLock probe;  // taken: the owner is gone; busy: another editor is running with it
        if (!probe.acquire(files.lock)) continue;
        std::ifstream in(files.info);
        const nlohmann::json info = nlohmann::json::parse(in, nullptr, false);
        if (!info.is_object()) continue;
        entry.documentPath = files.document;
        entry.originalPath = info.value("original", std::string());
        entry.savedAt = info.value("savedAt", std::string());
        entry.unixTime = info.value("unixTime", std::int64_t{0});
        found.push_back(std::move(entry));
    }
    std::sort(found.begin(), found.end(),
              [](const RecoveryEntry& a, const RecoveryEntry& b) { return a.unixTime > b.unixTime; });
    return found;
}

std::vector<std::string> removeStaleRecoveryFiles(const std::string& folder) {
    std::vector<std::string> removed;
    std::error_code ec;
    if (folder.empty() || !fs::is_directory(folder, ec)) return removed;
    removed = campath::removeStaleTemporaries(folder);
    const std::string prefix = kPrefix;
    std::vector<fs::path> names;
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) names.push_back(e.path());
    for (const fs::path& p : names) {
        const std::string name = p.filename().string();
        if (name.compare(0, prefix.size(), prefix) != 0 || !fs::is_regular_file(fs::symlink_status(p, ec))) continue;
        // The id is what lies between the prefix and the first '.' ("PID-SECONDS").
        const std::string id = name.substr(prefix.size(), name.find('.', prefix.size()) - prefix.size());
        const RecoveryFiles files = recoveryFiles(folder, id);
        const bool orphanTemp = endsWith(name, ".tmp") && lockIsFree(files.lock);
        const bool orphanLock = p.string() == files.lock && !fs::exists(files.document, ec) && lockIsFree(files.lock);
        if ((orphanTemp || orphanLock) && fs::remove(p, ec)) removed.push_back(p.string());
    }
    return removed;
}

void discardRecovery(const std::string& folder, const std::string& id, RecoveryLock* lock) {
    if (folder.empty() || id.empty()) return;
    const RecoveryFiles files = recoveryFiles(folder, id);
    std::error_code ec;
    fs::remove(files.document, ec);
    fs::remove(files.document + ".bak", ec);
    fs::remove(files.info, ec);
    fs::remove(files.lock, ec);
    if (lock) lock->release();
}

}  // namespace app

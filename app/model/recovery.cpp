#include "model/recovery.h"

#include <fcntl.h>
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

#include "campath/scene_file.h"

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

// Write `text` to `path` through a temporary file in the same folder and a rename.
bool writeAtomically(const std::string& path, const std::string& text, std::string& error) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::trunc | std::ios::binary);
        out << text;
        out.flush();
        if (!out) {
            error = "cannot write " + tmp;
            return false;
        }
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        error = "cannot rename " + tmp + " to " + path + ": " + ec.message();
        fs::remove(tmp, ec);
        return false;
    }
    return true;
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
    const campath::SaveResult saved = campath::saveSceneFile(files.document, document);
    if (!saved.ok) {
        error = saved.message;
        return false;
    }
    const std::int64_t now =
        std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count();
    const nlohmann::json info = {{"original", originalPath}, {"savedAt", localTime(now)}, {"unixTime", now},
                                 {"pid", static_cast<long long>(::getpid())}};
    return writeAtomically(files.info, info.dump(2) + "\n", error);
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
        if (!fs::is_regular_file(files.document, ec)) continue;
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

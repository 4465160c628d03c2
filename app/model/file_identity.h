#pragma once
#include <cstdint>
#include <string>

namespace app {

// What identifies one version of a file on disk: its inode (and device), size and modification
// time. Another program's save (a new inode after an atomic rename, or the same inode rewritten)
// changes at least one of them.
struct FileIdentity {
    bool exists = false;        // false: the file was missing (or unreadable by stat) when taken
    std::uint64_t device = 0;   // st_dev
    std::uint64_t inode = 0;    // st_ino
    std::int64_t size = 0;      // bytes
    std::int64_t mtimeNs = 0;   // modification time, nanoseconds since 1970
    friend bool operator==(const FileIdentity&, const FileIdentity&) = default;
};

// The identity of the file at `path` now (symlinks followed: the file a save writes to).
FileIdentity fileIdentity(const std::string& path);

}  // namespace app

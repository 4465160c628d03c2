#include "campath/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace campath {
namespace {

// The folder and the file name of `path` ("a.json" -> ".", "a.json").
void splitPath(const std::string& path, std::string& folder, std::string& base) {
    const std::size_t slash = path.find_last_of('/');
    folder = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
    base = slash == std::string::npos ? path : path.substr(slash + 1);
}

// Writes all of `bytes` to `fd`, retrying short writes and EINTR; false with errno set on failure.
bool writeAll(int fd, std::string_view bytes) {
    std::size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        written += static_cast<std::size_t>(n);
    }
    return true;
}

// Copies the regular file `from` to a new file `to` (replacing it) with `mode`; false with errno.
bool copyFile(const std::string& from, const std::string& to, mode_t mode) {
    const int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    if (in < 0) return false;
    ::unlink(to.c_str());
    const int out = ::open(to.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, mode);
    if (out < 0) {
        const int e = errno;
        ::close(in);
        errno = e;
        return false;
    }
    char buffer[1 << 16];
    bool ok = true;
    for (;;) {
        const ssize_t n = ::read(in, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) { ok = false; break; }
        if (n == 0) break;
        if (!writeAll(out, std::string_view(buffer, static_cast<std::size_t>(n)))) { ok = false; break; }
    }
    const int e = errno;
    if (::fchmod(out, mode) != 0) ok = false;
    if (::close(out) != 0) ok = false;
    ::close(in);
    if (!ok) errno = e ? e : errno;
    return ok;
}

}  // namespace

std::string resolveWriteTarget(const std::string& path) {
    std::string current = path;
    for (int level = 0; level < 40; ++level) {
        struct stat st {};
        if (::lstat(current.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return current;
        std::string link(4096, '\0');
        const ssize_t n = ::readlink(current.c_str(), link.data(), link.size());
        if (n < 0 || static_cast<std::size_t>(n) >= link.size()) return current;
        link.resize(static_cast<std::size_t>(n));
        if (!link.empty() && link[0] == '/') {
            current = link;
        } else {
            std::string folder, base;
            splitPath(current, folder, base);
            current = folder + "/" + link;
        }
    }
    return current;
}

AtomicWriteResult writeFileAtomically(const std::string& path, std::string_view bytes,
                                      const AtomicWriteOptions& options) {
    const auto fail = [&](const std::string& step, int error) {
        return AtomicWriteResult{false, path + ": " + step + (error ? std::string(": ") + std::strerror(error) : "")};
    };
    if (path.empty()) return AtomicWriteResult{false, "no file name"};
    const std::string target = resolveWriteTarget(path);
    struct stat old {};
    const bool exists = ::stat(target.c_str(), &old) == 0;
    if (exists && !S_ISREG(old.st_mode))
        return fail(S_ISDIR(old.st_mode) ? "is a folder" : "exists and is not a regular file (a device, FIFO or socket)", 0);
    const mode_t mode = exists ? (old.st_mode & 07777) : static_cast<mode_t>(options.newFileMode & 07777);

    std::string folder, base;
    splitPath(target, folder, base);
    // ".BASE.tmp-PID-XXXXXX": random (mkstemp), and the PID tells a later start whether the
    // writer is gone (removeStaleTemporaries).
    std::string tmp = folder + "/." + base + ".tmp-" + std::to_string(::getpid()) + "-XXXXXX";
    const int fd = ::mkostemp(tmp.data(), O_CLOEXEC);
    if (fd < 0) return fail("cannot create a temporary file in " + folder, errno);
    const auto abandon = [&](const std::string& step) {
        const int e = errno;
        ::close(fd);
        ::unlink(tmp.c_str());
        return fail(step, e);
    };
    if (!writeAll(fd, bytes)) return abandon("write failed");
    if (::fchmod(fd, mode) != 0) return abandon("cannot set the file mode (fchmod)");
    // The owner of an existing file is kept where the process may (root, or the same owner);
    // a failure here is not an error: the file then belongs to whoever saves it.
    if (exists && (old.st_uid != ::geteuid() || old.st_gid != ::getegid())) {
        [[maybe_unused]] const int ignored = ::fchown(fd, old.st_uid, old.st_gid);
    }
    if (::fsync(fd) != 0) return abandon("fsync failed");
    if (::close(fd) != 0) {
        const int e = errno;
        ::unlink(tmp.c_str());
        return fail("close failed", e);
    }
    if (options.keepBackup && exists) {
        // The previous version as TARGET.bak: a hard link to the old inode (which the rename below
        // detaches from TARGET), or a copy where the file system has no hard links.
        const std::string backup = target + ".bak";
        ::unlink(backup.c_str());
        if (::link(target.c_str(), backup.c_str()) != 0 && !copyFile(target, backup, mode)) {
            const int e = errno;
            ::unlink(tmp.c_str());
            return fail("cannot keep the previous version as " + backup, e);
        }
    }
    if (::rename(tmp.c_str(), target.c_str()) != 0) {
        const int e = errno;
        ::unlink(tmp.c_str());
        return fail("rename failed", e);
    }
    // Make the rename itself durable.
    const int dirFd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dirFd >= 0) {
        const bool synced = ::fsync(dirFd) == 0;
        const int e = errno;
        ::close(dirFd);
        if (!synced && e != EINVAL) return fail("fsync of the folder failed", e);
    }
    return {true, ""};
}

}  // namespace campath

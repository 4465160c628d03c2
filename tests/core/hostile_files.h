#pragma once
// Hostile files for tests: FIFOs, devices, sockets, a full disk, planted symlinks, dead PIDs.
// Each maker returns false (with the reason in `why`) where this environment cannot make one;
// the test then prints the reason and skips that case.
#include <fcntl.h>
#include <signal.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <sys/mount.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

namespace hostile {

namespace fs = std::filesystem;

// A fresh folder under the temp folder, removed with everything in it at the end of the scope.
struct TempDir {
    fs::path path;
    TempDir() {
        std::string name = (fs::temp_directory_path() / "campath-hostile-XXXXXX").string();
        if (::mkdtemp(name.data())) path = name;
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    std::string operator/(const std::string& name) const { return (path / name).string(); }
};

inline std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void writeText(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

inline void skip(const std::string& what, const std::string& why) {
    std::printf("SKIPPED: %s: %s\n", what.c_str(), why.c_str());
}

// Runs `fn` in a forked child; its exit code, or nullopt when it ran over `seconds` (killed).
inline std::optional<int> runWithTimeout(const std::function<int()>& fn, double seconds) {
    std::fflush(stdout);
    const pid_t child = ::fork();
    if (child < 0) return std::nullopt;
    if (child == 0) ::_exit(fn());
    const auto start = std::chrono::steady_clock::now();
    int status = 0;
    for (;;) {
        const pid_t done = ::waitpid(child, &status, WNOHANG);
        if (done == child) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > seconds) {
            ::kill(child, SIGKILL);
            ::waitpid(child, &status, 0);
            return std::nullopt;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

inline bool makeFifo(const std::string& path, std::string& why) {
    if (::mkfifo(path.c_str(), 0644) == 0) return true;
    why = std::string("mkfifo failed: ") + std::strerror(errno);
    return false;
}

// A character device node (major 1, minor 3: what /dev/null is) at `path`; needs root.
inline bool makeCharDevice(const std::string& path, std::string& why) {
    if (::mknod(path.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) return true;
    why = std::string("mknod failed (needs root): ") + std::strerror(errno);
    return false;
}

// A Unix socket bound at `path` (closed again; the node stays).
inline bool makeSocket(const std::string& path, std::string& why) {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    if (fd < 0 || path.size() >= sizeof addr.sun_path) {
        why = "cannot make a socket";
        if (fd >= 0) ::close(fd);
        return false;
    }
    std::strcpy(addr.sun_path, path.c_str());
    const bool ok = ::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0;
    if (!ok) why = std::string("bind failed: ") + std::strerror(errno);
    ::close(fd);
    return ok;
}

// A 64 KiB tmpfs mounted at a fresh folder (a disk that fills up); unmounted at the end.
struct SmallDisk {
    TempDir dir;
    bool mounted = false;
    std::string why;
    SmallDisk() {
        if (::mount("tmpfs", dir.path.c_str(), "tmpfs", 0, "size=64k") == 0) mounted = true;
        else why = std::string("mount -t tmpfs failed (needs root and mount rights): ") + std::strerror(errno);
    }
    ~SmallDisk() {
        if (mounted) ::umount2(dir.path.c_str(), MNT_DETACH);
    }
    std::string operator/(const std::string& name) const { return dir / name; }
};

// From now on system call `nr` of this process (and its children) fails with EPERM: a seccomp
// filter, for a forked child only. False where seccomp is not available.
inline bool failSyscallWithEperm(long nr) {
    sock_filter filter[] = {
        BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, nr)),
        BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, static_cast<unsigned>(nr), 0, 1),
        BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ERRNO | (EPERM & SECCOMP_RET_DATA)),
        BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ALLOW),
    };
    sock_fprog program{static_cast<unsigned short>(sizeof filter / sizeof filter[0]), filter};
    return ::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) == 0 && ::prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &program) == 0;
}

// The id of a process that has exited (and been reaped): nobody owns it right now.
inline long deadPid() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return child;
}

inline bool isSymlink(const std::string& path) {
    struct stat st {};
    return ::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode);
}
inline bool isRegular(const std::string& path) {
    struct stat st {};
    return ::lstat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}
inline bool isCharDevice(const std::string& path) {
    struct stat st {};
    return ::lstat(path.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}
inline unsigned modeOf(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 ? (st.st_mode & 07777) : 0;
}

}  // namespace hostile

#include "campath/stale_temporaries.h"

#include <dirent.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

namespace campath {

long temporaryFileOwner(const std::string& name) {
    const std::string marker = ".tmp-";
    if (name.size() < 2 || name[0] != '.') return 0;
    const std::size_t at = name.rfind(marker);
    if (at == std::string::npos || at < 2) return 0;
    std::size_t i = at + marker.size(), digits = 0;
    long pid = 0;
    while (i < name.size() && name[i] >= '0' && name[i] <= '9' && digits < 9) {
        pid = pid * 10 + (name[i] - '0');
        ++i;
        ++digits;
    }
    if (digits == 0 || pid <= 0) return 0;
    // Either the end (".BASE.tmp-PID") or "-" and mkstemp's 6 characters.
    if (i == name.size()) return pid;
    if (name[i] == '-' && name.size() - i - 1 == 6) return pid;
    return 0;
}

bool processIsGone(long pid) {
    if (pid <= 0) return false;
    return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

std::vector<std::string> removeStaleTemporaries(const std::string& folder, const std::string& base) {
    std::vector<std::string> removed;
    DIR* dir = ::opendir(folder.empty() ? "." : folder.c_str());
    if (!dir) return removed;
    const std::string prefix = base.empty() ? "." : "." + base + ".tmp-";
    while (const dirent* e = ::readdir(dir)) {
        const std::string name = e->d_name;
        if (name.compare(0, prefix.size(), prefix) != 0) continue;
        if (!base.empty() && name.rfind(".tmp-") != base.size() + 1) continue;
        const long pid = temporaryFileOwner(name);
        if (pid == 0 || !processIsGone(pid)) continue;
        const std::string path = (folder.empty() ? "." : folder) + "/" + name;
        struct stat st {};
        if (::lstat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;  // never a planted link
        if (::unlink(path.c_str()) == 0) removed.push_back(path);
    }
    ::closedir(dir);
    return removed;
}

}  // namespace campath

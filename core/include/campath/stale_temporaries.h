#pragma once
#include <string>
#include <vector>

namespace campath {

// The PID in the name of a temporary file of writeFileAtomically, ".BASE.tmp-PID-XXXXXX" (or the
// older ".BASE.tmp-PID"); 0 when `name` (a file name, no folder) is not such a name.
long temporaryFileOwner(const std::string& name);

// True when no process with id `pid` (> 0) exists (kill(pid, 0) fails with ESRCH).
bool processIsGone(long pid);

// Removes the temporaries writeFileAtomically leaves when killed mid-write: regular files in
// `folder` named ".BASE.tmp-PID[-XXXXXX]" whose process PID is gone. `base` limits it to the
// temporaries of one file name ("" for every file in the folder). Symlinks, folders and files of
// live processes are left alone. Returns the paths removed.
std::vector<std::string> removeStaleTemporaries(const std::string& folder, const std::string& base = "");

}  // namespace campath

#pragma once
#include <string>
#include <string_view>

namespace campath {

// How writeFileAtomically treats the file it replaces.
struct AtomicWriteOptions {
    // Keep the replaced file's previous content as PATH.bak (a regular file, never a link).
    bool keepBackup = false;
    // Permission bits of a file that does not exist yet (an existing file keeps its own mode and,
    // where the process may, its owner). 0644 for documents, 0600 for private copies.
    unsigned newFileMode = 0644;
};

// Outcome of a write: ok, or a message that names the file and the failing step
// ("a.json: fsync failed: No space left on device").
struct AtomicWriteResult {
    bool ok = false;
    std::string message;
};

// Writes `bytes` to `path` so that `path` holds either its old content or all of `bytes`, never a
// part, even if the process or the machine dies: a temporary file ".BASE.tmp-PID-XXXXXX" with a
// random suffix created with O_EXCL in the same folder (mkstemp: a planted file or symlink is
// never followed; the PID lets removeStaleTemporaries tell a dead writer's leftovers), every
// write checked, the mode set, fsync, rename over the target, fsync of the folder.
// Edge cases, checked first:
// - `path` is a symlink: the link's final target is written and the link stays a link;
// - `path` exists and is not a regular file (a device, a FIFO, a folder): refused, nothing written;
// - the folder does not exist or is not writable: refused with the step that failed.
AtomicWriteResult writeFileAtomically(const std::string& path, std::string_view bytes,
                                      const AtomicWriteOptions& options = {});

// The file a write to `path` lands in: `path` with every symlink of its last component followed
// (at most 40 levels, like the kernel); `path` itself when it is not a symlink or does not exist.
std::string resolveWriteTarget(const std::string& path);

}  // namespace campath

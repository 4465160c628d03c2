#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "campath/diagnostic.h"
#include "campath/document.h"

namespace campath {

// The scene file format version this build reads and writes.
inline constexpr int kSceneFileVersion = 1;
// Limits checked before anything large is allocated. The file's text is held while it is parsed;
// the keyframes are streamed (no JSON tree of them), so 1,000,000 keys as make_scene writes them
// (292 bytes each, pretty-printed) fit with room to spare.
inline constexpr std::size_t kMaxSceneFileBytes = 512u * 1024u * 1024u;
inline constexpr std::size_t kMaxKeyframes = 1000000;
inline constexpr int kMaxJsonNesting = 32;

// Outcome of reading a scene: a document only when there is no error; warnings (unknown keys,
// a missing "version") may accompany a document. Nothing is half-applied.
struct LoadResult {
    std::optional<Document> document;
    Diagnostics diagnostics;
};

// Parse scene JSON text. `sourceName` (a file name) prefixes the place of malformed-JSON errors as
// "NAME:LINE:COLUMN"; every other diagnostic is placed by its JSON path ("keyframes[3].velocity").
// UTF-16 text is an UnsupportedEncoding error; a key given twice in one object a DuplicateKey
// warning at the duplicate (the last value counts); a document over the bake budget
// (bake_budget.h) an OverBudget error.
LoadResult parseScene(std::string_view text, std::string_view sourceName);
// Read and parse a file; errors name the file (unreadable, too large, and all parse errors).
// Anything but a regular file (FIFO, device, socket, folder; symlinks are followed) is refused
// with NotARegularFile before it is opened; at most kMaxSceneFileBytes + 1 bytes are ever read.
LoadResult loadSceneFile(const std::string& path);

// The document as scene JSON (with "version" and every setting written out, except the timing
// keys settings.tension, settings.duration, settings.closed, keyframes[i].duration and
// keyframes[i].hold, which are written only when they differ from their defaults).
nlohmann::json sceneToJson(const Document& document);
// sceneToJson pretty-printed with 2-space indentation and a final newline.
std::string serializeScene(const Document& document);

// Outcome of a save: ok, or a message that names the file and the failing step.
struct SaveResult {
    bool ok = false;
    std::string message;
};
// Write with writeFileAtomically (campath/atomic_file.h): through a symlink to its target, the
// file's mode kept, the previous version kept as PATH.bak. Never leaves a half-written file.
SaveResult saveSceneFile(const std::string& path, const Document& document);

}  // namespace campath

#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "campath/diagnostic.h"
#include "campath/document.h"
#include "campath/export/keyframe_fit.h"

namespace campath {

// The formats `camera-editor import` reads.
enum class ImportFormat { Nerfstudio, Gltf, Csv };

// "nerfstudio", "gltf", "csv" -> the format; nullopt for anything else.
std::optional<ImportFormat> parseImportFormat(std::string_view name);
// The format a file's name and first bytes say: "glTF" magic or .glb/.gltf -> Gltf, .csv -> Csv,
// a JSON object with "keyframes" or "camera_path" (or .json) -> Nerfstudio; nullopt otherwise.
std::optional<ImportFormat> guessImportFormat(const std::string& file, std::string_view bytes);

// What to import: the format (nullopt: guessed), the glTF camera (node or camera name; "" the
// first animated camera) and the fit's tolerance (docs/import.md).
struct ImportOptions {
    std::optional<ImportFormat> format;
    std::string camera;
    FitTolerance tolerance;
};

// Outcome of an import: a document only when there is no error (nothing half-imported); the
// fit's report when baked poses were fitted (camera_path[] only, glTF, CSV).
struct ImportResult {
    std::optional<Document> document;
    Diagnostics diagnostics;
    std::optional<FitReport> fit;
};

// Largest file an import reads (bytes): the scene file's limit, 64 MiB.
inline constexpr std::size_t kMaxImportFileBytes = 64u * 1024u * 1024u;

// Imports `bytes`, the content of a file named `name` (placed in every diagnostic); external
// glTF buffers are read relative to `baseDir` (each a regular file within kMaxImportFileBytes).
ImportResult importPathBytes(std::string_view bytes, const std::string& name, const std::string& baseDir,
                             const ImportOptions& options);
// Reads `file` (a regular file, at most kMaxImportFileBytes + 1 bytes read) and imports it.
ImportResult importPathFile(const std::string& file, const ImportOptions& options);

// Reads a whole regular file of at most `maxBytes` (FIFOs, devices and folders are refused before
// they are opened); the error is placed at `file`.
std::optional<std::string> readBoundedFile(const std::string& file, std::size_t maxBytes, Diagnostics& diagnostics);

}  // namespace campath

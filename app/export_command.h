#pragma once
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "campath/camera_path.h"

namespace app {

enum class ExportFormat { Gltf, Nerfstudio, Csv };

// "gltf", "nerfstudio", "csv" -> the format; nullopt for anything else.
std::optional<ExportFormat> parseExportFormat(const std::string& name);

struct ExportOptions {
    ExportFormat format = ExportFormat::Gltf;
    double fps = 30.0;
    int width = 1920;
    int height = 1080;
};

struct ExportResult {
    bool ok = false;
    bool cancelled = false;
    std::size_t frames = 0;
    std::string message;  // on failure: one line naming the file and what went wrong
};

// Called while baking with (frames done, frames in all); return false to cancel.
using ExportProgress = std::function<bool(std::size_t done, std::size_t total)>;

// Bakes `path` at options.fps (the frame times of `camera-editor sample`) and writes it to `out`
// in options.format: glTF (.glb when `out` ends with .glb, else .gltf text with an embedded
// buffer), nerfstudio camera_path.json, or CSV. The file is written atomically (a temporary file
// in the same folder, then renamed), so a failed or cancelled export leaves no partial file.
// `out` "-" writes to stdout. Usable from the editor (File > Export) with a progress callback.
ExportResult exportPath(const campath::CameraPath& path, const ExportOptions& options, const std::string& out,
                        const ExportProgress& progress = {});

// `camera-editor export ...` (args[0] == "export"): exit 0 on success, 1 on bad input (one line
// on stderr), 2 on bad usage.
int runExportCommand(const std::vector<std::string>& args);

// The help text of the export command.
const char* exportHelp();

}  // namespace app

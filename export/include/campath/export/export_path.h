#pragma once
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "campath/camera_path.h"

namespace campath {

// The file formats exportPath writes.
enum class ExportFormat { Gltf, Nerfstudio, Csv, Chan };

// "gltf", "nerfstudio", "csv", "chan" -> the format; nullopt for anything else.
std::optional<ExportFormat> parseExportFormat(const std::string& name);

// Largest image side an export accepts (pixels).
inline constexpr int kMaxExportImageSide = 65536;

// What to export: the format, the frame rate (finite, > 0) and the render size the camera's
// aspect ratio is taken from (1 .. kMaxExportImageSide pixels each).
struct ExportOptions {
    ExportFormat format = ExportFormat::Gltf;
    double fps = 30.0;
    int width = 1920;
    int height = 1080;
};

// Outcome of an export: ok, cancelled, the number of frames written, or a one-line message
// naming the file and what went wrong.
struct ExportResult {
    bool ok = false;
    bool cancelled = false;
    std::size_t frames = 0;
    std::string message;
};

// Called while baking with (frames done, frames in all); return false to cancel.
using ExportProgress = std::function<bool(std::size_t done, std::size_t total)>;

// Bakes `path` at options.fps and writes it to `out` in options.format: glTF (.glb when `out`
// ends with .glb, else .gltf text with an embedded buffer) and CSV at the frame times of
// `camera-editor sample` (campath::sampleFrames), nerfstudio camera_path.json at the viewer's
// (nerfstudioFrames), Nuke .chan at whole frames (chanText). The file is written by
// writeFileAtomically, so a failed or cancelled export leaves no partial file. `out` "-" writes
// to stdout (every write and the final flush checked).
ExportResult exportPath(const CameraPath& path, const ExportOptions& options, const std::string& out,
                        const ExportProgress& progress = {});

}  // namespace campath

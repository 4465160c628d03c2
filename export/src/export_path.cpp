#include "campath/export/export_path.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <exception>
#include <vector>

#include "campath/atomic_file.h"
#include "campath/export/chan_export.h"
#include "campath/export/csv_export.h"
#include "campath/export/gltf_export.h"
#include "campath/export/nerfstudio_export.h"
#include "campath/frame_sampling.h"

namespace campath {
namespace {

// `bytes` to stdout, or atomically to the file `out`; "" or the failure.
std::string writeOutput(const std::string& out, const std::string& bytes) {
    if (out == "-") {
        if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout) != 0)
            return std::string("cannot write to stdout: ") + std::strerror(errno);
        return {};
    }
    return writeFileAtomically(out, bytes).message;
}

}  // namespace

std::optional<ExportFormat> parseExportFormat(const std::string& name) {
    if (name == "gltf") return ExportFormat::Gltf;
    if (name == "nerfstudio") return ExportFormat::Nerfstudio;
    if (name == "csv") return ExportFormat::Csv;
    if (name == "chan") return ExportFormat::Chan;
    return std::nullopt;
}

ExportResult exportPath(const CameraPath& path, const ExportOptions& options, const std::string& out,
                        const ExportProgress& progress) {
    ExportResult result;
    if (!(std::isfinite(options.fps) && options.fps > 0.0)) {
        result.message = "the frame rate must be a positive number";
        return result;
    }
    if (options.width < 1 || options.height < 1 || options.width > kMaxExportImageSide ||
        options.height > kMaxExportImageSide) {
        result.message = "the size must be between 1x1 and 65536x65536";
        return result;
    }
    if (!estimatedFrameCount(path, options.fps)) {
        result.message = "too many frames: " + std::to_string(path.duration()) + " s at " + std::to_string(options.fps) +
                         " fps exceeds " + std::to_string(kMaxExportFrames) + " frames";
        return result;
    }
    // glTF and CSV take the frames of `sample`; nerfstudio and .chan sample their own times.
    const bool sampled = options.format == ExportFormat::Gltf || options.format == ExportFormat::Csv;
    std::optional<std::vector<FrameSample>> frames = std::vector<FrameSample>{};
    if (sampled) frames = sampleFrames(path, options.fps, progress);
    if (!frames) {
        result.cancelled = true;
        result.message = "export cancelled";
        return result;
    }

    std::string bytes;
    std::size_t chanFrames = 0;
    try {
        switch (options.format) {
            case ExportFormat::Gltf: {
                GltfCameraSettings camera;
                camera.aspectRatio = static_cast<double>(options.width) / static_cast<double>(options.height);
                bytes = gltfBytes(*frames, camera, isGlbPath(out));
                break;
            }
            case ExportFormat::Nerfstudio: {
                const RenderSettings settings{options.fps, options.width, options.height};
                *frames = nerfstudioFrames(path, options.fps);
                bytes = nerfstudioCameraPath(path, *frames, settings).dump(2) + "\n";
                break;
            }
            case ExportFormat::Csv:
                bytes = csvFrames(*frames);
                break;
            case ExportFormat::Chan:
                bytes = chanText(path, options.fps);
                chanFrames = static_cast<std::size_t>(std::count(bytes.begin(), bytes.end(), '\n'));
                break;
        }
    } catch (const std::exception& e) {
        result.message = out + ": " + e.what();
        return result;
    }
    const std::size_t written = options.format == ExportFormat::Chan ? chanFrames : frames->size();
    if (!sampled && progress && !progress(written, written)) {
        result.cancelled = true;
        result.message = "export cancelled";
        return result;
    }
    result.message = writeOutput(out, bytes);
    result.ok = result.message.empty();
    result.frames = written;
    return result;
}

}  // namespace campath

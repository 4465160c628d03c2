#include "export_command.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "campath/csv_export.h"
#include "campath/frame_sampling.h"
#include "campath/nerfstudio_export.h"
#include "campath/scene_file.h"
#include "command_line.h"
#include "gltf_export.h"

namespace app {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxImageSide = 65536;

constexpr const char* kExportHelp =
    "usage: camera-editor export FILE --format gltf|nerfstudio|csv --fps N [--size WxH] -o OUT\n"
    "Bakes the camera path of scene FILE at N frames per second (t = k/N while t <= duration, then\n"
    "t = duration: the frames of `sample`) and writes OUT:\n"
    "  gltf        glTF 2.0: OUT.glb binary, else .gltf JSON with an embedded buffer. One camera\n"
    "              node, one animation (translation, rotation; yfov via KHR_animation_pointer\n"
    "              when the fov changes), aspect ratio from --size.\n"
    "  nerfstudio  camera_path.json for ns-render camera-path and the nerfstudio viewer.\n"
    "  csv         time,px,py,pz,lx,ly,lz,fx,fy,fz,ux,uy,uz,fov (position, look-at, forward, up,\n"
    "              vertical fov in degrees), 17 significant digits.\n"
    "Options: --fps N (> 0, may be fractional), --size WxH (default 1920x1080), -o OUT (- for\n"
    "stdout). Exit 0 on success, 1 on bad input, 2 on bad usage.\n";

int usageError(const std::string& message) {
    std::cerr << "camera-editor: " << message << "\n" << kExportHelp;
    return 2;
}

// Writes `bytes` to `out` atomically: a temporary file in the same folder, then rename.
std::string writeAtomically(const std::string& out, const std::string& bytes) {
    if (out == "-") {
        if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout) != 0)
            return "cannot write to stdout";
        return {};
    }
    const fs::path target(out);
    std::error_code ec;
    if (fs::is_directory(target, ec)) return out + ": is a directory";
    std::string tmpName(1, '.');
    tmpName += target.filename().string();
    tmpName += ".tmp-" + std::to_string(::getpid());
    const fs::path tmp = target.parent_path() / tmpName;
    {
        std::ofstream file(tmp, std::ios::binary | std::ios::trunc);
        if (!file) return out + ": cannot create file: " + std::strerror(errno);
        file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        file.flush();
        if (!file) {
            fs::remove(tmp, ec);
            return out + ": cannot write file";
        }
    }
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        return out + ": cannot replace file: " + ec.message();
    }
    return {};
}

}  // namespace

const char* exportHelp() { return kExportHelp; }

std::optional<ExportFormat> parseExportFormat(const std::string& name) {
    if (name == "gltf") return ExportFormat::Gltf;
    if (name == "nerfstudio") return ExportFormat::Nerfstudio;
    if (name == "csv") return ExportFormat::Csv;
    return std::nullopt;
}

ExportResult exportPath(const campath::CameraPath& path, const ExportOptions& options, const std::string& out,
                        const ExportProgress& progress) {
    ExportResult result;
    if (!(std::isfinite(options.fps) && options.fps > 0.0)) {
        result.message = "the frame rate must be a positive number";
        return result;
    }
    if (options.width < 1 || options.height < 1 || options.width > kMaxImageSide || options.height > kMaxImageSide) {
        result.message = "the size must be between 1x1 and 65536x65536";
        return result;
    }
    if (!campath::estimatedFrameCount(path, options.fps)) {
        result.message = "too many frames: " + std::to_string(path.duration()) + " s at " + std::to_string(options.fps) +
                         " fps exceeds " + std::to_string(campath::kMaxExportFrames) + " frames";
        return result;
    }
    const std::vector<double> times = campath::frameTimes(path, options.fps);
    std::vector<campath::FrameSample> frames;
    frames.reserve(times.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (progress && i % 256 == 0 && !progress(i, times.size())) {
            result.cancelled = true;
            result.message = "export cancelled";
            return result;
        }
        frames.push_back({times[i], path.evaluate(times[i])});
    }
    if (progress && !progress(times.size(), times.size())) {
        result.cancelled = true;
        result.message = "export cancelled";
        return result;
    }

    std::string bytes;
    try {
        switch (options.format) {
            case ExportFormat::Gltf: {
                GltfCameraSettings camera;
                camera.aspectRatio = static_cast<double>(options.width) / static_cast<double>(options.height);
                bytes = gltfBytes(frames, camera, isGlbPath(out));
                break;
            }
            case ExportFormat::Nerfstudio: {
                const campath::RenderSettings settings{options.fps, options.width, options.height};
                bytes = campath::nerfstudioCameraPath(path, frames, settings).dump(2) + "\n";
                break;
            }
            case ExportFormat::Csv:
                bytes = campath::csvFrames(frames);
                break;
        }
    } catch (const std::exception& e) {
        result.message = out + ": " + e.what();
        return result;
    }
    result.message = writeAtomically(out, bytes);
    result.ok = result.message.empty();
    result.frames = frames.size();
    return result;
}

int runExportCommand(const std::vector<std::string>& args) {
    for (const std::string& a : args)
        if (a == "--help" || a == "-h") {
            std::cout << kExportHelp;
            return 0;
        }
    std::string file, out;
    std::optional<ExportFormat> format;
    std::optional<double> fps;
    ExportOptions options;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        const bool takesValue = a == "--format" || a == "--fps" || a == "--size" || a == "-o" || a == "--output";
        if (takesValue && i + 1 >= args.size()) return usageError(a + " needs a value");
        if (a == "--format") {
            format = parseExportFormat(args[++i]);
            if (!format) return usageError("--format must be gltf, nerfstudio or csv, got '" + args[i] + "'");
        } else if (a == "--fps") {
            fps = parsePositiveNumber(args[++i]);
            if (!fps) return usageError("--fps must be a positive number, got '" + args[i] + "'");
        } else if (a == "--size") {
            const std::string& v = args[++i];
            const std::size_t x = v.find_first_of("xX");
            const auto w = x == std::string::npos ? std::nullopt : parseImageSide(v.substr(0, x), kMaxImageSide);
            const auto h = x == std::string::npos ? std::nullopt : parseImageSide(v.substr(x + 1), kMaxImageSide);
            if (!w || !h) return usageError("--size must be WxH with 1 <= W, H <= 65536, got '" + v + "'");
            options.width = *w;
            options.height = *h;
        } else if (a == "-o" || a == "--output") {
            out = args[++i];
            if (out.empty()) return usageError("-o needs a file name");
        } else if (file.empty() && !a.empty() && a[0] != '-') {
            file = a;
        } else {
            return usageError("unexpected argument '" + a + "'");
        }
    }
    if (file.empty()) return usageError("export needs a FILE");
    if (!format) return usageError("export needs --format gltf|nerfstudio|csv");
    if (!fps) return usageError("export needs --fps N");
    if (out.empty()) return usageError("export needs -o OUT");
    options.format = *format;
    options.fps = *fps;

    const auto path = loadPathForCommand(file);
    if (!path) return 1;
    if (path->keyframeCount() == 0) std::cerr << "warning: " << file << ": no keyframes, no frames\n";
    const ExportResult result = exportPath(*path, options, out);
    if (!result.ok) {
        std::cerr << "error: " << result.message << "\n";
        return 1;
    }
    if (out != "-") std::cerr << "exported " << result.frames << " frames to " << out << "\n";
    return 0;
}

}  // namespace app

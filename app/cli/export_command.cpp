#include "cli/export_command.h"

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

#include "campath/export/export_path.h"
#include "cli/command_line.h"

namespace app {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxImageSide = campath::kMaxExportImageSide;

constexpr const char* kExportHelp =
    "usage: camera-editor export FILE --format gltf|nerfstudio|csv|chan --fps N [--size WxH] -o OUT\n"
    "Bakes the camera path of scene FILE at N frames per second and writes OUT:\n"
    "  gltf        glTF 2.0: OUT.glb binary, else .gltf JSON with an embedded buffer. One camera\n"
    "              node, one animation (translation, rotation; yfov via KHR_animation_pointer\n"
    "              when the fov changes), aspect ratio from --size; the frames of `sample`\n"
    "              (t = k/N while t <= duration, then t = duration).\n"
    "  nerfstudio  camera_path.json for ns-render camera-path and the nerfstudio viewer, timed as\n"
    "              the viewer writes it: floor(duration x N) frames at i x duration / frames,\n"
    "              \"seconds\" = duration; keyframes[] keep their fov in the viewer.\n"
    "  csv         time,px,py,pz,lx,ly,lz,fx,fy,fz,ux,uy,uz,fov (position, look-at, forward, up,\n"
    "              vertical fov in degrees), 17 significant digits; the frames of `sample`.\n"
    "  chan        Nuke .chan (Blender's Import-Export: Nuke (.chan), Nuke, Houdini): per whole\n"
    "              frame k/N \"FRAME TX TY TZ RX RY RZ FOV\", frames from 1, rotation in degrees\n"
    "              in Blender's XYZ Euler order (the add-on's default), Y up, vertical fov.\n"
    "Options: --fps N (> 0, may be fractional), --size WxH (default 1920x1080), -o OUT (- for\n"
    "stdout). Exit 0 on success, 1 on bad input, 2 on bad usage.\n";

// Bad usage of this command: the message and the help, exit 2.
int usageError(const std::string& message) { return app::usageError(message, kExportHelp); }

}  // namespace

const char* exportHelp() { return kExportHelp; }

int runExportCommand(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::cout << kExportHelp;
        return 0;
    }
    std::string file, out;
    std::optional<campath::ExportFormat> format;
    std::optional<double> fps;
    campath::ExportOptions options;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        const bool takesValue = a == "--format" || a == "--fps" || a == "--size" || a == "-o" || a == "--output";
        if (takesValue && i + 1 >= args.size()) return usageError(a + " needs a value");
        if (a == "--format") {
            format = campath::parseExportFormat(args[++i]);
            if (!format) return usageError("--format must be gltf, nerfstudio, csv or chan, got '" + args[i] + "'");
        } else if (a == "--fps") {
            fps = parsePositiveNumber(args[++i]);
            if (!fps) return usageError("--fps must be a positive number, got '" + args[i] + "'");
        } else if (a == "--size") {
            const std::string& v = args[++i];
            const auto size = parseImageSize(v, kMaxImageSide);
            if (!size) return usageError("--size must be WxH with 1 <= W, H <= 65536, got '" + v + "'");
            options.width = size->width;
            options.height = size->height;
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
    if (!format) return usageError("export needs --format gltf|nerfstudio|csv|chan");
    if (!fps) return usageError("export needs --fps N");
    if (out.empty()) return usageError("export needs -o OUT");
    options.format = *format;
    options.fps = *fps;

    const auto path = loadPathForCommand(file);
    if (!path) return 1;
    if (path->keyframeCount() == 0) std::cerr << "warning: " << file << ": no keyframes, no frames\n";
    const campath::ExportResult result = campath::exportPath(*path, options, out);
    if (!result.ok) {
        std::cerr << "error: " << result.message << "\n";
        return 1;
    }
    if (out != "-") std::cerr << "exported " << result.frames << " frames to " << out << "\n";
    return 0;
}

}  // namespace app

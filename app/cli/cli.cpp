#include "cli/cli.h"
#include "cli/command_line.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "campath/camera_path.h"
#include "campath/export/csv_export.h"
#include "campath/frame_sampling.h"
#include "campath/scene_file.h"
#include "cli/export_command.h"
#include "cli/import_command.h"
#include "cli/render_command.h"
#include "cli/scene_info_command.h"

namespace app {
namespace {

constexpr const char* kInfoHelp =
    "usage: camera-editor info FILE\n"
    "Prints the baked path of scene FILE as JSON:\n"
    "  {\"duration\": S, \"segments\": [{\"length\": L, \"duration\": T, \"pinned\": B,\n"
    "                                  \"v0\": V, \"v1\": V}, ...],\n"
    "   \"holds\": [{\"keyframe\": I, \"start\": S, \"duration\": H}, ...]}\n"
    "T is the motion only (a hold at key i comes before segment i's motion); v0, v1 the solved\n"
    "velocities at the segment's ends; pinned: its duration was pinned and holds.\n"
    "Lengths in scene units, times in seconds. Warnings go to stderr.\n";

constexpr const char* kSampleHelp =
    "usage: camera-editor sample FILE --fps N\n"
    "Prints CSV with header time,px,py,pz,lx,ly,lz: the camera position and look-at point\n"
    "at t = k/N for every t <= duration, and a last row at t = duration. N > 0 (may be fractional).\n";

int runInfo(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::cout << kInfoHelp;
        return 0;
    }
    if (args.size() != 2) return usageError("info takes exactly one FILE", kInfoHelp);
    const auto path = loadPathForCommand(args[1]);
    if (!path) return 1;
    nlohmann::json out;
    out["duration"] = path->duration();
    out["segments"] = nlohmann::json::array();
    for (std::size_t i = 0; i < path->segmentCount(); ++i) {
        const campath::SegmentInfo s = path->segment(i);
        out["segments"].push_back(
            {{"length", s.length}, {"duration", s.duration}, {"pinned", s.pinned}, {"v0", s.v0}, {"v1", s.v1}});
    }
    out["holds"] = nlohmann::json::array();
    for (std::size_t i = 0; i < path->keyframeCount(); ++i)
        if (path->keyframeHold(i) > 0.0)
            out["holds"].push_back({{"keyframe", i}, {"start", path->keyframeTime(i)}, {"duration", path->keyframeHold(i)}});
    // Checked like every CLI write: a full disk, /dev/full or a closed pipe exits 1.
    const std::string text = out.dump(2) + "\n";
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0 || std::ferror(stdout)) {
        std::cerr << "error: cannot write the path info to stdout: " << std::strerror(errno) << "\n";
        return 1;
    }
    return 0;
}

int runSample(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::cout << kSampleHelp;
        return 0;
    }
    std::string file;
    std::optional<double> fps;
    for (std::size_t i = 1; i < args.size(); ++i) {
        if (args[i] == "--fps") {
            if (i + 1 >= args.size()) return usageError("--fps needs a value", kSampleHelp);
            fps = parsePositiveNumber(args[i + 1]);
            if (!fps) return usageError("--fps must be a positive number, got '" + args[i + 1] + "'", kSampleHelp);
            ++i;
        } else if (file.empty() && (args[i].empty() || args[i][0] != '-')) {
            file = args[i];
        } else {
            return usageError("unexpected argument '" + args[i] + "'", kSampleHelp);
        }
    }
    if (file.empty()) return usageError("sample needs a FILE", kSampleHelp);
    if (!fps) return usageError("sample needs --fps N", kSampleHelp);
    const auto path = loadPathForCommand(file);
    if (!path) return 1;
    if (path->keyframeCount() == 0) std::cerr << "warning: " << file << ": no keyframes, no samples\n";
    if (!campath::estimatedFrameCount(*path, *fps)) {
        std::cerr << "error: " << file << ": too many frames: " << path->duration() << " s at " << *fps
                  << " fps exceeds " << campath::kMaxExportFrames << " frames (lower --fps)\n";
        return 1;
    }
    // Rows are written as they are evaluated, in blocks of about 64 KiB: memory stays bounded
    // whatever the length. Every write and the final flush are checked (a full disk, /dev/full,
    // a closed pipe: exit 1).
    std::string out = campath::csvHeader(campath::CsvColumns::PositionLookAt);
    out += '\n';
    bool writeFailed = false;
    const auto flush = [&] {
        if (!out.empty() && std::fwrite(out.data(), 1, out.size(), stdout) != out.size()) writeFailed = true;
        out.clear();
        return !writeFailed;
    };
    campath::forEachFrameTime(*path, *fps, [&](std::size_t, double t) {
        campath::appendCsvRow(out, {t, path->evaluate(t)}, campath::CsvColumns::PositionLookAt);
        return out.size() < (1u << 16) || flush();
    });
    if (!flush() || std::fflush(stdout) != 0 || std::ferror(stdout)) {
        std::cerr << "error: cannot write the samples to stdout: " << std::strerror(errno) << "\n";
        return 1;
    }
    return 0;
}

}  // namespace

bool isCommand(const std::vector<std::string>& args) {
    return !args.empty() && (args[0] == "info" || args[0] == "sample" || args[0] == "export" ||
                              args[0] == "import" || args[0] == "render" || args[0] == "scene-info");
}

std::string usage() {
    return "usage: camera-editor [FILE]                 open the editor (on FILE)\n"
           "       camera-editor info FILE              segment lengths and durations as JSON\n"
           "       camera-editor sample FILE --fps N    camera position and look-at as CSV\n"
           "       camera-editor export FILE --format gltf|nerfstudio|csv|chan --fps N [--size WxH] -o OUT\n"
           "                                            bake the path to glTF, nerfstudio JSON, CSV or Nuke .chan\n"
           "       camera-editor import FILE -o OUT.json [--format nerfstudio|gltf|csv] [--camera NAME] [--tolerance T]\n"
           "                                            a nerfstudio, glTF or CSV camera path as an editor document\n"
           "       camera-editor render FILE --fps N --size WxH [--scene MODEL] -o DIR|OUT.mp4\n"
           "                                            render the flythrough to PNG frames or a video\n"
           "       camera-editor scene-info MODEL       a model's meshes, triangles, points and bounds as JSON\n"
           "       camera-editor --screenshot OUT.png [--frames N] [--overview] [--splats-as-points] [--scene MODEL] FILE\n"
           "                                            render N frames (default 3), save the window as PNG\n"
           "       camera-editor ... [--look-through] [--time T] FILE\n"
           "                                            start at time T seconds, looking through the path\n"
           "                                            camera without the overlay (what render draws)\n"
           "       camera-editor --bench-frames N FILE  render N frames, print median and p95 frame time\n"
           "       camera-editor --bench-frames N --bench-edit velocity|gizmo FILE\n"
           "                                            the same, dragging a key's velocity every frame\n"
           "       camera-editor --full-detail ...      never draw the scene's simplified version while moving\n"
           "       camera-editor --autosave-seconds S [FILE]  editor with a recovery copy every S s (default 30)\n"
           "       camera-editor COMMAND --help         help for one command\n";
}

namespace {

int dispatch(const std::vector<std::string>& args) {
    if (args.empty()) return usageError("no command", usage().c_str());
    if (args[0] == "info") return runInfo(args);
    if (args[0] == "sample") return runSample(args);
    if (args[0] == "export") return runExportCommand(args);
    if (args[0] == "import") return runImportCommand(args);
    if (args[0] == "render") return runRenderCommand(args);  // the only command that opens a GL context
    if (args[0] == "scene-info") return runSceneInfoCommand(args);
    return usageError("unknown command '" + args[0] + "'", usage().c_str());
}

}  // namespace

int runCommand(const std::vector<std::string>& args) {
    const int status = dispatch(args);
    // The last check of every command's output (help text included): nothing written to stdout
    // may be lost silently.
    std::cout.flush();
    if (status == 0 && (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout))) {
        std::cerr << "error: cannot write to stdout: " << std::strerror(errno) << "\n";
        return 1;
    }
    return status;
}

}  // namespace app

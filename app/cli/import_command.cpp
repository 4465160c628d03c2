#include "cli/import_command.h"

#include <cstdio>
#include <iostream>

#include "campath/export/path_import.h"
#include "campath/scene_file.h"
#include "cli/command_line.h"

namespace app {
namespace {

constexpr const char* kImportHelp =
    "usage: camera-editor import FILE -o OUT.json [--format nerfstudio|gltf|csv] [--camera NAME]\n"
    "                            [--tolerance T]\n"
    "Reads a camera path of another tool and saves it as an editor document OUT.json:\n"
    "  nerfstudio  camera_path.json: its keyframes[] become keys (position, view, roll, fov,\n"
    "              transition seconds as pinned durations, is_cycle, smoothness as tension);\n"
    "              a file with only camera_path[] (baked frames) is fitted like glTF.\n"
    "  gltf        .gltf/.glb camera animation (STEP, LINEAR, CUBICSPLINE; parent transforms;\n"
    "              yfov through KHR_animation_pointer), sampled densely and fitted.\n"
    "  csv         this editor's export columns: time,px,py,pz and fx,fy,fz or lx,ly,lz;\n"
    "              ux,uy,uz and fov optional; fitted.\n"
    "The fit keeps the fewest keys it finds that reproduce every sampled pose within T scene units\n"
    "(default 1e-3 x the path length), 0.1 degrees of view and roll, 0.1 degrees of fov and 1 ms.\n"
    "Options: --format (default: from the extension and content), --camera NAME (a glTF node or\n"
    "camera name; default the first animated camera), --tolerance T (> 0, scene units), -o OUT.\n"
    "Exit 0 on success, 1 on bad input, 2 on bad usage.\n";

int usageError(const std::string& message) { return app::usageError(message, kImportHelp); }

}  // namespace

const char* importHelp() { return kImportHelp; }

int runImportCommand(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::cout << kImportHelp;
        return 0;
    }
    std::string file, out;
    campath::ImportOptions options;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        const bool takesValue = a == "--format" || a == "--camera" || a == "--tolerance" || a == "-o" || a == "--output";
        if (takesValue && i + 1 >= args.size()) return usageError(a + " needs a value");
        if (a == "--format") {
            options.format = campath::parseImportFormat(args[++i]);
            if (!options.format) return usageError("--format must be nerfstudio, gltf or csv, got '" + args[i] + "'");
        } else if (a == "--camera") {
            options.camera = args[++i];
            if (options.camera.empty()) return usageError("--camera needs a name");
        } else if (a == "--tolerance") {
            const std::optional<double> t = parsePositiveNumber(args[++i]);
            if (!t || *t > 1e9) return usageError("--tolerance must be a number in (0, 1e9], got '" + args[i] + "'");
            options.tolerance.position = *t;
        } else if (a == "-o" || a == "--output") {
            out = args[++i];
            if (out.empty()) return usageError("-o needs a file name");
        } else if (file.empty() && !a.empty() && a[0] != '-') {
            file = a;
        } else {
            return usageError("unexpected argument '" + a + "'");
        }
    }
    if (file.empty()) return usageError("import needs a FILE");
    if (out.empty()) return usageError("import needs -o OUT.json");

    const campath::ImportResult result = campath::importPathFile(file, options);
    for (const campath::Diagnostic& d : result.diagnostics)
        if (d.severity == campath::Diagnostic::Severity::Warning) std::cerr << "warning: " << d.text() << "\n";
    if (const campath::Diagnostic* e = campath::firstError(result.diagnostics)) {
        std::cerr << "error: " << e->text() << "\n";
        return 1;
    }
    const campath::SaveResult saved = campath::saveSceneFile(out, *result.document);
    if (!saved.ok) {
        std::cerr << "error: " << saved.message << "\n";
        return 1;
    }
    std::cerr << "imported " << result.document->keyframes.size() << " keyframes";
    if (result.fit) {
        const campath::FitReport& f = *result.fit;
        char line[512];
        std::snprintf(line, sizeof line,
                      " fitted to %zu poses in %zu rounds: max error position %.3g (tolerance %.3g), view %.3g deg, "
                      "fov %.3g deg, key times %.3g s",
                      f.samples, f.rounds, f.maxPositionError, f.positionTolerance, f.maxDirectionDegrees,
                      f.maxFovDegrees, f.maxTimeError);
        std::cerr << line;
    }
    std::cerr << " to " << out << "\n";
    return 0;
}

}  // namespace app

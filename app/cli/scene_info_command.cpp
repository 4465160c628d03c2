#include "cli/scene_info_command.h"

#include <iostream>

#include <nlohmann/json.hpp>

#include "scene/scene_load.h"

namespace app {
namespace {

constexpr const char* kSceneInfoHelp =
    "usage: camera-editor scene-info MODEL\n"
    "Loads the model or point cloud MODEL (.gltf, .glb, .obj, .ply, .stl, .fbx, .dae, 3D Gaussian\n"
    "Splatting .ply, ...) and prints JSON:\n"
    "  {\"file\": ..., \"meshes\": N, \"triangles\": N, \"points\": N,\n"
    "   \"bounds\": {\"min\": [x,y,z], \"max\": [x,y,z]}, \"textures\": N}\n"
    "Bounds after the node transforms, in the file's own axes and units. Warnings go to stderr;\n"
    "a file it cannot read is one line on stderr and exit status 1.\n";

}  // namespace

int runSceneInfoCommand(const std::vector<std::string>& args) {
    for (const std::string& a : args)
        if (a == "--help" || a == "-h") {
            std::cout << kSceneInfoHelp;
            return 0;
        }
    if (args.size() != 2 || args[1].empty() || args[1][0] == '-') {
        std::cerr << "camera-editor: scene-info takes exactly one MODEL\n" << kSceneInfoHelp;
        return 2;
    }
    SceneLoadOptions options;
    options.keepSplatGaussians = false;  // counts and bounds only: no need for the Gaussians' memory
    const SceneLoadResult r = loadScene(args[1], options);
    for (const campath::Diagnostic& d : r.diagnostics)
        std::cerr << (d.severity == campath::Diagnostic::Severity::Warning ? "warning: " : "error: ") << d.text() << "\n";
    if (!r.ok()) {
        if (r.diagnostics.empty()) std::cerr << "error: " << args[1] << ": cannot be read\n";
        return 1;
    }
    const SceneModel& m = *r.model;
    nlohmann::json out;
    out["file"] = m.file;
    out["meshes"] = m.meshCount();
    out["triangles"] = m.triangleCount();
    out["points"] = m.pointCount();
    out["bounds"] = {{"min", {m.bounds.min.x, m.bounds.min.y, m.bounds.min.z}},
                     {"max", {m.bounds.max.x, m.bounds.max.y, m.bounds.max.z}}};
    out["textures"] = m.textureCount();
    std::cout << out.dump(2) << "\n";
    return 0;
}

}  // namespace app

#pragma once
#include <string>
#include <vector>

namespace app {

// camera-editor scene-info MODEL: loads the model file MODEL in its own axes and units and prints
// {"file": ..., "meshes": N, "triangles": N, "points": N,
//  "bounds": {"min": [x, y, z], "max": [x, y, z]}, "textures": N}
// (bounds after the node transforms). Warnings go to stderr. Returns 0, 1 on a file it cannot read
// (one line "error: MODEL: what is wrong" on stderr), 2 on bad usage. args[0] is "scene-info".
int runSceneInfoCommand(const std::vector<std::string>& args);

}  // namespace app

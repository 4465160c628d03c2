#pragma once
#include <string>
#include <vector>

namespace app {

// `camera-editor import FILE -o OUT.json [--format nerfstudio|gltf|csv] [--camera NAME]
// [--tolerance T]` (args[0] == "import"): reads a camera path of another tool
// (campath::importPathFile), prints the fit's report to stderr and saves the editor document to
// OUT (atomically; nothing is written when the import fails). Exit 0 on success, 1 on bad input
// (one line on stderr naming the file and the place), 2 on bad usage.
int runImportCommand(const std::vector<std::string>& args);
// The help text of the import command.
const char* importHelp();

}  // namespace app

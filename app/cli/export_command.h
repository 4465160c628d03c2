#pragma once
#include <string>
#include <vector>

namespace app {

// `camera-editor export ...` (args[0] == "export"): parses the options, loads the file and calls
// campath::exportPath. Exit 0 on success, 1 on bad input (one line on stderr), 2 on bad usage.
int runExportCommand(const std::vector<std::string>& args);
// The help text of the export command.
const char* exportHelp();

}  // namespace app

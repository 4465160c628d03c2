#pragma once
#include <string>
#include <vector>

namespace app {

// Subcommands: "info", "sample" and "export" need no display; "render" opens a hidden GL window.
// Returns the process exit code: 0 on success, 1 on bad input (one line on stderr), 2 on bad usage.
int runCommand(const std::vector<std::string>& args);

// True when args[0] names a headless subcommand.
bool isCommand(const std::vector<std::string>& args);

// The top-level usage text (camera-editor --help).
std::string usage();

}  // namespace app

#pragma once
#include <string>
#include <vector>

namespace app {

// `camera-editor render ...` (args[0] == "render"): parses the options, initialises GLFW only for
// this command, calls renderPath and prints progress to stderr ("frame k of n, time left ~Xs")
// and the timing at the end. Exit 0 on success, 1 on bad input or a failed render (one line on
// stderr), 2 on bad usage.
int runRenderCommand(const std::vector<std::string>& args);
// The help text of the render command.
const char* renderHelp();

}  // namespace app

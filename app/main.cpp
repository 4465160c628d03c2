// camera-editor: the keyframed camera-path editor and its headless commands.
#include <iostream>
#include <string>
#include <vector>

#include "cli.h"

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
        std::cout << app::usage();
        return 0;
    }
    if (app::isCommand(args)) return app::runCommand(args);
    std::cerr << "camera-editor: the editor window is not built yet; use a command:\n" << app::usage();
    return 2;
}

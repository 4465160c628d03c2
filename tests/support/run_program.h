// Run a program of this project (the real camera-editor binary, a test tool) from a test, as a
// person would from a shell, and capture what it wrote.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace testsupport {

// What a finished run gave: its exit status (-1 when it did not exit normally) and its output.
struct Run {
    int exitCode = -1;
    std::string out, err;
};

// The whole file as bytes ("" when it cannot be read).
inline std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// A new empty folder under the system's temp folder, unique in this process (`prefix`-PID-N).
inline std::filesystem::path freshTempDir(const std::string& prefix) {
    static int counter = 0;
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / (prefix + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(dir);
    return dir;
}

// Runs `program` with `args` (each single-quoted for the shell; arguments must not contain a
// single quote), stdin from /dev/null, capturing stdout and stderr through files in a fresh
// temp folder that is removed afterwards.
inline Run runProgram(const std::string& program, const std::vector<std::string>& args) {
    const std::filesystem::path dir = freshTempDir("run");
    std::string cmd = "'" + program + "'";
    for (const std::string& a : args) cmd += " '" + a + "'";
    cmd += " >'" + (dir / "out").string() + "' 2>'" + (dir / "err").string() + "' </dev/null";
    const int status = std::system(cmd.c_str());
    Run r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = readFile(dir / "out");
    r.err = readFile(dir / "err");
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
    return r;
}

}  // namespace testsupport

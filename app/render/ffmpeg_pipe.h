#pragma once
#include <csignal>
#include <cstddef>
#include <string>
#include <vector>

#include <sys/types.h>

namespace app {

// Runs `argv` (argv[0] an executable path) with its stdout captured into `output` (stderr
// discarded, stdin /dev/null); false if it cannot start.
bool captureOutput(const std::vector<std::string>& argv, std::string& output);

// ffmpeg (or any program) reading raw frames from a pipe on its stdin.
class FfmpegPipe {
public:
    ~FfmpegPipe() { finish(); }
    // Starts `argv`; false with `error` when it cannot.
    bool start(const std::vector<std::string>& argv, std::string& error);
    // Writes all of `data`; false when the program stopped reading (it exited: see finish()).
    bool write(const unsigned char* data, std::size_t size);
    // Closes the pipe and waits: the exit status (-1 when it died by a signal or never ran).
    int finish();

private:
    pid_t pid_ = -1;
    int fd_ = -1;
};

// Ignores SIGPIPE for its lifetime (a dead ffmpeg makes write() fail with EPIPE instead).
class IgnoreSigpipe {
public:
    IgnoreSigpipe();
    ~IgnoreSigpipe();
    IgnoreSigpipe(const IgnoreSigpipe&) = delete;
    IgnoreSigpipe& operator=(const IgnoreSigpipe&) = delete;

private:
    struct sigaction previous_ {};
};

// The ffmpeg executable found on PATH (empty when there is none).
std::string findFfmpeg();

}  // namespace app

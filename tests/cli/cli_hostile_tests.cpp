// Issue 13 through the real binary: what a script or an unlucky user can throw at the CLI (a full
// disk, FIFOs, devices, huge frame counts, a file that demands gigabytes) must end with exit 1 and
// one clear line on stderr, never a hang, an abort or exit 0 with lost output.
#include <doctest/doctest.h>

#include <string>

#include "hostile_files.h"

namespace {

struct Shell {
    int exitCode = -1;
    std::string err;
};

// Runs `camera-editor ARGS` through the shell with stdout sent to `out` (a path, "/dev/full", ...),
// stderr captured; killed after 60 s (exit code -2).
Shell runTo(const std::string& args, const std::string& out) {
    hostile::TempDir dir;
    const std::string cmd = "timeout -s KILL 60 '" + std::string(CAMERA_EDITOR_BINARY) + "' " + args + " >'" + out +
                            "' 2>'" + (dir / "err") + "' </dev/null";
    const int status = std::system(cmd.c_str());
    Shell r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (r.exitCode == 137) r.exitCode = -2;
    r.err = hostile::readAll(dir / "err");
    return r;
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

const std::string kDemoScene = std::string(CAMERA_EDITOR_ASSETS) + "/demo.json";

}  // namespace

TEST_CASE("hostile: info, sample and export -o - to /dev/full exit 1 with a message") {
    const Shell info = runTo("info " + quoted(kDemoScene), "/dev/full");
    CHECK(info.exitCode == 1);
    CHECK(info.err.find("cannot write") != std::string::npos);
    CHECK(info.err.find("No space left on device") != std::string::npos);
    const Shell sample = runTo("sample " + quoted(kDemoScene) + " --fps 30", "/dev/full");
    CHECK(sample.exitCode == 1);
    CHECK(sample.err.find("cannot write the samples") != std::string::npos);
    for (const char* format : {"csv", "gltf", "nerfstudio"}) {
        const Shell exported = runTo("export " + quoted(kDemoScene) + " --format " + format + " --fps 30 -o -", "/dev/full");
        CHECK_MESSAGE(exported.exitCode == 1, format);
        CHECK_MESSAGE(exported.err.find("cannot write to stdout") != std::string::npos, format << ": " << exported.err);
    }
    const Shell help = runTo("info --help", "/dev/full");
    CHECK(help.exitCode == 1);
}

TEST_CASE("hostile: sample on a small disk that fills up exits 1 instead of leaving a truncated file and 0") {
    hostile::SmallDisk disk;
    if (!disk.mounted) {
        hostile::skip("full disk", disk.why);
        return;
    }
    const Shell r = runTo("sample " + quoted(kDemoScene) + " --fps 200", disk / "samples.csv");
    CHECK(r.exitCode == 1);
    CHECK(r.err.find("No space left on device") != std::string::npos);
    // The export's atomic write leaves the old file and no temporary.
    hostile::fs::remove(disk / "samples.csv");
    hostile::writeText(disk / "out.csv", "old\n");
    const Shell e = runTo("export " + quoted(kDemoScene) + " --format csv --fps 200 -o " + quoted(disk / "out.csv"), "/dev/null");
    CHECK(e.exitCode == 1);
    CHECK(hostile::readAll(disk / "out.csv") == "old\n");
    for (const auto& entry : hostile::fs::directory_iterator(disk.dir.path))
        CHECK(entry.path().filename().string().find(".tmp-") == std::string::npos);
}

TEST_CASE("hostile: sample with --fps 1e9, or a 1e8-second path at --fps 10, exits 1 with a limit message") {
    hostile::TempDir dir;
    const Shell fast = runTo("sample " + quoted(kDemoScene) + " --fps 1e9", dir / "out.csv");
    CHECK(fast.exitCode == 1);
    CHECK(fast.err.find("too many frames") != std::string::npos);
    CHECK(fast.err.find("lower --fps") != std::string::npos);
    // Two keys 1,000 units apart at 1e-5 units/s: ~1e8 s in a file of about 200 bytes.
    const std::string slow = dir / "slow.json";
    hostile::writeText(slow, R"({"version":1,"keyframes":[{"position":[0,0,0],"lookAt":[0,0,-1],"velocity":1e-5,"tangentLength":1},)"
                             R"({"position":[1000,0,0],"lookAt":[1000,0,-1],"velocity":1e-5,"tangentLength":1}]})");
    CHECK(hostile::fs::file_size(slow) < 256);
    const Shell longPath = runTo("sample " + quoted(slow) + " --fps 10", dir / "out.csv");
    CHECK(longPath.exitCode == 1);
    CHECK(longPath.err.find("too many frames") != std::string::npos);
    CHECK(hostile::fs::file_size(dir / "out.csv") == 0);
    const Shell exported = runTo("export " + quoted(slow) + " --format csv --fps 10 -o " + quoted(dir / "x.csv"), "/dev/null");
    CHECK(exported.exitCode == 1);
}

TEST_CASE("hostile: info on a FIFO, /dev/zero or a device fails at once (exit 1, names the kind)") {
    hostile::TempDir dir;
    std::string why;
    if (hostile::makeFifo(dir / "scene.json", why)) {
        const Shell r = runTo("info " + quoted(dir / "scene.json"), "/dev/null");
        CHECK(r.exitCode == 1);
        CHECK(r.err.find("is a FIFO (named pipe), not a scene file") != std::string::npos);
    } else {
        hostile::skip("FIFO", why);
    }
    const Shell zero = runTo("info /dev/zero", "/dev/null");
    CHECK(zero.exitCode == 1);
    CHECK(zero.err.find("/dev/zero: is a character device") != std::string::npos);
}

TEST_CASE("hostile: export -o a device node is refused and the node kept; -o - still writes stdout") {
    hostile::TempDir dir;
    std::string why;
    if (hostile::makeCharDevice(dir / "out.dev", why)) {
        const Shell r = runTo("export " + quoted(kDemoScene) + " --format csv --fps 5 -o " + quoted(dir / "out.dev"), "/dev/null");
        CHECK(r.exitCode == 1);
        CHECK(r.err.find("not a regular file") != std::string::npos);
        CHECK(hostile::isCharDevice(dir / "out.dev"));
    } else {
        hostile::skip("character device", why);
    }
    const Shell stdoutRun = runTo("export " + quoted(kDemoScene) + " --format csv --fps 5 -o -", dir / "stdout.csv");
    CHECK(stdoutRun.exitCode == 0);
    CHECK(hostile::readAll(dir / "stdout.csv").rfind("time,px,py,pz", 0) == 0);
}

TEST_CASE("hostile: a 580 KB file that would need 12.8 GB is refused by info (exit 1, names the setting)") {
    hostile::TempDir dir;
    std::string text = R"({"version":1,"settings":{"arcLength":"table","arcLengthSamples":100000},"keyframes":[)";
    for (int i = 0; i <= 8000; ++i)
        text += (i ? "," : "") + std::string("{\"position\":[") + std::to_string(i) + ",0,0],\"lookAt\":[" +
                std::to_string(i + 1) + ",0,0],\"velocity\":1,\"tangentLength\":1}";
    hostile::writeText(dir / "big.json", text + "]}");
    const Shell r = runTo("info " + quoted(dir / "big.json"), "/dev/null");
    CHECK(r.exitCode == 1);
    CHECK(r.err.find("settings.arcLengthSamples: 100000 samples x 8000 segments needs ~12.8 GB, over the 1 GiB budget") !=
          std::string::npos);
}

TEST_CASE("hostile: export through a symlinked output writes the target and keeps the link") {
    hostile::TempDir dir;
    hostile::writeText(dir / "target.csv", "old\n");
    REQUIRE(::chmod((dir / "target.csv").c_str(), 0600) == 0);
    hostile::fs::create_symlink("target.csv", dir / "link.csv");
    const Shell r = runTo("export " + quoted(kDemoScene) + " --format csv --fps 5 -o " + quoted(dir / "link.csv"), "/dev/null");
    CHECK(r.exitCode == 0);
    CHECK(hostile::isSymlink(dir / "link.csv"));
    CHECK(hostile::readAll(dir / "target.csv").rfind("time,px", 0) == 0);
    CHECK(hostile::modeOf(dir / "target.csv") == 0600u);
}

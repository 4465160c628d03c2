// Crash safety of saveSceneFile: a real child process saves two documents alternately, as fast as
// it can, and is killed with SIGKILL at random moments; the file must always parse and equal one
// of the two documents (never a half-written file), and so must its .bak.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include <doctest/doctest.h>

#include "campath/scene_file.h"
#include "test_support.h"

TEST_CASE("scene file: SIGKILL at random moments during 100 repeated saves never leaves a broken file") {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("campath-kill-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string file = (dir / "scene.json").string();
    std::mt19937_64 rng(2003);
    // About 0.8 MB each: one save cycle (serialize, write, fsync, rename) takes ~25 ms here, of
    // which the write-to-rename window is a few percent.
    const campath::Document a = testing::randomDocument(rng, 2000), b = testing::randomDocument(rng, 1500);
    REQUIRE(campath::saveSceneFile(file, a).ok);

    std::uniform_int_distribution<int> delayUs(0, 100000);
    int killedMidway = 0;
    for (int round = 0; round < 100; ++round) {
        const pid_t child = ::fork();
        REQUIRE(child >= 0);
        if (child == 0) {
            for (int k = 0;; ++k) campath::saveSceneFile(file, k % 2 ? a : b);  // until killed
        }
        std::this_thread::sleep_for(std::chrono::microseconds(delayUs(rng)));
        ::kill(child, SIGKILL);
        int status = 0;
        ::waitpid(child, &status, 0);
        killedMidway += WIFSIGNALED(status);
        for (const std::string& path : {file, file + ".bak"}) {
            if (path != file && !fs::exists(path)) continue;  // no save finished yet
            const campath::LoadResult r = campath::loadSceneFile(path);
            CAPTURE(round);
            CAPTURE(path);
            REQUIRE(r.document);
            CHECK((*r.document == a || *r.document == b));
        }
    }
    CHECK(killedMidway == 100);
    // Each killed save leaves its hidden temporary file: proof that kills landed inside a write.
    int leftovers = 0;
    for (const auto& e : fs::directory_iterator(dir)) leftovers += e.path().filename().string().rfind(".scene.json.tmp-", 0) == 0;
    MESSAGE(leftovers << " of 100 kills landed between a save's first write and its rename");
    fs::remove_all(dir);
}

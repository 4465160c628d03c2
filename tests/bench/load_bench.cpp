// load_bench: where the time and the memory of opening a large scene file go (issue 19, target 2).
//   load_bench FILE [--repeat R]
// Loads FILE with campath::loadSceneFile, bakes a CameraPath from it, and prints one JSON line:
// the CPU and wall seconds of the load and of the bake (best of R runs), the heap bytes still
// allocated after each step (counted by this program's own operator new / delete, so no heap
// profiler is needed), those bytes per key, the sizes of the baked tables' parts, and the peak
// RSS. A measurement, not a test: it asserts nothing about speed (files come from
// build/tests/ui/make_scene N FILE).
#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <new>
#include <string>

#include "campath/camera_path.h"
#include "campath/scene_file.h"

namespace {

// Bytes handed out by operator new and not yet deleted (malloc_usable_size of each block, the
// memory the program really holds, allocator rounding included; its 8-16 byte headers are not).
std::atomic<long long> liveBytes{0};

double cpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double wallSeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

long peakRssKiB() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

}  // namespace

void* operator new(std::size_t n) {
    void* p = std::malloc(n == 0 ? 1 : n);
    if (!p) throw std::bad_alloc();
    liveBytes += static_cast<long long>(malloc_usable_size(p));
    return p;
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept {
    if (!p) return;
    liveBytes -= static_cast<long long>(malloc_usable_size(p));
    std::free(p);
}
void operator delete[](void* p) noexcept { operator delete(p); }
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }
void operator delete[](void* p, std::size_t) noexcept { operator delete(p); }

int main(int argc, char** argv) {
    if (argc != 2 && !(argc == 4 && std::string(argv[2]) == "--repeat")) {
        std::fprintf(stderr, "usage: load_bench FILE [--repeat R]\n");
        return 2;
    }
    const std::string file = argv[1];
    const int repeat = argc == 4 ? std::max(1, std::atoi(argv[3])) : 1;
    double loadCpu = 1e300, loadWall = 1e300, bakeCpu = 1e300, bakeWall = 1e300;
    long long documentBytes = 0, pathBytes = 0;
    std::size_t keys = 0, segments = 0;
    for (int run = 0; run < repeat; ++run) {
        const long long base = liveBytes.load();
        const double c0 = cpuSeconds(), w0 = wallSeconds();
        campath::LoadResult loaded = campath::loadSceneFile(file);
        const double c1 = cpuSeconds(), w1 = wallSeconds();
        if (!loaded.document) {
            std::fprintf(stderr, "load_bench: %s does not load (%zu diagnostics)\n", file.c_str(), loaded.diagnostics.size());
            return 1;
        }
        loaded.diagnostics.clear();
        loaded.diagnostics.shrink_to_fit();
        const long long afterLoad = liveBytes.load();
        const double c2 = cpuSeconds(), w2 = wallSeconds();
        campath::CameraPath path(*loaded.document);
        const double c3 = cpuSeconds(), w3 = wallSeconds();
        const long long afterBake = liveBytes.load();
        loadCpu = std::min(loadCpu, c1 - c0);
        loadWall = std::min(loadWall, w1 - w0);
        bakeCpu = std::min(bakeCpu, c3 - c2);
        bakeWall = std::min(bakeWall, w3 - w2);
        documentBytes = afterLoad - base;
        pathBytes = afterBake - afterLoad;
        keys = path.keyframeCount();
        segments = path.segmentCount();
    }
    const double perKey = keys > 0 ? 1.0 / static_cast<double>(keys) : 0.0;
    std::printf(
        "{\"file\": \"%s\", \"keys\": %zu, \"segments\": %zu, \"load_cpu_s\": %.3f, \"load_wall_s\": %.3f, "
        "\"bake_cpu_s\": %.3f, \"bake_wall_s\": %.3f, \"document_bytes_per_key\": %.0f, \"path_bytes_per_key\": %.0f, "
        "\"sizeof\": {\"Keyframe\": %zu, \"HermiteSegment\": %zu, \"ArcLengthMeasure\": %zu, \"ArcLengthPool::Slot\": %zu, \"ViewCurve\": %zu, "
        "\"FrameTrack\": %zu, \"SpeedRamp\": %zu, \"CameraPath\": %zu}, \"peak_rss_mib\": %.1f}\n",
        file.c_str(), keys, segments, loadCpu, loadWall, bakeCpu, bakeWall, static_cast<double>(documentBytes) * perKey,
        static_cast<double>(pathBytes) * perKey, sizeof(campath::Keyframe), sizeof(campath::HermiteSegment),
        sizeof(campath::ArcLengthMeasure), sizeof(campath::ArcLengthPool::Slot), sizeof(campath::ViewCurve), sizeof(campath::FrameTrack),
        sizeof(campath::SpeedRamp), sizeof(campath::CameraPath), static_cast<double>(peakRssKiB()) / 1024.0);
    return 0;
}

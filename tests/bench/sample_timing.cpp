// The C++ side of the Python sampling benchmark (python_sample_bench.py): the best wall time of
// campath::sampleFrames(path, fps) for scene FILE -- what Path.sample(fps) is compared with.
//   sample_timing FILE FPS [REPEATS]   prints {"frames": N, "best_seconds": S}
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "campath/camera_path.h"
#include "campath/frame_sampling.h"
#include "campath/scene_file.h"

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: sample_timing FILE FPS [REPEATS]\n");
        return 2;
    }
    const campath::LoadResult loaded = campath::loadSceneFile(argv[1]);
    if (const campath::Diagnostic* e = campath::firstError(loaded.diagnostics)) {
        std::fprintf(stderr, "error: %s\n", e->text().c_str());
        return 1;
    }
    const double fps = std::atof(argv[2]);
    const int repeats = argc > 3 ? std::atoi(argv[3]) : 20;
    const campath::CameraPath path(*loaded.document);
    double best = std::numeric_limits<double>::infinity();
    std::size_t frames = 0;
    for (int r = 0; r < repeats; ++r) {
        const auto start = std::chrono::steady_clock::now();
        const std::vector<campath::FrameSample> samples = campath::sampleFrames(path, fps);
        const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
        frames = samples.size();
        if (took.count() < best) best = took.count();
    }
    std::printf("{\"frames\": %zu, \"best_seconds\": %.9g}\n", frames, best);
    return 0;
}

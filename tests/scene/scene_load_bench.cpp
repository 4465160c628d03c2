// scene_load_bench FILE... [--repeat N]: loads each model file with loadScene as the editor does
// and prints the wall-clock load time (best and median of N runs, default 3), with its counts, then the
// time of building the simplified version the editor's loader adds (scene/scene_lod.h, once).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "scene/scene_load.h"
#include "scene/scene_lod.h"

int main(int argc, char** argv) {
    std::vector<std::string> files;
    int repeat = 3;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
        else files.push_back(a);
    }
    if (files.empty()) {
        std::fprintf(stderr, "usage: scene_load_bench FILE... [--repeat N]\n");
        return 2;
    }
    int status = 0;
    for (const std::string& f : files) {
        std::vector<double> seconds;
        app::SceneLoadResult last;
        for (int r = 0; r < repeat; ++r) {
            const auto t0 = std::chrono::steady_clock::now();
            last = app::loadScene(f);
            seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            if (!last.ok()) break;
        }
        if (!last.ok()) {
            std::fprintf(stderr, "error: %s\n", last.errorText().c_str());
            status = 1;
            continue;
        }
        std::sort(seconds.begin(), seconds.end());
        std::printf("%s: load best %.3f s, median %.3f s over %d runs; %zu meshes, %zu triangles, %zu points\n", f.c_str(),
                    seconds.front(), seconds[seconds.size() / 2], static_cast<int>(seconds.size()), last.model->meshCount(),
                    last.model->triangleCount(), last.model->pointCount());
        const auto t0 = std::chrono::steady_clock::now();
        const app::SceneLod lod = app::buildSceneLod(*last.model, app::LodBudget{});
        const double lodSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("  simplified version: %.3f s, %zu triangles, %zu points drawn while moving (%zu KB of indices)\n",
                    lodSeconds, lod.triangles, lod.points, lod.bytes() / 1024);
    }
    return status;
}

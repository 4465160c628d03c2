// Bakes a two-key path from the installed headers and library and checks its length and timing.
#include <cmath>
#include <cstdio>

#include <campath/camera_path.h>
#include <campath/frame_sampling.h>
#include <campath/scene_file.h>

int main() {
    const campath::LoadResult loaded = campath::parseScene(R"({"version": 1, "keyframes": [
        {"position": [0, 0, 0], "lookAt": [0, 0, -1], "velocity": 2, "tangentLength": 0},
        {"position": [10, 0, 0], "lookAt": [10, 0, -1], "velocity": 2, "tangentLength": 0}]})", "inline");
    if (!loaded.document) {
        std::fprintf(stderr, "consumer: %s\n", campath::firstError(loaded.diagnostics)->text().c_str());
        return 1;
    }
    const campath::CameraPath path(*loaded.document);
    const double duration = path.duration();
    const std::size_t frames = campath::frameTimes(path, 10.0).size();
    std::printf("consumer: length %.6f, duration %.6f s, %zu frames at 10 fps\n", path.segment(0).length, duration, frames);
    // A straight 10-unit segment at 2 units/s: 5 s, 51 frames (t = 0, 0.1, ..., 5).
    return std::abs(duration - 5.0) < 1e-9 && frames == 51 ? 0 : 1;
}

// make_scene: writes a scene file with N keyframes on a looping, rising path through the test
// scene, for benchmarks and tests of large paths.   make_scene N OUT.json
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "campath/scene_file.h"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: make_scene N OUT.json\n");
        return 2;
    }
    const int n = std::atoi(argv[1]);
    if (n < 1) return 2;
    std::vector<campath::Keyframe> keys;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * 3.14159265358979323846 * i / 40.0;  // 40 keys per turn
        const double r = 14.0 + 4.0 * std::sin(i * 0.37);
        campath::Keyframe k;
        k.position = {r * std::cos(a), 2.0 + 6.0 * (0.5 + 0.5 * std::sin(i * 0.05)), r * std::sin(a)};
        k.lookAt = {0.0, 2.0, 0.0};
        k.velocity = 2.0 + 1.5 * std::sin(i * 0.21);
        k.tangentLength = 2.5;
        keys.push_back(k);
    }
    campath::Document d;
    d.keyframes = campath::KeyframeList(keys);
    const campath::SaveResult r = campath::saveSceneFile(argv[2], d);
    if (!r.ok) {
        std::fprintf(stderr, "make_scene: %s\n", r.message.c_str());
        return 1;
    }
    return 0;
}

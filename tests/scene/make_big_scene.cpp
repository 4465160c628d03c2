// make_big_scene DIR [TRIANGLES] [POINTS]: writes DIR/big_mesh.glb (a grid of TRIANGLES triangles,
// default 1,000,000, with normals and UVs) and DIR/big_splats.ply (POINTS splats, default
// 3,000,000, in the 3D Gaussian Splatting layout: 248 bytes each) for the scene load benchmark.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "model_files.h"

namespace {

scenetest::Splat splatAt(std::size_t i) {
    // A noisy sphere of radius ~10 with colours varying around it; every 10th splat transparent.
    const double u = std::fmod(static_cast<double>(i) * 0.6180339887, 1.0), v = std::fmod(static_cast<double>(i) * 0.7548776662, 1.0);
    const double theta = 2.0 * M_PI * u, phi = std::acos(2.0 * v - 1.0);
    const double r = 10.0 + 0.5 * std::sin(static_cast<double>(i));
    scenetest::Splat s;
    s.position = glm::vec3(static_cast<float>(r * std::sin(phi) * std::cos(theta)), static_cast<float>(r * std::cos(phi)),
                           static_cast<float>(r * std::sin(phi) * std::sin(theta)));
    s.dc = glm::vec3(static_cast<float>(std::cos(theta)), static_cast<float>(std::sin(theta)), static_cast<float>(2.0 * v - 1.0));
    s.opacity = i % 10 == 0 ? -8.0f : 2.0f;
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || argc > 4) {
        std::fprintf(stderr, "usage: make_big_scene DIR [TRIANGLES] [POINTS]\n");
        return 2;
    }
    const std::string dir = argv[1];
    const long triangles = argc > 2 ? std::atol(argv[2]) : 1'000'000;
    const long points = argc > 3 ? std::atol(argv[3]) : 3'000'000;
    if (triangles < 2 || points < 1) {
        std::fprintf(stderr, "make_big_scene: TRIANGLES >= 2 and POINTS >= 1\n");
        return 2;
    }
    std::filesystem::create_directories(dir);
    // rows x cols cells of two triangles each, about twice as wide as deep.
    const int rows = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(triangles) / 4.0)));
    const int cols = static_cast<int>(triangles / 2 / rows);
    const auto grid = scenetest::gridSpec(cols, rows);
    scenetest::writeGlb(dir + "/big_mesh.glb", grid);
    std::printf("%s/big_mesh.glb: %zu triangles, %zu vertices\n", dir.c_str(), grid.indices.size() / 3, grid.positions.size());
    scenetest::writeSplatPlyStream(dir + "/big_splats.ply", static_cast<std::size_t>(points), splatAt);
    std::printf("%s/big_splats.ply: %ld splats (%ld transparent)\n", dir.c_str(), points, (points + 9) / 10);
    return 0;
}

// scene_view_tool: the files and pixel checks of scene_view_test.sh (the user's scene drawn by the
// editor's screenshot and by `camera-editor render`).
//   scene_view_tool write DIR
//       DIR/cube.glb: a red cube [-1,1] x [0,2] x [-1,1] (flat normals, base colour (1,0,0));
//       DIR/points.ply: 40,000 green points (uchar 0,255,0) on the square [-1.5,1.5]^2 at z = 0,
//       y in [-0.5, 2.5]; and documents whose path looks from (0,1,6) at (0,1,0):
//       cube.json (scene cube.glb), points.json (points.ply), missing.json (nothing.glb, absent),
//       zup.json (cube.glb with upAxis "z": the cube turned to y in [-1,1], z in [-2,0]).
//   scene_view_tool dominant FILE.png X Y HALF CHANNEL MIN_FRACTION
//       of the pixels in the square of side 2*HALF+1 around (X, Y) (top-left origin), the fraction
//       whose CHANNEL (r, g or b) is >= 100 and more than twice each other channel; exit 0 when it
//       is >= MIN_FRACTION, 1 when not (printing it), 2 on bad usage.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <stb/stb_image.h>

#include "model_files.h"

namespace {

void addFace(scenetest::GltfSpec& s, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 n) {
    const auto base = static_cast<std::uint32_t>(s.positions.size());
    for (const glm::vec3& p : {a, b, c, d}) {
        s.positions.push_back(p);
        s.normals.push_back(n);
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) s.indices.push_back(base + i);
}

scenetest::GltfSpec cube() {
    scenetest::GltfSpec s;
    const float l = -1, h = 1, y0 = 0, y1 = 2;
    addFace(s, {h, y0, l}, {h, y1, l}, {h, y1, h}, {h, y0, h}, {1, 0, 0});
    addFace(s, {l, y0, l}, {l, y0, h}, {l, y1, h}, {l, y1, l}, {-1, 0, 0});
    addFace(s, {l, y1, l}, {l, y1, h}, {h, y1, h}, {h, y1, l}, {0, 1, 0});
    addFace(s, {l, y0, l}, {h, y0, l}, {h, y0, h}, {l, y0, h}, {0, -1, 0});
    addFace(s, {l, y0, h}, {h, y0, h}, {h, y1, h}, {l, y1, h}, {0, 0, 1});
    addFace(s, {l, y0, l}, {l, y1, l}, {h, y1, l}, {h, y0, l}, {0, 0, -1});
    s.baseColour = glm::vec4(1, 0, 0, 1);
    return s;
}

std::string document(const std::string& sceneJson) {
    return "{\"version\": 1, " + sceneJson +
           "\"keyframes\": [{\"position\": [0, 1, 6], \"lookAt\": [0, 1, 0], \"velocity\": 1, \"tangentLength\": 1},"
           " {\"position\": [0.3, 1, 6], \"lookAt\": [0, 1, 0], \"velocity\": 1, \"tangentLength\": 1}]}\n";
}

int write(const std::string& dir) {
    std::filesystem::create_directories(dir);
    scenetest::writeGlb(dir + "/cube.glb", cube());
    std::vector<glm::vec3> positions;
    std::vector<glm::u8vec4> colours;
    for (int i = 0; i < 200; ++i)
        for (int j = 0; j < 200; ++j) {
            positions.emplace_back(-1.5f + 3.0f * i / 199.0f, -0.5f + 3.0f * j / 199.0f, 0.0f);
            colours.emplace_back(0, 255, 0, 255);
        }
    scenetest::writePlyPoints(dir + "/points.ply", scenetest::PlyEncoding::BinaryLittle, positions, colours);
    scenetest::writeText(dir + "/cube.json", document("\"scene\": {\"file\": \"cube.glb\"}, "));
    scenetest::writeText(dir + "/points.json", document("\"scene\": {\"file\": \"points.ply\"}, "));
    scenetest::writeText(dir + "/missing.json", document("\"scene\": {\"file\": \"nothing.glb\"}, "));
    scenetest::writeText(dir + "/zup.json", document("\"scene\": {\"file\": \"cube.glb\", \"upAxis\": \"z\"}, "));
    scenetest::writeText(dir + "/plain.json", document(""));
    return 0;
}

int dominant(int argc, char** argv) {
    if (argc != 8) return 2;
    int w = 0, h = 0, n = 0;
    unsigned char* px = stbi_load(argv[2], &w, &h, &n, 3);
    if (!px) {
        std::fprintf(stderr, "scene_view_tool: cannot read %s\n", argv[2]);
        return 1;
    }
    const int cx = std::atoi(argv[3]), cy = std::atoi(argv[4]), half = std::atoi(argv[5]);
    const std::string ch = argv[6];
    const int c = ch == "r" ? 0 : ch == "g" ? 1 : ch == "b" ? 2 : -1;
    const double minFraction = std::atof(argv[7]);
    if (c < 0) return 2;
    long total = 0, hits = 0;
    for (int y = cy - half; y <= cy + half; ++y)
        for (int x = cx - half; x <= cx + half; ++x) {
            if (x < 0 || y < 0 || x >= w || y >= h) continue;
            const unsigned char* p = px + 3 * (static_cast<long>(y) * w + x);
            ++total;
            const int v = p[c], o1 = p[(c + 1) % 3], o2 = p[(c + 2) % 3];
            if (v >= 100 && v > 2 * o1 && v > 2 * o2) ++hits;
        }
    stbi_image_free(px);
    const double fraction = total ? static_cast<double>(hits) / static_cast<double>(total) : 0.0;
    std::printf("%s: %.3f of %ld pixels around (%d, %d) are %s\n", argv[2], fraction, total, cx, cy, ch.c_str());
    return fraction >= minFraction ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "write" && argc == 3) return write(argv[2]);
    if (mode == "dominant") {
        const int r = dominant(argc, argv);
        if (r != 2) return r;
    }
    std::fprintf(stderr, "usage: scene_view_tool write DIR | dominant FILE.png X Y HALF r|g|b MIN_FRACTION\n");
    return 2;
}

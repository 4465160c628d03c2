#pragma once
// Writers for the small model files the scene tests load (and the big ones make_big_scene writes):
// glTF 2.0 (.glb, or .gltf with an external .bin), PNG, OBJ+MTL, PLY meshes, point clouds and
// 3D Gaussian Splatting PLY. Test code: minimal, no validation beyond what the tests need.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace scenetest {

// One triangle mesh under two nodes: a parent with `translation` and a child with `scale`, so
// the world position of a vertex is translation + scale * position.
struct GltfSpec {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;     // empty: none in the file
    std::vector<glm::vec2> uvs;         // empty: none
    std::vector<std::uint32_t> indices;
    glm::vec4 baseColour{1.0f};
    glm::vec3 translation{0.0f};
    glm::vec3 scale{1.0f};
    // The base-colour texture: PNG bytes embedded in the buffer (glb), or a file uri (gltf).
    std::vector<unsigned char> embeddedPng;
    std::string imageUri;
    bool noMeshes = false;              // a scene with one empty node and no mesh at all
};

// A PNG of w x h pixels, all `rgba`.
std::vector<unsigned char> pngBytes(int w, int h, glm::u8vec4 rgba);

// Writes `spec` as a binary glTF (.glb).
void writeGlb(const std::string& path, const GltfSpec& spec);
// Writes `spec` as a .gltf with its buffer in the file `binName` next to it (not written when
// writeBin is false: a missing buffer).
void writeGltf(const std::string& path, const GltfSpec& spec, const std::string& binName, bool writeBin = true);

// A grid mesh of 2 * cols * rows triangles over [0, cols] x [0, rows] in x, z, with a little
// height in y, normals and UVs.
GltfSpec gridSpec(int cols, int rows);

// A unit cube [0,1]^3 as an OBJ with an MTL (usemtl with Kd = `kd`).
void writeObjCube(const std::string& objPath, const std::string& mtlName, glm::vec3 kd);

enum class PlyEncoding { Ascii, BinaryLittle, BinaryBig };
// A PLY mesh: positions and triangles.
void writePlyMesh(const std::string& path, PlyEncoding enc, const std::vector<glm::vec3>& positions,
                  const std::vector<std::uint32_t>& indices);
// A PLY point cloud with uchar (or float when floatColours) red/green/blue.
void writePlyPoints(const std::string& path, PlyEncoding enc, const std::vector<glm::vec3>& positions,
                    const std::vector<glm::u8vec4>& colours, bool floatColours = false);
// A 3D Gaussian Splatting PLY (binary little endian, the layout of the reference code: x y z
// nx ny nz f_dc_0..2 f_rest_0..44 opacity scale_0..2 rot_0..3), written in blocks.
struct Splat {
    glm::vec3 position;
    glm::vec3 dc;
    float opacity;  // the logit, as stored
};
void writeSplatPly(const std::string& path, const std::vector<Splat>& splats);
// As writeSplatPly, `count` splats made by `make(i)`, streaming (for millions).
void writeSplatPlyStream(const std::string& path, std::size_t count, Splat (*make)(std::size_t));

// Writes `text` (or bytes) to `path`.
void writeText(const std::string& path, const std::string& text);

}  // namespace scenetest

#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace app {

// An axis-aligned box in scene units. Empty (min > max) until a point is added.
struct SceneBounds {
    glm::dvec3 min{1.0, 1.0, 1.0};
    glm::dvec3 max{-1.0, -1.0, -1.0};

    // True until the first add(); an empty box has no centre or size.
    bool empty() const { return min.x > max.x; }
    // Grow to contain `p` (finite coordinates only; callers reject NaN and infinity first).
    void add(const glm::dvec3& p);
    // Grow to contain `other` (nothing when it is empty).
    void add(const SceneBounds& other);
};

// A decoded base-colour texture: RGBA8 pixels, rows from the top of the image down, as the file
// stores them (the values are sRGB-encoded; the renderer decodes them). width, height in [1, 16384].
struct SceneTexture {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4 bytes
    std::string source;              // the file name or "*N" for the N-th embedded image (for messages)
};

// One triangle mesh, in scene coordinates: node transforms and the load options already applied.
// Every index is < positions.size(); every position is finite.
struct SceneMesh {
    std::string name;                    // from the file; may be empty
    std::vector<glm::vec3> positions;    // scene units
    std::vector<glm::vec3> normals;      // unit length, one per position (generated where the file had none)
    std::vector<glm::vec4> colours;      // linear RGBA in [0, 1], one per position; empty when the file has none
    std::vector<glm::vec2> uvs;          // first UV set, one per position; empty when none. v = 0 is the image's
                                         // bottom row (OpenGL convention, as Assimp delivers it)
    std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise front faces
    glm::vec4 baseColour{1.0f};          // linear RGBA material factor in [0, 1] (multiplies colours and texture)
    std::optional<std::size_t> texture;  // index into SceneModel::textures; none when untextured or missing

    std::size_t triangleCount() const { return indices.size() / 3; }
};

// A point cloud (a face-less PLY, a 3D Gaussian Splatting PLY or point primitives of a mesh file).
struct ScenePoints {
    std::vector<glm::vec3> positions;          // scene units, finite
    std::vector<glm::u8vec4> colours;          // sRGB-encoded RGBA8, one per position
    std::optional<float> pointSize;            // in pixels, > 0; none: the renderer's default
};

// Everything a file held that the editor draws: meshes, points, their textures, and the box around
// them. A value type (copyable, no GL handles).
struct SceneModel {
    std::string file;                    // the path it was loaded from
    std::vector<SceneMesh> meshes;
    std::vector<SceneTexture> textures;  // decoded base-colour textures, shared by index between meshes
    ScenePoints points;
    SceneBounds bounds;                  // of every mesh vertex and point, in scene coordinates
    bool splats = false;                 // the points came from a 3D Gaussian Splatting PLY
    std::size_t droppedSplats = 0;       // splats left out for their low opacity

    std::size_t meshCount() const { return meshes.size(); }
    std::size_t triangleCount() const;
    std::size_t vertexCount() const;
    std::size_t pointCount() const { return points.positions.size(); }
    std::size_t textureCount() const { return textures.size(); }
    // True when there is nothing to draw (no triangles and no points).
    bool emptyGeometry() const { return triangleCount() == 0 && pointCount() == 0; }
};

// The bounds of `model`'s meshes and points, computed from the vertices (used after a transform).
SceneBounds computeBounds(const SceneModel& model);

}  // namespace app

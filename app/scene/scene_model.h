#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/scene_lod.h"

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

// The Gaussians of a 3D Gaussian Splatting PLY, parallel to ScenePoints::positions (entry i belongs to
// the splat at points.positions[i]); all empty for other point clouds. Activations are applied at
// load (docs/splats.md): what is kept is what the renderer draws with.
struct SceneSplats {
    std::vector<glm::vec3> scales;     // standard deviations along the splat's own axes, exp(scale_0..2)
                                       // times the placement's scale (scene units, > 0, finite)
    std::vector<glm::quat> rotations;  // unit quaternions, splat axes -> world: normalize(rot_0..3) with
                                       // rot_0 = w, turned by the placement's rotation
    std::vector<float> opacities;      // sigmoid(opacity), in [0, 1]
    int shDegree = 0;                  // spherical-harmonic degree kept, 0..3 (from the f_rest_* count)
    std::vector<float> sh;             // per splat K = (shDegree + 1)^2 RGB coefficients, coefficient-major:
                                       // sh[(i * K + k) * 3 + c], k = 0 is f_dc_c, k >= 1 is
                                       // f_rest_{c * (K - 1) + k - 1} (the reference exporter's order)
    glm::mat3 shFrame{1.0f};           // world direction -> the file's axes, where the SH were fitted
                                       // (the inverse of the placement's rotation)

    std::size_t count() const { return opacities.size(); }
    // (shDegree + 1)^2: RGB coefficients a splat has.
    std::size_t coefficients() const { return static_cast<std::size_t>((shDegree + 1) * (shDegree + 1)); }
    // True when every array has count() entries (sh: count() * coefficients() * 3).
    bool consistent() const {
        const std::size_t n = count();
        return scales.size() == n && rotations.size() == n && sh.size() == n * coefficients() * 3;
    }
    // Heap bytes the arrays hold (for the memory figures).
    std::size_t bytes() const {
        return scales.capacity() * sizeof(glm::vec3) + rotations.capacity() * sizeof(glm::quat) +
               opacities.capacity() * sizeof(float) + sh.capacity() * sizeof(float);
    }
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
    SceneSplats gaussians;               // their Gaussians (splats only), parallel to points.positions
    std::size_t droppedSplats = 0;       // splats left out for their low opacity
    SceneLod lod;                        // drawn while the camera moves (built by the editor's loader; inactive else)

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

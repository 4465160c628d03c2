#pragma once
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene_load.h"
#include "scene/scene_model.h"

namespace app {

// The largest glTF JSON read (the .gltf file, or a .glb's JSON chunk): 64 MiB.
inline constexpr std::size_t kMaxGltfJsonBytes = std::size_t{64} << 20;

// Reads a glTF 2.0 file (.gltf with external or data: buffers, or .glb) with our own reader:
// faster than Assimp 5.2 on big meshes (a 1,000,000-triangle glb in well under a second instead of
// about 3 s), and strict where Assimp is lenient (it drops faces whose index is out of range).
// The .glb's binary chunk is read once, in blocks, into the one buffer (the file is never held
// twice). Triangles, strips and fans become triangle meshes, point primitives become points, lines
// are left out (a warning). Node transforms (matrix or TRS) are applied, then `placement`; smooth
// normals are generated where a primitive has none; UVs are flipped to v-up (SceneMesh's
// convention). Material: baseColorFactor and the baseColorTexture (embedded, data: or a file).
// Returns nullopt and sets `error` (one phrase, without the file name) when the file is truncated,
// not glTF, malformed, needs an unsupported extension (Draco, meshopt) or a missing buffer, has an
// accessor outside its buffer, an index out of range, a NaN or infinite position, no geometry, or
// exceeds a budget; sets *cancelled when *cancel became true. A missing or undecodable image is
// a warning in `warnings`.
std::optional<SceneModel> readGltf(const std::string& path, const glm::dmat4& placement, const SceneLoadOptions& options,
                                   const SceneProgress& progress, const std::atomic<bool>* cancel, bool* cancelled,
                                   std::string* error, std::vector<std::string>* warnings);

}  // namespace app

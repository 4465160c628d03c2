#pragma once
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene_load.h"
#include "scene/scene_model.h"

namespace app {

// Reads the meshes of the model file `path` through Assimp (glTF 2.0, OBJ+MTL, PLY, STL, FBX,
// COLLADA, ... whatever this Assimp reads): triangulated, identical vertices joined, smooth normals
// generated where the file has none; each node's meshes placed by the node's global transform and
// then by `placement`. Point primitives become model.points; lines are left out (a warning).
// Base colours from the material (glTF baseColorFactor, else the diffuse colour), vertex colours,
// and the base-colour (else diffuse) texture, embedded or a file next to the model.
// Returns nullopt with `error` (one phrase, without the file name) when Assimp cannot read the
// file, an index is out of range, a position is NaN or infinite, or a budget of `options` is
// exceeded; with *cancelled set when *cancel became true. `warnings` gets one phrase per problem
// that does not stop the load (a texture that is missing or unreadable).
std::optional<SceneModel> importWithAssimp(const std::string& path, const glm::dmat4& placement,
                                           const SceneLoadOptions& options, const SceneProgress& progress,
                                           const std::atomic<bool>* cancel, bool* cancelled, std::string* error,
                                           std::vector<std::string>* warnings);

// True when this Assimp has an importer for the extension of `path` (".glb", ".obj", ...).
bool assimpReadsExtension(const std::string& path);

}  // namespace app

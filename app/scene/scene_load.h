#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "campath/diagnostic.h"
#include "scene/scene_model.h"

namespace app {

// Which file axis points up. The editor's world is +Y up; a "z" file is turned so that its +Z
// becomes +Y (x, y, z) -> (x, z, -y), keeping it right-handed.
enum class SceneUpAxis { Y, Z };

// How a loaded file is placed in the editor's world: p_world = translate + scale * up(p_file).
// Defaults: the file's own axes and units (what scene-info reports).
struct SceneLoadOptions {
    SceneUpAxis upAxis = SceneUpAxis::Y;
    double scale = 1.0;                 // finite, > 0
    glm::dvec3 translate{0.0};          // scene units, finite
    // Splats whose opacity sigmoid(opacity) is below this are left out; in [0, 1].
    double splatMinOpacity = 0.05;
    // Keep each splat's Gaussian (scale, rotation, opacity, SH: SceneModel::gaussians, up to 240
    // bytes a splat) for the splat renderer; false keeps only positions and colours (scene-info).
    bool keepSplatGaussians = true;
    // Pixels per point for the renderer; none: its default. When set, finite and > 0.
    std::optional<float> pointSize;
    // Budgets, checked before anything that size is allocated.
    std::uint64_t maxFileBytes = std::uint64_t{8} << 30;  // 8 GiB
    std::size_t maxPoints = 100'000'000;
    std::size_t maxTriangles = 50'000'000;
    std::size_t maxTextureBytes = std::size_t{512} << 20;  // all decoded textures together
};

// Reports the fraction done in [0, 1], from the loading thread (keep it cheap).
using SceneProgress = std::function<void(double fraction)>;

// What loadScene gives: the model, or the error, plus any warnings (a missing texture, dropped
// lines). `diagnostics` holds at most one error; when it does, `model` is empty.
struct SceneLoadResult {
    std::optional<SceneModel> model;
    campath::Diagnostics diagnostics;
    bool cancelled = false;  // stopped because *cancel became true (then `model` is empty, no error)

    bool ok() const { return model.has_value(); }
    // The error's one-line text ("FILE: what is wrong"), "" when there is none.
    std::string errorText() const;
};

// True when the options are usable; else `why` says which one is wrong.
bool validSceneLoadOptions(const SceneLoadOptions& options, std::string* why = nullptr);

// Loads the meshes, points and textures of the model file `path`:
//   .ply without faces (a point cloud or a 3D Gaussian Splatting file): read by readPly (streaming);
//   anything else (.gltf, .glb, .obj+.mtl, .ply meshes, .stl, .fbx, .dae, ...): through Assimp,
//   triangulated, with smooth normals generated where missing and node transforms applied.
// Then places it by `options`. Never throws: a directory, a zero-byte or missing file, a corrupt or
// truncated file, indices out of range, NaN or infinite positions, no geometry, counts larger than
// the file or than the budgets are one error naming the file. A missing texture is a warning (the
// mesh keeps its base colour). `progress` may be empty; `cancel` may be null, and when it becomes
// true the load stops soon and returns `cancelled`.
SceneLoadResult loadScene(const std::string& path, const SceneLoadOptions& options = {},
                          const SceneProgress& progress = {}, const std::atomic<bool>* cancel = nullptr);

}  // namespace app

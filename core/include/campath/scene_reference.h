#pragma once
#include <optional>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

namespace campath {

// The model or point cloud a document's path is planned around, as the scene file names it:
//   "scene": {"file": "model.glb", "upAxis": "y", "scale": 1.0, "translate": [0, 0, 0]}
// The model is placed in the editor's +Y-up world as translate + scale * up(p_file).
struct SceneReference {
    enum class UpAxis { Y, Z };
    // As stored: relative to the scene file's folder (when the model lies below it) or absolute.
    // Not empty; at most kMaxScenePathBytes bytes.
    std::string file;
    UpAxis upAxis = UpAxis::Y;      // which axis of the model file points up
    double scale = 1.0;             // finite, in (0, 1e9]
    glm::dvec3 translate{0.0};      // scene units, finite

    friend bool operator==(const SceneReference&, const SceneReference&) = default;
};

// The longest "scene.file" accepted, in bytes.
inline constexpr std::size_t kMaxScenePathBytes = 4096;
// The largest "scene.scale".
inline constexpr double kMaxSceneScale = 1e9;

// "y" / "z" and back; nullopt for any other name.
std::optional<SceneReference::UpAxis> parseUpAxis(std::string_view name);
const char* upAxisName(SceneReference::UpAxis axis);

// The model path to open: `file` as is when absolute, else relative to the folder of the scene
// file `documentPath` ("" when the document has no file yet: then relative to the working folder).
std::string resolveScenePath(const std::string& documentPath, const std::string& file);

// How to store `modelPath` in the scene file at `documentPath`: relative to its folder when the
// model lies in it or below it, else the absolute path. (Both made absolute first.)
std::string storedScenePath(const std::string& documentPath, const std::string& modelPath);

}  // namespace campath

#include "campath/scene_reference.h"

#include <filesystem>

namespace campath {

namespace fs = std::filesystem;

std::optional<SceneReference::UpAxis> parseUpAxis(std::string_view name) {
    if (name == "y") return SceneReference::UpAxis::Y;
    if (name == "z") return SceneReference::UpAxis::Z;
    return std::nullopt;
}

const char* upAxisName(SceneReference::UpAxis axis) { return axis == SceneReference::UpAxis::Z ? "z" : "y"; }

std::string resolveScenePath(const std::string& documentPath, const std::string& file) {
    const fs::path p(file);
    if (p.is_absolute() || documentPath.empty()) return p.lexically_normal().string();
    return (fs::path(documentPath).parent_path() / p).lexically_normal().string();
}

std::string storedScenePath(const std::string& documentPath, const std::string& modelPath) {
    std::error_code ec;
    const fs::path model = fs::absolute(modelPath, ec).lexically_normal();
    if (documentPath.empty() || ec) return model.string();
    const fs::path folder = fs::absolute(documentPath, ec).parent_path().lexically_normal();
    if (ec) return model.string();
    const fs::path rel = model.lexically_relative(folder);
    // Below the folder: no ".." step (and not empty, which would mean unrelated roots).
    if (rel.empty() || *rel.begin() == "..") return model.string();
    return rel.string();
}

}  // namespace campath

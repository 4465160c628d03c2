#include "campath/export/nerfstudio_export.h"

#include <algorithm>

namespace campath {
namespace {

// The viewer's transition field accepts at least a millisecond (its PCHIP timeline needs
// strictly increasing key times); a zero-length segment is written as that.
constexpr double kMinViewerTransition = 0.001;

}  // namespace

std::vector<double> rowMajor(const glm::dmat4& m) {
    std::vector<double> out;
    out.reserve(16);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out.push_back(m[c][r]);
    return out;
}

nlohmann::json nerfstudioCameraPath(const CameraPath& path, const std::vector<FrameSample>& frames,
                                    const RenderSettings& settings) {
    const double aspect = static_cast<double>(settings.width) / static_cast<double>(settings.height);
    nlohmann::json out;
    out["camera_type"] = "perspective";
    out["render_width"] = settings.width;
    out["render_height"] = settings.height;
    out["fps"] = settings.fps;
    out["seconds"] = static_cast<double>(frames.size()) / settings.fps;
    out["is_cycle"] = false;
    out["smoothness_value"] = 0.0;

    nlohmann::json keyframes = nlohmann::json::array();
    const std::size_t n = path.keyframeCount();
    double defaultFov = n > 0 ? path.evaluate(path.keyframeTime(0)).fov : 60.0;
    for (std::size_t i = 0; i < n; ++i) {
        const CameraPose pose = path.evaluate(path.keyframeTime(i));
        nlohmann::json key;
        key["matrix"] = rowMajor(cameraToWorld(pose.frame, pose.position));
        key["fov"] = pose.fov;
        key["aspect"] = aspect;
        if (i == 0) {
            key["override_transition_enabled"] = false;
            key["override_transition_sec"] = nullptr;
        } else {
            key["override_transition_enabled"] = true;
            key["override_transition_sec"] =
                std::max(kMinViewerTransition, path.keyframeTime(i) - path.keyframeTime(i - 1));
        }
        keyframes.push_back(std::move(key));
    }
    out["default_fov"] = defaultFov;
    out["default_transition_sec"] =
        n >= 2 ? std::max(kMinViewerTransition, path.duration() / static_cast<double>(n - 1)) : 2.0;
    out["keyframes"] = std::move(keyframes);

    nlohmann::json cameraPath = nlohmann::json::array();
    for (const FrameSample& f : frames) {
        cameraPath.push_back({{"camera_to_world", rowMajor(cameraToWorld(f.pose.frame, f.pose.position))},
                              {"fov", f.pose.fov},
                              {"aspect", aspect}});
    }
    out["camera_path"] = std::move(cameraPath);
    out["camera_editor"] = {{"duration", path.duration()}};
    return out;
}

}  // namespace campath

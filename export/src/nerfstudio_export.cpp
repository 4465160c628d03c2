#include "campath/export/nerfstudio_export.h"

#include <algorithm>
#include <cmath>

namespace campath {
namespace {

// The viewer's transition field accepts at least a millisecond (its PCHIP timeline needs
// strictly increasing key times); a zero-length segment is written as that.
constexpr double kMinViewerTransition = 0.001;

}  // namespace

std::vector<FrameSample> nerfstudioFrames(const CameraPath& path, double fps) {
    std::vector<FrameSample> out;
    if (path.keyframeCount() == 0) return out;
    const double duration = path.duration();
    // A hair of slack so that a duration * fps that is whole up to rounding counts as whole.
    const double n = std::floor(duration * fps * (1.0 + 1e-12));
    if (!(n >= 1.0)) {
        out.push_back({0.0, path.evaluate(0.0)});
        return out;
    }
    const std::size_t frames = static_cast<std::size_t>(n);
    out.reserve(frames);
    for (std::size_t i = 0; i < frames; ++i) {
        const double t = static_cast<double>(i) * duration / n;
        out.push_back({t, path.evaluate(t)});
    }
    return out;
}

double nerfstudioSeconds(const CameraPath& path, double fps) {
    const double n = std::floor(path.duration() * fps * (1.0 + 1e-12));
    return n >= 1.0 ? path.duration() : 1.0 / fps;
}

double distinctDefaultFov(std::vector<double> fovs) {
    constexpr double gap = 1e-2;
    const auto clear = [&](double candidate) {
        return std::none_of(fovs.begin(), fovs.end(), [&](double f) { return std::abs(f - candidate) <= gap; });
    };
    if (clear(75.0) || fovs.empty()) return 75.0;
    const auto [lo, hi] = std::minmax_element(fovs.begin(), fovs.end());
    if (*hi + 1.0 <= 175.0) return *hi + 1.0;
    return std::max(*lo - 1.0, 0.5 * *lo);
}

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
    out["seconds"] = nerfstudioSeconds(path, settings.fps);
    const PathSettings& ps = path.settings();
    const bool closed = ps.closed && path.keyframeCount() >= 2;
    out["is_cycle"] = closed;
    out["smoothness_value"] = ps.tangentMode == TangentMode::CatmullRom ? std::clamp(ps.tension, 0.0, 1.0) : 0.0;

    nlohmann::json keyframes = nlohmann::json::array();
    const std::size_t n = path.keyframeCount();
    std::vector<double> fovs;
    fovs.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const CameraPose pose = path.evaluate(path.keyframeTime(i));
        fovs.push_back(pose.fov);
        nlohmann::json key;
        key["matrix"] = rowMajor(cameraToWorld(pose.frame, pose.position));
        key["fov"] = pose.fov;
        key["aspect"] = aspect;
        // The transition into key i; key 0's is the closing segment of a cycle (the viewer's
        // compute_transition_times_cumsum).
        double transition = 0.0;
        if (i > 0) transition = path.keyframeTime(i) - path.keyframeTime(i - 1);
        else if (closed) transition = path.duration() - path.keyframeTime(n - 1);
        if (i > 0 || closed) {
            key["override_transition_enabled"] = true;
            key["override_transition_sec"] = std::max(kMinViewerTransition, transition);
        } else {
            key["override_transition_enabled"] = false;
            key["override_transition_sec"] = nullptr;
        }
        keyframes.push_back(std::move(key));
    }
    out["default_fov"] = distinctDefaultFov(fovs);
    const std::size_t transitions = closed ? n : (n >= 1 ? n - 1 : 0);
    out["default_transition_sec"] =
        transitions >= 1 ? std::max(kMinViewerTransition, path.duration() / static_cast<double>(transitions)) : 2.0;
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

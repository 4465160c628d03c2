#include "campath/frame_sampling.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace campath {

std::optional<std::size_t> estimatedFrameCount(const CameraPath& path, double fps) {
    if (!(std::isfinite(fps) && fps > 0.0)) return std::nullopt;
    if (path.keyframeCount() == 0) return 0;
    const double n = std::floor(path.duration() * fps) + 2.0;
    if (!std::isfinite(n) || n > static_cast<double>(kMaxExportFrames)) return std::nullopt;
    return static_cast<std::size_t>(n);
}

std::vector<double> frameTimes(const CameraPath& path, double fps) {
    std::vector<double> times;
    if (path.keyframeCount() == 0) return times;
    if (const auto n = estimatedFrameCount(path, fps)) times.reserve(*n);
    const double duration = path.duration();
    // The same arithmetic as `sample` (app/cli.cpp): t = k / fps, not an accumulated sum.
    for (long long k = 0;; ++k) {
        const double t = static_cast<double>(k) / fps;
        if (t > duration) break;
        times.push_back(t);
    }
    if (times.empty() || times.back() != duration) times.push_back(duration);
    return times;
}

std::vector<FrameSample> sampleFrames(const CameraPath& path, double fps) {
    const std::vector<double> times = frameTimes(path, fps);
    std::vector<FrameSample> frames;
    frames.reserve(times.size());
    for (const double t : times) frames.push_back({t, path.evaluate(t)});
    return frames;
}

glm::dmat4 cameraToWorld(const CameraFrame& frame, const glm::dvec3& position) {
    glm::dmat4 m(1.0);
    m[0] = glm::dvec4(frame.right, 0.0);
    m[1] = glm::dvec4(frame.up, 0.0);
    m[2] = glm::dvec4(-frame.forward, 0.0);
    m[3] = glm::dvec4(position, 1.0);
    return m;
}

glm::dquat cameraRotation(const CameraFrame& frame) {
    const glm::dmat3 r(frame.right, frame.up, -frame.forward);
    return glm::normalize(glm::quat_cast(r));
}

std::vector<glm::dquat> continuousRotations(const std::vector<FrameSample>& frames) {
    std::vector<glm::dquat> out;
    out.reserve(frames.size());
    for (const FrameSample& f : frames) {
        glm::dquat q = cameraRotation(f.pose.frame);
        if (out.empty() ? q.w < 0.0 : glm::dot(q, out.back()) < 0.0) q = -q;
        out.push_back(q);
    }
    return out;
}

}  // namespace campath

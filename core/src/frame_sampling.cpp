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

bool forEachFrameTime(const CameraPath& path, double fps, const FrameTimeVisitor& visit) {
    if (path.keyframeCount() == 0) return true;
    const double duration = path.duration();
    // t = k / fps, not an accumulated sum: the same bits whatever the chunk a caller starts at.
    double last = -1.0;
    std::size_t k = 0;
    for (;; ++k) {
        const double t = static_cast<double>(k) / fps;
        if (t > duration) break;
        if (!visit(k, t)) return false;
        last = t;
    }
    if (last != duration) return visit(k, duration);
    return true;
}

std::vector<double> frameTimes(const CameraPath& path, double fps) {
    std::vector<double> times;
    if (const auto n = estimatedFrameCount(path, fps)) times.reserve(*n);
    forEachFrameTime(path, fps, [&](std::size_t, double t) {
        times.push_back(t);
        return true;
    });
    return times;
}

std::optional<std::vector<FrameSample>> sampleFrames(const CameraPath& path, double fps,
                                                     const SampleProgress& progress) {
    const std::vector<double> times = frameTimes(path, fps);
    std::vector<FrameSample> frames;
    frames.reserve(times.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (progress && i % 256 == 0 && !progress(i, times.size())) return std::nullopt;
        frames.push_back({times[i], path.evaluate(times[i])});
    }
    if (progress && !progress(times.size(), times.size())) return std::nullopt;
    return frames;
}

std::vector<FrameSample> sampleFrames(const CameraPath& path, double fps) {
    return *sampleFrames(path, fps, SampleProgress{});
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

#include "campath/export/chan_export.h"

#include <charconv>
#include <cmath>
#include <numbers>

#include <glm/mat4x4.hpp>

#include "campath/export/keyframe_fit.h"
#include "campath/frame_sampling.h"

namespace campath {

glm::dvec3 eulerXyzDegrees(const CameraFrame& frame) {
    constexpr double deg = 180.0 / std::numbers::pi;
    const glm::dmat4 m = cameraToWorld(frame, glm::dvec3(0.0));  // m[c][r]
    // Rz Ry Rx: row 2 is (-sin y, cos y sin x, cos y cos x); column 0 is cos y (cos z, sin z, .).
    const double sy = -m[0][2];
    if (std::abs(sy) < 1.0 - 1e-12) {
        return {std::atan2(m[1][2], m[2][2]) * deg, std::asin(sy) * deg, std::atan2(m[0][1], m[0][0]) * deg};
    }
    // Gimbal lock: only x - z (y = +90) or x + z (y = -90) is defined; z = 0.
    return {std::atan2(-m[2][1], m[1][1]) * deg, sy > 0.0 ? 90.0 : -90.0, 0.0};
}

std::string chanText(const CameraPath& path, double fps) {
    std::string out;
    if (path.keyframeCount() == 0) return out;
    const double last = std::floor(path.duration() * fps + 1e-9);
    const std::size_t frames = static_cast<std::size_t>(last) + 1;
    out.reserve(frames * 160);
    glm::dvec3 previous(0.0);
    char line[16 * 32];
    for (std::size_t k = 0; k < frames; ++k) {
        const double t = std::min(static_cast<double>(k) / fps, path.duration());
        const CameraPose pose = path.evaluate(t);
        glm::dvec3 e = eulerXyzDegrees(pose.frame);
        if (k > 0)
            for (int c = 0; c < 3; ++c) e[c] = unwrapDegrees(e[c], previous[c]);
        previous = e;
        char* at = line;
        at = std::to_chars(at, line + sizeof line, kChanFirstFrame + static_cast<long>(k)).ptr;
        for (const double v : {pose.position.x, pose.position.y, pose.position.z, e.x, e.y, e.z, pose.fov}) {
            *at++ = ' ';
            at = std::to_chars(at, line + sizeof line, v, std::chars_format::general, 17).ptr;
        }
        *at++ = '\n';
        out.append(line, static_cast<std::size_t>(at - line));
    }
    return out;
}

}  // namespace campath

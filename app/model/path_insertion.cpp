#include "model/path_insertion.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace app {
namespace {

// |C'(u)| of segment i by central differences (scene units per unit of u).
double parametricSpeed(const campath::CameraPath& path, std::size_t i, double u) {
    constexpr double h = 1e-5;
    const double lo = std::max(0.0, u - h), hi = std::min(1.0, u + h);
    return glm::length(path.curvePoint(i, hi) - path.curvePoint(i, lo)) / (hi - lo);
}

}  // namespace

std::optional<PathInsertion> keyframeOnPath(const campath::Document& document, const campath::CameraPath& path) {
    const campath::KeyframeList& keys = document.keyframes;
    // Edge cases first: no segment to split, or a path that is not the bake of this document.
    if (keys.size() < 2 || path.segmentCount() == 0 || path.keyframeCount() != keys.size()) return std::nullopt;
    const std::size_t current = keys.current();
    const std::size_t segment = current < path.segmentCount() ? current : current - 1;
    const std::size_t next = segment + 1 < keys.size() ? segment + 1 : 0;
    const campath::Keyframe& a = keys[segment];
    const campath::Keyframe& b = keys[next];
    const campath::SegmentInfo info = path.segment(segment);

    PathInsertion out;
    out.segment = segment;
    out.index = segment + 1;
    out.before = a;
    campath::Keyframe& k = out.key;
    k = a;
    k.hold = 0.0;
    k.duration.reset();
    double u = 0.5;
    if (info.duration > 0.0 && !info.neverArrives) {
        const campath::CameraPose pose = path.evaluate(info.startTime + 0.5 * info.duration);
        u = pose.segment == segment ? pose.u : 0.5;
        k.position = pose.position;
        k.lookAt = pose.lookAt;
        k.velocity = pose.speed;
        k.fov = pose.fov;
        k.roll = pose.roll;
    } else {
        k.position = path.curvePoint(segment, 0.5);
        k.lookAt = k.position + 0.5 * ((a.lookAt - a.position) + (b.lookAt - b.position));
        k.velocity = 0.5 * (a.velocity + b.velocity);
        k.fov = 0.5 * (a.fov + b.fov);
        k.roll = 0.5 * (a.roll + b.roll);
    }
    k.tangentLength = std::min(campath::kMaxTangentLength, 0.5 * parametricSpeed(path, segment, u));
    if (a.duration) {
        out.before.duration = 0.5 * *a.duration;
        k.duration = 0.5 * *a.duration;
    }
    return out;
}

}  // namespace app

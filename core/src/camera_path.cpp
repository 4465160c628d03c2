#include "campath/camera_path.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "campath/tangents.h"

namespace campath {
namespace {

// Above this turn a Slerp segment's view direction is reported as ambiguous.
constexpr double kAmbiguousTurnDegrees = 179.0;

// Segments slower than this count as never arriving (keeps every sum of durations finite).
constexpr double kMaxSegmentDuration = 1e12;  // seconds, ~31,700 years

double clampedNonNegative(double v, double max) { return std::isfinite(v) && v > 0.0 ? std::min(v, max) : 0.0; }

glm::dvec3 clampedCoordinates(const glm::dvec3& v) {
    if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))) return glm::dvec3(0.0);
    return glm::clamp(v, glm::dvec3(-kMaxCoordinate), glm::dvec3(kMaxCoordinate));
}

double sanitizedFov(double fov) {
    if (!std::isfinite(fov)) return 60.0;
    return std::clamp(fov, 1e-3, 180.0 - 1e-3);
}

std::vector<Keyframe> sanitizedKeys(const std::vector<Keyframe>& in, std::size_t begin, std::size_t end) {
    std::vector<Keyframe> out(in.begin() + static_cast<std::ptrdiff_t>(begin),
                              in.begin() + static_cast<std::ptrdiff_t>(end));
    for (Keyframe& k : out) {
        k.position = clampedCoordinates(k.position);
        k.lookAt = clampedCoordinates(k.lookAt);
        k.velocity = clampedNonNegative(k.velocity, kMaxVelocity);
        k.tangentLength = clampedNonNegative(k.tangentLength, kMaxTangentLength);
        k.fov = sanitizedFov(k.fov);
        k.roll = std::isfinite(k.roll) ? std::clamp(k.roll, -kMaxRollDegrees, kMaxRollDegrees) : 0.0;
    }
    return out;
}

std::string segmentPlace(std::size_t i) { return "segments[" + std::to_string(i) + "]"; }

}  // namespace

void CameraPath::bakeKey(const std::vector<Keyframe>& keys, std::size_t local, std::size_t i) {
    const Keyframe& k = keys[local];
    BakedKey& b = keys_[i];
    b.position = k.position;
    b.direction = viewDirection(keys, local);
    b.tangent = tangent(keys, local, settings_.tangentMode);
    b.lookDistance = lookDistance(k);
    b.velocity = k.velocity;
    b.fov = k.fov;
    b.roll = k.roll;
}

void CameraPath::bakeSegment(std::size_t i) {
    const BakedKey& k0 = keys_[i];
    const BakedKey& k1 = keys_[i + 1];
    BakedSegment& s = segments_[i];
    s.curve = HermiteSegment(k0.position, k1.position, k0.tangent, k1.tangent);
    s.arc = ArcLengthTable(s.curve, settings_.arcLength, settings_.arcLengthSamples);
    s.ramp = SpeedRamp(k0.velocity, k1.velocity, settings_.easeFraction, settings_.speedProfile);
    const glm::dvec3& before = i == 0 ? k0.direction : keys_[i - 1].direction;
    const glm::dvec3& after = i + 2 < keys_.size() ? keys_[i + 2].direction : k1.direction;
    s.view = ViewCurve(settings_.viewInterpolation, before, k0.direction, k1.direction, after);
    const double mean = s.ramp.meanSpeed();
    const double duration = (s.arc.length() > 0.0 && mean > 0.0) ? s.arc.length() / mean : 0.0;
    s.neverArrives = mean <= 0.0 || !(duration <= kMaxSegmentDuration);
    s.duration = s.neverArrives ? 0.0 : duration;
}

glm::dvec3 CameraPath::transportedReference(std::size_t i) const {
    if (i == 0) return glm::dvec3(-keys_[0].direction.z, 0.0, keys_[0].direction.x);  // level right
    const BakedSegment& s = segments_[i - 1];
    return s.view.transport(keys_[i - 1].rightReference, 1.0, keys_[i].direction);
}

void CameraPath::rebuild(const Document& document) {
    settings_ = document.settings;
    settings_.easeFraction = std::isfinite(settings_.easeFraction) ? std::clamp(settings_.easeFraction, 0.0, 0.5) : 0.25;
    settings_.arcLengthSamples = std::clamp(settings_.arcLengthSamples, 1, kMaxArcLengthSamples);
    const std::vector<Keyframe> keys = sanitizedKeys(document.keyframes.keys(), 0, document.keyframes.size());
    const std::size_t n = keys.size();
    keys_.assign(n, BakedKey{});
    segments_.assign(n > 1 ? n - 1 : 0, BakedSegment{});
    for (std::size_t i = 0; i < n; ++i) bakeKey(keys, i, i);
    std::vector<double> durations(segments_.size());
    for (std::size_t i = 0; i < segments_.size(); ++i) {
        bakeSegment(i);
        durations[i] = segments_[i].duration;
    }
    for (std::size_t i = 0; i < n; ++i) keys_[i].rightReference = levelRight(keys_[i].direction, transportedReference(i));
    times_.assign(durations);
}

void CameraPath::updateKeyframe(const Document& document, std::size_t k) {
    const std::size_t n = keys_.size();
    assert(document.keyframes.size() == n && k < n);
    // Keys whose derived data (direction and tangent fall back to neighbours) may change.
    const std::size_t keyBegin = k == 0 ? 0 : k - 1;
    const std::size_t keyEnd = std::min(k + 2, n);
    // The window of keys that data depends on: one more key either side. Direction and tangent
    // fallbacks read i - 1 and i + 1 clamped to the list, which the window holds (or clamps the
    // same way at the list ends).
    const std::size_t winBegin = keyBegin == 0 ? 0 : keyBegin - 1;
    const std::size_t winEnd = std::min(keyEnd + 1, n);
    const std::vector<Keyframe> window = sanitizedKeys(document.keyframes.keys(), winBegin, winEnd);
    for (std::size_t i = keyBegin; i < keyEnd; ++i) bakeKey(window, i - winBegin, i);
    // Segments that read any changed key: j uses keys j, j+1 and (Smooth) j-1, j+2.
    const std::size_t segCount = segments_.size();
    const std::size_t segBegin = keyBegin >= 2 ? keyBegin - 2 : 0;
    const std::size_t segEnd = std::min(keyEnd + 1, segCount);
    for (std::size_t j = segBegin; j < segEnd; ++j) {
        bakeSegment(j);
        times_.set(j, segments_[j].duration);
    }
    // Frame references: recompute from the first changed key on, until one comes out unchanged
    // past the changed region (everything after it is then unchanged too).
    for (std::size_t i = keyBegin; i < n; ++i) {
        const glm::dvec3 r = levelRight(keys_[i].direction, transportedReference(i));
        const bool same = r == keys_[i].rightReference;
        keys_[i].rightReference = r;
        if (same && i > segEnd) break;
    }
}

SegmentInfo CameraPath::segment(std::size_t i) const {
    assert(i < segments_.size());
    const BakedSegment& s = segments_[i];
    SegmentInfo info;
    info.length = s.arc.length();
    info.duration = s.duration;
    info.startTime = times_.startTime(i);
    info.viewTurnDegrees = s.view.turnAngle() * (180.0 / std::numbers::pi);
    info.neverArrives = s.neverArrives;
    info.ambiguousTurn = settings_.viewInterpolation == ViewInterpolation::Slerp &&
                         (s.view.ambiguous() || info.viewTurnDegrees > kAmbiguousTurnDegrees);
    return info;
}

double CameraPath::keyframeTime(std::size_t i) const {
    assert(i < keys_.size());
    return times_.startTime(std::min(i, segments_.size()));
}

std::size_t CameraPath::locate(double t, double& u, double& tau) const {
    assert(!segments_.empty());
    double start = 0.0;
    std::size_t i = times_.find(std::isnan(t) ? 0.0 : std::max(t, 0.0), start);
    if (i >= segments_.size()) {  // at or past the end
        u = 1.0;
        tau = 1.0;
        return segments_.size() - 1;
    }
    const BakedSegment& s = segments_[i];
    if (!(s.duration > 0.0)) {
        u = 0.0;
        tau = 0.0;
        return i;
    }
    tau = std::clamp((t - start) / s.duration, 0.0, 1.0);
    const double distance = s.duration * s.ramp.distanceAt(tau);
    u = s.arc.parameterAt(s.curve, distance);
    return i;
}

CameraPose CameraPath::stillPose(std::size_t key) const {
    const BakedKey& k = keys_[key];
    CameraPose pose;
    pose.position = k.position;
    pose.lookAt = k.position + k.lookDistance * k.direction;
    pose.frame = makeFrame(k.direction, k.rightReference, k.roll);
    pose.fov = k.fov;
    pose.roll = k.roll;
    pose.speed = 0.0;
    pose.segment = 0;
    pose.u = 0.0;
    return pose;
}

CameraPose CameraPath::evaluate(double t) const {
    if (keys_.empty()) return CameraPose{};
    if (segments_.empty()) return stillPose(0);
    double u = 0.0, tau = 0.0;
    const std::size_t i = locate(t, u, tau);
    const BakedSegment& s = segments_[i];
    const BakedKey& k0 = keys_[i];
    const BakedKey& k1 = keys_[i + 1];
    CameraPose pose;
    pose.segment = i;
    pose.u = u;
    pose.position = s.curve.position(u);
    const glm::dvec3 forward = s.view.at(u);
    pose.lookAt = pose.position + ((1.0 - u) * k0.lookDistance + u * k1.lookDistance) * forward;
    pose.fov = (1.0 - u) * k0.fov + u * k1.fov;
    pose.roll = (1.0 - u) * k0.roll + u * k1.roll;
    pose.speed = s.ramp.speedAt(tau);
    pose.frame = makeFrame(forward, s.view.transport(k0.rightReference, u, forward), pose.roll);
    return pose;
}

glm::dvec3 CameraPath::positionAt(double t) const {
    if (keys_.empty()) return glm::dvec3(0.0);
    if (segments_.empty()) return keys_[0].position;
    double u = 0.0, tau = 0.0;
    const std::size_t i = locate(t, u, tau);
    return segments_[i].curve.position(u);
}

double CameraPath::speedAt(double t) const {
    if (segments_.empty()) return 0.0;
    double u = 0.0, tau = 0.0;
    const std::size_t i = locate(t, u, tau);
    return segments_[i].ramp.speedAt(tau);
}

Diagnostics CameraPath::diagnostics() const {
    Diagnostics out;
    for (std::size_t i = 0; i < segments_.size(); ++i) {
        const SegmentInfo info = segment(i);
        if (info.neverArrives)
            out.push_back({Diagnostic::Severity::Error, segmentPlace(i),
                           segments_[i].ramp.meanSpeed() <= 0.0
                               ? "keyframes " + std::to_string(i) + " and " + std::to_string(i + 1) +
                                     " both have velocity 0: the camera would never arrive"
                               : "keyframes " + std::to_string(i) + " and " + std::to_string(i + 1) +
                                     " are so slow that the segment would last over 1e12 s"});
        if (info.ambiguousTurn) {
            char angle[32];
            std::snprintf(angle, sizeof angle, "%.1f", info.viewTurnDegrees);
            out.push_back({Diagnostic::Severity::Warning, segmentPlace(i),
                           std::string("the view turns ") + angle +
                               " degrees; the turn direction is ambiguous (turning about world up)"});
        }
    }
    return out;
}

}  // namespace campath

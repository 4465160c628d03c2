#include "campath/camera_path.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "campath/bake_budget.h"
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
    s.arc.assign(s.curve, settings_);
    tableHints_[i] = s.arc.memoryHint();
    s.ramp = SpeedRamp(k0.velocity, k1.velocity, settings_.easeFraction, settings_.speedProfile);
    const glm::dvec3& before = i == 0 ? k0.direction : keys_[i - 1].direction;
    const glm::dvec3& after = i + 2 < keys_.size() ? keys_[i + 2].direction : k1.direction;
    s.view = ViewCurve(settings_.viewInterpolation, before, k0.direction, k1.direction, after);
    const double mean = s.ramp.meanSpeed();
    const double duration = (s.arc.length() > 0.0 && mean > 0.0) ? s.arc.length() / mean : 0.0;
    s.neverArrives = mean <= 0.0 || !(duration <= kMaxSegmentDuration);
    s.duration = s.neverArrives ? 0.0 : duration;
    s.inverseDuration = s.duration > 0.0 ? 1.0 / s.duration : 0.0;
}

void CameraPath::bakeFrames(std::size_t i) {
    const glm::dvec3& d = keys_[i].direction;
    const glm::dvec3 entry = (i > 0 && inVerticalZone(d)) ? segments_[i - 1].frames.exitRight() : levelRight(d);
    segments_[i].frames = FrameTrack(segments_[i].view, entry);
}

void CameraPath::rebuild(const Document& document) {
    settings_ = document.settings;
    settings_.easeFraction = std::isfinite(settings_.easeFraction) ? std::clamp(settings_.easeFraction, 0.0, 0.5) : 0.25;
    settings_.arcLengthSamples = std::clamp(settings_.arcLengthSamples, 1, kMaxArcLengthSamples);
    const PathSettings defaults;
    if (!(settings_.midpointTolerance > 0.0 && settings_.midpointTolerance <= kMaxMidpointTolerance))
        settings_.midpointTolerance = defaults.midpointTolerance;
    if (!(settings_.varianceTolerance > 0.0 && settings_.varianceTolerance <= kMaxVarianceTolerance))
        settings_.varianceTolerance = defaults.varianceTolerance;
    // Over the bake budget: bake with as many table samples as the budget allows, report it.
    const std::size_t segmentCount = document.keyframes.size() > 1 ? document.keyframes.size() - 1 : 0;
    budget_.clear();
    if (const auto overBudget = checkBakeBudget(settings_, segmentCount)) {
        budget_.push_back(*overBudget);
        settings_.arcLengthSamples = affordableArcLengthSamples(settings_, segmentCount);
    }
    const std::vector<Keyframe> keys = sanitizedKeys(document.keyframes.keys(), 0, document.keyframes.size());
    const std::size_t n = keys.size();
    // resize, not assign: a re-bake reuses the segments' arc-length tables and their memory
    // (bakeKey, bakeSegment and bakeFrames set every field).
    keys_.resize(n);
    segments_.resize(n > 1 ? n - 1 : 0);
    tableHints_.resize(segments_.size());
    for (std::size_t i = 0; i < n; ++i) bakeKey(keys, i, i);
    std::vector<double> durations(segments_.size());
    std::vector<std::uint8_t> flips(segments_.size());
    for (std::size_t i = 0; i < segments_.size(); ++i) {
        bakeSegment(i);
        bakeFrames(i);
        durations[i] = segments_[i].duration;
        flips[i] = segments_[i].frames.flips();
    }
    times_.assign(durations, flips);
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
        bakeFrames(j);
        times_.set(j, segments_[j].duration, segments_[j].frames.flips());
    }
    // A segment that starts looking straight up continues the previous one's frame: carry the
    // change on while keys stay vertical (usually not at all).
    for (std::size_t j = segEnd; j < segCount && inVerticalZone(keys_[j].direction); ++j) {
        const glm::dvec3 before = segments_[j].frames.exitRight();
        const bool flipBefore = segments_[j].frames.flips();
        bakeFrames(j);
        times_.set(j, segments_[j].duration, segments_[j].frames.flips());
        if (segments_[j].frames.exitRight() == before && segments_[j].frames.flips() == flipBefore) break;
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

CameraPath::Place CameraPath::locate(double t, bool withParameter) const {
    assert(!segments_.empty());
    const SegmentTimeIndex::Location where = times_.find(std::isnan(t) ? 0.0 : std::max(t, 0.0));
    Place place;
    if (where.segment >= segments_.size()) {  // at or past the end
        place.segment = segments_.size() - 1;
        place.u = 1.0;
        place.tau = 1.0;
        place.sign = times_.flipsBefore(place.segment) ? -1.0 : 1.0;
        return place;
    }
    place.segment = where.segment;
    place.sign = where.flipsBefore ? -1.0 : 1.0;
    const BakedSegment& s = segments_[where.segment];
    if (withParameter) ArcLengthTable::prefetch(tableHints_[where.segment]);
    if (!(s.duration > 0.0)) return place;
    place.tau = std::clamp((t - where.start) * s.inverseDuration, 0.0, 1.0);
    if (withParameter) place.u = s.arc.parameterAt(s.curve, s.duration * s.ramp.distanceAt(place.tau));
    return place;
}

CameraPose CameraPath::stillPose(std::size_t key) const {
    const BakedKey& k = keys_[key];
    CameraPose pose;
    pose.position = k.position;
    pose.lookAt = k.position + k.lookDistance * k.direction;
    pose.frame = makeFrame(k.direction, levelRight(k.direction), k.roll);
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
    const Place at = locate(t);
    const double u = at.u;
    const BakedSegment& s = segments_[at.segment];
    const BakedKey& k0 = keys_[at.segment];
    const BakedKey& k1 = keys_[at.segment + 1];
    CameraPose pose;
    pose.segment = at.segment;
    pose.u = u;
    pose.position = s.curve.position(u);
    pose.fov = (1.0 - u) * k0.fov + u * k1.fov;
    pose.roll = (1.0 - u) * k0.roll + u * k1.roll;
    pose.speed = s.ramp.speedAt(at.tau);
    glm::dvec3 forward;
    if (s.view.isSlerp() && s.frames.isLevel()) {
        // The usual segment: one great-circle arc, a level frame. Both sines and cosines (view
        // angle, roll) in one two-lane pass; the same values as the general branch.
        SinCos view, roll;
        sinCosPair(u * s.view.arc().angle(), pose.roll * (std::numbers::pi / 180.0), view, roll);
        forward = s.view.arc().at(u, view);
        pose.frame = frameFromUnitRight(forward, (at.sign * s.frames.levelSign()) * levelRight(forward), roll);
    } else {
        forward = s.view.at(u);
        pose.frame = frameFromUnitRight(forward, at.sign * s.frames.rightAt(u, forward), pose.roll);
    }
    pose.lookAt = pose.position + ((1.0 - u) * k0.lookDistance + u * k1.lookDistance) * forward;
    return pose;
}

glm::dvec3 CameraPath::positionAt(double t) const {
    if (keys_.empty()) return glm::dvec3(0.0);
    if (segments_.empty()) return keys_[0].position;
    const Place at = locate(t);
    return segments_[at.segment].curve.position(at.u);
}

double CameraPath::speedAt(double t) const {
    if (segments_.empty()) return 0.0;
    const Place at = locate(t, false);  // the speed needs tau only, not the arc-length inverse
    return segments_[at.segment].ramp.speedAt(at.tau);
}

Diagnostics CameraPath::diagnostics() const {
    Diagnostics out = budget_;
    for (std::size_t i = 0; i < segments_.size(); ++i) {
        const SegmentInfo info = segment(i);
        if (info.neverArrives) {
            const bool stopped = segments_[i].ramp.meanSpeed() <= 0.0;
            out.push_back(Diagnostic::atSegment(
                Diagnostic::Severity::Error, stopped ? Diagnostic::Code::SegmentNeverArrives : Diagnostic::Code::SegmentTooSlow, i,
                stopped ? "keyframes " + std::to_string(i) + " and " + std::to_string(i + 1) +
                              " both have velocity 0: the camera would never arrive"
                        : "keyframes " + std::to_string(i) + " and " + std::to_string(i + 1) +
                              " are so slow that the segment would last over 1e12 s"));
        }
        if (info.ambiguousTurn) {
            char angle[32];
            std::snprintf(angle, sizeof angle, "%.1f", info.viewTurnDegrees);
            out.push_back(Diagnostic::atSegment(Diagnostic::Severity::Warning, Diagnostic::Code::AmbiguousTurn, i,
                                                std::string("the view turns ") + angle +
                                                    " degrees; the turn direction is ambiguous (turning about world up)"));
        }
    }
    return out;
}

}  // namespace campath

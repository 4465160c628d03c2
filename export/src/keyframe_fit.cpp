#include "campath/export/keyframe_fit.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "campath/camera_path.h"
#include "campath/detail/frame_track.h"
#include "campath/keyframe.h"

namespace campath {
namespace {

using Code = Diagnostic::Code;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// Look-at distance of a key whose source gives none (scene units).
constexpr double kDefaultLookDistance = 1.0;

// Angle between unit vectors a and b in degrees (atan2: accurate near 0 and 180).
double angleDegrees(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * kRadToDeg;
}

bool finiteVec(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Speed at sample j from its neighbours (one-sided at the ends), units/s.
double sampleSpeed(const std::vector<PoseSample>& s, std::size_t j) {
    if (s.size() < 2) return 0.0;
    const std::size_t a = j == 0 ? 0 : j - 1, b = std::min(j + 1, s.size() - 1);
    const double dt = s[b].time - s[a].time;
    return dt > 0.0 ? std::min(glm::length(s[b].position - s[a].position) / dt, kMaxVelocity) : 0.0;
}

// The document of keys at sample indices `keys` (increasing, first 0, last samples.size() - 1).
Document buildDocument(const std::vector<PoseSample>& s, const std::vector<std::size_t>& keys) {
    Document doc;
    doc.settings.tangentMode = TangentMode::CatmullRom;
    doc.settings.easeFraction = 0.0;
    doc.settings.viewInterpolation = ViewInterpolation::Smooth;
    std::vector<Keyframe> out(keys.size());
    double previousRoll = 0.0;
    for (std::size_t k = 0; k < keys.size(); ++k) {
        const PoseSample& p = s[keys[k]];
        Keyframe& key = out[k];
        key.position = p.position;
        key.lookAt = p.position + p.forward * (p.lookDistance > 0.0 ? p.lookDistance : kDefaultLookDistance);
        key.fov = p.fov;
        key.roll = unwrapDegrees(rollFromUp(p.forward, p.up), previousRoll);
        previousRoll = key.roll;
        key.velocity = sampleSpeed(s, keys[k]);
        const double in = k > 0 ? glm::length(p.position - s[keys[k - 1]].position) : -1.0;
        const double outLen = k + 1 < keys.size() ? glm::length(s[keys[k + 1]].position - p.position) : -1.0;
        key.tangentLength = std::min(kMaxTangentLength, in < 0.0 ? std::max(outLen, 0.0)
                                                        : outLen < 0.0 ? in
                                                                       : 0.5 * (in + outLen));
        if (k + 1 < keys.size()) {
            const double dt = std::min(s[keys[k + 1]].time - p.time, kMaxDuration);
            // A segment of length 0 takes no time: the camera waits at the key instead.
            if (outLen > 1e-12 * (1.0 + glm::length(p.position))) key.duration = dt;
            else key.hold = dt;
        }
    }
    doc.keyframes = KeyframeList(std::move(out));
    return doc;
}

}  // namespace

double unwrapDegrees(double degrees, double previous) {
    if (!std::isfinite(degrees) || !std::isfinite(previous)) return degrees;
    return degrees - 360.0 * std::round((degrees - previous) / 360.0);
}

double rollFromUp(const glm::dvec3& forward, const glm::dvec3& up) {
    const glm::dvec3 right0 = levelRight(forward);
    const glm::dvec3 up0 = glm::cross(right0, forward);
    // frame.up = up0 cos(roll) + right0 sin(roll) (campath::frameFromUnitRight).
    return std::atan2(glm::dot(up, right0), glm::dot(up, up0)) * kRadToDeg;
}

Diagnostics checkPoseSamples(const std::vector<PoseSample>& samples, const std::string& field) {
    Diagnostics out;
    const auto error = [&](Code code, std::size_t i, const std::string& sub, const std::string& message) {
        out.push_back(Diagnostic::atField(Diagnostic::Severity::Error, code,
                                          field + "[" + std::to_string(i) + "]" + (sub.empty() ? "" : "." + sub),
                                          message));
    };
    if (samples.empty()) {
        out.push_back(Diagnostic::atField(Diagnostic::Severity::Error, Code::Missing, field, "no camera poses to import"));
        return out;
    }
    if (samples.size() > kMaxImportSamples) {
        out.push_back(Diagnostic::atField(Diagnostic::Severity::Error, Code::TooMany, field,
                                          "has " + std::to_string(samples.size()) + " poses; at most " +
                                              std::to_string(kMaxImportSamples) + " are imported"));
        return out;
    }
    for (std::size_t i = 0; i < samples.size() && out.size() < 1; ++i) {
        const PoseSample& p = samples[i];
        if (!std::isfinite(p.time)) error(Code::NotFinite, i, "time", "must be a finite number");
        else if (i > 0 && !(p.time > samples[i - 1].time))
            error(Code::OutOfRange, i, "time", "must be later than the previous pose's time");
        else if (!(std::abs(p.time - samples.front().time) <= kMaxDuration))
            error(Code::OutOfRange, i, "time", "is more than 1e12 s after the first pose");
        else if (!finiteVec(p.position)) error(Code::NotFinite, i, "position", "must be finite");
        else if (std::max({std::abs(p.position.x), std::abs(p.position.y), std::abs(p.position.z)}) > kMaxCoordinate)
            error(Code::OutOfRange, i, "position", "coordinates must be within +-1e9");
        else if (!finiteVec(p.forward) || !finiteVec(p.up)) error(Code::NotFinite, i, "rotation", "must be finite");
        else if (std::abs(glm::length(p.forward) - 1.0) > 1e-6 || std::abs(glm::length(p.up) - 1.0) > 1e-6 ||
                 std::abs(glm::dot(p.forward, p.up)) > 1e-6)
            error(Code::Invalid, i, "rotation", "not a rotation (forward and up must be unit and perpendicular)");
        else if (!std::isfinite(p.fov)) error(Code::NotFinite, i, "fov", "must be finite");
        else if (!(p.fov > 0.0 && p.fov < 180.0)) error(Code::OutOfRange, i, "fov", "must be in (0, 180) degrees");
        else if (!(std::isfinite(p.lookDistance) && p.lookDistance >= 0.0 && p.lookDistance <= 2 * kMaxCoordinate))
            error(Code::OutOfRange, i, "lookAt", "look-at distance must be finite and within 2e9");
    }
    return out;
}

bool alignRolls(Document& doc, const std::vector<glm::dvec3>& ups) {
    const CameraPath path(doc);
    std::vector<Keyframe> keys = doc.keyframes.keys();
    bool changed = false;
    for (std::size_t i = 0; i < keys.size() && i < ups.size(); ++i) {
        const CameraPose pose = path.evaluate(path.keyframeTime(i));
        const glm::dvec3& f = pose.frame.forward;
        // Signed angle from the baked up to the wanted one about forward (up turns towards right).
        const double delta =
            std::atan2(glm::dot(glm::cross(pose.frame.up, ups[i]), f), glm::dot(pose.frame.up, ups[i])) * kRadToDeg;
        if (std::abs(delta) > 1e-9) {
            keys[i].roll = std::clamp(keys[i].roll + delta, -kMaxRollDegrees, kMaxRollDegrees);
            changed = true;
        }
    }
    if (changed) {
        const std::size_t current = doc.keyframes.current();
        doc.keyframes = KeyframeList(std::move(keys));
        doc.keyframes.setCurrent(current);
    }
    return changed;
}

Diagnostics releaseInfeasiblePins(Document& doc, const std::string& field) {
    Diagnostics out;
    std::vector<Keyframe> keys = doc.keyframes.keys();
    std::string names;
    // One pin at a time (the last of the first conflict: a closed loop with every segment pinned
    // then becomes one open run, which the solve can meet), at most 64 rounds; then every
    // conflicting pin at once.
    for (int round = 0;; ++round) {
        const CameraPath path(doc);
        bool released = false;
        for (const Diagnostic& d : path.diagnostics()) {
            if (d.code != Code::InfeasibleDuration || d.severity != Diagnostic::Severity::Error) continue;
            std::vector<std::size_t> related = d.relatedKeyframes;
            if (related.empty() && d.keyframe) related.push_back(*d.keyframe);
            if (round < 64 && related.size() > 1) related.erase(related.begin(), related.end() - 1);
            for (const std::size_t k : related)
                if (k < keys.size() && keys[k].duration) {
                    keys[k].duration.reset();
                    names += (names.empty() ? "" : ", ") + std::to_string(k);
                    released = true;
                }
            if (round < 64) break;
        }
        if (!released) break;
        doc.keyframes = KeyframeList(keys);
    }
    if (names.empty()) return out;
    out.push_back(Diagnostic::atField(Diagnostic::Severity::Warning, Code::InfeasibleDuration, field,
                                      "the pinned durations of keys " + names +
                                          " cannot all hold with this editor's speed ramps (velocities >= 0); "
                                          "those segments' durations follow the velocities instead"));
    return out;
}

Document fitKeyframes(const std::vector<PoseSample>& input, const FitTolerance& tolerance, FitReport& report) {
    report = FitReport{};
    report.samples = input.size();
    if (input.empty()) return Document{};
    // Times from 0: the editor's path starts there.
    std::vector<PoseSample> s = input;
    const double t0 = s.front().time;
    for (PoseSample& p : s) p.time -= t0;

    double length = 0.0;
    for (std::size_t j = 1; j < s.size(); ++j) length += glm::length(s[j].position - s[j - 1].position);
    const double posTol = tolerance.position > 0.0 ? tolerance.position : std::max(1e-3 * length, 1e-9);
    const double dirTol = std::max(tolerance.directionDegrees, 1e-9);
    const double fovTol = std::max(tolerance.fovDegrees, 1e-9);
    const double timeTol = std::max(tolerance.time, 1e-12);
    report.positionTolerance = posTol;

    std::vector<std::size_t> keys{0};
    if (s.size() > 1) keys.push_back(s.size() - 1);
    Document doc;
    for (;;) {
        ++report.rounds;
        doc = buildDocument(s, keys);
        std::vector<glm::dvec3> ups(keys.size());
        for (std::size_t k = 0; k < keys.size(); ++k) ups[k] = s[keys[k]].up;
        alignRolls(doc, ups);
        const CameraPath path(doc);
        report.maxPositionError = report.maxDirectionDegrees = report.maxFovDegrees = report.maxTimeError = 0.0;
        // Per segment k (samples keys[k] .. keys[k + 1]): whether it fails, its worst inner sample.
        const std::size_t segments = keys.size() > 1 ? keys.size() - 1 : 0;
        std::vector<char> fails(segments, 0);
        std::vector<double> worst(segments, 0.0);
        std::vector<std::size_t> worstAt(segments, 0);
        const auto failKey = [&](std::size_t key) {
            if (key > 0 && key - 1 < segments) fails[key - 1] = 1;
            if (key < segments) fails[key] = 1;
        };
        // Pins the speed ramps cannot meet: the keys' times follow the velocities there; split.
        for (const Diagnostic& d : path.diagnostics())
            if (d.severity == Diagnostic::Severity::Error) {
                for (const std::size_t key : d.relatedKeyframes) failKey(key);
                if (d.keyframe) failKey(*d.keyframe);
                if (d.segment && *d.segment < segments) fails[*d.segment] = 1;
            }
        for (std::size_t key = 0; key < keys.size(); ++key) {
            const double et = std::abs(path.keyframeTime(key) - s[keys[key]].time);
            report.maxTimeError = std::max(report.maxTimeError, et);
            if (!(et <= timeTol)) failKey(key);
        }
        std::size_t k = 0;
        for (std::size_t j = 0; j < s.size(); ++j) {
            while (k + 1 < segments && j > keys[k + 1]) ++k;
            const CameraPose pose = path.evaluate(s[j].time);
            const double ep = glm::length(pose.position - s[j].position);
            const double ed = angleDegrees(pose.frame.forward, s[j].forward);
            const double eu = angleDegrees(pose.frame.up, s[j].up);
            const double ef = std::abs(pose.fov - s[j].fov);
            report.maxPositionError = std::max(report.maxPositionError, ep);
            report.maxDirectionDegrees = std::max({report.maxDirectionDegrees, ed, eu});
            report.maxFovDegrees = std::max(report.maxFovDegrees, ef);
            if (segments == 0) continue;
            double e = std::max({ep / posTol, ed / dirTol, eu / dirTol, ef / fovTol});
            if (!std::isfinite(e)) e = 1e300;
            if (e > 1.0) fails[k] = 1;
            if (j != keys[k] && j != keys[k + 1] && e > worst[k]) {
                worst[k] = e;
                worstAt[k] = j;
            }
        }
        report.met = report.maxPositionError <= posTol && report.maxDirectionDegrees <= dirTol &&
                     report.maxFovDegrees <= fovTol && report.maxTimeError <= timeTol;
        std::vector<std::size_t> split;
        for (std::size_t seg = 0; seg < segments; ++seg) {
            const std::size_t a = keys[seg], b = keys[seg + 1];
            if (!fails[seg] || b - a < 2) continue;
            // At the worst sample, kept within the middle half so that rounds stay O(log n).
            const std::size_t quarter = std::max<std::size_t>((b - a) / 4, 1);
            const std::size_t at = worst[seg] > 1.0 ? worstAt[seg] : a + (b - a) / 2;
            split.push_back(std::clamp(at, a + quarter, b - quarter));
        }
        if (split.empty()) break;
        std::vector<std::size_t> merged;
        merged.reserve(keys.size() + split.size());
        std::merge(keys.begin(), keys.end(), split.begin(), split.end(), std::back_inserter(merged));
        merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
        keys = std::move(merged);
    }
    report.keyframes = doc.keyframes.size();
    return doc;
}

}  // namespace campath

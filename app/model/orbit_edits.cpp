#include "model/orbit_edits.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "model/document_edits.h"
#include "model/editor_state.h"
#include "model/fly_camera.h"
#include "model/user_scene.h"

namespace app {
namespace {

using campath::Diagnostic;

constexpr double kMaxOrbitLength = 1e6;  // radius, |height|, |rise| (scene units)

Diagnostic invalid(const std::string& field, const std::string& message) {
    return Diagnostic::atField(Diagnostic::Severity::Error, Diagnostic::Code::Invalid, field, message);
}

bool finitePoint(const glm::dvec3& p) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(p[i]) || std::abs(p[i]) > campath::kMaxCoordinate) return false;
    return true;
}

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

}  // namespace

std::optional<Diagnostic> checkOrbit(const OrbitSpec& o) {
    if (!finitePoint(o.centre)) return invalid("centre", "must be finite, each coordinate within +-1e9");
    if (!(o.radius > 0.0 && o.radius <= kMaxOrbitLength)) return invalid("radius", "must be in (0, 1e6], got " + number(o.radius));
    if (!(std::abs(o.height) <= kMaxOrbitLength)) return invalid("height", "must be finite, within +-1e6, got " + number(o.height));
    const std::size_t fewest = o.closed ? 3 : 2;
    if (o.keyCount < fewest || o.keyCount > kMaxOrbitKeys)
        return invalid("keyCount", std::string("must be in [") + (o.closed ? "3" : "2") + ", 10000] for " +
                                       (o.closed ? "a closed" : "an open") + " orbit, got " + std::to_string(o.keyCount));
    if (!(o.turns > 0.0 && o.turns <= kMaxOrbitTurns)) return invalid("turns", "must be in (0, 1000], got " + number(o.turns));
    if (o.closed && o.turns != std::round(o.turns))
        return invalid("turns", "must be a whole number for a closed orbit (a loop ends where it starts), got " + number(o.turns));
    if (!(std::abs(o.rise) <= kMaxOrbitLength)) return invalid("rise", "must be finite, within +-1e6, got " + number(o.rise));
    if (o.closed && o.rise != 0.0) return invalid("rise", "must be 0 for a closed orbit (a loop ends where it starts)");
    if (!(o.duration > 0.0 && o.duration <= campath::kMaxDuration))
        return invalid("duration", "must be in (0, 1e12] seconds, got " + number(o.duration));
    if (!(o.fov > 0.0 && o.fov < 180.0)) return invalid("fov", "must be in (0, 180) degrees, got " + number(o.fov));
    // The key positions must stay within the coordinate limits.
    const glm::dvec3 reach(o.radius, std::abs(o.height) + std::abs(o.rise), o.radius);
    if (!finitePoint(glm::abs(o.centre) + reach)) return invalid("centre", "the orbit reaches beyond +-1e9 from the origin");
    return std::nullopt;
}

OrbitPath makeOrbit(const OrbitSpec& o, const campath::PathSettings& base) {
    const std::size_t n = o.keyCount;
    const double steps = static_cast<double>(o.closed ? n : n - 1);
    const double theta = 2.0 * std::numbers::pi * o.turns / steps;  // angle between neighbouring keys
    const double riseStep = o.rise / steps;
    // The cubic Bezier handle 4/3 tan(theta/4) r, times 3 for the Hermite tangent. Its direction
    // (catmullRom, P_{k+1} - P_{k-1}) has the horizontal part 2 r sin(theta) and the vertical
    // 2 riseStep: lambda is set so that the horizontal part is the circle's.
    const double horizontal = 4.0 * o.radius * std::tan(theta / 4.0);
    const double chordH = 2.0 * o.radius * std::sin(theta), chordV = 2.0 * riseStep;
    const double lambda = chordH > 0.0 ? horizontal * std::hypot(chordH, chordV) / chordH : horizontal;
    // Constant speed: every key the same velocity, the helix's length over the duration (the
    // total duration then rescales it to the baked arc length exactly).
    const double length = std::hypot(o.radius * theta, riseStep) * steps;
    OrbitPath out;
    out.keys.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
        const double a = theta * static_cast<double>(k);
        campath::Keyframe key;
        key.position = o.centre + glm::dvec3(o.radius * std::sin(a), o.height + riseStep * static_cast<double>(k),
                                             o.radius * std::cos(a));
        key.lookAt = o.centre;
        key.velocity = length / o.duration;
        key.tangentLength = lambda;
        key.fov = o.fov;
        out.keys.push_back(key);
    }
    out.settings = base;
    out.settings.tangentMode = campath::TangentMode::CatmullRom;
    out.settings.tension = 0.0;
    out.settings.viewInterpolation = campath::ViewInterpolation::LookAt;
    out.settings.closed = o.closed;
    // An open orbit's end keys: the neighbour's tangent mirrored about the end chord is the
    // circle's tangent there (the chord would be half a key angle off). Set for closed orbits
    // too, so opening the loop later keeps the ends on the circle.
    out.settings.endTangents = campath::EndTangents::Reflected;
    out.settings.duration = o.duration;
    return out;
}

std::optional<Diagnostic> applyOrbit(EditorState& s, const OrbitSpec& spec) {
    if (auto error = checkOrbit(spec)) {
        s.statusMessage = "orbit not made: " + error->text();
        return error;
    }
    OrbitPath orbit = makeOrbit(spec, s.document.settings);
    replaceKeyframes(s, std::move(orbit.keys), orbit.settings, "new orbit");
    s.statusMessage = "new orbit: " + std::to_string(spec.keyCount) + " keys, radius " + number(spec.radius) +
                      " around (" + number(spec.centre.x) + ", " + number(spec.centre.y) + ", " + number(spec.centre.z) + ")";
    return std::nullopt;
}

std::optional<glm::dvec3> pointUnderViewCentre(const EditorState& s) {
    const glm::dvec3 forward = cameraForward(s.camera);
    const std::optional<double> t = castSceneRay(s, s.camera.position, forward);
    if (!t) return std::nullopt;
    return s.camera.position + *t * forward;
}

std::optional<Diagnostic> lookAtOnePoint(EditorState& s, const glm::dvec3& point) {
    if (!finitePoint(point)) {
        auto error = invalid("lookAt", "the point must be finite, each coordinate within +-1e9");
        s.statusMessage = "look at one point: " + error.text();
        return error;
    }
    const std::vector<std::size_t> targets = selectionTargets(s);
    if (targets.empty()) {
        auto error = invalid("keyframes", "no key to set (add keys first)");
        s.statusMessage = "look at one point: " + error.text();
        return error;
    }
    std::vector<campath::Keyframe> keys;
    keys.reserve(targets.size());
    for (std::size_t i : targets) {
        campath::Keyframe k = s.document.keyframes[i];
        k.lookAt = point;
        keys.push_back(k);
    }
    setKeyframes(s, targets, keys);
    s.statusMessage = std::to_string(targets.size()) + (targets.size() == 1 ? " key looks" : " keys look") + " at (" +
                      number(point.x) + ", " + number(point.y) + ", " + number(point.z) + ")";
    return std::nullopt;
}

}  // namespace app

#include "campath/document_validation.h"

#include "campath/bake_budget.h"

#include <cmath>
#include <string>

namespace campath {
namespace {

using Code = Diagnostic::Code;
constexpr Diagnostic::Severity kError = Diagnostic::Severity::Error;

// An error about `field` of the document's settings (or root).
void error(Diagnostics& out, const char* field, std::string message) {
    out.push_back(Diagnostic::atField(kError, Code::OutOfRange, field, std::move(message)));
}

// An error about `field` of keyframe i: NotFinite when the message says so, else OutOfRange.
void keyError(Diagnostics& out, std::size_t i, const char* field, std::string message) {
    const Code code = message == "must be finite" ? Code::NotFinite : Code::OutOfRange;
    out.push_back(Diagnostic::atKeyframe(kError, code, i, field, std::move(message)));
}

bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool inRange3(const glm::dvec3& v) {
    return std::abs(v.x) <= kMaxCoordinate && std::abs(v.y) <= kMaxCoordinate && std::abs(v.z) <= kMaxCoordinate;
}

}  // namespace

Diagnostics validateDocument(const Document& document) {
    Diagnostics out;
    const PathSettings& s = document.settings;
    if (!std::isfinite(s.easeFraction) || s.easeFraction < 0.0 || s.easeFraction > 0.5)
        error(out, "settings.easeFraction", "must be in [0, 0.5]");
    if (s.arcLengthSamples < 1 || s.arcLengthSamples > kMaxArcLengthSamples)
        error(out, "settings.arcLengthSamples", "must be an integer in [1, " + std::to_string(kMaxArcLengthSamples) + "]");
    else if (const auto overBudget = checkBakeBudget(s, document.keyframes.size() > 1 ? document.keyframes.size() - 1 : 0))
        out.push_back(*overBudget);
    if (!std::isfinite(s.midpointTolerance) || !(s.midpointTolerance > 0.0) || s.midpointTolerance > kMaxMidpointTolerance)
        error(out, "settings.midpointTolerance", "must be in (0, 1e9]");
    if (!std::isfinite(s.varianceTolerance) || !(s.varianceTolerance > 0.0) || s.varianceTolerance > kMaxVarianceTolerance)
        error(out, "settings.varianceTolerance", "must be in (0, 1e18]");
    if (!std::isfinite(s.tension) || s.tension < -1.0 || s.tension > 1.0)
        error(out, "settings.tension", "must be in [-1, 1]");
    if (s.duration) {
        if (!std::isfinite(*s.duration)) error(out, "settings.duration", "must be finite");
        else if (!(*s.duration > 0.0)) error(out, "settings.duration", "must be > 0");
        else if (*s.duration > kMaxDuration) error(out, "settings.duration", "must be <= 1e12");
    }
    const auto& keys = document.keyframes.keys();
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const Keyframe& k = keys[i];
        if (!finite3(k.position)) keyError(out, i, "position", "must be finite");
        else if (!inRange3(k.position)) keyError(out, i, "position", "coordinates must be within +-1e9");
        if (!finite3(k.lookAt)) keyError(out, i, "lookAt", "must be finite");
        else if (!inRange3(k.lookAt)) keyError(out, i, "lookAt", "coordinates must be within +-1e9");
        if (!std::isfinite(k.velocity)) keyError(out, i, "velocity", "must be finite");
        else if (k.velocity < 0.0) keyError(out, i, "velocity", "must be >= 0");
        else if (k.velocity > kMaxVelocity) keyError(out, i, "velocity", "must be <= 1e9");
        if (!std::isfinite(k.tangentLength)) keyError(out, i, "tangentLength", "must be finite");
        else if (k.tangentLength < 0.0) keyError(out, i, "tangentLength", "must be >= 0");
        else if (k.tangentLength > kMaxTangentLength) keyError(out, i, "tangentLength", "must be <= 1e9");
        if (!std::isfinite(k.fov) || k.fov <= 0.0 || k.fov >= 180.0)
            keyError(out, i, "fov", "must be in (0, 180) degrees");
        if (!std::isfinite(k.roll)) keyError(out, i, "roll", "must be finite");
        else if (std::abs(k.roll) > kMaxRollDegrees) keyError(out, i, "roll", "must be within +-1e6 degrees");
        if (k.duration) {
            if (!std::isfinite(*k.duration)) keyError(out, i, "duration", "must be finite");
            else if (!(*k.duration > 0.0)) keyError(out, i, "duration", "must be > 0");
            else if (*k.duration > kMaxDuration) keyError(out, i, "duration", "must be <= 1e12");
        }
        if (!std::isfinite(k.hold)) keyError(out, i, "hold", "must be finite");
        else if (k.hold < 0.0) keyError(out, i, "hold", "must be >= 0");
        else if (k.hold > kMaxDuration) keyError(out, i, "hold", "must be <= 1e12");
    }
    return out;
}

}  // namespace campath

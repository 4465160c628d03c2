#include "campath/export/nerfstudio_import.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "campath/keyframe.h"

namespace campath {
namespace {

using Code = Diagnostic::Code;
using nlohmann::json;

Diagnostic error(Code code, std::string field, std::string message) {
    return Diagnostic::atField(Diagnostic::Severity::Error, code, std::move(field), std::move(message));
}

const char* typeName(const json& j) { return j.type_name(); }

// j[key] as a finite number into out; a missing key is an error only when `required`.
bool readNumber(const json& object, const char* key, const std::string& field, bool required, double& out,
                Diagnostics& d) {
    const auto it = object.find(key);
    if (it == object.end() || (!required && it->is_null())) {
        if (required) d.push_back(error(Code::Missing, field, "missing"));
        return false;
    }
    if (!it->is_number()) {
        d.push_back(error(Code::WrongType, field, std::string("must be a number, not ") + typeName(*it)));
        return false;
    }
    out = it->get<double>();
    if (!std::isfinite(out)) {
        d.push_back(error(Code::NotFinite, field, "must be finite"));
        return false;
    }
    return true;
}

// j[key]: 16 finite numbers, a rigid camera-to-world transform, into pose.
bool readMatrix(const json& object, const char* key, const std::string& field, PoseSample& pose, Diagnostics& d) {
    const auto it = object.find(key);
    if (it == object.end()) {
        d.push_back(error(Code::Missing, field, "missing (16 numbers, row by row)"));
        return false;
    }
    if (!it->is_array() || it->size() != 16) {
        d.push_back(error(Code::WrongType, field, "expected 16 numbers"));
        return false;
    }
    double m[16];
    for (std::size_t i = 0; i < 16; ++i) {
        const json& v = (*it)[i];
        if (!v.is_number()) {
            d.push_back(error(Code::WrongType, field, "expected 16 numbers"));
            return false;
        }
        m[i] = v.get<double>();
        if (!std::isfinite(m[i])) {
            d.push_back(error(Code::NotFinite, field, "must be finite"));
            return false;
        }
    }
    if (!poseFromRowMajor(m, pose)) {
        d.push_back(error(Code::Invalid, field, "not a rigid transform"));
        return false;
    }
    if (std::max({std::abs(pose.position.x), std::abs(pose.position.y), std::abs(pose.position.z)}) > kMaxCoordinate) {
        d.push_back(error(Code::OutOfRange, field, "translation must be within +-1e9"));
        return false;
    }
    return true;
}

}  // namespace

bool poseFromRowMajor(const double m[16], PoseSample& out) {
    const glm::dvec3 right(m[0], m[4], m[8]), up(m[1], m[5], m[9]), back(m[2], m[6], m[10]);
    constexpr double eps = 1e-6;
    const auto unit = [&](const glm::dvec3& v) { return std::abs(glm::length(v) - 1.0) <= eps; };
    if (!unit(right) || !unit(up) || !unit(back)) return false;
    if (std::abs(glm::dot(right, up)) > eps || std::abs(glm::dot(right, back)) > eps || std::abs(glm::dot(up, back)) > eps)
        return false;
    if (glm::dot(glm::cross(right, up), back) < 0.0) return false;  // a mirror
    if (std::abs(m[12]) > eps || std::abs(m[13]) > eps || std::abs(m[14]) > eps || std::abs(m[15] - 1.0) > eps)
        return false;
    out.position = glm::dvec3(m[3], m[7], m[11]);
    out.forward = glm::normalize(-back);
    out.up = glm::normalize(up - glm::dot(up, out.forward) * out.forward);
    return true;
}

Diagnostics readNerfstudioKeyframes(const json& root, Document& out) {
    Diagnostics d;
    const json& keys = root.at("keyframes");
    if (keys.size() > kMaxNerfstudioKeyframes) {
        d.push_back(error(Code::TooMany, "keyframes",
                          "has " + std::to_string(keys.size()) + " entries; at most " +
                              std::to_string(kMaxNerfstudioKeyframes) + " are imported"));
        return d;
    }
    double defaultTransition = 0.5;  // the viewer's own fallback when the key is absent
    readNumber(root, "default_transition_sec", "default_transition_sec", false, defaultTransition, d);
    bool cycle = false;
    if (const auto it = root.find("is_cycle"); it != root.end() && !it->is_null()) {
        if (!it->is_boolean()) d.push_back(error(Code::WrongType, "is_cycle", "must be true or false"));
        else cycle = it->get<bool>();
    }
    double tension = 0.0;
    if (readNumber(root, "smoothness_value", "smoothness_value", false, tension, d) && !(tension >= -1.0 && tension <= 1.0))
        d.push_back(error(Code::OutOfRange, "smoothness_value", "must be in [-1, 1]"));
    if (hasErrors(d)) return d;

    const std::size_t n = keys.size();
    std::vector<PoseSample> poses(n);
    std::vector<double> transition(n, defaultTransition);  // into key i (key 0: the closing segment)
    for (std::size_t i = 0; i < n && !hasErrors(d); ++i) {
        const json& k = keys[i];
        const std::string at = "keyframes[" + std::to_string(i) + "]";
        if (!k.is_object()) {
            d.push_back(error(Code::WrongType, at, std::string("must be an object, not ") + typeName(k)));
            break;
        }
        if (!readMatrix(k, "matrix", at + ".matrix", poses[i], d)) break;
        if (readNumber(k, "fov", at + ".fov", true, poses[i].fov, d) && !(poses[i].fov > 0.0 && poses[i].fov < 180.0))
            d.push_back(error(Code::OutOfRange, at + ".fov", "must be in (0, 180) degrees"));
        bool override = false;
        if (const auto it = k.find("override_transition_enabled"); it != k.end() && !it->is_null()) {
            if (!it->is_boolean()) d.push_back(error(Code::WrongType, at + ".override_transition_enabled", "must be true or false"));
            else override = it->get<bool>();
        }
        double sec = 0.0;
        if (readNumber(k, "override_transition_sec", at + ".override_transition_sec", false, sec, d) && override)
            transition[i] = sec;
    }
    if (hasErrors(d)) return d;
    // Only the transitions that form a segment count.
    for (std::size_t i = 0; i < n; ++i) {
        if (i == 0 && !(cycle && n >= 2)) continue;
        if (!(transition[i] > 0.0 && transition[i] <= kMaxDuration)) {
            d.push_back(error(Code::OutOfRange, "keyframes[" + std::to_string(i) + "].override_transition_sec",
                              "the transition into this key must be in (0, 1e12] seconds"));
            return d;
        }
    }

    std::vector<Keyframe> out_keys(n);
    double previousRoll = 0.0;
    // Neighbours as catmullRom reads them: clamped at an open path's ends, wrapped on a cycle.
    const auto previousIndex = [&](std::size_t i) { return cycle ? (i + n - 1) % n : (i == 0 ? 0 : i - 1); };
    const auto nextIndex = [&](std::size_t i) { return cycle ? (i + 1) % n : std::min(i + 1, n - 1); };
    for (std::size_t i = 0; i < n; ++i) {
        Keyframe& key = out_keys[i];
        key.position = poses[i].position;
        key.lookAt = poses[i].position + poses[i].forward;
        key.fov = poses[i].fov;
        key.roll = unwrapDegrees(rollFromUp(poses[i].forward, poses[i].up), previousRoll);
        previousRoll = key.roll;
        const glm::dvec3 prev = poses[previousIndex(i)].position, next = poses[nextIndex(i)].position;
        key.tangentLength = std::min(0.5 * glm::length(next - prev), kMaxTangentLength);
        const bool hasNext = cycle ? n >= 2 : i + 1 < n;
        if (hasNext) {
            const std::size_t j = (i + 1) % n;
            const double dt = transition[j];
            const double len = glm::length(poses[j].position - poses[i].position);
            key.velocity = std::min(len / dt, kMaxVelocity);
            // A segment of length 0 takes no time: the camera waits at the key instead.
            if (len > 1e-12 * (1.0 + glm::length(poses[i].position))) key.duration = dt;
            else key.hold = dt;
        } else if (i > 0) {
            key.velocity = out_keys[i - 1].velocity;
        }
    }
    out = Document{};
    out.settings.tangentMode = TangentMode::CatmullRom;
    out.settings.tension = tension;
    out.settings.closed = cycle;
    out.keyframes = KeyframeList(std::move(out_keys));
    // Each key keeps the matrix's up even where the path went up and over, and the viewer's
    // times where our speed ramps can meet them.
    std::vector<glm::dvec3> ups(n);
    for (std::size_t i = 0; i < n; ++i) ups[i] = poses[i].up;
    alignRolls(out, ups);
    Diagnostics released = releaseInfeasiblePins(out, "keyframes");
    d.insert(d.end(), released.begin(), released.end());
    return d;
}

Diagnostics readNerfstudioFrames(const json& root, std::vector<PoseSample>& out) {
    Diagnostics d;
    const auto it = root.find("camera_path");
    if (it == root.end()) {
        d.push_back(error(Code::Missing, "camera_path", "missing (neither keyframes[] nor camera_path[] to import)"));
        return d;
    }
    if (!it->is_array()) {
        d.push_back(error(Code::WrongType, "camera_path", std::string("must be an array, not ") + typeName(*it)));
        return d;
    }
    if (it->empty()) {
        d.push_back(error(Code::Missing, "camera_path", "is empty: no camera poses to import"));
        return d;
    }
    if (it->size() > kMaxImportSamples) {
        d.push_back(error(Code::TooMany, "camera_path",
                          "has " + std::to_string(it->size()) + " frames; at most " + std::to_string(kMaxImportSamples) +
                              " are imported"));
        return d;
    }
    double seconds = 0.0;
    if (!readNumber(root, "seconds", "seconds", true, seconds, d)) return d;
    if (!(seconds > 0.0 && seconds <= kMaxDuration)) {
        d.push_back(error(Code::OutOfRange, "seconds", "must be in (0, 1e12]"));
        return d;
    }
    const std::size_t n = it->size();
    out.assign(n, PoseSample{});
    for (std::size_t i = 0; i < n; ++i) {
        const json& f = (*it)[i];
        const std::string at = "camera_path[" + std::to_string(i) + "]";
        if (!f.is_object()) {
            d.push_back(error(Code::WrongType, at, std::string("must be an object, not ") + typeName(f)));
            return d;
        }
        if (!readMatrix(f, "camera_to_world", at + ".camera_to_world", out[i], d)) return d;
        if (readNumber(f, "fov", at + ".fov", true, out[i].fov, d) && !(out[i].fov > 0.0 && out[i].fov < 180.0))
            d.push_back(error(Code::OutOfRange, at + ".fov", "must be in (0, 180) degrees"));
        if (hasErrors(d)) return d;
        // The viewer's writer: frame i of N at i / N of the duration (render.py plays N / seconds fps).
        out[i].time = static_cast<double>(i) * seconds / static_cast<double>(n);
    }
    return d;
}

}  // namespace campath

#include "model/keyframe_field.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "model/document_edits.h"

namespace app {
namespace {

struct FieldRange {
    double lo, hi;
    const char* unit;  // appended to a clamped value in messages
};

FieldRange rangeOf(KeyField field) {
    switch (field) {
    case KeyField::Position:
    case KeyField::LookAt: return {-1e5, 1e5, ""};
    case KeyField::Velocity: return {0.0, 1e4, " u/s"};
    case KeyField::TangentLength: return {0.0, 1e4, ""};
    case KeyField::Fov: return {1.0, 179.0, " deg"};
    case KeyField::Roll: return {-3600.0, 3600.0, " deg"};
    }
    return {0.0, 0.0, ""};
}

double* fieldIn(campath::Keyframe& k, KeyField field) {
    switch (field) {
    case KeyField::Position: return &k.position.x;
    case KeyField::LookAt: return &k.lookAt.x;
    case KeyField::Velocity: return &k.velocity;
    case KeyField::TangentLength: return &k.tangentLength;
    case KeyField::Fov: return &k.fov;
    case KeyField::Roll: return &k.roll;
    }
    return nullptr;
}

}  // namespace

int keyFieldSize(KeyField field) { return field == KeyField::Position || field == KeyField::LookAt ? 3 : 1; }

const char* keyFieldName(KeyField field) {
    switch (field) {
    case KeyField::Position: return "position";
    case KeyField::LookAt: return "look at";
    case KeyField::Velocity: return "velocity";
    case KeyField::TangentLength: return "tangent length";
    case KeyField::Fov: return "fov";
    case KeyField::Roll: return "roll";
    }
    return "?";
}

void readKeyField(const campath::Keyframe& key, KeyField field, double* values) {
    campath::Keyframe k = key;
    const double* v = fieldIn(k, field);
    for (int i = 0; i < keyFieldSize(field); ++i) values[i] = v[i];
}

double clampKeyFieldValue(KeyField field, double value) {
    const FieldRange range = rangeOf(field);
    return std::clamp(value, range.lo, range.hi);
}

std::string applyKeyField(EditorState& s, std::size_t key, KeyField field, const double* values) {
    if (key >= s.document.keyframes.size()) return "";
    const int n = keyFieldSize(field);
    for (int i = 0; i < n; ++i)
        if (std::isnan(values[i])) return std::string(keyFieldName(field)) + " of key " + std::to_string(key + 1) +
                                          ": not a number, unchanged";
    const FieldRange range = rangeOf(field);
    campath::Keyframe k = s.document.keyframes[key];
    double* target = fieldIn(k, field);
    bool clamped = false;
    double clampedTo = 0.0;
    for (int i = 0; i < n; ++i) {
        target[i] = std::clamp(values[i], range.lo, range.hi);
        if (target[i] != values[i]) clamped = true, clampedTo = target[i];
    }
    if (k == s.document.keyframes[key]) return "";
    setKeyframe(s, key, k);
    char text[160];
    const int used = n == 1 ? std::snprintf(text, sizeof text, "%s of key %zu set to %g", keyFieldName(field), key + 1, target[0])
                            : std::snprintf(text, sizeof text, "%s of key %zu set to (%g, %g, %g)", keyFieldName(field),
                                            key + 1, target[0], target[1], target[2]);
    std::string message(text, static_cast<std::size_t>(std::clamp(used, 0, static_cast<int>(sizeof text) - 1)));
    if (clamped) {
        std::snprintf(text, sizeof text, " (clamped to %g%s)", clampedTo, range.unit);
        message += text;
    }
    return message;
}

}  // namespace app

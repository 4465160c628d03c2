#include "model/transform_edits.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "model/document_edits.h"

namespace app {
namespace {

using campath::Diagnostic;

Diagnostic invalid(Diagnostic::Code code, std::string field, std::string message) {
    return Diagnostic::atField(Diagnostic::Severity::Error, code, "transform." + field,
                               "transform." + field + ": " + message);
}

bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

double snapTo(double value, double step) {
    if (!(step > 0.0) || !std::isfinite(step)) return value;
    return std::round(value / step) * step;
}

}  // namespace

std::optional<Diagnostic> checkTransform(const KeyTransform& t) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(t.offset[i]))
            return invalid(Diagnostic::Code::NotFinite, "offset[" + std::to_string(i) + "]", "must be a finite number");
    if (!finite3(t.axis)) return invalid(Diagnostic::Code::NotFinite, "axis", "must be finite");
    if (!std::isfinite(t.angleDegrees)) return invalid(Diagnostic::Code::NotFinite, "angle", "must be a finite number");
    if (!std::isfinite(t.scale)) return invalid(Diagnostic::Code::NotFinite, "scale", "must be a finite number");
    if (t.scale < 1.0 / kMaxTransformScale || t.scale > kMaxTransformScale)
        return invalid(Diagnostic::Code::OutOfRange, "scale", "must be in [1e-6, 1e6]");
    if (t.angleDegrees != 0.0 && !(glm::length(t.axis) > 1e-12))
        return invalid(Diagnostic::Code::Invalid, "axis", "must not be zero when the angle is not 0");
    return std::nullopt;
}

glm::dvec3 transformPoint(const KeyTransform& t, const glm::dvec3& pivot, const glm::dvec3& p) {
    glm::dvec3 d = (p - pivot) * t.scale;
    if (t.angleDegrees != 0.0) {
        const glm::dquat q = glm::angleAxis(glm::radians(t.angleDegrees), glm::normalize(t.axis));
        d = q * d;
    }
    return pivot + d + t.offset;
}

campath::Keyframe transformKey(const campath::Keyframe& key, const KeyTransform& t, const glm::dvec3& pivot,
                               bool keepLookAt) {
    campath::Keyframe k = key;
    k.position = transformPoint(t, pivot, key.position);
    if (!keepLookAt) k.lookAt = transformPoint(t, pivot, key.lookAt);
    k.tangentLength = std::min(key.tangentLength * t.scale, campath::kMaxTangentLength);
    return k;
}

glm::dvec3 selectionCentre(const campath::KeyframeList& keys, std::span<const std::size_t> indices) {
    glm::dvec3 sum(0.0);
    std::size_t n = 0;
    for (std::size_t i : indices) {
        if (i >= keys.size()) continue;
        sum += keys[i].position;
        ++n;
    }
    return n == 0 ? glm::dvec3(0.0) : sum / static_cast<double>(n);
}

glm::dvec3 pivotPosition(const campath::KeyframeList& keys, std::span<const std::size_t> indices,
                         TransformPivot pivot, const glm::dvec3& point) {
    switch (pivot) {
        case TransformPivot::Point: return point;
        case TransformPivot::CurrentKey:
            if (keys.current() < keys.size()) return keys[keys.current()].position;
            break;
        case TransformPivot::SelectionCentre: break;
    }
    return selectionCentre(keys, indices);
}

KeyTransform snapTransform(const KeyTransform& t, const SnapSteps& steps) {
    KeyTransform s = t;
    for (int i = 0; i < 3; ++i) s.offset[i] = snapTo(t.offset[i], steps.translate);
    s.angleDegrees = snapTo(t.angleDegrees, steps.rotateDegrees);
    if (steps.scale > 0.0 && std::isfinite(steps.scale)) s.scale = std::max(steps.scale, snapTo(t.scale, steps.scale));
    return s;
}

bool beginTransformDrag(EditorState& s, bool lookAtOnly) {
    TransformTool& tool = s.transform;
    if (tool.dragging) endTransformDrag(s);
    const campath::KeyframeList& keys = s.document.keyframes;
    if (keys.empty()) return false;
    if (lookAtOnly) {
        if (keys.current() >= keys.size()) return false;
        tool.dragKeys = {keys.current()};
        tool.dragPivot = keys[keys.current()].lookAt;
    } else {
        tool.dragKeys = selectionTargets(s);
        if (tool.dragKeys.empty()) return false;
        tool.dragPivot = pivotPosition(keys, tool.dragKeys, tool.pivot, tool.pivotPoint);
    }
    tool.dragLookAt = lookAtOnly;
    tool.dragging = true;
    beginWidgetEdit(s);
    return true;
}

void dragTransform(EditorState& s, const KeyTransform& total) {
    TransformTool& tool = s.transform;
    if (!tool.dragging || !s.editBefore || checkTransform(total)) return;
    const campath::KeyframeList& start = s.editBefore->keyframes;
    std::vector<std::size_t> indices;
    std::vector<campath::Keyframe> moved;
    indices.reserve(tool.dragKeys.size());
    moved.reserve(tool.dragKeys.size());
    for (std::size_t i : tool.dragKeys) {
        if (i >= start.size() || i >= s.document.keyframes.size()) continue;
        campath::Keyframe k = start[i];
        if (tool.dragLookAt) {
            k.lookAt = transformPoint(total, tool.dragPivot, k.lookAt);
        } else {
            k = transformKey(k, total, tool.dragPivot, tool.keepLookAt);
        }
        indices.push_back(i);
        moved.push_back(k);
    }
    if (!indices.empty()) setKeyframes(s, indices, moved);
}

void endTransformDrag(EditorState& s) {
    TransformTool& tool = s.transform;
    if (!tool.dragging) return;
    tool.dragging = false;
    tool.dragLookAt = false;
    tool.dragKeys.clear();
    endWidgetEdit(s);
}

std::optional<campath::Diagnostic> applyTransform(EditorState& s, const KeyTransform& t) {
    if (auto problem = checkTransform(t)) return problem;
    const std::vector<std::size_t> targets = selectionTargets(s);
    if (targets.empty()) return std::nullopt;
    const campath::KeyframeList& keys = s.document.keyframes;
    const glm::dvec3 pivot = pivotPosition(keys, targets, s.transform.pivot, s.transform.pivotPoint);
    std::vector<campath::Keyframe> moved;
    moved.reserve(targets.size());
    for (std::size_t i : targets) moved.push_back(transformKey(keys[i], t, pivot, s.transform.keepLookAt));
    setKeyframes(s, targets, moved);
    return std::nullopt;
}

}  // namespace app

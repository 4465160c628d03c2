#pragma once
#include <cstddef>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace app {

// What the viewport's gizmo does when dragged (W/E/R, or Blender's G/R/S).
enum class GizmoMode { Translate, Rotate, Scale };

// The point rotate and scale act about.
enum class TransformPivot {
    SelectionCentre,  // the mean of the selected keys' positions
    CurrentKey,       // the current key's position
    Point,            // TransformTool::pivotPoint (the 3D cursor: typed, or a picked scene point)
};

// A move of keys about a pivot c: p -> c + scale * R(axis, angleDegrees) * (p - c) + offset.
// The identity by default.
struct KeyTransform {
    // Translation (scene units), applied last.
    glm::dvec3 offset{0.0};
    // Rotation axis (any length > 0; only its direction counts) and angle (degrees, right-hand
    // rule about the axis, any finite value).
    glm::dvec3 axis{0.0, 1.0, 0.0};
    double angleDegrees = 0.0;
    // Uniform scale factor, in (0, kMaxTransformScale].
    double scale = 1.0;
};

// Largest accepted uniform scale factor (and 1 / smallest).
inline constexpr double kMaxTransformScale = 1e6;

// Ctrl while dragging: the steps the gizmo's values snap to.
struct SnapSteps {
    double translate = 1.0;       // grid step of each offset component (scene units, > 0)
    double rotateDegrees = 15.0;  // angle step (degrees, > 0)
    double scale = 0.1;           // scale factor step (> 0; the snapped factor is at least one step)
};

// The transform tool's settings and the gizmo or glyph drag in progress (model/transform_edits.h).
struct TransformTool {
    // The viewport shows the gizmo (View > Gizmo).
    bool visible = true;
    GizmoMode mode = GizmoMode::Translate;
    TransformPivot pivot = TransformPivot::SelectionCentre;
    // Pivot for TransformPivot::Point (scene units).
    glm::dvec3 pivotPoint{0.0};
    // Only positions move; the keys keep looking at the same points.
    bool keepLookAt = false;
    SnapSteps snap;

    // --- the drag in progress (beginTransformDrag .. endTransformDrag)
    bool dragging = false;
    // The keys it moves (ascending) and the pivot, both fixed at its start.
    std::vector<std::size_t> dragKeys;
    glm::dvec3 dragPivot{0.0};
    // Dragging the current key's look-at handle (only its lookAt moves) instead of the keys.
    bool dragLookAt = false;
    // Viewport: the gizmo was hovered or in use in the last frame (clicks do not select or orbit).
    bool gizmoHot = false;
    // Viewport: the gizmo's matrix (ImGuizmo's), at the pivot between drags, moved by the drag.
    glm::mat4 gizmoMatrix{1.0f};
    // Viewport: the drag is of a key's glyph or look-at handle (in the view plane), not the gizmo.
    bool glyphDrag = false;
    // Viewport: the glyph drag's start (the grabbed point, scene units) and its view plane normal.
    glm::dvec3 grabPoint{0.0};
    glm::dvec3 grabNormal{0.0, 0.0, 1.0};
};

}  // namespace app

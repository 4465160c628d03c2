#include "ui/panels/viewport_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <glad/gl.h>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <imgui.h>
#include <ImGuizmo.h>

#include "model/document_edits.h"
#include "model/label_thinning.h"
#include "model/point_pick.h"
#include "model/screen_projection.h"
#include "model/user_scene.h"
#include "model/transform_edits.h"
#include "model/view_navigation.h"
#include "gfx/path_renderer.h"

namespace app {
namespace {

constexpr double kLookDegreesPerPixel = 0.15;
constexpr double kShiftSpeedFactor = 4.0;
constexpr float kPickRadius = 14.0f;
constexpr float kHandleRadius = 6.0f;
// At most one key number per cell of this many pixels (the nearest key wins, as map labels):
// dense paths stay readable, and software GL pays for every glyph quad.
constexpr float kLabelCellWidth = 40.0f;
constexpr float kLabelCellHeight = 20.0f;

// Screen position (window pixels) of world point p, or false when behind the eye.
bool project(const ViewportFrame& v, const glm::dvec3& p, ImVec2& out) {
    const glm::vec4 c = v.viewProjection * glm::vec4(glm::vec3(p), 1.0f);
    if (c.w <= 1e-4f) return false;
    const float x = c.x / c.w, y = c.y / c.w;
    out = ImVec2(v.origin.x + (x * 0.5f + 0.5f) * v.size.x, v.origin.y + (0.5f - y * 0.5f) * v.size.y);
    return true;
}

// World-space ray through window pixel `mouse` (model/screen_projection.h).
glm::dvec3 pixelRay(const ViewportFrame& v, ImVec2 mouse) { return app::pixelRay(v, glm::dvec2(mouse.x, mouse.y)); }

float distance2(ImVec2 a, ImVec2 b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }

// Parameter s of the point on line P + s*d (d unit) closest to the ray o + t*r (r unit).
double closestOnLine(const glm::dvec3& p, const glm::dvec3& d, const glm::dvec3& o, const glm::dvec3& r) {
    const glm::dvec3 w = p - o;
    const double b = glm::dot(d, r), dd = glm::dot(d, w), e = glm::dot(r, w);
    const double denom = 1.0 - b * b;
    if (denom < 1e-9) return 0.0;
    return (b * e - dd) / denom;
}

void handleKeyboardFlight(EditorState& s, double seconds) {
    const ImGuiIO& io = ImGui::GetIO();
    // Letters fly only when the viewport has the mouse or the focus, never while a text field or
    // a menu has the keyboard.
    if (!s.viewport.hasKeyboard || io.WantTextInput || io.KeyCtrl || io.KeySuper || io.KeyAlt ||
        ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId))
        return;
    glm::dvec3 move(0.0);
    if (ImGui::IsKeyDown(ImGuiKey_W)) move.z += 1;
    if (ImGui::IsKeyDown(ImGuiKey_S)) move.z -= 1;
    if (ImGui::IsKeyDown(ImGuiKey_D)) move.x += 1;
    if (ImGui::IsKeyDown(ImGuiKey_A)) move.x -= 1;
    if (ImGui::IsKeyDown(ImGuiKey_E)) move.y += 1;
    if (ImGui::IsKeyDown(ImGuiKey_Q)) move.y -= 1;
    if (move == glm::dvec3(0.0)) return;
    if (s.view.lookThroughPathCamera) {  // the path camera is not flown by hand: say how to get back
        s.statusMessage = "looking through the path camera: press V (or untick \"Look through path camera\") to fly";
        return;
    }
    // Long frames (a loaded machine) still move, but never jump more than 0.1 s at once.
    const double dt = std::min(seconds, 0.1) * (io.KeyShift ? kShiftSpeedFactor : 1.0);
    flyCamera(s.camera, move, dt);
}

// Start dragging a tangent handle end under the mouse; true when one was hit.
bool pickTangentHandle(EditorState& s, ImVec2 mouse) {
    const campath::KeyframeList& keys = s.document.keyframes;
    if (!s.view.tangentHandles || keys.empty() || keys.current() >= s.path.keyframeCount()) return false;
    const std::size_t k = keys.current();
    const glm::dvec3 t = s.path.keyTangent(k) / 3.0;
    if (glm::length(t) < 1e-9) return false;
    for (double sign : {1.0, -1.0}) {
        ImVec2 sp;
        if (project(s.viewport, keys[k].position + sign * t, sp) && distance2(sp, mouse) <= 4.0f * kHandleRadius * kHandleRadius) {
            s.handleDrag = {true, k, sign};
            beginWidgetEdit(s);
            return true;
        }
    }
    return false;
}

void dragTangentHandle(EditorState& s, ImVec2 mouse) {
    const campath::KeyframeList& keys = s.document.keyframes;
    const std::size_t k = s.handleDrag.key;
    if (k >= keys.size() || k >= s.path.keyframeCount()) return;
    const glm::dvec3 t = s.path.keyTangent(k);
    if (glm::length(t) < 1e-9) return;
    const glm::dvec3 d = glm::normalize(t) * s.handleDrag.sign;
    const double along = closestOnLine(keys[k].position, d, s.viewport.eye, pixelRay(s.viewport, mouse));
    campath::Keyframe key = keys[k];
    key.tangentLength = std::clamp(3.0 * along, 0.0, 1e4);
    setKeyframe(s, k, key);
}

// Select the glyph nearest to the mouse, within kPickRadius pixels (Shift extends, Ctrl toggles).
// False when there is none.
bool pickKeyframe(EditorState& s, ImVec2 mouse) {
    const campath::KeyframeList& keys = s.document.keyframes;
    std::size_t best = campath::KeyframeList::npos;
    float bestDistance = kPickRadius * kPickRadius;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        ImVec2 sp;
        if (!project(s.viewport, keys[i].position, sp)) continue;
        const float d = distance2(sp, mouse);
        if (d <= bestDistance) {
            best = i;
            bestDistance = d;
        }
    }
    if (best == campath::KeyframeList::npos) return false;
    const ImGuiIO& io = ImGui::GetIO();
    clickKeyframe(s, best, io.KeyCtrl ? SelectClick::Toggle : io.KeyShift ? SelectClick::Extend : SelectClick::Replace);
    return true;
}

// Box select: the keys whose glyphs project into the rectangle between the drag's start and `mouse`.
void finishViewportBox(EditorState& s, ImVec2 mouse) {
    ViewportBox& box = s.viewportBox;
    box.active = false;
    const float x0 = std::min(box.x0, mouse.x), x1 = std::max(box.x0, mouse.x);
    const float y0 = std::min(box.y0, mouse.y), y1 = std::max(box.y0, mouse.y);
    if (x1 - x0 < 3.0f && y1 - y0 < 3.0f) return;  // a click on empty space
    const campath::KeyframeList& keys = s.document.keyframes;
    std::vector<std::size_t> inside;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        ImVec2 sp;
        if (project(s.viewport, keys[i].position, sp) && sp.x >= x0 && sp.x <= x1 && sp.y >= y0 && sp.y <= y1)
            inside.push_back(i);
    }
    selectKeyframes(s, std::move(inside), box.add);
    s.statusMessage = std::to_string(s.selection.size()) + " keys selected";
}

// Begin dragging the current key (its glyph) or its look-at point (`lookAt`) in the view plane
// through the grabbed point (transform_edits.h: one undo step per drag).
void beginGlyphDrag(EditorState& s, bool lookAt) {
    const campath::KeyframeList& keys = s.document.keyframes;
    if (keys.current() >= keys.size() || !beginTransformDrag(s, lookAt)) return;
    TransformTool& tool = s.transform;
    tool.glyphDrag = true;
    tool.grabPoint = lookAt ? keys[keys.current()].lookAt : keys[keys.current()].position;
    tool.grabNormal = s.viewport.forward;
}

// The look-at handle of the current key under the mouse: start dragging it; true when hit.
bool pickLookAtHandle(EditorState& s, ImVec2 mouse) {
    const campath::KeyframeList& keys = s.document.keyframes;
    if (keys.current() >= keys.size()) return false;
    ImVec2 sp;
    if (!project(s.viewport, keys[keys.current()].lookAt, sp) || distance2(sp, mouse) > 4.0f * kHandleRadius * kHandleRadius)
        return false;
    beginGlyphDrag(s, true);
    return true;
}

// The glyph drag follows the mouse: the grabbed point moves to where the mouse ray meets the view
// plane through it (once the mouse has moved 3 px: a click alone changes nothing).
void dragGlyph(EditorState& s, ImVec2 mouse) {
    TransformTool& tool = s.transform;
    if (!ImGui::IsMouseDragging(ImGuiMouseButton_Left, 3.0f)) return;
    const glm::dvec3 ray = pixelRay(s.viewport, mouse);
    const double facing = glm::dot(ray, tool.grabNormal);
    if (std::abs(facing) < 1e-6) return;
    const double along = glm::dot(tool.grabPoint - s.viewport.eye, tool.grabNormal) / facing;
    if (!(along > 0.0)) return;
    KeyTransform t;
    t.offset = s.viewport.eye + ray * along - tool.grabPoint;
    dragTransform(s, t);
}

void handleMouse(EditorState& s) {
    ImGuiIO& io = ImGui::GetIO();
    const ImVec2 mouse = io.MousePos;
    const bool active = ImGui::IsItemActive();
    const bool hovered = ImGui::IsItemHovered();
    // Shift+wheel: fly speed (some systems turn Shift+wheel into a horizontal wheel).
    const float wheel = io.MouseWheel != 0.0f ? io.MouseWheel : io.KeyShift ? io.MouseWheelH : 0.0f;
    if (hovered && wheel != 0.0f && io.KeyShift) {
        scaleFlySpeed(s.camera, wheel);
        char text[64];
        std::snprintf(text, sizeof text, "fly speed %.2f units/s", s.camera.speed);
        s.statusMessage = text;
    }
    // "Pick in scene" (point_pick.h): the next left click picks a point, whatever is under it.
    // Esc cancels: here for the gizmo's pivot, else in the dialog that asked (orbit_dialog).
    if (s.pick.waiting != PickTarget::None) {
        if (s.pick.waiting == PickTarget::GizmoPivot && ImGui::IsKeyPressed(ImGuiKey_Escape)) cancelPointPick(s);
        // (the view's own button is active from this very click: not a block)
        else if (ImGui::IsWindowHovered(ImGuiHoveredFlags_AllowWhenBlockedByActiveItem) &&
                 ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
            clickPointPick(s, glm::dvec2(mouse.x, mouse.y));
            return;
        }
    }
    if (s.view.lookThroughPathCamera) return;  // the path camera is not steered by hand
    // Wheel: dolly towards the point under the cursor (Blender's habit).
    if (hovered && wheel != 0.0f && !io.KeyShift) {
        const glm::dvec3 ray = pixelRay(s.viewport, mouse);
        dollyCamera(s.camera, ray, castSceneRay(s, s.camera.position, ray), wheel);
    }

    // Orbit: middle drag or Alt + left drag, around the scene point under the cursor at the press
    // (nothing near under it: the current key's look-at point).
    // The gizmo (hovered or dragged in the last frame) takes the clicks: no orbit, no pick.
    const bool gizmo = s.transform.gizmoHot || s.transform.dragging;
    const bool orbitPress = hovered && !gizmo && (ImGui::IsMouseClicked(ImGuiMouseButton_Middle) ||
                                        (io.KeyAlt && ImGui::IsMouseClicked(ImGuiMouseButton_Left)));
    if (orbitPress) {
        const glm::dvec3 ray = pixelRay(s.viewport, mouse);
        const auto hit = castSceneRay(s, s.camera.position, ray);
        const campath::KeyframeList& keys = s.document.keyframes;
        const std::optional<glm::dvec3> lookAt =
            keys.empty() ? std::nullopt : std::optional<glm::dvec3>(keys[keys.current()].lookAt);
        s.orbit = {true, orbitPivot(s.camera.position, ray, hit, lookAt)};
        // Face the pivot without a jump of the pivot on screen: look at it from where we are.
        lookAlong(s.camera, s.orbit.pivot - s.camera.position);
    }
    if (s.orbit.active) {
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Middle) && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            s.orbit.active = false;
        } else {
            orbitCamera(s.camera, s.orbit.pivot, io.MouseDelta.x * kLookDegreesPerPixel,
                        -io.MouseDelta.y * kLookDegreesPerPixel);
        }
        return;
    }

    // Look around with the right mouse button held.
    if (active && ImGui::IsMouseDown(ImGuiMouseButton_Right))
        turnCamera(s.camera, io.MouseDelta.x * kLookDegreesPerPixel, -io.MouseDelta.y * kLookDegreesPerPixel);

    // Left: drag a tangent handle end, else pick a glyph.
    if (hovered && !gizmo && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.KeyAlt) {
        // A tangent handle end, the current key's look-at handle, a glyph (a plain click also starts
        // dragging it), else a box select on empty space (Shift adds).
        if (!pickTangentHandle(s, mouse) && !(s.view.lookAtLines && pickLookAtHandle(s, mouse))) {
            if (s.view.keyframes && pickKeyframe(s, mouse)) {
                if (!io.KeyShift && !io.KeyCtrl) beginGlyphDrag(s, false);
            } else {
                s.viewportBox = {true, mouse.x, mouse.y, io.KeyShift};
            }
        }
    }
    if (s.viewportBox.active) {
        if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            ImDrawList* dl = ImGui::GetWindowDrawList();
            const ImVec2 a(std::min(s.viewportBox.x0, mouse.x), std::min(s.viewportBox.y0, mouse.y));
            const ImVec2 b(std::max(s.viewportBox.x0, mouse.x), std::max(s.viewportBox.y0, mouse.y));
            dl->AddRectFilled(a, b, IM_COL32(80, 170, 255, 50));
            dl->AddRect(a, b, IM_COL32(80, 170, 255, 220));
        } else {
            finishViewportBox(s, mouse);
        }
    }
    if (s.transform.dragging && s.transform.glyphDrag) {
        if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) dragGlyph(s, mouse);
        } else {
            s.transform.glyphDrag = false;
            endTransformDrag(s);
        }
    }
    if (s.handleDrag.active) {
        if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) dragTangentHandle(s, mouse);
        } else {
            s.handleDrag.active = false;
            endWidgetEdit(s);
        }
    }
}

// Alt+W / Alt+E / Alt+R (Blender: Alt+G / Alt+R / Alt+S) switch the gizmo's mode while the viewport
// has the keyboard. Plain W/E/S are flight and G toggles the keyframes (ui/shortcuts.cpp), so the
// letters need Alt here.
void handleGizmoKeys(EditorState& s) {
    const ImGuiIO& io = ImGui::GetIO();
    if (!s.viewport.hasKeyboard || io.WantTextInput || !io.KeyAlt || io.KeyCtrl) return;
    GizmoMode& mode = s.transform.mode;
    if (ImGui::IsKeyPressed(ImGuiKey_W, false) || ImGui::IsKeyPressed(ImGuiKey_G, false)) mode = GizmoMode::Translate;
    else if (ImGui::IsKeyPressed(ImGuiKey_E, false) || ImGui::IsKeyPressed(ImGuiKey_R, false)) mode = GizmoMode::Rotate;
    else if (ImGui::IsKeyPressed(ImGuiKey_S, false)) mode = GizmoMode::Scale;
    else return;
    s.statusMessage = mode == GizmoMode::Translate ? "gizmo: move" : mode == GizmoMode::Rotate ? "gizmo: rotate" : "gizmo: scale";
}

// The whole transform since the drag began, read from the gizmo's matrix `m` (it was a pure
// translation to `pivot` at the start).
KeyTransform gizmoTransform(const glm::mat4& m, const glm::dvec3& pivot, GizmoMode mode) {
    KeyTransform t;
    const glm::dvec3 c0(m[0]), c1(m[1]), c2(m[2]);
    switch (mode) {
        case GizmoMode::Translate: t.offset = glm::dvec3(m[3]) - pivot; break;
        case GizmoMode::Scale: t.scale = std::max(1e-6, (glm::length(c0) + glm::length(c1) + glm::length(c2)) / 3.0); break;
        case GizmoMode::Rotate: {
            const glm::dmat3 r(glm::normalize(c0), glm::normalize(c1), glm::normalize(c2));
            const glm::dquat q = glm::quat_cast(r);
            t.angleDegrees = glm::degrees(glm::angle(q));
            t.axis = glm::axis(q);
            if (!(glm::length(t.axis) > 1e-9) || !std::isfinite(t.angleDegrees)) t = KeyTransform{};
            break;
        }
    }
    return t;
}

// The transform gizmo (ImGuizmo) on the selection (or the current key) at the tool's pivot, drawn
// over the 3D image; a drag moves the keys through beginTransformDrag / dragTransform /
// endTransformDrag (one undo step). Ctrl snaps.
void drawGizmo(EditorState& s, ImVec2 lo, ImVec2 size) {
    TransformTool& tool = s.transform;
    tool.gizmoHot = false;
    const campath::KeyframeList& keys = s.document.keyframes;
    if (tool.glyphDrag) return;  // a glyph or look-at handle is being dragged (handleMouse)
    if (keys.empty() || s.view.lookThroughPathCamera || !tool.visible) {
        if (tool.dragging) endTransformDrag(s);
        return;
    }
    if (!tool.dragging) {
        const std::vector<std::size_t> targets = selectionTargets(s);
        if (targets.empty()) return;
        const glm::dvec3 pivot = pivotPosition(keys, targets, tool.pivot, tool.pivotPoint);
        tool.gizmoMatrix = glm::translate(glm::mat4(1.0f), glm::vec3(pivot));
    }
    const ImGuiIO& io = ImGui::GetIO();
    ImGuizmo::SetOrthographic(false);
    ImGuizmo::SetDrawlist(ImGui::GetWindowDrawList());
    ImGuizmo::SetRect(lo.x, lo.y, size.x, size.y);
    const ImGuizmo::OPERATION op = tool.mode == GizmoMode::Translate ? ImGuizmo::TRANSLATE
                                   : tool.mode == GizmoMode::Rotate  ? ImGuizmo::ROTATE
                                                                     : ImGuizmo::SCALEU;
    float snap[3];
    const float step = tool.mode == GizmoMode::Translate ? static_cast<float>(tool.snap.translate)
                       : tool.mode == GizmoMode::Rotate  ? static_cast<float>(tool.snap.rotateDegrees)
                                                         : static_cast<float>(tool.snap.scale);
    snap[0] = snap[1] = snap[2] = step;
    const glm::mat4 view = s.viewport.view, projection = s.viewport.projection;
    ImGuizmo::Manipulate(glm::value_ptr(view), glm::value_ptr(projection), op, ImGuizmo::WORLD,
                         glm::value_ptr(tool.gizmoMatrix), nullptr, io.KeyCtrl ? snap : nullptr);
    const bool using_ = ImGuizmo::IsUsing();
    tool.gizmoHot = using_ || ImGuizmo::IsOver();
    if (using_ && !tool.dragging) {
        const glm::mat4 moved = tool.gizmoMatrix;
        if (!beginTransformDrag(s)) return;
        tool.gizmoMatrix = moved;
    }
    if (!tool.dragging) return;
    if (!using_) {
        endTransformDrag(s);
        return;
    }
    KeyTransform t = gizmoTransform(tool.gizmoMatrix, tool.dragPivot, tool.mode);
    if (io.KeyCtrl) t = snapTransform(t, tool.snap);
    dragTransform(s, t);
}

// Draw callback (ImGui's OpenGL3 backend, default framebuffer bound): draw the 3D view
// (ViewportFrame::draw) straight into the viewport's rectangle, clipped to the command's clip
// rectangle (the window's). Drawn here, between the lists under the viewport window and those over
// it, so floating windows and popups stay on top; a render-state reset follows it in the list
// (the backend's state for its next commands).
void drawViewportImage(const ImDrawList*, const ImDrawCmd* cmd) {
    const ViewportFrame& v = *static_cast<const ViewportFrame*>(cmd->UserCallbackData);
    const ImDrawData* data = ImGui::GetDrawData();
    if (!v.visible || !v.draw || !data) return;
    const ImVec2 scale = data->FramebufferScale;
    const int framebufferHeight = static_cast<int>(data->DisplaySize.y * scale.y);
    PixelRect view;
    view.width = std::max(1, static_cast<int>(std::lround(v.size.x * scale.x)));
    view.height = std::max(1, static_cast<int>(std::lround(v.size.y * scale.y)));
    view.x = static_cast<int>(std::lround((v.origin.x - data->DisplayPos.x) * scale.x));
    view.y = framebufferHeight - static_cast<int>(std::lround((v.origin.y - data->DisplayPos.y) * scale.y)) - view.height;
    const ImVec4 c = cmd->ClipRect;
    const int cx0 = static_cast<int>(std::floor((c.x - data->DisplayPos.x) * scale.x));
    const int cx1 = static_cast<int>(std::ceil((c.z - data->DisplayPos.x) * scale.x));
    const int cy0 = framebufferHeight - static_cast<int>(std::ceil((c.w - data->DisplayPos.y) * scale.y));
    const int cy1 = framebufferHeight - static_cast<int>(std::floor((c.y - data->DisplayPos.y) * scale.y));
    PixelRect clip;
    clip.x = std::max(view.x, cx0);
    clip.y = std::max(view.y, cy0);
    clip.width = std::min(view.x + view.width, cx1) - clip.x;
    clip.height = std::min(view.y + view.height, cy1) - clip.y;
    if (clip.width <= 0 || clip.height <= 0) return;
    v.draw(view, clip);
}

ImU32 colourU32(const float c[3], float alpha = 1.0f) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], alpha)); }

// The overlay over the 3D image at [lo, lo + size) (window coordinates).
void drawOverlay(EditorState& s, ImVec2 lo, ImVec2 size) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ViewToggles shown = shownOverlays(s.view);  // none while looking through, unless asked for
    const campath::KeyframeList& keys = s.document.keyframes;
    const ViewportFrame& v = s.viewport;
    const ImVec2 hi(lo.x + size.x, lo.y + size.y);
    // HUD: its box is kept free of key numbers.
    char hud[160];
    if (s.view.lookThroughPathCamera)
        std::snprintf(hud, sizeof hud, "Path camera  t = %.2f s  (V fly again, O overlays %s)", s.playback.time,
                      s.view.overlaysInLookThrough ? "on" : "off");
    else
        std::snprintf(hud, sizeof hud, "Free camera  %.1f units/s  (RMB look, WASD QE, wheel dolly, Shift+wheel speed)",
                      s.camera.speed);
    const ImVec2 hudSize = ImGui::CalcTextSize(hud);
    if (shown.keyframes) {
        // Numbers, thinned by screen density (one per label cell, the nearest key wins; then no two
        // overlap, nor the HUD). Long paths offer every 5th or 10th key (numbers 5, 10, ...), plus
        // the first and current one.
        static std::vector<LabelCandidate> candidates;  // reused: no allocation per frame
        static std::vector<std::size_t> chosen;
        candidates.clear();
        const std::size_t step = keys.size() <= 100 ? 1 : keys.size() <= 400 ? 5 : 10;
        // The text box of a number at (5, -17) from its key: digits of the font's digit width
        // (the widest), " !" for a key with a problem.
        const float digit = ImGui::CalcTextSize("0").x, lineHeight = ImGui::GetTextLineHeight();
        const float problemWidth = ImGui::CalcTextSize(" !").x;
        for (std::size_t i = 0; i < keys.size(); ++i) {
            const bool current = i == keys.current();
            if (!current && (i + 1) % step != 0 && i != 0) continue;
            const glm::vec4 c = v.viewProjection * glm::vec4(glm::vec3(keys[i].position), 1.0f);
            if (c.w <= 1e-4f || std::abs(c.x) > c.w || std::abs(c.y) > c.w) continue;
            ImVec2 sp;
            if (!project(v, keys[i].position, sp)) continue;
            int digits = 1;
            for (std::size_t n = i + 1; n >= 10; n /= 10) ++digits;
            const bool problem = i < s.keyProblems.size() && s.keyProblems[i] != KeyProblem::None;
            const float textWidth = static_cast<float>(digits) * digit + (problem ? problemWidth : 0.0f);
            candidates.push_back({sp.x - lo.x, sp.y - lo.y, c.w, i, 5.0f, -17.0f, 5.0f + textWidth, -17.0f + lineHeight});
        }
        const std::vector<LabelBox> reserved = {{6.0f, 4.0f, 10.0f + hudSize.x, 8.0f + hudSize.y}};
        thinLabels(candidates, size.x, size.y, kLabelCellWidth, kLabelCellHeight, keys.current(), chosen, reserved);
        char text[32];
        for (std::size_t i : chosen) {
            const bool current = i == keys.current();
            ImVec2 sp;
            if (!project(v, keys[i].position, sp)) continue;
            const KeyProblem p = i < s.keyProblems.size() ? s.keyProblems[i] : KeyProblem::None;
            const bool problem = p != KeyProblem::None, error = p == KeyProblem::Error;
            std::snprintf(text, sizeof text, problem ? "%zu !" : "%zu", i + 1);
            ImU32 colour = current ? colourU32(kCurrentKeyColour) : IM_COL32(235, 245, 255, 255);
            if (problem) colour = error ? IM_COL32(255, 80, 70, 255) : IM_COL32(255, 190, 60, 255);
            if (current) dl->AddText(ImVec2(sp.x + 6, sp.y - 16), IM_COL32(0, 0, 0, 190), text);  // shadow
            dl->AddText(ImVec2(sp.x + 5, sp.y - 17), colour, text);
        }
    }
    if (shown.tangentHandles && !keys.empty() && keys.current() < s.path.keyframeCount()) {
        const std::size_t k = keys.current();
        const glm::dvec3 t = s.path.keyTangent(k) / 3.0;
        if (glm::length(t) > 1e-9) {
            for (double sign : {1.0, -1.0}) {
                ImVec2 sp;
                if (!project(v, keys[k].position + sign * t, sp)) continue;
                const bool dragged = s.handleDrag.active && s.handleDrag.sign == sign;
                dl->AddCircleFilled(sp, kHandleRadius, dragged ? IM_COL32(255, 255, 255, 255) : colourU32(kTangentColour));
                dl->AddCircle(sp, kHandleRadius, IM_COL32(0, 0, 0, 200));
            }
        }
    }
    // The current key's look-at point: a second handle (drag it to move only the look-at point).
    if (shown.lookAtLines && keys.current() < keys.size()) {
        ImVec2 sp;
        if (project(v, keys[keys.current()].lookAt, sp)) {
            const bool dragged = s.transform.glyphDrag && s.transform.dragLookAt;
            const ImVec2 a(sp.x - kHandleRadius * 0.8f, sp.y - kHandleRadius * 0.8f), b(sp.x + kHandleRadius * 0.8f, sp.y + kHandleRadius * 0.8f);
            dl->AddRectFilled(a, b, dragged ? IM_COL32(255, 255, 255, 255) : colourU32(kCurrentKeyColour));
            dl->AddRect(a, b, IM_COL32(0, 0, 0, 200));
        }
    }
    dl->AddText(ImVec2(lo.x + 9, lo.y + 7), IM_COL32(0, 0, 0, 150), hud);
    dl->AddText(ImVec2(lo.x + 8, lo.y + 6), IM_COL32(255, 255, 255, 230), hud);
    if (keys.empty()) {
        const char* hint = "No keyframes yet: fly somewhere and press Ctrl+N to add one.";
        dl->AddText(ImVec2(lo.x + 8, lo.y + 26), IM_COL32(255, 255, 200, 255), hint);
    }
    if (!s.view.lookThroughPathCamera) {  // screen-centre cross: the focus point of Ctrl+N
        const ImVec2 c(lo.x + size.x * 0.5f, lo.y + size.y * 0.5f);
        dl->AddLine(ImVec2(c.x - 6, c.y), ImVec2(c.x + 7, c.y), IM_COL32(255, 255, 255, 140));
        dl->AddLine(ImVec2(c.x, c.y - 6), ImVec2(c.x, c.y + 7), IM_COL32(255, 255, 255, 140));
    }
}

}  // namespace

void updateViewportCamera(EditorState& s, ImVec2 pos, ImVec2 size) {
    ViewportFrame& v = s.viewport;
    v.origin = glm::vec2(pos.x, pos.y);
    v.size = glm::vec2(std::max(1.0f, size.x), std::max(1.0f, size.y));
    v.visible = size.x >= 1.0f && size.y >= 1.0f;
    if (s.view.lookThroughPathCamera && !s.document.keyframes.empty()) {
        const campath::CameraPose pose = s.path.evaluate(s.playback.time);
        v.eye = pose.position;
        v.forward = pose.frame.forward;
        v.up = pose.frame.up;
        v.fovDegrees = pose.fov;
    } else {
        v.eye = s.camera.position;
        v.forward = cameraForward(s.camera);
        v.up = cameraUp(s.camera);
        v.fovDegrees = s.camera.fovDegrees;
    }
    v.view = viewMatrix(v.eye, v.forward, v.up);
    const ClipPlanes planes = viewClipPlanes(s, v.eye);  // from the scene's size (km or mm alike)
    v.projection = projectionMatrix(v.fovDegrees, static_cast<double>(v.size.x) / v.size.y, planes.nearPlane, planes.farPlane);
    v.viewProjection = v.projection * v.view;
}

void drawViewportContent(EditorState& s, double seconds) {
    // Letter keys reach the 3D view while the mouse is over it or its window has the focus.
    s.viewport.hasKeyboard = ImGui::IsWindowHovered() || ImGui::IsWindowFocused();
    // The whole content region is the 3D image (the window pushes no padding, see editor_frame).
    const ImVec2 pos = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const ImVec2 size(std::floor(std::max(0.0f, avail.x)), std::floor(std::max(0.0f, avail.y)));
    handleKeyboardFlight(s, seconds);
    handleGizmoKeys(s);
    updateViewportCamera(s, pos, size);
    if (size.x < 1.0f || size.y < 1.0f) return;
    // While the gizmo is hovered or dragged (last frame) the view is no button: ImGuizmo takes a
    // click only when no item is hovered or active, and the click must not select or orbit.
    if (s.transform.gizmoHot || (s.transform.dragging && !s.transform.glyphDrag))
        ImGui::Dummy(size);
    else
        ImGui::InvisibleButton("##view", size,
                               ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                                   ImGuiButtonFlags_MouseButtonMiddle);
    handleMouse(s);
    updateViewportCamera(s, pos, size);  // the mouse may have moved the camera
    // The 3D view is drawn under the overlay by a draw callback, with this frame's view, once the
    // GUI is built (gfx/viewport_renderer); the backend then sets its own state again.
    if (s.viewport.draw) {
        ImGui::GetWindowDrawList()->AddCallback(drawViewportImage, &s.viewport);
        ImGui::GetWindowDrawList()->AddCallback(ImGui::GetPlatformIO().DrawCallback_ResetRenderState, nullptr);
    }
    drawOverlay(s, pos, size);
    drawGizmo(s, pos, size);
}

void hideViewport(EditorState& s) { s.viewport.visible = false; }

}  // namespace app

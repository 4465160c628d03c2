#include "model/point_pick.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "model/editor_state.h"
#include "model/screen_projection.h"
#include "model/user_scene.h"

namespace app {
namespace {

const char* targetName(PickTarget t) {
    switch (t) {
        case PickTarget::OrbitCentre: return "the orbit's centre";
        case PickTarget::LookAtPoint: return "the look-at point";
        case PickTarget::GizmoPivot: return "the pivot";
        case PickTarget::None: break;
    }
    return "a point";
}

std::string pointText(const glm::dvec3& p) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.4f, %.4f, %.4f)", p.x, p.y, p.z);
    return text;
}

}  // namespace

std::optional<PickedPoint> pickPoint(const EditorState& s, glm::dvec2 pixel) {
    const ViewportFrame& v = s.viewport;
    const glm::dvec3 ray = pixelRay(v, pixel);
    if (const std::optional<double> t = castSceneRay(s, v.eye, ray)) {
        if (const auto p = pixelPoint(v, pixel, *t)) return PickedPoint{*p, *t, PickedPoint::Surface::Scene};
    }
    // The ground's plane, beyond the drawn square: only where the ray goes down onto it.
    const double groundY = sceneGround(s).y;
    if (!(ray.y < 0.0) || !(v.eye.y > groundY)) return std::nullopt;
    const double t = (groundY - v.eye.y) / ray.y;
    const auto p = pixelPoint(v, pixel, t);
    if (!p) return std::nullopt;
    PickedPoint out{*p, t, PickedPoint::Surface::Ground};
    out.point.y = groundY;  // exactly on the plane
    return out;
}

void beginPointPick(EditorState& s, PickTarget target) {
    if (target == PickTarget::None) return cancelPointPick(s);
    s.pick.waiting = target;
    s.statusMessage = std::string("click in the 3D view to pick ") + targetName(target) + " (Esc cancels)";
}

void cancelPointPick(EditorState& s) {
    if (s.pick.waiting == PickTarget::None) return;
    s.statusMessage = std::string("picking ") + targetName(s.pick.waiting) + " cancelled";
    s.pick.waiting = PickTarget::None;
}

bool clickPointPick(EditorState& s, glm::dvec2 pixel) {
    const PickTarget target = s.pick.waiting;
    if (target == PickTarget::None) return false;
    const std::optional<PickedPoint> hit = pickPoint(s, pixel);
    if (!hit) {
        s.statusMessage = "nothing under the cursor (sky): click on the scene or the ground, Esc cancels";
        return true;
    }
    s.pick.waiting = PickTarget::None;
    if (target == PickTarget::GizmoPivot) {
        s.transform.pivot = TransformPivot::Point;
        s.transform.pivotPoint = hit->point;
    } else {
        s.pick.pickedFor = target;
        s.pick.picked = hit->point;
    }
    s.statusMessage = std::string("picked ") + targetName(target) + " " + pointText(hit->point) +
                      (hit->surface == PickedPoint::Surface::Scene ? " on the scene" : " on the ground's plane");
    return true;
}

std::optional<glm::dvec3> takePickedPoint(EditorState& s, PickTarget target) {
    if (target == PickTarget::None || s.pick.pickedFor != target) return std::nullopt;
    s.pick.pickedFor = PickTarget::None;
    return s.pick.picked;
}

}  // namespace app

#pragma once
#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace app {

struct EditorState;

// What a "Pick in scene" click sets: the New orbit centre, the Look at one point point, or the
// transform pivot (TransformPivot::Point, set at once).
enum class PickTarget { None, OrbitCentre, LookAtPoint, GizmoPivot };

// A point picked in the viewport: where the ray from the eye through a pixel first meets what the
// viewport shows.
struct PickedPoint {
    enum class Surface {
        Scene,   // the test scene's boxes or ground square, or the user scene's triangles, points and ground square
        Ground,  // the ground's plane beyond its square (the fallback)
    };
    glm::dvec3 point{0.0};    // scene units
    double distance = 0.0;    // from the eye along the ray (scene units, >= 0)
    Surface surface = Surface::Scene;
};

// "Pick in scene" in progress: the next left click in the viewport picks a point for `waiting`;
// the result waits in `picked` until its dialog takes it (takePickedPoint).
struct PointPick {
    PickTarget waiting = PickTarget::None;
    PickTarget pickedFor = PickTarget::None;
    glm::dvec3 picked{0.0};
};

// The point under window pixel `pixel` of this frame's viewport (state.viewport: its eye, which is
// the path camera's while looking through it): castSceneRay (user_scene.h) along
// pixelRay(screen_projection.h), else the ground's plane (y = sceneGround().y, unbounded) where the
// ray goes down to it; std::nullopt for the sky (a ray that meets neither, e.g. level or upwards).
std::optional<PickedPoint> pickPoint(const EditorState& state, glm::dvec2 pixel);

// Wait for a click for `target` (None: the same as cancelPointPick); the status bar says so.
void beginPointPick(EditorState& state, PickTarget target);
// Stop waiting (Esc); the status bar says so. Nothing when not waiting.
void cancelPointPick(EditorState& state);
// A left click at `pixel` in the viewport while waiting: picks the point (for GizmoPivot it becomes
// state.transform.pivotPoint with pivot Point), ends the wait and names the point in the status
// bar; a click on the sky keeps waiting and says so. Returns true when the click was for the pick
// (the viewport then does nothing else with it), false when no pick is waiting.
bool clickPointPick(EditorState& state, glm::dvec2 pixel);
// The point picked for `target`, once (then cleared); std::nullopt when there is none for it.
std::optional<glm::dvec3> takePickedPoint(EditorState& state, PickTarget target);

}  // namespace app

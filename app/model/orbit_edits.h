#pragma once
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "campath/diagnostic.h"
#include "campath/keyframe.h"
#include "campath/path_settings.h"

namespace app {

struct EditorState;

// Largest key count and number of turns Path > New orbit accepts.
inline constexpr std::size_t kMaxOrbitKeys = 10000;
inline constexpr double kMaxOrbitTurns = 1000.0;

// What Path > New orbit... makes: keys on a circle (a helix with `rise`) about the vertical axis
// through `centre`, all looking at the centre. Scene units and seconds; world up is +Y.
struct OrbitSpec {
    // The point every key looks at (scene units, |x|, |y|, |z| <= kMaxCoordinate).
    glm::dvec3 centre{0.0};
    // Horizontal distance of the camera from the centre's vertical axis, in (0, 1e6].
    double radius = 5.0;
    // Height of the camera above the centre (negative: below), finite, |height| <= 1e6.
    double height = 2.0;
    // Number of keys: >= 3 for a closed orbit, >= 2 for an open one, <= kMaxOrbitKeys.
    std::size_t keyCount = 8;
    // Turns about the axis, in (0, kMaxOrbitTurns]; a whole number for a closed orbit (it ends
    // where it starts: the keys of a closed orbit with 2 turns go round twice).
    double turns = 1.0;
    // Height gained from the first key to the last (a helix), finite, |rise| <= 1e6; must be 0
    // for a closed orbit (a loop ends at its start).
    double rise = 0.0;
    // Duration of the whole orbit (seconds), in (0, kMaxDuration].
    double duration = 10.0;
    // A closed loop (settings.closed): the last key runs back into the first.
    bool closed = true;
    // Vertical field of view of every key (degrees), in (0, 180).
    double fov = 60.0;
};

// The keys and path settings of an orbit.
struct OrbitPath {
    std::vector<campath::Keyframe> keys;
    campath::PathSettings settings;
};

// Check `spec`: an Invalid error placed at the field ("radius", "keyCount", ...), naming the
// valid range; std::nullopt when it is usable.
std::optional<campath::Diagnostic> checkOrbit(const OrbitSpec& spec);

// The orbit of a checked spec (precondition: !checkOrbit(spec)). Key k sits at angle
// a_k = 2 pi turns k / m (m = keyCount for closed, keyCount - 1 for open) from +Z towards +X, at
// centre + (r sin a_k, height + rise k / m, r cos a_k), looking at the centre. Settings
// (`base` otherwise kept): tangentMode catmullRom with tension 0, endTangents reflected (an open
// orbit's end keys get the circle's tangent), viewInterpolation lookAt (the view hits the centre
// at every t), closed as asked, duration = spec.duration; every key has the
// same velocity (the arc length over the duration: constant speed) and the tangent length
// 4 r tan(theta / 4) (theta = 2 pi turns / m the angle between keys), the Hermite form of the
// cubic Bezier circle handle 4/3 tan(theta / 4) r (a Hermite tangent is 3 times the handle).
// Radius error of a closed orbit (relative to r, measured by tests/model/orbit_tests): 2.7e-4 at
// theta = 90 degrees, 4.2e-6 at 45, 6.6e-8 at 22.5; an open orbit's end segments are as good as
// its inner ones (endTangents reflected; with chord ends they left the circle by up to 2% of r).
OrbitPath makeOrbit(const OrbitSpec& spec, const campath::PathSettings& base = {});

// Path > New orbit...: replace the document's keys and path settings by the orbit of `spec`, one
// undo step; the first key becomes current and selected. Returns the error instead (nothing
// changes, the status bar shows it) when the spec is unusable.
std::optional<campath::Diagnostic> applyOrbit(EditorState& state, const OrbitSpec& spec);

// The point under the view centre (the scene ray cast from the free camera), if the ray hits.
std::optional<glm::dvec3> pointUnderViewCentre(const EditorState& state);

// "Look at one point": set the lookAt of every key that multi-key edits act on
// (selectionTargets) to `point`, one undo step (setKeyframes). Returns the error instead for a
// point that is not finite or beyond kMaxCoordinate, or when there is no key.
std::optional<campath::Diagnostic> lookAtOnePoint(EditorState& state, const glm::dvec3& point);

}  // namespace app

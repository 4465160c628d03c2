#pragma once
#include <glm/vec3.hpp>

namespace campath {

// Limits of valid keyframe values (beyond them a path's arithmetic could overflow).
inline constexpr double kMaxCoordinate = 1e9;      // |x|, |y|, |z| of position and lookAt
inline constexpr double kMaxVelocity = 1e9;        // scene units per second
inline constexpr double kMaxTangentLength = 1e9;   // scene units
inline constexpr double kMaxRollDegrees = 1e6;     // |roll|

// One key of a camera path, as the user enters it. Units are scene units and seconds.
struct Keyframe {
    // Camera position P (scene units).
    glm::dvec3 position{0.0};
    // Point the camera looks at, B (scene units). B == P is allowed: the view direction then
    // falls back to the path direction (see tangents.h).
    glm::dvec3 lookAt{0.0};
    // Speed with which the camera passes this key, in scene units per second; in [0, kMaxVelocity].
    double velocity = 0.0;
    // Length lambda of the Hermite tangent at this key (scene units); in [0, kMaxTangentLength].
    // Larger bulges the path.
    double tangentLength = 0.0;
    // Vertical field of view in degrees, in (0, 180).
    double fov = 60.0;
    // Roll in degrees about the view direction by the right-hand rule (any finite value): positive
    // turns the camera's up towards its right, clockwise as seen from behind the camera.
    double roll = 0.0;

    friend bool operator==(const Keyframe&, const Keyframe&) = default;
};

}  // namespace campath

#pragma once
#include <optional>

#include <glm/vec3.hpp>

namespace campath {

// Limits of valid keyframe values (beyond them a path's arithmetic could overflow).
inline constexpr double kMaxCoordinate = 1e9;      // |x|, |y|, |z| of position and lookAt
inline constexpr double kMaxVelocity = 1e9;        // scene units per second
inline constexpr double kMaxTangentLength = 1e9;   // scene units
inline constexpr double kMaxRollDegrees = 1e6;     // |roll|
inline constexpr double kMaxDuration = 1e12;       // seconds: a pinned duration, a hold, settings.duration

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
    // Pinned duration of the segment from this key to the next (seconds), in (0, kMaxDuration];
    // std::nullopt: the duration follows from the velocities. The bake solves the velocities so
    // that it holds (see timing_solve.h); ignored on the last key of an open path (no segment).
    std::optional<double> duration;
    // Rest at this key (seconds), in [0, kMaxDuration]: the camera arrives at speed 0, stays at
    // this key with its view for `hold` seconds, and leaves from speed 0 (its velocity counts as 0
    // when hold > 0).
    double hold = 0.0;

    friend bool operator==(const Keyframe&, const Keyframe&) = default;
};

}  // namespace campath

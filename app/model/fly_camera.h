#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace app {

// The free camera of the viewport (the user's eye, not the path camera). Pure math.
// Direction from yaw and pitch: yaw 0 looks along +X, -90 along -Z; pitch in [-89, 89] degrees.
struct FlyCamera {
    glm::dvec3 position{0.0, 4.0, 22.0};
    double yawDegrees = -90.0;
    double pitchDegrees = -8.0;
    // Fly speed in scene units per second, in [kMinFlySpeed, kMaxFlySpeed].
    double speed = 5.0;
    // Vertical field of view of the viewport, degrees.
    double fovDegrees = 60.0;
};

inline constexpr double kMinFlySpeed = 0.1;
inline constexpr double kMaxFlySpeed = 500.0;

// Unit view direction, right (level) and up of the camera.
glm::dvec3 cameraForward(const FlyCamera& camera);
glm::dvec3 cameraRight(const FlyCamera& camera);
glm::dvec3 cameraUp(const FlyCamera& camera);

// Turn the camera to look along `direction` (non-zero); pitch is clamped to +-89 degrees.
void lookAlong(FlyCamera& camera, const glm::dvec3& direction);
// Rotate by mouse deltas in degrees (positive yaw turns right, positive pitch looks up).
void turnCamera(FlyCamera& camera, double yawDelta, double pitchDelta);
// Move in the camera's frame: x right, y world up, z forward; units are `speed` seconds, i.e. the
// camera moves speed * seconds * normalize(move) (move may be zero).
void flyCamera(FlyCamera& camera, const glm::dvec3& move, double seconds);
// Orbit around `pivot` keeping the distance: turn by the deltas (degrees), then place the camera so
// it looks at the pivot from the same distance.
void orbitCamera(FlyCamera& camera, const glm::dvec3& pivot, double yawDelta, double pitchDelta);
// Multiply the fly speed by 1.2^steps (scroll wheel), clamped into the speed range.
void scaleFlySpeed(FlyCamera& camera, double steps);

// View matrix (world to eye) for a camera at `eye` with unit forward and up.
glm::mat4 viewMatrix(const glm::dvec3& eye, const glm::dvec3& forward, const glm::dvec3& up);
// Near and far clip planes of the test scene's viewport (scene units; model/clip_planes.h picks them
// for a user's scene).
inline constexpr double kNearPlane = 0.05;
inline constexpr double kFarPlane = 2000.0;

// OpenGL perspective projection; fov in degrees, aspect = width / height, 0 < nearPlane < farPlane.
glm::mat4 projectionMatrix(double fovDegrees, double aspect, double nearPlane = kNearPlane, double farPlane = kFarPlane);

}  // namespace app

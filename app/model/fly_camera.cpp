#include "model/fly_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace app {
namespace {
constexpr double kDegrees = 3.14159265358979323846 / 180.0;
}

glm::dvec3 cameraForward(const FlyCamera& c) {
    const double yaw = c.yawDegrees * kDegrees, pitch = c.pitchDegrees * kDegrees;
    return {std::cos(pitch) * std::cos(yaw), std::sin(pitch), std::cos(pitch) * std::sin(yaw)};
}

glm::dvec3 cameraRight(const FlyCamera& c) {
    const double yaw = c.yawDegrees * kDegrees;
    return {-std::sin(yaw), 0.0, std::cos(yaw)};
}

glm::dvec3 cameraUp(const FlyCamera& c) { return glm::cross(cameraRight(c), cameraForward(c)); }

void lookAlong(FlyCamera& c, const glm::dvec3& d) {
    const double len = glm::length(d);
    if (!(len > 0.0) || !std::isfinite(len)) return;
    const glm::dvec3 u = d / len;
    c.pitchDegrees = std::clamp(std::asin(std::clamp(u.y, -1.0, 1.0)) / kDegrees, -89.0, 89.0);
    if (std::abs(u.x) + std::abs(u.z) > 1e-12) c.yawDegrees = std::atan2(u.z, u.x) / kDegrees;
}

void turnCamera(FlyCamera& c, double yawDelta, double pitchDelta) {
    c.yawDegrees = std::remainder(c.yawDegrees + yawDelta, 360.0);
    c.pitchDegrees = std::clamp(c.pitchDegrees + pitchDelta, -89.0, 89.0);
}

void flyCamera(FlyCamera& c, const glm::dvec3& move, double seconds) {
    const double len = glm::length(move);
    if (!(len > 0.0)) return;
    const glm::dvec3 m = move / len;
    const glm::dvec3 dir = m.x * cameraRight(c) + m.y * glm::dvec3(0, 1, 0) + m.z * cameraForward(c);
    c.position += dir * (c.speed * seconds);
}

void orbitCamera(FlyCamera& c, const glm::dvec3& pivot, double yawDelta, double pitchDelta) {
    const double distance = glm::length(pivot - c.position);
    turnCamera(c, yawDelta, pitchDelta);
    c.position = pivot - cameraForward(c) * distance;
}

void scaleFlySpeed(FlyCamera& c, double steps) {
    c.speed = std::clamp(c.speed * std::pow(1.2, steps), kMinFlySpeed, kMaxFlySpeed);
}

glm::mat4 viewMatrix(const glm::dvec3& eye, const glm::dvec3& forward, const glm::dvec3& up) {
    return glm::mat4(glm::lookAt(eye, eye + forward, up));
}

glm::mat4 projectionMatrix(double fovDegrees, double aspect, double nearPlane, double farPlane) {
    const double fov = std::clamp(fovDegrees, 1.0, 179.0) * kDegrees;
    return glm::mat4(glm::perspective(fov, std::max(aspect, 1e-3), nearPlane, farPlane));
}

}  // namespace app

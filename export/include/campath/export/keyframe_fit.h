#pragma once
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "campath/diagnostic.h"
#include "campath/document.h"

namespace campath {

// Most baked poses an import reads: kMaxKeyframes, since in the worst case every pose becomes a
// key (a 64 MiB camera_path.json holds ~400,000 frames). More are refused before allocating.
inline constexpr std::size_t kMaxImportSamples = 1'000'000;

// One pose of a baked camera animation, as an import reads it.
struct PoseSample {
    double time = 0.0;                 // seconds; strictly increasing along a track
    glm::dvec3 position{0.0};          // scene units, |x|, |y|, |z| <= kMaxCoordinate
    glm::dvec3 forward{0.0, 0.0, -1.0};  // unit view direction
    glm::dvec3 up{0.0, 1.0, 0.0};      // unit image up, perpendicular to forward
    double fov = 60.0;                 // vertical field of view, degrees, in (0, 180)
    double lookDistance = 0.0;         // distance to the look-at point (0: unknown)
};

// How close the fitted path must come to every sampled pose.
struct FitTolerance {
    // Position (scene units); <= 0: 1e-3 x the sampled path's length (polyline through the
    // samples), at least 1e-9.
    double position = 0.0;
    // Angle between sampled and fitted forward, and between the up vectors (roll), degrees.
    double directionDegrees = 0.1;
    // Field of view, degrees.
    double fovDegrees = 0.1;
    // Arrival time at each keyframe (seconds).
    double time = 1e-3;
};

// What a fit achieved: keys used, refinement rounds, and the largest errors over all samples.
struct FitReport {
    std::size_t samples = 0;
    std::size_t keyframes = 0;
    std::size_t rounds = 0;
    double positionTolerance = 0.0;  // the tolerance used (scene units)
    double maxPositionError = 0.0;   // scene units
    double maxDirectionDegrees = 0.0;
    double maxFovDegrees = 0.0;
    double maxTimeError = 0.0;       // seconds, at the keys
    bool met = false;                // every error within its tolerance
};

// Checks a track before fitting: not empty, at most kMaxImportSamples, times finite and strictly
// increasing, positions finite within kMaxCoordinate, forward/up unit and perpendicular (1e-6),
// fov in (0, 180). Errors are placed at `field`[i] ("camera_path[3]") with the sub-field named.
Diagnostics checkPoseSamples(const std::vector<PoseSample>& samples, const std::string& field);

// The document with the fewest keyframes this greedy fit finds (docs/import.md) whose path
// reproduces every sample within `tolerance`: keys at a subset of the samples (first and last
// always), catmullRom tangents, each segment's duration pinned to the samples' time difference
// (times shifted so the first sample is at 0), roll from the up vector, fov per key. Starts with
// the end samples and splits, each round, every segment whose samples miss the tolerance at its
// worst sample, until all are met or no segment has a sample left inside (then report.met is
// false: every sample is a key). Precondition: checkPoseSamples(samples) has no error.
Document fitKeyframes(const std::vector<PoseSample>& samples, const FitTolerance& tolerance, FitReport& report);

// Bakes `doc` and adds to each key's roll the signed angle from its baked up vector to ups[i]
// (about the baked forward): a path that went up and over carries its right vector flipped, so a
// roll measured from the level frame (rollFromUp) can be 180 degrees off there. ups.size() must
// equal the key count. True when a roll changed by more than 1e-9 degrees.
bool alignRolls(Document& doc, const std::vector<glm::dvec3>& ups);

// Bakes `doc`; when pinned durations cannot all hold (InfeasibleDuration), drops the conflicting
// keys' pins, so their segments' durations follow the velocities, and returns a warning naming
// them (placed at `field`); else nothing.
Diagnostics releaseInfeasiblePins(Document& doc, const std::string& field);

// Roll (degrees, in (-180, 180]) of a camera whose unit forward and up are given, relative to the
// level frame the path builds (right = levelRight(forward)); by the right-hand rule about
// forward, as Keyframe::roll. For a vertical forward the level right is world +X.
double rollFromUp(const glm::dvec3& forward, const glm::dvec3& up);

// `degrees` plus the multiple of 360 that brings it nearest to `previous` (continuous rolls and
// Euler angles).
double unwrapDegrees(double degrees, double previous);

}  // namespace campath

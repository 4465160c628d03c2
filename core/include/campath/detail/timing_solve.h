#pragma once
#include <cstddef>
#include <optional>
#include <vector>

namespace campath {

// Mean speed of a segment as a linear function of its keys' velocities: m = c0 v0 + c1 v1
// (scene units per second). SpeedRamp's phases give, for both profiles (the ramp shape w has
// integral 1/2 over [0, 1] for linear and sine alike) and easeFraction alpha:
//   v0 > 0, v1 > 0:  m = (v0 + v1) / 2                (alpha at v0, ramp, alpha at v1)
//   v0 == 0 < v1:    m = (1 + alpha) / 2 * v1         (no constant phase at the stop)
//   v0 > 0 == v1:    m = (1 + alpha) / 2 * v0
//   v0 == v1 == 0:   m = 0                            (the segment never ends)
// so the mean is linear while it is known which velocities are 0. stop0 / stop1 say which are.
struct MeanSpeedCoefficients {
    double c0 = 0.5, c1 = 0.5;
};
MeanSpeedCoefficients meanSpeedCoefficients(bool stop0, bool stop1, double easeFraction);

// One run of consecutive pinned segments j = 0..m-1 from key j to key j+1 (m >= 1, keys 0..m).
struct PinnedRun {
    std::vector<double> velocity;  // the user's velocity of each key (m + 1 entries, >= 0)
    std::vector<bool> stop;        // keys that must stay at speed 0 (a hold or velocity 0)
    std::vector<double> meanSpeed; // required mean speed L_j / T_j of each segment (m entries, > 0)
    double easeFraction = 0.25;    // in [0, 0.5]
};

// Result of solvePinnedRun: velocities (m + 1, >= 0) with every segment's mean speed equal to the
// required one up to rounding; or, when no such velocities exist, feasible == false and
// [conflictBegin, conflictEnd) the segments (relative to the run) that cannot all hold.
struct RunSolution {
    bool feasible = false;
    std::vector<double> velocity;
    std::size_t conflictBegin = 0, conflictEnd = 0;
};

// The velocities closest to the user's in the Euclidean norm, sum_k (v_k - user_k)^2 over the
// keys that are not stops, subject to m_j(v) = meanSpeed_j for every segment and v >= 0. Solved
// as a minimal-norm correction v = user + A^T y with (A A^T) y = b - A user (A A^T tridiagonal:
// O(m)). A velocity the solution would make <= 0 becomes a stop (its neighbours' coefficients
// change) and the run is solved again, the most negative first; this is the exact minimum when no
// velocity is clamped, else a feasible point near it. Between two stops the velocities are
// determined (one fewer unknown than constraints): they are solved forwards and the last
// constraint must hold to 1e-12 relative, else the segments between the stops conflict.
RunSolution solvePinnedRun(const PinnedRun& run);

// One segment's duration as a function of the free-velocity scale s: T(s) = length / (a + b s),
// with a, b >= 0 the mean speed's parts from fixed and from free velocities.
struct ScaledSegment {
    double length = 0.0, a = 0.0, b = 0.0;
};
// The scale s > 0 with sum_j T_j(s) == target (seconds, > 0), solved by safeguarded Newton steps
// on w = 1 / s (sum T_j is increasing and concave in w) to full precision; std::nullopt when
// no s > 0 reaches target (no segment with b > 0 and length > 0, or target beyond what the
// fixed velocities allow: the limit s -> 0 of segments with a > 0).
std::optional<double> solveSpeedScale(const std::vector<ScaledSegment>& segments, double target);

}  // namespace campath

#pragma once
#include "campath/path_settings.h"

namespace campath {

// The speed profile of one segment over its normalised time tau in [0, 1]:
// v = va for tau < a; v = va + (vb - va) w((tau - a) / (b - a)) for a <= tau <= b; v = vb after b,
// with a = easeFraction (0 when va == 0) and b = 1 - easeFraction (1 when vb == 0).
class SpeedRamp {
public:
    SpeedRamp() = default;
    // va, vb >= 0 (scene units per second); easeFraction in [0, 0.5].
    SpeedRamp(double va, double vb, double easeFraction, SpeedProfile profile);

    // Mean speed m = integral_0^1 v(tau) dtau (scene units per second). 0 only when va == vb == 0.
    double meanSpeed() const { return mean_; }
    // Speed v(tau); tau is clamped to [0, 1].
    double speedAt(double tau) const;
    // integral_0^tau v (scene units per second times tau), in closed form; tau clamped to [0, 1].
    // The distance travelled in a segment of duration T is T * distanceAt(tau).
    double distanceAt(double tau) const;

    double rampStart() const { return a_; }
    double rampEnd() const { return b_; }

private:
    double va_ = 0.0, vb_ = 0.0, a_ = 0.0, b_ = 1.0;
    SpeedProfile profile_ = SpeedProfile::Linear;
    double mean_ = 0.0;
    double inverseWidth_ = 1.0;  // 1 / (b - a), 0 when a == b
};

}  // namespace campath

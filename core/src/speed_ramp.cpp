#include "campath/detail/speed_ramp.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace campath {
namespace {

// w(x) for the profile, x in [0, 1].
double rampShape(SpeedProfile profile, double x) {
    if (profile == SpeedProfile::Sine) return 0.5 * (1.0 - std::cos(std::numbers::pi * x));
    return x;
}

// W(x) = integral_0^x w, x in [0, 1]; W(1) = 1/2 for both profiles.
double rampShapeIntegral(SpeedProfile profile, double x) {
    if (profile == SpeedProfile::Sine)
        return 0.5 * x - std::sin(std::numbers::pi * x) / (2.0 * std::numbers::pi);
    return 0.5 * x * x;
}

}  // namespace

SpeedRamp::SpeedRamp(double va, double vb, double easeFraction, SpeedProfile profile)
    : va_(va), vb_(vb), profile_(profile) {
    const double alpha = std::clamp(easeFraction, 0.0, 0.5);
    a_ = va == 0.0 ? 0.0 : alpha;
    b_ = vb == 0.0 ? 1.0 : 1.0 - alpha;
    mean_ = va_ * a_ + (va_ + vb_) * (b_ - a_) * 0.5 + vb_ * (1.0 - b_);
    inverseWidth_ = b_ > a_ ? 1.0 / (b_ - a_) : 0.0;
}

// Both below are branch-free in tau (clamps and selects): tau is random when scrubbing, and a
// mispredicted branch per phase cost more than the arithmetic.
double SpeedRamp::speedAt(double tau) const {
    tau = std::clamp(tau, 0.0, 1.0);
    if (!(b_ > a_)) return tau < a_ ? va_ : vb_;  // no ramp: a jump at a == b
    const double x = std::clamp((tau - a_) * inverseWidth_, 0.0, 1.0);
    return va_ + (vb_ - va_) * rampShape(profile_, x);
}

double SpeedRamp::distanceAt(double tau) const {
    tau = std::clamp(tau, 0.0, 1.0);
    const double before = std::min(tau, a_);             // time at va before the ramp
    const double within = std::clamp(tau, a_, b_) - a_;  // time on the ramp
    const double after = std::clamp(tau, b_, 1.0) - b_;   // time at vb after it
    const double width = b_ - a_;
    return va_ * before + (va_ * within + (vb_ - va_) * width * rampShapeIntegral(profile_, within * inverseWidth_)) +
           vb_ * after;
}

}  // namespace campath

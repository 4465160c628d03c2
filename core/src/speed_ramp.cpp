#include "campath/speed_ramp.h"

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
}

double SpeedRamp::speedAt(double tau) const {
    tau = std::clamp(tau, 0.0, 1.0);
    if (tau < a_) return va_;
    if (tau > b_) return vb_;
    const double width = b_ - a_;
    if (width <= 0.0) return tau < a_ ? va_ : vb_;
    return va_ + (vb_ - va_) * rampShape(profile_, (tau - a_) / width);
}

double SpeedRamp::distanceAt(double tau) const {
    tau = std::clamp(tau, 0.0, 1.0);
    if (tau <= a_) return va_ * tau;
    const double width = b_ - a_;
    const double atRampStart = va_ * a_;
    if (tau <= b_ && width > 0.0) {
        const double x = (tau - a_) / width;
        return atRampStart + va_ * (tau - a_) + (vb_ - va_) * width * rampShapeIntegral(profile_, x);
    }
    const double atRampEnd = atRampStart + (va_ + vb_) * width * 0.5;
    return atRampEnd + vb_ * (tau - b_);
}

}  // namespace campath

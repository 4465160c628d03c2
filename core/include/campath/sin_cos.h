#pragma once
#include <cmath>
#include <cstdint>

namespace campath {

// Sine and cosine of one angle.
struct SinCos {
    double sin = 0.0;
    double cos = 1.0;
};

// Largest |x| (radians) that sinCos() reduces itself; beyond it, std::sin and std::cos are used.
inline constexpr double kSinCosFastRange = 1e5;

// sin(x) and cos(x) together, inline and branch-light: the evaluation of a camera pose needs two
// of them (the view direction's slerp angle and the roll), and the library calls were a sixth of
// its time. x is reduced to r in [-pi/4, pi/4] by k = round(2x / pi) with pi/2 split into three
// parts (exact products for |k| < 2^20), then Taylor polynomials up to r^15 (sin) and r^16 (cos),
// whose truncation error at pi/4 is below 1e-16. Within 2 units in the last place of std::sin
// and std::cos for |x| <= kSinCosFastRange (tests/unit/test_sin_cos.cpp); NaN gives NaN.
inline SinCos sinCos(double x) {
    if (!(std::abs(x) <= kSinCosFastRange)) return {std::sin(x), std::cos(x)};
    constexpr double kTwoOverPi = 0.6366197723675814;
    // pi/2 = kPiOver2Hi + kPiOver2Mid + kPiOver2Lo; the first two have 33 significant bits.
    constexpr double kPiOver2Hi = 1.5707963267341256, kPiOver2Mid = 6.077100506303966e-11,
                     kPiOver2Lo = 2.0222662487959506e-21;
    // Round to nearest by the 1.5 * 2^52 trick (valid for |x 2/pi| < 2^51; default rounding mode).
    constexpr double kRound = 6755399441055744.0;
    const double k = (x * kTwoOverPi + kRound) - kRound;
    const double r = ((x - k * kPiOver2Hi) - k * kPiOver2Mid) - k * kPiOver2Lo;
    const double z = r * r;
    // sin r = r (1 - z/3! + z^2/5! - ...), cos r = 1 - z/2! + z^2/4! - ..., Horner in z.
    const double s = r + r * z *
                             (-1.0 / 6.0 +
                              z * (1.0 / 120.0 +
                                   z * (-1.0 / 5040.0 +
                                        z * (1.0 / 362880.0 +
                                             z * (-1.0 / 39916800.0 +
                                                  z * (1.0 / 6227020800.0 + z * (-1.0 / 1307674368000.0)))))));
    const double c = 1.0 - 0.5 * z +
                     z * z *
                         (1.0 / 24.0 +
                          z * (-1.0 / 720.0 +
                               z * (1.0 / 40320.0 +
                                    z * (-1.0 / 3628800.0 +
                                         z * (1.0 / 479001600.0 +
                                              z * (-1.0 / 87178291200.0 + z * (1.0 / 20922789888000.0)))))));
    // Quadrant k mod 4 swaps and negates (as selects, not a switch: the angles are random).
    const std::int64_t q = static_cast<std::int64_t>(k);
    const double sinR = (q & 1) ? c : s;
    const double cosR = (q & 1) ? s : c;
    return {(q & 2) ? -sinR : sinR, ((q + 1) & 2) ? -cosR : cosR};
}

}  // namespace campath

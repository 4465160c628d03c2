#pragma once
#include <bit>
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

namespace detail {

// Two doubles and two 64-bit integers (GCC and Clang vector extensions: SSE2 on x86-64).
typedef double SinCosDouble2 __attribute__((vector_size(16)));
typedef std::int64_t SinCosInt2 __attribute__((vector_size(16)));

// The shared kernel of sinCos() and sinCosPair() for T = double or SinCosDouble2: x is reduced
// to r in [-pi/4, pi/4] by k = round(2x / pi) with pi/2 split into three parts (exact products
// for |k| < 2^20); s = sin r, c = cos r by Taylor polynomials up to r^15 and r^16, whose
// truncation error at pi/4 is below 1e-16. Returns k + 1.5 * 2^52, whose low bits are k mod 4.
template <class T>
inline T sinCosReduced(T x, T& s, T& c) {
    constexpr double kTwoOverPi = 0.6366197723675814;
    // pi/2 = kPiOver2Hi + kPiOver2Mid + kPiOver2Lo; the first two have 33 significant bits.
    constexpr double kPiOver2Hi = 1.5707963267341256, kPiOver2Mid = 6.077100506303966e-11,
                     kPiOver2Lo = 2.0222662487959506e-21;
    // Round to nearest by the 1.5 * 2^52 trick (valid for |x 2/pi| < 2^51; default rounding mode).
    constexpr double kRound = 6755399441055744.0;
    const T shifted = x * kTwoOverPi + kRound;
    const T k = shifted - kRound;
    const T r = ((x - k * kPiOver2Hi) - k * kPiOver2Mid) - k * kPiOver2Lo;
    const T z = r * r;
    // sin r = r (1 - z/3! + z^2/5! - ...), cos r = 1 - z/2! + z^2/4! - ..., by Estrin's scheme in
    // z (pairs of terms in parallel, then z^2 and z^4): a shorter dependency chain than Horner's.
    const T z2 = z * z, z4 = z2 * z2;
    const T sinTail = ((-1.0 / 6.0 + z * (1.0 / 120.0)) + z2 * (-1.0 / 5040.0 + z * (1.0 / 362880.0))) +
                      z4 * ((-1.0 / 39916800.0 + z * (1.0 / 6227020800.0)) + z2 * (-1.0 / 1307674368000.0));
    const T cosTail = ((1.0 / 24.0 + z * (-1.0 / 720.0)) + z2 * (1.0 / 40320.0 + z * (-1.0 / 3628800.0))) +
                      z4 * ((1.0 / 479001600.0 + z * (-1.0 / 87178291200.0)) + z2 * (1.0 / 20922789888000.0));
    s = r + (r * z) * sinTail;
    c = (1.0 - 0.5 * z) + z2 * cosTail;
    return shifted;
}

}  // namespace detail

// sin(x) and cos(x) together, inline and branch-light: the library calls were a sixth of the
// time of a camera pose. Within 2 units in the last place of std::sin and std::cos for
// |x| <= kSinCosFastRange (tests/core/test_sin_cos.cpp); NaN gives NaN.
inline SinCos sinCos(double x) {
    if (!(std::abs(x) <= kSinCosFastRange)) return {std::sin(x), std::cos(x)};
    double s, c;
    const double k = detail::sinCosReduced(x, s, c) - 6755399441055744.0;
    // Quadrant k mod 4 swaps and negates (as selects, not a switch: the angles are random).
    const std::int64_t q = static_cast<std::int64_t>(k);
    const double sinR = (q & 1) ? c : s;
    const double cosR = (q & 1) ? s : c;
    return {(q & 2) ? -sinR : sinR, ((q + 1) & 2) ? -cosR : cosR};
}

// sinCos(a) and sinCos(b) in one pass over two vector lanes: bit for bit the same results, in
// about the time of one (a camera pose needs the view angle's and the roll's).
inline void sinCosPair(double a, double b, SinCos& ofA, SinCos& ofB) {
    if (!(std::abs(a) <= kSinCosFastRange && std::abs(b) <= kSinCosFastRange)) {
        ofA = sinCos(a);
        ofB = sinCos(b);
        return;
    }
    using detail::SinCosDouble2;
    using detail::SinCosInt2;
    SinCosDouble2 s, c;
    const SinCosDouble2 shifted = detail::sinCosReduced(SinCosDouble2{a, b}, s, c);
    // The low mantissa bits of k + 1.5 * 2^52 are k's two's complement low bits.
    const SinCosInt2 q = std::bit_cast<SinCosInt2>(shifted);
    const SinCosInt2 swap = -(q & 1);  // all ones where k is odd
    const SinCosInt2 sBits = std::bit_cast<SinCosInt2>(s), cBits = std::bit_cast<SinCosInt2>(c);
    const SinCosInt2 sinR = (sBits & ~swap) | (cBits & swap);
    const SinCosInt2 cosR = (cBits & ~swap) | (sBits & swap);
    const SinCosInt2 sinSign = (q & 2) << 62, cosSign = ((q + 1) & 2) << 62;
    const SinCosInt2 sinBits = sinR ^ sinSign, cosBits = cosR ^ cosSign;
    const SinCosDouble2 sinV = std::bit_cast<SinCosDouble2>(sinBits);
    const SinCosDouble2 cosV = std::bit_cast<SinCosDouble2>(cosBits);
    ofA = {sinV[0], cosV[0]};
    ofB = {sinV[1], cosV[1]};
}

}  // namespace campath

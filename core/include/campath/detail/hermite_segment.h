#pragma once
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <glm/vec3.hpp>

namespace campath {

// One cubic Hermite segment C(u), u in [0, 1], from P0 (tangent T0) to P1 (tangent T1):
// C(u) = (2u^3 - 3u^2 + 1) P0 + (-2u^3 + 3u^2) P1 + (u^3 - 2u^2 + u) T0 + (u^3 - u^2) T1.
// Stored in power form C(u) = a u^3 + b u^2 + c u + d for fast evaluation.
class HermiteSegment {
public:
    HermiteSegment() = default;
    HermiteSegment(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& t0, const glm::dvec3& t1);

    // Position at u (not clamped); u == 0 and u == 1 return P0 and P1 exactly.
    glm::dvec3 position(double u) const;
    // First derivative dC/du at u (scene units per unit u).
    glm::dvec3 derivative(double u) const {
        return (3.0 * a_ * u + 2.0 * b_) * u + c_;
    }
    // |dC/du| at u: the integrand of the arc length.
    double speed(double u) const {
        const glm::dvec3 d = derivative(u);
        return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    }
    // |dC/du| at the N parameters u into out: the same values as speed(), two at a time in vector
    // registers (SSE2 on x86-64; the compiler's own vectorization of the plain loop spent a third
    // of its instructions on shuffles). The quadrature rules call this.
    template <int N>
    void speeds(const double (&u)[N], double (&out)[N]) const {
        int j = 0;
#if defined(__SSE2__)
        typedef double Double2 __attribute__((vector_size(16)));
        const glm::dvec3 a3 = 3.0 * a_, b2 = 2.0 * b_;
        const Double2 ax = {a3.x, a3.x}, ay = {a3.y, a3.y}, az = {a3.z, a3.z};
        const Double2 bx = {b2.x, b2.x}, by = {b2.y, b2.y}, bz = {b2.z, b2.z};
        const Double2 cx = {c_.x, c_.x}, cy = {c_.y, c_.y}, cz = {c_.z, c_.z};
        for (; j + 2 <= N; j += 2) {
            const Double2 v = {u[j], u[j + 1]};
            const Double2 x = (ax * v + bx) * v + cx;
            const Double2 y = (ay * v + by) * v + cy;
            const Double2 z = (az * v + bz) * v + cz;
            const Double2 r = static_cast<Double2>(_mm_sqrt_pd(static_cast<__m128d>(x * x + y * y + z * z)));
            out[j] = r[0];
            out[j + 1] = r[1];
        }
#endif
        for (; j < N; ++j) out[j] = speed(u[j]);
    }
    // Second derivative d2C/du2 at u.
    glm::dvec3 secondDerivative(double u) const { return 2.0 * (3.0 * a_) * u + 2.0 * b_; }
    // |d3C/du3|, the same for every u (6 |a| of the power form).
    double thirdDerivativeNorm() const {
        const glm::dvec3 a3 = 3.0 * a_;
        return 2.0 * std::sqrt(a3.x * a3.x + a3.y * a3.y + a3.z * a3.z);
    }

    const glm::dvec3& start() const { return p0_; }
    const glm::dvec3& end() const { return p1_; }
    // Length of the Bezier control polygon P0, P0 + T0/3, P1 - T1/3, P1: an upper bound of the
    // arc length, used as the segment's length scale.
    double controlPolygonLength() const;
    // An upper bound of |dC/du| on [0, 1] (sum of the derivative's coefficient norms), also a
    // scale for the rounding error of derivative() far from the origin.
    double derivativeBound() const;
    // True when the curve is a single point (P0 == P1 and both tangents zero): length 0.
    bool isPoint() const;

private:
    // 144 bytes: the start tangent T0 is c_, and the derivative's 3a and 2b are formed where they
    // are used (the same products, so the same bits as when they were stored).
    glm::dvec3 p0_{0.0}, p1_{0.0}, t1_{0.0};
    glm::dvec3 a_{0.0}, b_{0.0}, c_{0.0};  // power-form coefficients (d = p0_, c = T0)
};

}  // namespace campath

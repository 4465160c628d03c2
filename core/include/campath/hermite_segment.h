#pragma once
#include <cmath>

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
        return (a3_ * u + b2_) * u + c_;
    }
    // |dC/du| at u: the integrand of the arc length.
    double speed(double u) const {
        const glm::dvec3 d = derivative(u);
        return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    }
    // |dC/du| at the N parameters u into out: the same values as speed(), in one fixed-size loop
    // the compiler unrolls and vectorizes (the quadrature rules call this).
    template <int N>
    void speeds(const double (&u)[N], double (&out)[N]) const {
        const double ax = a3_.x, ay = a3_.y, az = a3_.z, bx = b2_.x, by = b2_.y, bz = b2_.z;
        const double cx = c_.x, cy = c_.y, cz = c_.z;
        for (int j = 0; j < N; ++j) {
            const double x = (ax * u[j] + bx) * u[j] + cx;
            const double y = (ay * u[j] + by) * u[j] + cy;
            const double z = (az * u[j] + bz) * u[j] + cz;
            out[j] = std::sqrt(x * x + y * y + z * z);
        }
    }
    // Second derivative d2C/du2 at u.
    glm::dvec3 secondDerivative(double u) const { return 2.0 * a3_ * u + b2_; }
    // |d3C/du3|, the same for every u (6 |a| of the power form).
    double thirdDerivativeNorm() const { return 2.0 * std::sqrt(a3_.x * a3_.x + a3_.y * a3_.y + a3_.z * a3_.z); }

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
    glm::dvec3 p0_{0.0}, p1_{0.0}, t0_{0.0}, t1_{0.0};
    glm::dvec3 a_{0.0}, b_{0.0}, c_{0.0};  // power-form coefficients (d = p0_)
    glm::dvec3 a3_{0.0}, b2_{0.0};         // 3a and 2b, for the derivative
};

}  // namespace campath

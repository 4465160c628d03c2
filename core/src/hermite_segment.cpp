#include "campath/detail/hermite_segment.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace campath {

HermiteSegment::HermiteSegment(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& t0,
                               const glm::dvec3& t1)
    : p0_(p0), p1_(p1), t1_(t1) {
    a_ = 2.0 * p0 - 2.0 * p1 + t0 + t1;
    b_ = -3.0 * p0 + 3.0 * p1 - 2.0 * t0 - t1;
    c_ = t0;
}

glm::dvec3 HermiteSegment::position(double u) const {
    if (u == 0.0) return p0_;
    if (u == 1.0) return p1_;
    return ((a_ * u + b_) * u + c_) * u + p0_;
}

double HermiteSegment::controlPolygonLength() const {
    const glm::dvec3 q1 = p0_ + c_ / 3.0;
    const glm::dvec3 q2 = p1_ - t1_ / 3.0;
    return glm::length(q1 - p0_) + glm::length(q2 - q1) + glm::length(p1_ - q2);
}

double HermiteSegment::derivativeBound() const {
    // Rounding in the power-form coefficients is relative to the points they came from.
    const double pointScale = glm::length(p0_) + glm::length(p1_);
    return glm::length(3.0 * a_) + glm::length(2.0 * b_) + glm::length(c_) + pointScale;
}

bool HermiteSegment::isPoint() const {
    return p0_ == p1_ && c_ == glm::dvec3(0.0) && t1_ == glm::dvec3(0.0);
}

}  // namespace campath

#include "campath/detail/view_direction.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "campath/detail/sin_cos.h"

namespace campath {
namespace {

// Below this |cross| the two directions count as numerically parallel or antipodal.
constexpr double kParallelSine = 1e-9;

glm::dvec3 normalizedOr(const glm::dvec3& v, const glm::dvec3& fallback) {
    const double len = glm::length(v);
    return len > 1e-300 ? v / len : fallback;
}

// Rodrigues: rotate v about unit axis k by the angle with cosine c and sine s.
glm::dvec3 rotateAbout(const glm::dvec3& v, const glm::dvec3& k, double c, double s) {
    return v * c + glm::cross(k, v) * s + k * (glm::dot(k, v) * (1.0 - c));
}

}  // namespace

GreatCircleArc::GreatCircleArc(const glm::dvec3& from, const glm::dvec3& to) : from_(from), to_(to) {
    const glm::dvec3 k = glm::cross(from, to);
    const double s = glm::length(k);
    const double c = glm::dot(from, to);
    angle_ = std::atan2(s, c);
    if (s > kParallelSine) {
        axis_ = k / s;
        perp_ = glm::cross(axis_, from);
        return;
    }
    if (c > 0.0) {  // same direction: stay at `from`
        angle_ = 0.0;
        perp_ = glm::dvec3(0.0);
        axis_ = glm::dvec3(0.0, 1.0, 0.0);
        return;
    }
    // Antipodal: turn about world up (its part normal to `from`), or world +X when from || up.
    ambiguous_ = true;
    glm::dvec3 axis = kWorldUp - glm::dot(kWorldUp, from) * from;
    if (glm::length(axis) < 1e-6) {
        const glm::dvec3 x(1.0, 0.0, 0.0);
        axis = x - glm::dot(x, from) * from;
    }
    axis_ = glm::normalize(axis);
    perp_ = glm::cross(axis_, from);
}

glm::dvec3 GreatCircleArc::at(double u) const {
    if (u >= 1.0) return to_;
    if (angle_ == 0.0 || u <= 0.0) return from_;
    return at(u, sinCos(u * angle_));
}

glm::dvec3 GreatCircleArc::rotate(const glm::dvec3& v, double u) const {
    if (angle_ == 0.0 || u <= 0.0) return v;
    const SinCos sc = sinCos(std::min(u, 1.0) * angle_);
    return rotateAbout(v, axis_, sc.cos, sc.sin);
}

double GreatCircleArc::maxAbsY() const {
    double best = std::max(std::abs(from_.y), std::abs(to_.y));
    if (angle_ == 0.0) return best;
    // y(phi) = cos(phi) from.y + sin(phi) perp.y = A cos(phi - phi0): extremes at phi0 + k pi, of
    // which one, psi, lies in [0, pi]; its cosine is +-from.y / A (the sign that makes sin(psi) =
    // +-perp.y / A >= 0). It is on the arc when psi <= angle, i.e. cos(psi) >= cos(angle).
    const double amplitude = std::sqrt(from_.y * from_.y + perp_.y * perp_.y);
    if (!(amplitude > 0.0)) return best;
    const double cosPsi = (perp_.y >= 0.0 ? from_.y : -from_.y) / amplitude;
    if (cosPsi >= sinCos(angle_).cos) best = std::max(best, amplitude);
    return best;
}

glm::dvec3 slerp(const glm::dvec3& a, const glm::dvec3& b, double u) {
    return GreatCircleArc(a, b).at(u);
}

glm::dvec3 rotateMinimal(const glm::dvec3& v, const glm::dvec3& from, const glm::dvec3& to) {
    const glm::dvec3 k = glm::cross(from, to);
    const double c = glm::dot(from, to);
    if (c <= -1.0 + 1e-12) return v;
    // Rodrigues with the unnormalised axis k = sin * axis: v c + k x v + k (k.v) / (1 + c).
    return v * c + glm::cross(k, v) + k * (glm::dot(k, v) / (1.0 + c));
}

ViewCurve::ViewCurve(ViewInterpolation mode, const glm::dvec3& before, const glm::dvec3& start,
                     const glm::dvec3& end, const glm::dvec3& after)
    : mode_(mode), startToEnd_(start, end) {
    if (mode_ != ViewInterpolation::Smooth) return;
    // The offsets are projected onto the tangent planes at the keys, so that the control points
    // either side of a key (Y of the segment before, X of the one after) sit at the same angle in
    // opposite directions: the angular velocity dD/du is continuous across keys (C1).
    const auto tangential = [](const glm::dvec3& d, const glm::dvec3& w) { return w - glm::dot(w, d) * d; };
    const glm::dvec3 x = normalizedOr(start + tangential(start, (end - before) / 6.0), start);
    const glm::dvec3 y = normalizedOr(end - tangential(end, (after - start) / 6.0), end);
    legs_ = std::make_unique<const std::array<GreatCircleArc, 3>>(
        std::array<GreatCircleArc, 3>{GreatCircleArc(start, x), GreatCircleArc(x, y), GreatCircleArc(y, end)});
}

ViewCurve::ViewCurve(const HermiteSegment& position, const HermiteSegment& lookAt, const glm::dvec3& start,
                     const glm::dvec3& end)
    : mode_(ViewInterpolation::LookAt),
      startToEnd_(start, end),
      curves_(std::make_unique<const std::array<HermiteSegment, 2>>(std::array<HermiteSegment, 2>{position, lookAt})) {}

ViewCurve::ViewCurve(const ViewCurve& other) : mode_(other.mode_), startToEnd_(other.startToEnd_) {
    if (other.legs_) legs_ = std::make_unique<const std::array<GreatCircleArc, 3>>(*other.legs_);
    if (other.curves_) curves_ = std::make_unique<const std::array<HermiteSegment, 2>>(*other.curves_);
}

ViewCurve& ViewCurve::operator=(const ViewCurve& other) {
    if (this != &other) *this = ViewCurve(other);
    return *this;
}

HermiteSegment ViewCurve::lookAtCurve(const glm::dvec3& before, const glm::dvec3& start, const glm::dvec3& end,
                                      const glm::dvec3& after) {
    return HermiteSegment(start, end, (end - before) * 0.5, (after - start) * 0.5);
}

glm::dvec3 ViewCurve::at(double u) const {
    if (mode_ == ViewInterpolation::Slerp || (mode_ == ViewInterpolation::LookAt && !curves_))
        return startToEnd_.at(u);
    if (mode_ == ViewInterpolation::LookAt) {
        if (u <= 0.0) return startToEnd_.from();
        if (u >= 1.0) return startToEnd_.at(1.0);
        const glm::dvec3 c = (*curves_)[0].position(u);
        const glm::dvec3 l = (*curves_)[1].position(u);
        const glm::dvec3 d = l - c;
        const double scale = 1.0 + std::max({std::abs(c.x), std::abs(c.y), std::abs(c.z), std::abs(l.x), std::abs(l.y), std::abs(l.z)});
        const double len = glm::length(d);
        if (len > 1e-12 * scale) return d / len;
        const glm::dvec3 along = (*curves_)[0].derivative(u);
        const double alongLen = glm::length(along);
        if (alongLen > 1e-300) return along / alongLen;
        return startToEnd_.at(u);
    }
    if (u <= 0.0) return startToEnd_.from();
    if (u >= 1.0) return startToEnd_.at(1.0);
    // De Casteljau with slerp: level 1 on precomputed arcs, then two more levels.
    const std::array<GreatCircleArc, 3>& legs = *legs_;
    const glm::dvec3 a = legs[0].at(u), b = legs[1].at(u), c = legs[2].at(u);
    const glm::dvec3 ab = slerp(a, b, u), bc = slerp(b, c, u);
    return slerp(ab, bc, u);
}

bool ViewCurve::staysAwayFromVertical(double sineLimit) const {
    const double maxY = std::sqrt(std::max(0.0, 1.0 - sineLimit * sineLimit));
    if (mode_ == ViewInterpolation::Slerp || (mode_ == ViewInterpolation::LookAt && !curves_))
        return startToEnd_.maxAbsY() < maxY;
    if (mode_ == ViewInterpolation::LookAt) {
        constexpr int kSamples = 32;
        const double limitAngle = std::asin(std::min(1.0, sineLimit));
        double step = 0.0, closest = std::numbers::pi;
        glm::dvec3 previous = at(0.0);
        for (int k = 0; k <= kSamples; ++k) {
            const glm::dvec3 d = at(static_cast<double>(k) / kSamples);
            step = std::max(step, std::acos(std::clamp(glm::dot(d, previous), -1.0, 1.0)));
            closest = std::min(closest, std::acos(std::min(1.0, std::abs(d.y))));
            previous = d;
        }
        return closest > limitAngle + 2.0 * step;
    }
    // |D'(u)| <= 3 * (largest control leg angle): between two samples 1/16 apart the direction
    // moves at most that / 16, so a sample farther than half of it from the zone is safe.
    const double legMax = std::max({(*legs_)[0].angle(), (*legs_)[1].angle(), (*legs_)[2].angle()});
    const double margin = 3.0 * legMax / 32.0;
    const double limitAngle = std::asin(std::min(1.0, sineLimit));
    for (int k = 0; k <= 16; ++k) {
        const glm::dvec3 d = at(k / 16.0);
        const double fromVertical = std::acos(std::min(1.0, std::abs(d.y)));
        if (fromVertical <= limitAngle + margin) return false;
    }
    return true;
}

glm::dvec3 ViewCurve::transport(const glm::dvec3& v, double u, const glm::dvec3& directionAtU) const {
    if (mode_ == ViewInterpolation::Slerp || (mode_ == ViewInterpolation::LookAt && !curves_))
        return startToEnd_.rotate(v, u);
    return rotateMinimal(v, startToEnd_.from(), directionAtU);
}

}  // namespace campath

#pragma once
#include <array>
#include <memory>

#include <glm/vec3.hpp>

#include "campath/path_settings.h"
#include "campath/detail/hermite_segment.h"
#include "campath/detail/sin_cos.h"

namespace campath {

// World up, the reference for "level" camera frames and for ambiguous 180-degree turns.
inline constexpr glm::dvec3 kWorldUp{0.0, 1.0, 0.0};

// The great-circle arc from unit `from` to unit `to`, evaluated without inverse trigonometry:
// at(u) = cos(u angle) from + sin(u angle) perp. Angle ~ 0 stays at `from`. Antipodal input
// (angle ~ 180 degrees, no unique great circle) turns about world up, or about world +X when
// `from` is parallel to up; ambiguous() then reports it.
class GreatCircleArc {
public:
    GreatCircleArc() = default;
    GreatCircleArc(const glm::dvec3& from, const glm::dvec3& to);

    // Unit direction at u in [0, 1]; u == 1 returns `to` exactly.
    glm::dvec3 at(double u) const;
    // at(u) from ofUAngle = sinCos(u * angle()), computed by the caller (sinCosPair with another
    // angle): the same result, inline.
    glm::dvec3 at(double u, const SinCos& ofUAngle) const {
        if (u >= 1.0) return to_;
        if (angle_ == 0.0 || u <= 0.0) return from_;
        return ofUAngle.cos * from_ + ofUAngle.sin * perp_;
    }
    // Rotate `v` by the rotation that carries `from` to at(u) about the arc's axis.
    glm::dvec3 rotate(const glm::dvec3& v, double u) const;
    // Angle between from and to, in radians, in [0, pi].
    double angle() const { return angle_; }
    // The start direction, as given.
    const glm::dvec3& from() const { return from_; }
    // Largest |y| (the sine of the elevation) of at(u) over u in [0, 1], exactly.
    double maxAbsY() const;
    // True when the turn was numerically antipodal and the world-up rule chose the circle.
    bool ambiguous() const { return ambiguous_; }

private:
    glm::dvec3 from_{0.0, 0.0, -1.0}, to_{0.0, 0.0, -1.0}, perp_{0.0}, axis_{0.0, 1.0, 0.0};
    double angle_ = 0.0;
    bool ambiguous_ = false;
};

// Spherical linear interpolation of unit vectors a and b (same rules as GreatCircleArc).
glm::dvec3 slerp(const glm::dvec3& a, const glm::dvec3& b, double u);

// Rotate `v` by the smallest rotation that carries unit `from` onto unit `to` (parallel transport
// along the shortest arc). Returns `v` unchanged when from and to are (nearly) opposite.
glm::dvec3 rotateMinimal(const glm::dvec3& v, const glm::dvec3& from, const glm::dvec3& to);

// The view direction D(u) along one segment i, from the unit directions of keys i-1 .. i+2
// (indices clamped by the caller: pass D_i for a missing D_{i-1}, D_{i+1} for a missing D_{i+2}).
//  Slerp:  slerp(D_i, D_{i+1}; u).
//  Smooth: spherical cubic Bezier D_i, X_i, Y_i, D_{i+1} by De Casteljau with slerp, where
//          X_i = normalize(D_i + P_i (D_{i+1} - D_{i-1}) / 6), Y_i = normalize(D_{i+1} - P_{i+1} (D_{i+2} - D_i) / 6)
//          with P_k w = w - (w . D_k) D_k the projection onto the tangent plane at D_k; it passes
//          through every D_i and is C1 in u across keys (X_i and Y_{i-1} at equal angles atan(|P_i w|)
//          on either side of D_i), hence C1 in time on a path (du/dt = v / |C'| is continuous at
//          keys: both segments share the tangent T_i and the speed v_i).
//  LookAt: normalize(L(u) - C(u)) for the segment's position curve C and look-at curve L (see
//          lookAtCurve); where |L(u) - C(u)| is below 1e-12 of the coordinates' scale, the path
//          direction normalize(C'(u)), then slerp(D_i, D_{i+1}; u). C1 in u wherever L != C.
class ViewCurve {
public:
    ViewCurve() = default;
    // Copies hold their own copy of the Smooth legs or LookAt curves.
    ViewCurve(const ViewCurve& other);
    ViewCurve& operator=(const ViewCurve& other);
    ViewCurve(ViewCurve&&) noexcept = default;
    ViewCurve& operator=(ViewCurve&&) noexcept = default;
    // Slerp or Smooth (a LookAt mode passed here behaves as Slerp: use the other constructor).
    ViewCurve(ViewInterpolation mode, const glm::dvec3& before, const glm::dvec3& start,
              const glm::dvec3& end, const glm::dvec3& after);
    // LookAt: the segment's position curve, its look-at curve, and the key directions D_i, D_{i+1}
    // (at(0) and at(1) return them exactly).
    ViewCurve(const HermiteSegment& position, const HermiteSegment& lookAt, const glm::dvec3& start,
              const glm::dvec3& end);

    // The look-at curve of segment i for ViewInterpolation::LookAt: the cubic Hermite from B_i to
    // B_{i+1} with Catmull-Rom tangents M_k = (B_{k+1} - B_{k-1}) / 2 (neighbours clamped at an
    // open path's ends, so M_0 = (B_1 - B_0) / 2), shared by both segments at a key: C1 in u.
    // Equal look-at points give the constant curve L(u) == B exactly.
    static HermiteSegment lookAtCurve(const glm::dvec3& before, const glm::dvec3& start, const glm::dvec3& end,
                                      const glm::dvec3& after);
    // True for LookAt: lookAtPoint() is defined.
    bool followsPoint() const { return mode_ == ViewInterpolation::LookAt; }
    // LookAt only: the look-at point L(u) (scene units).
    glm::dvec3 lookAtPoint(double u) const { return (*curves_)[1].position(u); }

    // Unit view direction at u in [0, 1].
    glm::dvec3 at(double u) const;
    // True for Slerp: at(u) is arc().at(u).
    bool isSlerp() const { return mode_ == ViewInterpolation::Slerp; }
    // The great-circle arc D_i -> D_{i+1}.
    const GreatCircleArc& arc() const { return startToEnd_; }
    // Carry vector v from the segment start to u: the arc's own rotation for Slerp, the minimal
    // rotation from D_i to `directionAtU` for Smooth.
    glm::dvec3 transport(const glm::dvec3& v, double u, const glm::dvec3& directionAtU) const;
    // Angle between the end directions (radians) and whether the Slerp turn was ambiguous.
    double turnAngle() const { return startToEnd_.angle(); }
    bool ambiguous() const { return mode_ == ViewInterpolation::Slerp && startToEnd_.ambiguous(); }
    // True when the direction provably keeps |cross(D(u), up)| >= sineLimit for all u (never
    // comes within asin(sineLimit) of straight up or down). Exact for Slerp; for Smooth a
    // conservative bound from 16 samples and the control polygon's turn rate; for LookAt 33
    // samples with a margin of twice the largest turn between neighbouring samples.
    bool staysAwayFromVertical(double sineLimit) const;

private:
    ViewInterpolation mode_ = ViewInterpolation::Slerp;
    GreatCircleArc startToEnd_;          // D_i -> D_{i+1}
    // Smooth only (null for Slerp and LookAt: on the heap, so that a Slerp segment pays 8 bytes
    // for it): D_i -> X_i, X_i -> Y_i, Y_i -> D_{i+1}. (D_i itself is startToEnd_.from().)
    std::unique_ptr<const std::array<GreatCircleArc, 3>> legs_;
    // LookAt only (else null): the position curve C and the look-at curve L.
    std::unique_ptr<const std::array<HermiteSegment, 2>> curves_;
};

}  // namespace campath

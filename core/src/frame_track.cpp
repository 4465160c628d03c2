#include "campath/detail/frame_track.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "campath/detail/sin_cos.h"

namespace campath {
namespace {

// Samples of the dense scan for zone boundaries (only for segments that may enter the zone),
// and bisection steps to refine each boundary.
constexpr int kScanSamples = 256;
constexpr int kBisections = 40;

glm::dvec3 perpendicularUnit(const glm::dvec3& v, const glm::dvec3& f) {
    const glm::dvec3 p = v - glm::dot(v, f) * f;
    const double len = glm::length(p);
    return len > 1e-12 ? p / len : levelRight(f);
}

// v (perpendicular to unit f) turned about f by angle a, right-handed.
glm::dvec3 turnAbout(const glm::dvec3& v, const glm::dvec3& f, double a) {
    const SinCos sc = sinCos(a);
    return v * sc.cos + glm::cross(f, v) * sc.sin;
}

// The u in (lo, hi] where inVerticalZone(view.at(u)) first differs from its value at lo.
double refineBoundary(const ViewCurve& view, double lo, double hi) {
    const bool atLo = inVerticalZone(view.at(lo));
    for (int i = 0; i < kBisections; ++i) {
        const double mid = 0.5 * (lo + hi);
        (inVerticalZone(view.at(mid)) == atLo ? lo : hi) = mid;
    }
    return hi;
}

}  // namespace

bool inVerticalZone(const glm::dvec3& d) {
    return d.x * d.x + d.z * d.z < kVerticalZoneSine * kVerticalZoneSine;
}

FrameTrack::FrameTrack(const ViewCurve& view, const glm::dvec3& entryRight) {
    if (view.staysAwayFromVertical(kVerticalZoneSine)) {
        exitRight_ = levelRight(view.at(1.0));
        return;
    }
    // Zone intervals by a dense scan with refined boundaries.
    struct Interval {
        double enter, exit;
    };
    std::vector<Interval> intervals;
    bool inside = inVerticalZone(view.at(0.0));
    double enter = 0.0;
    double prevU = 0.0;
    for (int k = 1; k <= kScanSamples; ++k) {
        const double u = k == kScanSamples ? 1.0 : static_cast<double>(k) / kScanSamples;
        const bool now = inVerticalZone(view.at(u));
        if (now != inside) {
            const double boundary = refineBoundary(view, prevU, u);
            if (now) enter = boundary;
            else intervals.push_back({enter, boundary});
            inside = now;
        }
        prevU = u;
    }
    if (inside) intervals.push_back({enter, 1.0});

    double sign = 1.0;
    exitRight_ = levelRight(view.at(1.0));
    for (const Interval& in : intervals) {
        Zone z;
        z.enter = in.enter;
        z.exit = in.exit;
        z.enterDirection = view.at(in.enter);
        z.enterRight = in.enter == 0.0 ? perpendicularUnit(entryRight, z.enterDirection)
                                       : sign * levelRight(z.enterDirection);
        z.signBefore = sign;
        if (in.exit < 1.0) {
            const glm::dvec3 d = view.at(in.exit);
            const glm::dvec3 carried = perpendicularUnit(rotateMinimal(z.enterRight, z.enterDirection, d), d);
            const glm::dvec3 level = levelRight(d);
            sign = glm::dot(carried, level) >= 0.0 ? 1.0 : -1.0;
            const glm::dvec3 target = sign * level;
            z.correction = std::atan2(glm::dot(glm::cross(carried, target), d), glm::dot(carried, target));
        } else {
            const glm::dvec3 d = view.at(1.0);
            exitRight_ = perpendicularUnit(rotateMinimal(z.enterRight, z.enterDirection, d), d);
        }
        zones_.push_back(z);
    }
    signAfter_ = sign;
    const bool endsInZone = !intervals.empty() && intervals.back().exit >= 1.0;
    if (!endsInZone) {
        exitRight_ = sign * levelRight(view.at(1.0));
        flips_ = sign < 0.0;
    }
}

glm::dvec3 FrameTrack::rightAt(double u, const glm::dvec3& forward) const {
    for (const Zone& z : zones_) {
        if (u < z.enter) return z.signBefore * levelRight(forward);
        if (u <= z.exit) {
            const glm::dvec3 carried = perpendicularUnit(rotateMinimal(z.enterRight, z.enterDirection, forward), forward);
            const double width = z.exit - z.enter;
            const double phi = width > 0.0 ? z.correction * ((u - z.enter) / width) : z.correction;
            return perpendicularUnit(turnAbout(carried, forward, phi), forward);
        }
    }
    return signAfter_ * levelRight(forward);
}

}  // namespace campath

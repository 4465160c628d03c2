#pragma once
#include <cstddef>
#include <vector>

#include "campath/hermite_segment.h"
#include "campath/path_settings.h"

namespace campath {

// Arc length s(u) of one Hermite segment and its inverse u(s), by one of the methods:
//  Accurate: adaptive Gauss-Kronrod (7/15) on pieces of u, each piece's error estimate below
//            1e-13 of the segment's control-polygon length; the inverse is a monotone cubic guess
//            refined by safeguarded Newton steps on a 7-point Gauss-Legendre partial integral.
//            Robust where |C'| -> 0 (cusps, zero tangents): Newton falls back to bisection.
//  Table:    the thesis' method: N equal u-steps, chord lengths summed, the nearest entry returned
//            (no interpolation). Its length is the chord sum.
class ArcLengthTable {
public:
    ArcLengthTable() = default;
    // Measures `curve` with `method`; `tableSamples` (>= 1) is used by Table only.
    ArcLengthTable(const HermiteSegment& curve, ArcLengthMethod method, int tableSamples);

    // Total length L of the segment (scene units, >= 0).
    double length() const { return length_; }
    // Parameter u in [0, 1] at arc length `distance` from the start; distance is clamped to
    // [0, length()]. A zero-length segment returns 0.
    double parameterAt(const HermiteSegment& curve, double distance) const;
    // Arc length from u = 0 to `u` (clamped to [0, 1]), by the same method.
    double distanceAt(const HermiteSegment& curve, double u) const;

    ArcLengthMethod method() const { return method_; }
    // Number of stored breakpoints (memory use is about 24 bytes each).
    std::size_t entryCount() const { return entries_.size(); }

private:
    struct Entry {
        double u;      // breakpoint parameter
        double s;      // arc length from 0 to u
        double speed;  // |C'(u)| (Accurate only)
    };
    std::vector<Entry> entries_;
    double length_ = 0.0;
    ArcLengthMethod method_ = ArcLengthMethod::Accurate;
};

}  // namespace campath

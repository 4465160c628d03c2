#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "campath/detail/hermite_segment.h"
#include "campath/path_settings.h"

namespace campath {

// One breakpoint of an arc-length table: the curve parameter u in [0, 1] and the arc length s
// from u = 0 to it (scene units). 16 bytes; a table is an array of them in increasing u and s,
// the first at (0, 0), the last at (1, length).
struct ArcLengthEntry {
    double u;
    double s;
};

// What a table knows of its segment besides its breakpoints.
struct ArcLengthMeasure {
    double length = 0.0;  // total arc length L (scene units, >= 0)
    double jerk = 0.0;    // |d3C/du3| (constant along a cubic; Accurate only), for the inverse's error bound
};

// Arc length s(u) of one Hermite segment and its inverse u(s), by one of the methods:
//  Accurate: adaptive Gauss-Kronrod (7/15) on pieces of u, each piece's error estimate below
//            1e-13 of the segment's control-polygon length; the inverse is a quintic Hermite
//            guess (from ds/du and d2s/du2 at the piece's two breakpoints, formed from the
//            curve's derivatives there when a piece is searched into: the table keeps only
//            (u, s), 16 bytes per breakpoint) refined by safeguarded Chebyshev steps (Newton plus
//            the second-order term) on a 5-point Gauss-Legendre integral from the nearer
//            breakpoint.
//            Robust where |C'| -> 0 (cusps, zero tangents): the iteration falls back to bisection.
//  Table:    the thesis' method: N equal u-steps, chord lengths summed, the nearest entry returned
//            (no interpolation). Its length is the chord sum.
//  TableLerp: the same table, linear interpolation between entries (Cinemachine's distance table).
//  Midpoint: adaptive chords (thesis appendix 7.2): a piece is split while the curve point at its
//            middle parameter lies farther than midpointTolerance from its chord; at least 4
//            pieces, so that a chord crossing an S-shaped piece at its middle is not accepted.
//  Variance: adaptive chords, split while integral |C(u) - l(u)|^2 du over the piece exceeds
//            varianceTolerance (l: the chord, linear in u; computed exactly by 4-point Gauss).
// Midpoint and Variance invert by linear interpolation along the chords, like TableLerp; their
// length is the chord sum. Adaptive methods stop at depth 24 or 2048 pieces.
//
// The static functions work on a table held anywhere (CameraPath keeps all its segments' tables
// in one ArcLengthPool); an ArcLengthTable object owns one table in its own array.
class ArcLengthTable {
public:
    // Upper bound on the breakpoints of one table: Table and TableLerp's steps plus one (the
    // adaptive methods stop at 2048 pieces).
    static constexpr std::size_t kMaxEntries = static_cast<std::size_t>(kMaxArcLengthSamples) + 1;

    // Measure `curve` with settings.arcLength and its parameters: out is replaced by the table's
    // breakpoints (its memory reused), the length and jerk returned.
    static ArcLengthMeasure build(const HermiteSegment& curve, const PathSettings& settings,
                                  std::vector<ArcLengthEntry>& out);
    // Parameter u in [0, 1] at arc length `distance` from the start of the table
    // entries[0 .. count) (count >= 2) built for `curve` by `method`; distance is clamped to
    // [0, measure.length]. A zero-length segment returns 0.
    static double parameterAt(const HermiteSegment& curve, ArcLengthMethod method, const ArcLengthEntry* entries,
                              std::size_t count, const ArcLengthMeasure& measure, double distance);
    // Arc length from u = 0 to `u` (clamped to [0, 1]) of the same table, by the same method.
    static double distanceAt(const HermiteSegment& curve, ArcLengthMethod method, const ArcLengthEntry* entries,
                             std::size_t count, const ArcLengthMeasure& measure, double u);

    ArcLengthTable() = default;
    // Measures `curve` with settings.arcLength and its parameters.
    ArcLengthTable(const HermiteSegment& curve, const PathSettings& settings);
    // Shorthand: default parameters but for the method and the table's step count (>= 1).
    ArcLengthTable(const HermiteSegment& curve, ArcLengthMethod method, int tableSamples);

    // Total length L of the segment (scene units, >= 0).
    double length() const { return measure_.length; }
    // parameterAt() and distanceAt() above on this table (a default-constructed table: 0).
    double parameterAt(const HermiteSegment& curve, double distance) const;
    double distanceAt(const HermiteSegment& curve, double u) const;

    ArcLengthMethod method() const { return method_; }
    // Number of stored breakpoints (16 bytes each).
    std::size_t entryCount() const { return entries_.size(); }

private:
    std::vector<ArcLengthEntry> entries_;
    ArcLengthMeasure measure_;
    ArcLengthMethod method_ = ArcLengthMethod::Accurate;
};

}  // namespace campath

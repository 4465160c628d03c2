#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "campath/detail/hermite_segment.h"
#include "campath/path_settings.h"

namespace campath {

// Arc length s(u) of one Hermite segment and its inverse u(s), by one of the methods:
//  Accurate: adaptive Gauss-Kronrod (7/15) on pieces of u, each piece's error estimate below
//            1e-13 of the segment's control-polygon length; the inverse is a quintic Hermite
//            guess (from ds/du and d2s/du2 at the breakpoints, formed when a piece is searched
//            into: the table keeps only the breakpoints' values, 40 bytes each) refined by safeguarded Chebyshev
//            steps (Newton plus the second-order term) on a 5-point Gauss-Legendre integral from
//            the nearer breakpoint.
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
class ArcLengthTable {
    static constexpr std::size_t kPrefetchBytes = 512;  // per array, for prefetch()

public:
    ArcLengthTable() = default;
    // Measures `curve` with settings.arcLength and its parameters.
    ArcLengthTable(const HermiteSegment& curve, const PathSettings& settings);
    // Re-measure in place (reusing the table's memory): the same as *this = ArcLengthTable(...).
    void assign(const HermiteSegment& curve, const PathSettings& settings);
    // Shorthand: default parameters but for the method and the table's step count (>= 1).
    ArcLengthTable(const HermiteSegment& curve, ArcLengthMethod method, int tableSamples);

    // Total length L of the segment (scene units, >= 0).
    double length() const { return length_; }
    // Parameter u in [0, 1] at arc length `distance` from the start; distance is clamped to
    // [0, length()]. A zero-length segment returns 0.
    double parameterAt(const HermiteSegment& curve, double distance) const;
    // Arc length from u = 0 to `u` (clamped to [0, 1]), by the same method.
    double distanceAt(const HermiteSegment& curve, double u) const;

    // Where the table's memory is (for prefetch() by a caller that keeps these apart from the
    // table: the hint can then be read before the table object itself).
    struct MemoryHint {
        const char* entries = nullptr;
        const char* slopes = nullptr;
        std::uint32_t entryBytes = 0, slopeBytes = 0;
    };
    MemoryHint memoryHint() const {
        return {reinterpret_cast<const char*>(entries_.data()), reinterpret_cast<const char*>(slopes_.data()),
                static_cast<std::uint32_t>(std::min(entries_.size() * sizeof(Entry), kPrefetchBytes)),
                static_cast<std::uint32_t>(std::min(slopes_.size() * sizeof(Slope), kPrefetchBytes))};
    }
    // Ask the cache for the memory of a table ahead of parameterAt() (a hint, no effect on
    // results): otherwise each step of the binary search may wait for another cache miss.
    static void prefetch(const MemoryHint& hint) {
        for (std::uint32_t b = 0; b < hint.entryBytes; b += 64) __builtin_prefetch(hint.entries + b);
        for (std::uint32_t b = 0; b < hint.slopeBytes; b += 64) __builtin_prefetch(hint.slopes + b);
    }

    ArcLengthMethod method() const { return method_; }
    // Number of stored breakpoints (16 bytes each, plus 24 for Accurate).
    std::size_t entryCount() const { return entries_.size(); }

private:

    // Midpoint / Variance: depth-first adaptive subdivision into chords.
    // assign()'s work, into entries_ and slopes_ as they are (assign gives them scratch memory).
    void build(const HermiteSegment& curve, const PathSettings& settings);
    void buildAdaptiveChords(const HermiteSegment& curve, const PathSettings& settings);

    struct Entry {
        double u;  // breakpoint parameter
        double s;  // arc length from 0 to u
    };

    // An Accurate breakpoint at u with arc length s, and the derivatives its guesses use.
    struct Breakpoint {
        double u, s;
        double speed;         // |C'(u)| = ds/du
        double inverseSpeed;  // 1 / speed (0 where speed is 0)
        double bend;   // d2u/ds2 = -(C'.C'') / |C'|^4 (0 where speed is ~0)
    };
    static Breakpoint accurateBreakpoint(const HermiteSegment& curve, double u, double s);
    // Append breakpoint b: its entry and its slope.
    void appendAccurate(const Breakpoint& b);

    // Accurate: the derivatives of u(s) at breakpoint k (parallel to entries_): what the guess of
    // the pieces on either side of it is formed from.
    struct Slope {
        double speed;         // |C'(u)| = ds/du (>= 0)
        double inverseSpeed;  // 1 / speed (0 where speed is 0)
        double bend;          // d2u/ds2 (0 where speed is ~0)
    };

    // Accurate: the inverse's initial guess for the piece [entries_[k], entries_[k + 1]], in the
    // piece's normalised coordinates x = (s - s_k) / (s_k+1 - s_k), u = u_k + h clamp(g(x), 0, 1),
    // g(x) = q1 x + q2 x^2 + ... + q5 x^5: the quintic Hermite with the end slopes and second
    // derivatives of u(s), or near a cusp (an end speed ~0) a monotone cubic (q4 = q5 = 0). Baked
    // in power form so that evaluation needs no division and a short chain of multiplications.
    struct Guess {
        double inverseDs;  // 1 / (s_k+1 - s_k)
        double q[5];       // q1 .. q5
    };
    // The guess of the piece from (e0, s0) to (e1, s1): a few multiplications and two divisions,
    // the same bits whenever it is formed.
    static Guess guessOf(const Entry& e0, const Slope& s0, const Entry& e1, const Slope& s1);

    std::vector<Entry> entries_;
    std::vector<Slope> slopes_;  // one per breakpoint (Accurate only)
    double length_ = 0.0;
    double jerk_ = 0.0;  // |d3C/du3| (constant along a cubic), for the inverse's error bound
    ArcLengthMethod method_ = ArcLengthMethod::Accurate;
};

}  // namespace campath

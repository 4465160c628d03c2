#include "campath/detail/arc_length_table.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <type_traits>
#include <utility>

#include <glm/geometric.hpp>

namespace campath {
namespace {

// Gauss-Kronrod 7/15 on [-1, 1] (QUADPACK qk15). Kronrod nodes; odd indices are the Gauss nodes.
constexpr std::array<double, 8> kKronrodNodes{
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr std::array<double, 8> kKronrodWeights{
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
// 7-point Gauss weights for nodes kKronrodNodes[1], [3], [5] (each +-) and [7] (= 0).
constexpr std::array<double, 4> kGaussWeights{
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

// Relative accuracy asked of the arc length, against the control-polygon length.
constexpr double kRelativeTolerance = 1e-13;
// Initial equal pieces per segment (more pieces: better inverse guesses, slower bake).
constexpr int kInitialPieces = 6;
constexpr int kMaxDepth = 40;
// Hard cap on pieces per segment: bounds memory and bake time for pathological input.
constexpr std::size_t kMaxPieces = 2048;

struct QuadratureResult {
    double kronrod;
    double gauss;
};

// The Kronrod and Gauss sums of one piece from its 15 node speeds (ordered as in nodesOf).
QuadratureResult combine(const double* f, double half) {
    double kronrod = f[14] * kKronrodWeights[7];
    double gauss = f[14] * kGaussWeights[3];
    for (int j = 0; j < 7; ++j) {
        const double pair = f[j] + f[7 + j];
        kronrod += kKronrodWeights[j] * pair;
        if (j % 2 == 1) gauss += kGaussWeights[j / 2] * pair;
    }
    return {kronrod * half, gauss * half};
}

// The 15 nodes of [lo, hi]: mid - half x_j, mid + half x_j (j < 7), mid.
void nodesOf(double lo, double hi, double* u) {
    const double half = 0.5 * (hi - lo);
    const double mid = 0.5 * (hi + lo);
    for (int j = 0; j < 7; ++j) {
        u[j] = mid - half * kKronrodNodes[j];
        u[7 + j] = mid + half * kKronrodNodes[j];
    }
    u[14] = mid;
}

QuadratureResult gaussKronrod15(const HermiteSegment& c, double lo, double hi) {
    double u[15], f[15];
    nodesOf(lo, hi, u);
    c.speeds(u, f);
    return combine(f, 0.5 * (hi - lo));
}

// Gauss-Kronrod on the N equal pieces of [0, 1], all 15 N speeds in one vectorized batch.
template <int N>
std::array<QuadratureResult, N> gaussKronrod15Pieces(const HermiteSegment& c) {
    double u[15 * N], f[15 * N];
    for (int p = 0; p < N; ++p) nodesOf(static_cast<double>(p) / N, p + 1 == N ? 1.0 : static_cast<double>(p + 1) / N, u + 15 * p);
    c.speeds(u, f);
    std::array<QuadratureResult, N> result;
    for (int p = 0; p < N; ++p)
        result[p] = combine(f + 15 * p, 0.5 * ((p + 1 == N ? 1.0 : static_cast<double>(p + 1) / N) - static_cast<double>(p) / N));
    return result;
}

// 7-point Gauss-Legendre integral of |C'| over [lo, hi] (lo > hi gives the negative).
double gauss7(const HermiteSegment& c, double lo, double hi) {
    const double half = 0.5 * (hi - lo);
    const double mid = 0.5 * (hi + lo);
    double u[7], f[7];
    for (int j = 0; j < 3; ++j) {
        u[j] = mid - half * kKronrodNodes[2 * j + 1];
        u[3 + j] = mid + half * kKronrodNodes[2 * j + 1];
    }
    u[6] = mid;
    c.speeds(u, f);
    double sum = f[6] * kGaussWeights[3];
    for (int j = 0; j < 3; ++j) sum += kGaussWeights[j] * (f[j] + f[3 + j]);
    return sum * half;
}

// 5-point Gauss-Legendre integral of |C'| over [lo, hi], for partial pieces during inversion
// (at most half an accepted piece, where it is as accurate as the 7-point rule on the whole),
// together with the speed at the Newton iterate `at`.
struct PartialIntegral {
    double integral;  // integral of |C'| over [lo, hi]
    double speed;     // |C'(at)|
};
[[gnu::always_inline]] inline PartialIntegral gauss5(const HermiteSegment& c, double lo, double hi, double at) {
    constexpr double x1 = 0.538469310105683091036314420700, x2 = 0.906179845938663992797626878299;
    constexpr double w0 = 0.568888888888888888888888888889, w1 = 0.478628670499366468041291514836,
                     w2 = 0.236926885056189087514264040720;
    const double half = 0.5 * (hi - lo);
    const double mid = 0.5 * (hi + lo);
    // The five nodes and `at` in one batch of six speeds (three vector square roots).
    const double u[6] = {mid - half * x1, mid + half * x1, mid - half * x2, mid + half * x2, mid, at};
    double f[6];
    c.speeds(u, f);
    return {(w0 * f[4] + w1 * (f[0] + f[1]) + w2 * (f[2] + f[3])) * half, f[5]};
}

// Adaptive-chord limits.
constexpr int kMinChordDepth = 2;   // at least 4 pieces
constexpr int kMaxChordDepth = 24;

// Distance from p to the segment [a, b].
double distanceToChord(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + t * ab));
}

// integral_lo^hi |C(u) - l(u)|^2 du, l the chord linear in u. The integrand is a polynomial of
// degree 6, so 4-point Gauss-Legendre is exact.
double chordVariance(const HermiteSegment& c, double lo, double hi, const glm::dvec3& a, const glm::dvec3& b) {
    constexpr double x[2] = {0.339981043584856264802665759103, 0.861136311594052575223946488893};
    constexpr double w[2] = {0.652145154862546142626936050778, 0.347854845137453857373063949222};
    const double half = 0.5 * (hi - lo), mid = 0.5 * (hi + lo);
    double sum = 0.0;
    for (int j = 0; j < 2; ++j) {
        for (double sign : {-1.0, 1.0}) {
            const double u = mid + sign * half * x[j];
            const double f = (u - lo) / (hi - lo);
            const glm::dvec3 d = c.position(u) - (a + f * (b - a));
            sum += w[j] * glm::dot(d, d);
        }
    }
    return sum * half;
}

// The derivatives of u(s) at a breakpoint at u: what the guesses of the pieces on either side of
// it are formed from. Computed on every search into a piece by this one function (the same bits
// each time; the table stores none of them).
struct Slope {
    double speed;         // |C'(u)| = ds/du (>= 0)
    double inverseSpeed;  // 1 / speed (0 where speed is 0)
    double bend;          // d2u/ds2 = -(C'.C'') / |C'|^4 (0 where speed is 0 or the quotient is not finite)
};
[[gnu::always_inline]] inline Slope slopeAt(const HermiteSegment& curve, double u) {
    const glm::dvec3 d1 = curve.derivative(u);
    const double speed2 = glm::dot(d1, d1);
    const double speed = std::sqrt(speed2);
    // d2u/ds2 = -s''/s'^3 with s'' = (C'.C'')/|C'|; meaningless (and unused) near a cusp.
    const double bend = speed2 > 0.0 ? -glm::dot(d1, curve.secondDerivative(u)) / (speed2 * speed2) : 0.0;
    return {speed, speed > 0.0 ? 1.0 / speed : 0.0, std::isfinite(bend) ? bend : 0.0};
}

// Accurate: the inverse's initial guess for the piece [e0, e1], in the piece's normalised
// coordinates x = (s - s0) / (s1 - s0), u = u0 + h clamp(g(x), 0, 1),
// g(x) = q1 x + q2 x^2 + ... + q5 x^5: the quintic Hermite with the end slopes and second
// derivatives of u(s), or near a cusp (an end speed ~0) a monotone cubic (q4 = q5 = 0). In power
// form so that evaluation needs a short chain of multiplications.
struct Guess {
    double inverseDs;  // 1 / (s1 - s0)
    double q[5];       // q1 .. q5
};
// The guess of the piece from (e0, s0) to (e1, s1): a few multiplications and two divisions,
// the same bits whenever it is formed. Inlined into parameterAt (on the hot path of evaluate).
[[gnu::always_inline]] inline Guess guessOf(const ArcLengthEntry& e0, const Slope& s0, const ArcLengthEntry& e1,
                                            const Slope& s1) {
    const double h = e1.u - e0.u;
    const double ds = e1.s - e0.s;
    Guess g{0.0, {1.0, 0.0, 0.0, 0.0, 0.0}};  // u linear in s
    if (!(ds > 0.0 && h > 0.0)) return g;  // a piece of zero length: never searched into
    g.inverseDs = 1.0 / ds;
    // End slopes du/ds = 1/|C'| and curvatures d2u/ds2, normalised to the piece.
    const double inverseH = 1.0 / h;
    const double mean = ds * inverseH;
    if (s0.speed > 1e-3 * mean && s1.speed > 1e-3 * mean) {
        // Quintic Hermite h5 + m0 h1 + m1 h4 + c0 h2 + c1 h3 from 0 to 1 (error O(h^6)):
        // h1 = x - 6x^3 + 8x^4 - 3x^5, h2 = (x^2 - 3x^3 + 3x^4 - x^5) / 2, h3 = (x^3 - 2x^4 + x^5) / 2,
        // h4 = -4x^3 + 7x^4 - 3x^5, h5 = 10x^3 - 15x^4 + 6x^5.
        const double m0 = mean * s0.inverseSpeed, m1 = mean * s1.inverseSpeed;
        const double c0 = s0.bend * ds * ds * inverseH, c1 = s1.bend * ds * ds * inverseH;
        g.q[0] = m0;
        g.q[1] = 0.5 * c0;
        g.q[2] = 10.0 - 6.0 * m0 - 4.0 * m1 - 1.5 * c0 + 0.5 * c1;
        g.q[3] = -15.0 + 8.0 * m0 + 7.0 * m1 + 1.5 * c0 - c1;
        g.q[4] = 6.0 - 3.0 * m0 - 3.0 * m1 - 0.5 * c0 + 0.5 * c1;
        return g;
    }
    // Near a cusp: the monotone cubic (3x^2 - 2x^3) + m0 (x^3 - 2x^2 + x) + m1 (x^3 - x^2)
    // with slopes clamped to [0, 3].
    const double m0 = std::clamp(s0.speed > 0.0 ? mean / s0.speed : 3.0, 0.0, 3.0);
    const double m1 = std::clamp(s1.speed > 0.0 ? mean / s1.speed : 3.0, 0.0, 3.0);
    g.q[0] = m0;
    g.q[1] = 3.0 - 2.0 * m0 - m1;
    g.q[2] = -2.0 + m0 + m1;
    return g;
}

// Midpoint / Variance: depth-first adaptive subdivision into chords, appended to out (empty);
// returns the chord sum.
double buildAdaptiveChords(const HermiteSegment& curve, const PathSettings& settings, std::vector<ArcLengthEntry>& out) {
    const bool byMidpoint = settings.arcLength == ArcLengthMethod::Midpoint;
    const double tolerance = byMidpoint ? settings.midpointTolerance : settings.varianceTolerance;
    struct Piece {
        double lo, hi;
        glm::dvec3 a, b;
        int depth;
    };
    std::array<Piece, kMaxChordDepth + 2> stack{};
    int top = 0;
    stack[top++] = {0.0, 1.0, curve.position(0.0), curve.position(1.0), 0};
    out.push_back({0.0, 0.0});
    double s = 0.0;
    while (top > 0) {
        const Piece p = stack[--top];
        const double mid = 0.5 * (p.lo + p.hi);
        const glm::dvec3 m = curve.position(mid);
        bool split = p.depth < kMinChordDepth;
        if (!split && p.depth < kMaxChordDepth && out.size() < kMaxPieces) {
            const double error = byMidpoint ? distanceToChord(m, p.a, p.b) : chordVariance(curve, p.lo, p.hi, p.a, p.b);
            split = error > tolerance;
        }
        if (split) {
            stack[top++] = {mid, p.hi, m, p.b, p.depth + 1};
            stack[top++] = {p.lo, mid, p.a, m, p.depth + 1};
            continue;
        }
        s += glm::length(p.b - p.a);
        out.push_back({p.hi, s});
    }
    return s;
}

}  // namespace

static_assert(kMaxPieces + 2 <= ArcLengthTable::kMaxEntries);

ArcLengthMeasure ArcLengthTable::build(const HermiteSegment& curve, const PathSettings& settings,
                                       std::vector<ArcLengthEntry>& out) {
    const ArcLengthMethod method = settings.arcLength;
    out.clear();  // keeps its memory for the new entries
    ArcLengthMeasure measure;
    if (curve.isPoint()) {
        out.push_back({0.0, 0.0});
        out.push_back({1.0, 0.0});
        return measure;
    }
    if (method == ArcLengthMethod::Midpoint || method == ArcLengthMethod::Variance) {
        measure.length = buildAdaptiveChords(curve, settings, out);
        return measure;
    }
    if (method == ArcLengthMethod::Table || method == ArcLengthMethod::TableLerp) {
        const int n = std::clamp(settings.arcLengthSamples, 1, kMaxArcLengthSamples);
        out.reserve(static_cast<std::size_t>(n) + 1);
        glm::dvec3 prev = curve.position(0.0);
        double s = 0.0;
        out.push_back({0.0, 0.0});
        for (int k = 1; k <= n; ++k) {
            const double u = k == n ? 1.0 : static_cast<double>(k) / n;
            const glm::dvec3 p = curve.position(u);
            s += glm::length(p - prev);
            prev = p;
            out.push_back({u, s});
        }
        measure.length = s;
        return measure;
    }

    // Accurate: adaptive Gauss-Kronrod, depth-first so the pieces come out in order of u.
    // Absolute tolerance for the whole segment: relative to its size, but never below the
    // rounding noise of |C'| (far from the origin a tiny segment's C' is mostly noise).
    measure.jerk = curve.thirdDerivativeNorm();
    const double scale = curve.controlPolygonLength();
    const double tolerance = std::max(kRelativeTolerance * scale, 1e-14 * curve.derivativeBound());
    out.reserve(kInitialPieces + 2);
    out.push_back({0.0, 0.0});
    double s = 0.0;
    struct Piece {
        double lo, hi;
        int depth;
    };
    std::array<Piece, kMaxDepth + 2> stack;  // no zero-fill: only pushed entries are read
    const std::array<QuadratureResult, kInitialPieces> initial = gaussKronrod15Pieces<kInitialPieces>(curve);
    for (int p = 0; p < kInitialPieces; ++p) {
        int top = 0;
        const double lo = static_cast<double>(p) / kInitialPieces;
        const double hi = p + 1 == kInitialPieces ? 1.0 : static_cast<double>(p + 1) / kInitialPieces;
        stack[top++] = {lo, hi, 0};
        while (top > 0) {
            const Piece piece = stack[--top];
            const QuadratureResult q = piece.depth == 0 ? initial[p] : gaussKronrod15(curve, piece.lo, piece.hi);
            const double allowed = tolerance * (piece.hi - piece.lo);
            if (std::abs(q.kronrod - q.gauss) <= allowed || piece.depth >= kMaxDepth || out.size() >= kMaxPieces) {
                s += q.kronrod;
                out.push_back({piece.hi, s});
                continue;
            }
            const double mid = 0.5 * (piece.lo + piece.hi);
            stack[top++] = {mid, piece.hi, piece.depth + 1};  // right half later
            stack[top++] = {piece.lo, mid, piece.depth + 1};  // left half first
        }
    }
    measure.length = s;
    return measure;
}

ArcLengthTable::ArcLengthTable(const HermiteSegment& curve, ArcLengthMethod method, int tableSamples)
    : ArcLengthTable(curve, [&] {
          PathSettings s;
          s.arcLength = method;
          s.arcLengthSamples = tableSamples;
          return s;
      }()) {}

ArcLengthTable::ArcLengthTable(const HermiteSegment& curve, const PathSettings& settings) : method_(settings.arcLength) {
    // Built in this thread's scratch array (it grows while the pieces are split), then copied at
    // its exact size.
    thread_local std::vector<ArcLengthEntry> scratch;
    measure_ = build(curve, settings, scratch);
    entries_.assign(scratch.begin(), scratch.end());
}

double ArcLengthTable::parameterAt(const HermiteSegment& curve, double distance) const {
    if (entries_.size() < 2) return 0.0;
    return parameterAt(curve, method_, entries_.data(), entries_.size(), measure_, distance);
}

double ArcLengthTable::distanceAt(const HermiteSegment& curve, double u) const {
    if (entries_.size() < 2) return 0.0;
    return distanceAt(curve, method_, entries_.data(), entries_.size(), measure_, u);
}

double ArcLengthTable::distanceAt(const HermiteSegment& curve, ArcLengthMethod method, const ArcLengthEntry* entries,
                                  std::size_t count, const ArcLengthMeasure& measure, double u) {
    u = std::clamp(u, 0.0, 1.0);
    if (measure.length == 0.0) return 0.0;
    const ArcLengthEntry* end = entries + count;
    const ArcLengthEntry* it = std::upper_bound(entries, end, u, [](double x, const ArcLengthEntry& e) { return x < e.u; });
    if (method != ArcLengthMethod::Accurate) {
        // Chord sum to the entry before u plus the chord to C(u).
        const ArcLengthEntry& e = *(it - 1);
        return e.s + glm::length(curve.position(u) - curve.position(e.u));
    }
    if (it == end) return measure.length;
    const ArcLengthEntry& e = *(it - 1);
    return e.s + gauss7(curve, e.u, u);
}

double ArcLengthTable::parameterAt(const HermiteSegment& curve, ArcLengthMethod method, const ArcLengthEntry* entries,
                                   std::size_t count, const ArcLengthMeasure& measure, double distance) {
    const double length = measure.length;
    if (!(distance > 0.0) || length == 0.0) return 0.0;
    if (distance >= length) return 1.0;
    // The piece [e0, e1]: e0 the last entry with s <= distance (entries[0].s == 0 < distance <
    // length == entries[count - 1].s), by a branch-free binary search.
    const ArcLengthEntry* base = entries;
    for (std::size_t len = count; len > 1;) {
        const std::size_t half = len / 2;
        base = base[half].s <= distance ? base + half : base;
        len -= half;
    }
    assert(base + 1 < entries + count);
    const ArcLengthEntry& e0 = base[0];
    const ArcLengthEntry& e1 = base[1];

    if (method == ArcLengthMethod::Table)  // nearest entry, as in the thesis
        return (distance - e0.s) <= (e1.s - distance) ? e0.u : e1.u;
    if (method != ArcLengthMethod::Accurate)  // linear along the chord
        return e0.u + (e1.u - e0.u) * ((distance - e0.s) / (e1.s - e0.s));

    const double h = e1.u - e0.u;
    const Guess guess = guessOf(e0, slopeAt(curve, e0.u), e1, slopeAt(curve, e1.u));
    const double x = (distance - e0.s) * guess.inverseDs;
    // Estrin's scheme, x ((q1 + q2 x) + x^2 ((q3 + q4 x) + x^2 q5)): few dependent steps.
    const double x2 = x * x;
    const double g = x * ((guess.q[0] + guess.q[1] * x) + x2 * ((guess.q[2] + guess.q[3] * x) + x2 * guess.q[4]));
    double u = e0.u + h * std::clamp(g, 0.0, 1.0);

    // Safeguarded Chebyshev iteration (Newton plus its second-order term) on f(u) = s(u) - distance,
    // bracket [lo, hi] with f(lo) < 0 < f(hi). The cube of the step bounds the error after it
    // (cubic convergence), so the usual case needs a single partial integral.
    double lo = e0.u, hi = e1.u;
    // Far inside the contract's 1e-9 L: the error must also be smooth in distance, or 1 kHz finite
    // differences of positions show it as speed error (1e-10 L measured 1e-5 relative there).
    const double tolerance = 1e-12 * length;
    const double jerk = measure.jerk;
    for (int iter = 0; iter < 100; ++iter) {
        // The partial integral from the nearer end of the piece.
        const bool fromStart = (u - e0.u) <= (e1.u - u);
        const PartialIntegral partial = fromStart ? gauss5(curve, e0.u, u, u) : gauss5(curve, u, e1.u, u);
        const double su = fromStart ? e0.s + partial.integral : e1.s - partial.integral;
        const double f = su - distance;
        const double speed = partial.speed;
        // s'' = C'.C'' / |C'|; |C''| bounds it and stays meaningful where |C'| -> 0 (cusps).
        const glm::dvec3 d1 = curve.derivative(u), d2 = curve.secondDerivative(u);
        const double bend2 = glm::dot(d2, d2);
        double next = u, errorBound = 0.0;
        if (speed > 0.0) {
            const double inverseSpeed = 1.0 / speed;
            const double step = f * inverseSpeed;
            const double s2 = glm::dot(d1, d2) * inverseSpeed;
            next = u - step - 0.5 * s2 * step * step * inverseSpeed;
            // |error after the step| <= (s''^2 / (2 s') + |s'''| / 6) |step|^3 with |s''| <= |C''|
            // and |s'''| <= |C''|^2 / |C'| + |d3C/du3|, doubled for the terms of higher order
            // (the step is small wherever the bound can pass).
            const double absStep = std::abs(step);
            errorBound = 2.0 * ((2.0 / 3.0) * bend2 * inverseSpeed + jerk * (1.0 / 6.0)) * absStep * absStep * absStep;
        }
        if (std::abs(f) <= tolerance) {
            // u is within the tolerance: one more step shrinks the remaining error, unless |C'| ~ 0
            // makes it unreliable (its bound exceeds the tolerance): then u stands.
            if (speed > 0.0 && errorBound <= tolerance) u = std::clamp(next, lo, hi);
            break;
        }
        if (f < 0.0) lo = u; else hi = u;
        if (speed > 0.0 && next > lo && next < hi) {
            u = next;
            if (errorBound <= tolerance) break;
            continue;
        }
        u = 0.5 * (lo + hi);
        if (hi - lo <= 1e-15) break;
    }
    return u;
}

}  // namespace campath

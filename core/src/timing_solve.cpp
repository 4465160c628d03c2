#include "campath/detail/timing_solve.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace campath {

MeanSpeedCoefficients meanSpeedCoefficients(bool stop0, bool stop1, double easeFraction) {
    const double alpha = std::clamp(easeFraction, 0.0, 0.5);
    if (stop0 && stop1) return {0.0, 0.0};
    if (stop0) return {0.0, 0.5 * (1.0 + alpha)};
    if (stop1) return {0.5 * (1.0 + alpha), 0.0};
    return {0.5, 0.5};
}

namespace {

// Solve the component of segments [a, b) of the run whose inner keys a+1..b-1 are free, in
// place on v (stops already 0). Returns false when it is overdetermined and inconsistent.
bool solveComponent(const PinnedRun& run, const std::vector<bool>& stop, std::size_t a, std::size_t b,
                    std::vector<double>& v) {
    const auto coefficients = [&](std::size_t j) { return meanSpeedCoefficients(stop[j], stop[j + 1], run.easeFraction); };
    if (stop[a] && stop[b]) {
        // b - a constraints, b - a - 1 unknowns: forwards, then the last constraint must agree.
        for (std::size_t j = a; j + 1 < b; ++j) {
            const MeanSpeedCoefficients c = coefficients(j);
            v[j + 1] = (run.meanSpeed[j] - c.c0 * v[j]) / c.c1;
        }
        const MeanSpeedCoefficients c = coefficients(b - 1);
        const double last = c.c0 * v[b - 1];
        return std::abs(last - run.meanSpeed[b - 1]) <= 1e-12 * run.meanSpeed[b - 1];
    }
    // Minimal-norm correction: (A A^T) y = r, tridiagonal, by the Thomas algorithm (A A^T is
    // symmetric positive definite: A has full row rank with at least one free end key).
    const std::size_t m = b - a;
    std::vector<double> diag(m), upper(m, 0.0), rhs(m);
    for (std::size_t r = 0; r < m; ++r) {
        const std::size_t j = a + r;
        const MeanSpeedCoefficients c = coefficients(j);
        const double f0 = stop[j] ? 0.0 : 1.0, f1 = stop[j + 1] ? 0.0 : 1.0;
        diag[r] = f0 * c.c0 * c.c0 + f1 * c.c1 * c.c1;
        if (r + 1 < m) upper[r] = f1 * c.c1 * coefficients(j + 1).c0;
        rhs[r] = run.meanSpeed[j] - (c.c0 * v[j] + c.c1 * v[j + 1]);
    }
    for (std::size_t r = 1; r < m; ++r) {
        const double factor = upper[r - 1] / diag[r - 1];
        diag[r] -= factor * upper[r - 1];
        rhs[r] -= factor * rhs[r - 1];
    }
    std::vector<double> y(m);
    for (std::size_t r = m; r-- > 0;) y[r] = (rhs[r] - (r + 1 < m ? upper[r] * y[r + 1] : 0.0)) / diag[r];
    for (std::size_t k = a; k <= b; ++k) {
        if (stop[k]) continue;
        double dv = 0.0;
        if (k < b) dv += coefficients(k).c0 * y[k - a];
        if (k > a) dv += coefficients(k - 1).c1 * y[k - 1 - a];
        v[k] += dv;
    }
    return true;
}

}  // namespace

RunSolution solvePinnedRun(const PinnedRun& run) {
    const std::size_t m = run.meanSpeed.size();
    assert(m >= 1 && run.velocity.size() == m + 1 && run.stop.size() == m + 1);
    std::vector<bool> stop = run.stop;
    RunSolution out;
    for (;;) {
        for (std::size_t j = 0; j < m; ++j) {
            if (stop[j] && stop[j + 1]) {  // a segment from rest to rest has mean speed 0
                out.conflictBegin = j;
                out.conflictEnd = j + 1;
                return out;
            }
        }
        std::vector<double> v(m + 1);
        for (std::size_t k = 0; k <= m; ++k) v[k] = stop[k] ? 0.0 : run.velocity[k];
        for (std::size_t a = 0; a < m;) {
            std::size_t b = a + 1;
            while (b < m && !stop[b]) ++b;
            if (!solveComponent(run, stop, a, b, v)) {
                out.conflictBegin = a;
                out.conflictEnd = b;
                return out;
            }
            a = b;
        }
        std::size_t worst = m + 1;
        for (std::size_t k = 0; k <= m; ++k)
            if (!stop[k] && !(v[k] > 0.0) && (worst > m || v[k] < v[worst])) worst = k;
        if (worst > m) {
            out.feasible = true;
            out.velocity = std::move(v);
            return out;
        }
        stop[worst] = true;
    }
}

std::optional<double> solveSpeedScale(const std::vector<ScaledSegment>& segments, double target) {
    double fixed = 0.0;       // seconds of segments without a free velocity
    double supremum = 0.0;    // limit of the free segments' time as w -> infinity (s -> 0)
    bool unbounded = false, anyFree = false;
    for (const ScaledSegment& g : segments) {
        if (!(g.length > 0.0) || !(g.a + g.b > 0.0)) continue;
        if (g.b > 0.0) {
            anyFree = true;
            if (g.a > 0.0) supremum += g.length / g.a;
            else unbounded = true;
        } else {
            fixed += g.length / g.a;
        }
    }
    const double rest = target - fixed;
    if (!anyFree || !(rest > 0.0) || (!unbounded && rest >= supremum)) return std::nullopt;
    // h(w) = sum L w / (a w + b) - rest over free segments: increasing, concave, h(0) = -rest.
    // Start at the root of the upper bound sum L w / b (exact when no free segment has a fixed
    // part): h <= 0 there, and Newton from the left of the root of a concave increasing function
    // climbs monotonically (quadratically near it).
    double inverseRate = 0.0;  // sum L / b
    for (const ScaledSegment& g : segments)
        if (g.length > 0.0 && g.b > 0.0) inverseRate += g.length / g.b;
    double lo = 0.0, hi = std::numeric_limits<double>::infinity(), w = rest / inverseRate;
    for (int iteration = 0; iteration < 100; ++iteration) {
        double h = -rest, slope = 0.0;
        for (const ScaledSegment& g : segments) {
            if (!(g.length > 0.0) || !(g.b > 0.0)) continue;
            const double q = g.a * w + g.b;
            h += g.length * w / q;
            slope += g.length * g.b / (q * q);
        }
        if (h == 0.0) break;
        if (h < 0.0) lo = w;
        else hi = w;
        double next = w - h / slope;
        if (!(next > lo && next < hi)) next = std::isfinite(hi) ? 0.5 * (lo + hi) : 2.0 * w;
        // Converged to a few ulps (Newton is quadratic here; the cap only guards rounding loops).
        const bool done = std::abs(next - w) <= 4.0 * std::numeric_limits<double>::epsilon() * w;
        w = next;
        if (done) break;
    }
    return 1.0 / w;
}

}  // namespace campath

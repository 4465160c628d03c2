#pragma once
// An independent, slow, high-precision arc-length reference for the tests: adaptive Simpson in
// long double on |C'(u)| of the Hermite formula written out again here (not campath's code).
#include <cmath>
#include <vector>

#include <glm/vec3.hpp>

namespace testing {

class ReferenceArcLength {
public:
    ReferenceArcLength(glm::dvec3 p0, glm::dvec3 p1, glm::dvec3 t0, glm::dvec3 t1, int panels = 1024)
        : p0_(p0), p1_(p1), t0_(t0), t1_(t1), panels_(panels) {
        cumulative_.assign(static_cast<std::size_t>(panels) + 1, 0.0L);
        for (int k = 0; k < panels; ++k)
            cumulative_[k + 1] = cumulative_[k] + integrate(static_cast<long double>(k) / panels, static_cast<long double>(k + 1) / panels);
    }

    long double length() const { return cumulative_.back(); }

    // Position from the Hermite basis functions directly.
    glm::dvec3 position(long double u) const {
        const long double u2 = u * u, u3 = u2 * u;
        const long double h0 = 2 * u3 - 3 * u2 + 1, h1 = -2 * u3 + 3 * u2, h2 = u3 - 2 * u2 + u, h3 = u3 - u2;
        glm::dvec3 r;
        for (int c = 0; c < 3; ++c)
            r[c] = static_cast<double>(h0 * p0_[c] + h1 * p1_[c] + h2 * t0_[c] + h3 * t1_[c]);
        return r;
    }

    long double distanceAt(long double u) const {
        const int k = std::min(panels_ - 1, static_cast<int>(u * panels_));
        return cumulative_[k] + integrate(static_cast<long double>(k) / panels_, u);
    }

    // u with distanceAt(u) == d, by bisection to ~1e-18.
    long double parameterAt(long double d) const {
        long double lo = 0, hi = 1;
        for (int i = 0; i < 80; ++i) {
            const long double mid = 0.5L * (lo + hi);
            (distanceAt(mid) < d ? lo : hi) = mid;
        }
        return 0.5L * (lo + hi);
    }

private:
    long double speed(long double u) const {
        const long double u2 = u * u;
        const long double d0 = 6 * u2 - 6 * u, d1 = -6 * u2 + 6 * u, d2 = 3 * u2 - 4 * u + 1, d3 = 3 * u2 - 2 * u;
        long double sum = 0;
        for (int c = 0; c < 3; ++c) {
            const long double v = d0 * p0_[c] + d1 * p1_[c] + d2 * t0_[c] + d3 * t1_[c];
            sum += v * v;
        }
        return std::sqrt(sum);
    }
    long double simpson(long double a, long double b, long double fa, long double fm, long double fb) const {
        return (b - a) / 6 * (fa + 4 * fm + fb);
    }
    long double adaptive(long double a, long double b, long double fa, long double fm, long double fb,
                         long double whole, long double tol, int depth) const {
        const long double m = 0.5L * (a + b), lm = 0.5L * (a + m), rm = 0.5L * (m + b);
        const long double flm = speed(lm), frm = speed(rm);
        const long double left = simpson(a, m, fa, flm, fm), right = simpson(m, b, fm, frm, fb);
        if (depth > 40 || std::fabs(left + right - whole) <= 15 * tol) return left + right + (left + right - whole) / 15;
        return adaptive(a, m, fa, flm, fm, left, tol / 2, depth + 1) + adaptive(m, b, fm, frm, fb, right, tol / 2, depth + 1);
    }
    long double integrate(long double a, long double b) const {
        if (b <= a) return 0;
        const long double fa = speed(a), fm = speed(0.5L * (a + b)), fb = speed(b);
        return adaptive(a, b, fa, fm, fb, simpson(a, b, fa, fm, fb), 1e-17L, 0);
    }

    glm::dvec3 p0_, p1_, t0_, t1_;
    int panels_;
    std::vector<long double> cumulative_;
};

}  // namespace testing

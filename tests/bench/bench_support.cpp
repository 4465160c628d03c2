#include "bench_support.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace campath_bench {
namespace {

using campath::Keyframe;
using glm::dvec3;

std::uint64_t splitMix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

dvec3 randomUnit(Random& r) {
    for (;;) {
        const dvec3 v(r.uniform(-1.0, 1.0), r.uniform(-1.0, 1.0), r.uniform(-1.0, 1.0));
        const double len = glm::length(v);
        if (len > 0.1 && len <= 1.0) return v / len;
    }
}

// Gauss-Legendre nodes and weights on [-1, 1], computed here (Newton on P_n in long double)
// rather than copied from campath or a table.
constexpr int kGaussOrder = 8;
struct GaussLegendre {
    std::array<long double, kGaussOrder> node{}, weight{};
    GaussLegendre() {
        constexpr int n = kGaussOrder;
        for (int i = 0; i < n; ++i) {
            long double x = std::cos(std::numbers::pi_v<long double> * (i + 0.75L) / (n + 0.5L));
            long double dp = 0.0L;
            for (int iter = 0; iter < 100; ++iter) {
                long double p0 = 1.0L, p1 = x;  // P_0, P_1
                for (int k = 2; k <= n; ++k) {
                    const long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n * (x * p1 - p0) / (x * x - 1.0L);  // P_n'(x)
                const long double dx = p1 / dp;
                x -= dx;
                if (std::fabs(dx) < 1e-21L) break;
            }
            node[i] = x;
            weight[i] = 2.0L / ((1.0L - x * x) * dp * dp);
        }
    }
};
const GaussLegendre& gaussLegendre() {
    static const GaussLegendre gl;
    return gl;
}

long double norm3(const long double v[3]) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

}  // namespace

// ---------------------------------------------------------------------------------------------
Random::Random(std::uint64_t seed) {
    for (auto& s : state_) s = splitMix64(seed);
}

std::uint64_t Random::next() {  // xoshiro256**
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
}

double Random::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
double Random::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
std::size_t Random::index(std::size_t n) { return static_cast<std::size_t>(uniform() * static_cast<double>(n)); }

campath::PathSettings settingsFor(campath::ArcLengthMethod method, int samples) {
    campath::PathSettings s;
    s.arcLength = method;
    if (method == campath::ArcLengthMethod::Table) s.arcLengthSamples = samples;
    return s;
}

campath::Document randomDocument(std::size_t keyCount, std::uint64_t seed, const campath::PathSettings& settings) {
    Random r(seed);
    std::vector<Keyframe> keys;
    keys.reserve(keyCount);
    dvec3 p(0.0, 2.0, 0.0);
    dvec3 heading(1.0, 0.0, 0.0);
    bool previousAtRest = false;
    const dvec3 up(0.0, 1.0, 0.0);
    for (std::size_t i = 0; i < keyCount; ++i) {
        // Heading of the step to the next key: a smooth wander, mostly level, kept in 1..40 of height.
        heading = glm::normalize(heading + 0.7 * randomUnit(r));
        heading.y *= 0.4;
        if (p.y > 40.0) heading.y = -std::abs(heading.y);
        if (p.y < 1.0) heading.y = std::abs(heading.y);
        heading = glm::normalize(heading);
        const double step = r.uniform(3.0, 20.0);

        Keyframe k;
        k.position = p;
        dvec3 view;
        const double pick = r.uniform();
        if (pick < 0.75) {  // ahead, with noise
            view = glm::normalize(heading + 0.35 * randomUnit(r));
        } else if (pick < 0.90) {  // sideways
            const dvec3 side = glm::normalize(glm::cross(heading, up));
            view = glm::normalize((r.uniform() < 0.5 ? 1.0 : -1.0) * side + 0.3 * heading + 0.2 * randomUnit(r));
        } else if (pick < 0.97) {  // steeply up or down
            view = glm::normalize(0.5 * heading + dvec3(0.0, r.uniform() < 0.5 ? 1.5 : -1.5, 0.0) + 0.1 * randomUnit(r));
        } else {  // anywhere, backwards included (loops the path)
            view = randomUnit(r);
        }
        k.lookAt = p + r.uniform(2.0, 40.0) * view;
        const bool atRest = !previousAtRest && r.uniform() < 0.05;
        k.velocity = atRest ? 0.0 : r.uniform(0.5, 12.0);
        previousAtRest = atRest;
        k.tangentLength = r.uniform() < 0.03 ? 0.0 : step * r.uniform(0.3, 1.5);
        k.fov = r.uniform(30.0, 90.0);
        k.roll = r.uniform(-20.0, 20.0);
        keys.push_back(k);
        p += step * heading;
    }
    campath::Document doc;
    doc.settings = settings;
    doc.keyframes = campath::KeyframeList(std::move(keys));
    return doc;
}

std::vector<double> randomTimes(double duration, std::size_t count, std::uint64_t seed) {
    Random r(seed);
    std::vector<double> t(count);
    for (double& x : t) x = r.uniform() * duration;
    return t;
}

// ---------------------------------------------------------------------------------------------
ReferencePath::ReferencePath(const campath::Document& document, int subintervals, const std::vector<double>* velocities)
    : subintervals_(subintervals) {
    const campath::PathSettings& st = document.settings;
    if (st.tangentMode != campath::TangentMode::View)
        throw std::invalid_argument("reference: only the \"view\" tangent mode is implemented");
    const auto& keys = document.keyframes.keys();
    const std::size_t n = keys.size();
    if (n < 2) throw std::invalid_argument("reference: needs at least 2 keys");
    const long double alpha = std::clamp(static_cast<long double>(st.easeFraction), 0.0L, 0.5L);
    sine_ = st.speedProfile == campath::SpeedProfile::Sine;

    // Tangents T_i = lambda_i * normalize(B_i - P_i), in long double.
    std::vector<std::array<long double, 3>> tangents(n);
    for (std::size_t i = 0; i < n; ++i) {
        long double d[3];
        for (int c = 0; c < 3; ++c)
            d[c] = static_cast<long double>(keys[i].lookAt[c]) - static_cast<long double>(keys[i].position[c]);
        const long double len = norm3(d);
        if (!(len > 0.0L)) throw std::invalid_argument("reference: lookAt == position is not supported");
        for (int c = 0; c < 3; ++c) tangents[i][c] = static_cast<long double>(keys[i].tangentLength) * d[c] / len;
    }

    const std::size_t count = st.closed ? n : n - 1;
    const auto velocity = [&](std::size_t k) -> long double { return velocities ? (*velocities)[k] : keys[k].velocity; };
    segments_.resize(count);
    durations_.resize(count);
    holds_.resize(count);
    starts_.resize(count + 1);
    starts_[0] = 0.0L;
    const GaussLegendre& gl = gaussLegendre();
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t j = (i + 1) % n;
        Segment& s = segments_[i];
        for (int c = 0; c < 3; ++c) {
            s.p0[c] = keys[i].position[c];
            s.p1[c] = keys[j].position[c];
            s.t0[c] = tangents[i][c];
            s.t1[c] = tangents[j][c];
        }
        s.va = velocity(i);
        s.vb = velocity(j);
        s.a = s.va == 0.0L ? 0.0L : alpha;
        s.b = s.vb == 0.0L ? 1.0L : 1.0L - alpha;
        s.mean = s.va * s.a + (s.va + s.vb) * (s.b - s.a) / 2.0L + s.vb * (1.0L - s.b);
        if (!(s.mean > 0.0L)) throw std::invalid_argument("reference: a segment never arrives");

        s.cumulative.resize(static_cast<std::size_t>(subintervals) + 1);
        s.cumulative[0] = 0.0L;
        long double sum = 0.0L;
        for (int j = 0; j < subintervals; ++j) {
            sum += integral(s, static_cast<long double>(j) / subintervals, static_cast<long double>(j + 1) / subintervals);
            s.cumulative[static_cast<std::size_t>(j) + 1] = sum;
        }
        // Convergence check with 8x coarser pieces.
        const int coarse = std::max(1, subintervals / 8);
        long double coarseSum = 0.0L;
        for (int j = 0; j < coarse; ++j)
            coarseSum += integral(s, static_cast<long double>(j) / coarse, static_cast<long double>(j + 1) / coarse);
        if (sum > 0.0L) selfCheck_ = std::max(selfCheck_, std::fabs(sum - coarseSum) / sum);

        durations_[i] = sum / s.mean;
        holds_[i] = keys[i].hold;
        const long double tail = !st.closed && i + 1 == count ? static_cast<long double>(keys[j].hold) : 0.0L;
        starts_[i + 1] = starts_[i] + holds_[i] + durations_[i] + tail;
    }
    (void)gl;
}

long double ReferencePath::speed(const Segment& s, long double u) const {
    // dC/du from the derivatives of the Hermite basis functions.
    const long double h00 = 6.0L * u * u - 6.0L * u;
    const long double h01 = -6.0L * u * u + 6.0L * u;
    const long double h10 = 3.0L * u * u - 4.0L * u + 1.0L;
    const long double h11 = 3.0L * u * u - 2.0L * u;
    long double d[3];
    for (int c = 0; c < 3; ++c) d[c] = h00 * s.p0[c] + h01 * s.p1[c] + h10 * s.t0[c] + h11 * s.t1[c];
    return norm3(d);
}

long double ReferencePath::integral(const Segment& s, long double lo, long double hi) const {
    const GaussLegendre& gl = gaussLegendre();
    const long double half = 0.5L * (hi - lo), mid = 0.5L * (hi + lo);
    long double sum = 0.0L;
    for (int k = 0; k < kGaussOrder; ++k) sum += gl.weight[k] * speed(s, mid + half * gl.node[k]);
    return sum * half;
}

long double ReferencePath::arcTo(const Segment& s, long double u) const {
    u = std::clamp(u, 0.0L, 1.0L);
    const long double x = u * subintervals_;
    const int j = std::min(static_cast<int>(x), subintervals_ - 1);
    const long double lo = static_cast<long double>(j) / subintervals_;
    return s.cumulative[static_cast<std::size_t>(j)] + integral(s, lo, u);
}

void ReferencePath::position(const Segment& s, long double u, long double out[3]) const {
    const long double u2 = u * u, u3 = u2 * u;
    const long double h00 = 2.0L * u3 - 3.0L * u2 + 1.0L;
    const long double h01 = -2.0L * u3 + 3.0L * u2;
    const long double h10 = u3 - 2.0L * u2 + u;
    const long double h11 = u3 - u2;
    for (int c = 0; c < 3; ++c) out[c] = h00 * s.p0[c] + h01 * s.p1[c] + h10 * s.t0[c] + h11 * s.t1[c];
}

long double ReferencePath::parameterAt(const Segment& s, long double distance) const {
    const long double total = s.cumulative.back();
    if (!(distance > 0.0L) || total == 0.0L) return 0.0L;
    if (distance >= total) return 1.0L;
    // Subinterval j with cumulative[j] <= distance < cumulative[j + 1], then bisection inside.
    const auto it = std::upper_bound(s.cumulative.begin(), s.cumulative.end(), distance);
    const std::size_t j = static_cast<std::size_t>(it - s.cumulative.begin()) - 1;
    long double lo = static_cast<long double>(j) / subintervals_;
    long double hi = static_cast<long double>(j + 1) / subintervals_;
    const long double base = s.cumulative[j];
    const long double from = lo;
    for (int iter = 0; iter < 80 && hi - lo > 0.0L; ++iter) {
        const long double mid = 0.5L * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        if (base + integral(s, from, mid) < distance) lo = mid; else hi = mid;
    }
    return 0.5L * (lo + hi);
}

long double ReferencePath::curvature(std::size_t i, long double u) const {
    const Segment& s = segments_[i];
    // First and second derivatives of the Hermite basis.
    const long double d00 = 6.0L * u * u - 6.0L * u, d01 = -d00;
    const long double d10 = 3.0L * u * u - 4.0L * u + 1.0L, d11 = 3.0L * u * u - 2.0L * u;
    const long double e00 = 12.0L * u - 6.0L, e01 = -e00;
    const long double e10 = 6.0L * u - 4.0L, e11 = 6.0L * u - 2.0L;
    long double d[3], e[3];
    for (int c = 0; c < 3; ++c) {
        d[c] = d00 * s.p0[c] + d01 * s.p1[c] + d10 * s.t0[c] + d11 * s.t1[c];
        e[c] = e00 * s.p0[c] + e01 * s.p1[c] + e10 * s.t0[c] + e11 * s.t1[c];
    }
    const long double cr[3] = {d[1] * e[2] - d[2] * e[1], d[2] * e[0] - d[0] * e[2], d[0] * e[1] - d[1] * e[0]};
    const long double sp = norm3(d);
    return sp > 0.0L ? norm3(cr) / (sp * sp * sp) : 0.0L;
}

long double ReferencePath::distanceFraction(std::size_t i, long double tau) const {
    const Segment& s = segments_[i];
    tau = std::clamp(tau, 0.0L, 1.0L);
    long double d;
    if (tau <= s.a) {
        d = s.va * tau;
    } else if (tau <= s.b && s.b > s.a) {
        const long double w = s.b - s.a, x = (tau - s.a) / w;
        // integral of (vb - va) w(x) over the ramp: W(x) = x^2 / 2 (linear, the default) or
        // x / 2 - sin(pi x) / (2 pi) (sine).
        const long double pi = std::numbers::pi_v<long double>;
        const long double W = sine_ ? 0.5L * x - std::sin(pi * x) / (2.0L * pi) : 0.5L * x * x;
        d = s.va * s.a + s.va * (tau - s.a) + (s.vb - s.va) * w * W;
    } else {
        d = s.va * s.a + (s.va + s.vb) * (s.b - s.a) / 2.0L + s.vb * (tau - s.b);
    }
    return d / s.mean;
}

long double ReferencePath::speedAt(std::size_t i, long double tau) const {
    const Segment& s = segments_[i];
    tau = std::clamp(tau, 0.0L, 1.0L);
    if (tau < s.a) return s.va;
    if (tau > s.b) return s.vb;
    if (!(s.b > s.a)) return s.vb;
    const long double x = (tau - s.a) / (s.b - s.a);
    const long double w = sine_ ? 0.5L * (1.0L - std::cos(std::numbers::pi_v<long double> * x)) : x;
    return s.va + (s.vb - s.va) * w;
}

void ReferencePath::positionAtDistance(std::size_t i, long double distance, long double out[3]) const {
    position(segments_[i], parameterAt(segments_[i], distance), out);
}

void ReferencePath::positionAtTime(long double t, long double out[3], std::size_t* segment) const {
    t = std::clamp(t, 0.0L, totalDuration());
    const auto it = std::upper_bound(starts_.begin(), starts_.end(), t);
    std::size_t i = static_cast<std::size_t>(it - starts_.begin());
    i = i == 0 ? 0 : i - 1;
    i = std::min(i, segments_.size() - 1);
    const long double tau = durations_[i] > 0.0L ? (t - starts_[i] - holds_[i]) / durations_[i] : 0.0L;
    positionAtDistance(i, distanceFraction(i, tau) * length(i), out);
    if (segment) *segment = i;
}

const std::vector<ReferencePath::SegmentSample>& ReferencePath::segmentSamples() const {
    if (!samples_.empty()) return samples_;
    Random r(0x5eed0001);
    constexpr int kPerSegment = 64;
    samples_.reserve(segments_.size() * kPerSegment);
    for (std::size_t i = 0; i < segments_.size(); ++i) {
        for (int k = 0; k < kPerSegment; ++k) {
            // Mostly random, plus the ramp corners and the middle.
            long double tau = r.uniform();
            if (k == 0) tau = rampStart(i);
            if (k == 1) tau = rampEnd(i);
            if (k == 2) tau = 0.5L;
            if (tau <= 0.0L || tau >= 1.0L) tau = 0.5L * (tau + 0.5L);  // stay inside the segment
            SegmentSample smp{i, tau, {}};
            positionAtDistance(i, distanceFraction(i, tau) * length(i), smp.point);
            samples_.push_back(smp);
        }
    }
    return samples_;
}

// ---------------------------------------------------------------------------------------------
Accuracy measureAccuracy(const campath::Document& document, const ReferencePath& ref,
                         campath::ArcLengthMethod method, int samples) {
    if (document.settings.speedProfile != campath::SpeedProfile::Linear)
        throw std::invalid_argument("reference: only the linear speed profile is implemented");
    campath::Document doc = document;
    doc.settings = settingsFor(method, samples);
    doc.settings.easeFraction = document.settings.easeFraction;
    const campath::CameraPath path(doc);
    if (path.segmentCount() != ref.segmentCount()) throw std::logic_error("segment count mismatch");

    Accuracy acc;
    acc.method = method == campath::ArcLengthMethod::Table ? "table" : "accurate";
    acc.samples = method == campath::ArcLengthMethod::Table ? samples : 0;
    const std::size_t segs = path.segmentCount();

    auto errorTo = [](const glm::dvec3& p, const long double q[3]) {
        long double d[3];
        for (int c = 0; c < 3; ++c) d[c] = static_cast<long double>(p[c]) - q[c];
        return norm3(d);
    };

    // Lengths, and positions per segment at the same normalised time.
    for (std::size_t i = 0; i < segs; ++i) {
        const long double L = ref.length(i);
        if (L > 0.0L)
            acc.maxLengthError = std::max(acc.maxLengthError, static_cast<double>(std::fabs(path.segment(i).length - L) / L));
    }
    double sum = 0.0;
    for (const ReferencePath::SegmentSample& smp : ref.segmentSamples()) {
        const campath::SegmentInfo info = path.segment(smp.segment);
        const double t = info.startTime + static_cast<double>(smp.tau) * info.duration;
        const campath::CameraPose pose = path.evaluate(t);
        const double e = static_cast<double>(errorTo(pose.position, smp.point) / ref.length(smp.segment));
        acc.maxPositionError = std::max(acc.maxPositionError, e);
        sum += e;
        ++acc.positionSamples;
    }
    acc.meanPositionError = sum / static_cast<double>(acc.positionSamples);

    // Absolute times, with the reference's own start times.
    const double total = std::min(path.duration(), static_cast<double>(ref.totalDuration()));
    for (double t : randomTimes(total, 20000, 0x5eed0002)) {
        const campath::CameraPose pose = path.evaluate(t);
        long double q[3];
        std::size_t seg = 0;
        ref.positionAtTime(t, q, &seg);
        acc.maxAbsoluteTimeError = std::max(acc.maxAbsoluteTimeError, static_cast<double>(errorTo(pose.position, q) / ref.length(seg)));
        ++acc.timeSamples;
    }

    // Speed at 1 kHz: windows [t - 2h, t + 2h] free of corners (segment ends, ramp start/end).
    constexpr double h = 1e-3;
    std::vector<double> corners;
    corners.reserve(3 * segs + 1);
    for (std::size_t i = 0; i < segs; ++i) {
        const campath::SegmentInfo info = path.segment(i);
        corners.push_back(info.startTime);
        corners.push_back(info.startTime + static_cast<double>(ref.rampStart(i)) * info.duration);
        corners.push_back(info.startTime + static_cast<double>(ref.rampEnd(i)) * info.duration);
    }
    corners.push_back(path.duration());
    std::sort(corners.begin(), corners.end());
    const std::size_t count = static_cast<std::size_t>(std::floor(path.duration() / h));
    campath::CameraPose ring[5];
    long double arcRing[5];  // reference s_i(pose.u) of each sample, in its own segment
    std::size_t corner = 0;
    double speedSum = 0.0;
    for (std::size_t k = 0; k <= count; ++k) {
        ring[k % 5] = path.evaluate(static_cast<double>(k) * h);
        arcRing[k % 5] = ref.arcLength(ring[k % 5].segment, ring[k % 5].u);
        if (k < 4) continue;
        const std::size_t c = k - 2;  // window centre
        const double t = static_cast<double>(c) * h;
        const double lo = t - 2.0 * h - 1e-9, hi = t + 2.0 * h + 1e-9;
        while (corner < corners.size() && corners[corner] < lo) ++corner;
        if (corner < corners.size() && corners[corner] <= hi) continue;
        const campath::CameraPose& mid = ring[c % 5];
        const campath::CameraPose& before = ring[(c - 1) % 5];
        const campath::CameraPose& after = ring[(c + 1) % 5];
        const std::size_t seg = mid.segment;
        if (before.segment != seg || after.segment != seg) continue;
        const double v = mid.speed;
        const double scale = std::max(v, 0.1);

        // ds/dt against the contract's profile (reference timing).
        const long double ds = arcRing[(c + 1) % 5] - arcRing[(c - 1) % 5];
        const long double tau = (static_cast<long double>(t) - ref.startTime(seg)) / ref.duration(seg);
        const double vRef = static_cast<double>(ref.speedAt(seg, tau));
        const double eArc = std::abs(static_cast<double>(ds / (2.0L * h)) - vRef) / std::max(vRef, 0.1);
        acc.maxArcSpeedError = std::max(acc.maxArcSpeedError, eArc);
        ++acc.arcSpeedSamples;

        // |dP/dt| by finite differences of positions, where 1 kHz resolves the turn.
        const double turn = static_cast<double>(ref.curvature(seg, mid.u)) * v * 4.0 * h;
        if (turn > kMaxFdTurn) {
            ++acc.speedSkippedCurved;
            continue;
        }
        const double d1 = glm::length(after.position - before.position) / (2.0 * h);
        const double d2 = glm::length(ring[(c + 2) % 5].position - ring[(c - 2) % 5].position) / (4.0 * h);
        const double estimate = (4.0 * d1 - d2) / 3.0;
        const double e = std::abs(estimate - v) / scale;
        acc.maxSpeedError = std::max(acc.maxSpeedError, e);
        speedSum += e;
        ++acc.speedSamples;
    }
    acc.meanSpeedError = acc.speedSamples ? speedSum / static_cast<double>(acc.speedSamples) : 0.0;
    return acc;
}

std::string accuracyLabel(const Accuracy& a) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "pos_err/L max %.2e mean %.2e, len_err/L %.2e, speed_err FD %.2e ds/dt %.2e",
                  a.maxPositionError, a.meanPositionError, a.maxLengthError, a.maxSpeedError, a.maxArcSpeedError);
    return buf;
}

}  // namespace campath_bench

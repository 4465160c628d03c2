// Arc length and motion quality report (issue 5): every arc-length method of the core, swept over
// its sample count or tolerance, next to an independent Boost.Math implementation, on a fixed set
// of paths, against the long-double reference of bench_support.h. Also the view smoothness at
// interior keys, "slerp" against "smooth".
//
//   arc_length_report [--quick] [--demo FILE] [--csv FILE] [--view-csv FILE] [--reps N]
//
// Prints Markdown tables to stdout; --csv / --view-csv also write them as CSV (for plotting, see
// docs/plot-arc-length.gp). --quick: a small sweep, a short random path and one timing
// repetition (the CTest entry). Exit 1 when an assertion fails (accuracy only, never timing):
//  - accurate is within the contract (max position error <= 1e-9 L) and beats table N = 10 in max
//    position error by more than 1000x on every path;
//  - every table/tableLerp/midpoint/variance sweep converges: length and position errors never
//    grow from coarse to fine and drop >= 5x (not midpoint's position error on paths with zero
//    tangents, where its criterion cannot converge); tableLerp beats table at the same N; the
//    tight Boost configurations agree with the reference (<= 1e-9 L) where there is no cusp;
//  - "smooth" has less than half of slerp's view angular-velocity jump at keys (max and mean) on
//    every path where slerp's jump is not negligible;
//  - every reference converged (self-check <= 1e-12).
// (The cusp path's position sample at the cusp itself found the accurate inverse's final Newton
// step at |C'| ~ 0, fixed in the core; the accurate checks keep it fixed.)
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <time.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/roots.hpp>
#include <glm/geometric.hpp>

#include "bench_support.h"
#include "campath/detail/arc_length_table.h"
#include "campath/camera_path.h"
#include "campath/detail/hermite_segment.h"
#include "campath/scene_file.h"
#include "campath/detail/speed_ramp.h"

#ifndef CAMPATH_DEMO_FILE
#define CAMPATH_DEMO_FILE "assets/demo.json"
#endif

namespace {

using campath::ArcLengthMethod;
using campath::CameraPath;
using campath::Document;
using campath::HermiteSegment;
using campath::Keyframe;
using campath::PathSettings;
using campath_bench::ReferencePath;
using glm::dvec3;

// ---------------------------------------------------------------------------------------------
// The paths.

struct NamedPath {
    std::string name;
    std::string description;
    Document doc;
    bool zeroSpeed = false;    // has cusps (C'(u) = 0 inside a segment): the cusp path
    bool zeroTangent = false;  // has a key with tangent length 0 (|C'| = 0 at that key)
};

Keyframe key(dvec3 p, dvec3 dir, double tangentLength, double velocity) {
    Keyframe k;
    k.position = p;
    k.lookAt = p + 4.0 * glm::normalize(dir);
    k.tangentLength = tangentLength;
    k.velocity = velocity;
    return k;
}

// A conical spiral: 5 turns, 6 keys per turn, radius 8 shrinking to 0.25 (curvature up to ~4 per
// unit), slowly rising; views along the spiral, tangents 1.3 x the chord (bulging past the circle).
Document spiralDocument() {
    std::vector<Keyframe> keys;
    const int perTurn = 6, turns = 5, n = perTurn * turns + 1;
    auto point = [&](int i) {
        const double theta = 2.0 * std::numbers::pi * i / perTurn;
        const double r = 8.0 * std::pow(0.25 / 8.0, static_cast<double>(i) / (n - 1));
        return std::pair<dvec3, double>{dvec3(r * std::cos(theta), 2.0 + 0.05 * theta, r * std::sin(theta)), r};
    };
    for (int i = 0; i < n; ++i) {
        const auto [p, r] = point(i);
        const dvec3 prev = point(std::max(i - 1, 0)).first, next = point(std::min(i + 1, n - 1)).first;
        const double chord = glm::length(next - prev) / (i == 0 || i == n - 1 ? 1.0 : 2.0);
        keys.push_back(key(p, next - prev, 1.3 * chord, 0.5 + 0.5 * r));
    }
    Document doc;
    doc.keyframes = campath::KeyframeList(std::move(keys));
    return doc;
}

// Cusps and zero tangents: segment 0 and 4 have T_i + T_{i+1} = 6 (P_{i+1} - P_i), so C'(1/2) = 0
// (a cusp in the middle); key 2 has a zero tangent and is at rest, segment 2 has zero tangents at
// both ends (a straight line with |C'| -> 0 at both ends), segments 3 and 5 one zero tangent.
Document cuspDocument() {
    std::vector<Keyframe> keys;
    keys.push_back(key({0, 2, 0}, {3, 2, 0}, std::sqrt(30.0 * 30.0 + 20.0 * 20.0), 3.0));
    keys.push_back(key({10, 2, 0}, {3, -2, 0}, std::sqrt(30.0 * 30.0 + 20.0 * 20.0), 3.0));
    keys.push_back(key({10, 2, 10}, {1, 0, 1}, 0.0, 0.0));
    keys.push_back(key({20, 2, 10}, {1, 0, 0}, 0.0, 2.0));
    keys.push_back(key({30, 5, 0}, {0, 0, -1}, 15.0, 4.0));
    keys.push_back(key({35, 5, -5}, {2, 0, -1}, std::sqrt(30.0 * 30.0 + 15.0 * 15.0), 2.0));
    keys.push_back(key({40, 3, -10}, {0, -1, -1}, 0.0, 1.0));
    Document doc;
    doc.keyframes = campath::KeyframeList(std::move(keys));
    return doc;
}

// ---------------------------------------------------------------------------------------------
// An independent implementation a user could pick instead: Boost.Math. Hand-written Hermite basis,
// length by boost::math::quadrature::gauss_kronrod<double, 15>::integrate (adaptive, relative
// tolerance `tol`), inverse u(s) by boost::math::tools::newton_raphson_iterate on s(u) - d
// (`digits` binary digits of u).
//  pieces == 0 ("naive"): stores only L; s(u) is integrated from 0 at every Newton step.
//  pieces == n ("tabled"): s at n equal u-steps stored at bake; the inverse finds the piece by
//                binary search, guesses linearly inside it and integrates from the piece start.
//                It also works around what Boost 1.74's adaptive gauss_kronrod does on short
//                intervals: it compares the K15 - G7 difference of the rule mapped to [-1, 1]
//                (not multiplied by (b - a) / 2) with tol * |integral|, so the relative
//                tolerance it enforces is tol * (b - a) / 2; below ~1e-15 it recurses to
//                max_depth (2^15 rule calls). The tabled variant passes tol / ((b - a) / 2).

struct BoostConfig {
    double tol;  // relative tolerance of gauss_kronrod::integrate
    int digits;  // newton_raphson_iterate's digits
    int pieces;  // 0: naive; n: cumulative table of n equal u-steps
};

class BoostArc {
public:
    BoostArc() = default;
    BoostArc(const dvec3& p0, const dvec3& p1, const dvec3& t0, const dvec3& t1, BoostConfig config)
        : p0_(p0), p1_(p1), t0_(t0), t1_(t1), config_(config) {
        if (config.pieces > 0) {
            cumulative_.resize(static_cast<std::size_t>(config.pieces) + 1, 0.0);
            for (int k = 0; k < config.pieces; ++k)
                cumulative_[k + 1] = cumulative_[k] + integral(static_cast<double>(k) / config.pieces,
                                                               static_cast<double>(k + 1) / config.pieces);
            length_ = cumulative_.back();
        } else {
            length_ = integral(0.0, 1.0);
        }
    }
    double length() const { return length_; }
    std::size_t storedDoubles() const { return 1 + cumulative_.size(); }
    dvec3 position(double u) const {
        const double u2 = u * u, u3 = u2 * u;
        return (2.0 * u3 - 3.0 * u2 + 1.0) * p0_ + (-2.0 * u3 + 3.0 * u2) * p1_ + (u3 - 2.0 * u2 + u) * t0_ +
               (u3 - u2) * t1_;
    }
    double speed(double u) const {
        const double u2 = u * u;
        return glm::length((6.0 * u2 - 6.0 * u) * (p0_ - p1_) + (3.0 * u2 - 4.0 * u + 1.0) * t0_ + (3.0 * u2 - 2.0 * u) * t1_);
    }
    double integral(double lo, double hi) const {
        if (!(hi > lo)) return 0.0;
        auto f = [this](double x) { return speed(x); };
        const double tol = config_.pieces > 0 ? std::min(config_.tol / (0.5 * (hi - lo)), 1e-3) : config_.tol;
        return boost::math::quadrature::gauss_kronrod<double, 15>::integrate(f, lo, hi, 15, tol);
    }
    double parameterAt(double distance) const {
        if (!(distance > 0.0) || length_ == 0.0) return 0.0;
        if (distance >= length_) return 1.0;
        double lo = 0.0, hi = 1.0, base = 0.0, guess = distance / length_;
        if (!cumulative_.empty()) {
            const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), distance);
            const std::size_t k = static_cast<std::size_t>(it - cumulative_.begin()) - 1;
            const double n = static_cast<double>(config_.pieces);
            lo = static_cast<double>(k) / n;
            hi = static_cast<double>(k + 1) / n;
            base = cumulative_[k];
            const double ds = cumulative_[k + 1] - base;
            guess = lo + (hi - lo) * (ds > 0.0 ? (distance - base) / ds : 0.5);
        }
        auto f = [&](double u) { return std::make_pair(base + integral(lo, u) - distance, speed(u)); };
        std::uintmax_t iterations = 100;
        return boost::math::tools::newton_raphson_iterate(f, guess, lo, hi, config_.digits, iterations);
    }

private:
    dvec3 p0_{0.0}, p1_{0.0}, t0_{0.0}, t1_{0.0};
    BoostConfig config_{1e-8, 26, 0};
    double length_ = 0.0;
    std::vector<double> cumulative_;
};

// ---------------------------------------------------------------------------------------------
// What the metrics look at: a path evaluated at time t, with its own segment timing.

struct Eval {
    dvec3 position{0.0};
    double speed = 0.0;  // profile speed at t (what the user asked for)
    std::size_t segment = 0;
    double u = 0.0, tau = 0.0;
};

class Subject {
public:
    virtual ~Subject() = default;
    virtual std::size_t segmentCount() const = 0;
    virtual double length(std::size_t i) const = 0;
    virtual double start(std::size_t i) const = 0;
    virtual double duration(std::size_t i) const = 0;
    virtual double totalDuration() const = 0;
    virtual Eval at(double t) const = 0;
};

class CampathSubject : public Subject {
public:
    explicit CampathSubject(const Document& doc) : path_(doc) {
        for (std::size_t i = 0; i < path_.segmentCount(); ++i) info_.push_back(path_.segment(i));
    }
    std::size_t segmentCount() const override { return info_.size(); }
    double length(std::size_t i) const override { return info_[i].length; }
    double start(std::size_t i) const override { return info_[i].startTime; }
    double duration(std::size_t i) const override { return info_[i].duration; }
    double totalDuration() const override { return path_.duration(); }
    Eval at(double t) const override {
        const campath::CameraPose pose = path_.evaluate(t);
        const campath::SegmentInfo& s = info_[pose.segment];
        const double tau = s.duration > 0.0 ? std::clamp((t - s.startTime) / s.duration, 0.0, 1.0) : 0.0;
        return {pose.position, pose.speed, pose.segment, pose.u, tau};
    }
    const CameraPath& path() const { return path_; }

private:
    CameraPath path_;
    std::vector<campath::SegmentInfo> info_;
};

// The segments of a baked path as HermiteSegments (the same P_i and T_i as the path uses).
std::vector<HermiteSegment> curvesOf(const CameraPath& path) {
    std::vector<HermiteSegment> curves;
    for (std::size_t i = 0; i < path.segmentCount(); ++i)
        curves.emplace_back(path.curvePoint(i, 0.0), path.curvePoint(i, 1.0), path.keyTangent(i), path.keyTangent(i + 1));
    return curves;
}

class BoostSubject : public Subject {
public:
    BoostSubject(const Document& doc, const CameraPath& path, BoostConfig config) {
        const PathSettings& st = path.settings();
        const auto& keys = doc.keyframes.keys();
        double t = 0.0;
        for (std::size_t i = 0; i < path.segmentCount(); ++i) {
            Segment s;
            s.arc = BoostArc(path.curvePoint(i, 0.0), path.curvePoint(i, 1.0), path.keyTangent(i), path.keyTangent(i + 1), config);
            s.ramp = campath::SpeedRamp(keys[i].velocity, keys[i + 1].velocity, st.easeFraction, st.speedProfile);
            s.start = t;
            s.duration = s.ramp.meanSpeed() > 0.0 ? s.arc.length() / s.ramp.meanSpeed() : 0.0;
            t += s.duration;
            segments_.push_back(s);
        }
        total_ = t;
    }
    std::size_t segmentCount() const override { return segments_.size(); }
    double length(std::size_t i) const override { return segments_[i].arc.length(); }
    double start(std::size_t i) const override { return segments_[i].start; }
    double duration(std::size_t i) const override { return segments_[i].duration; }
    double totalDuration() const override { return total_; }
    Eval at(double t) const override {
        t = std::clamp(t, 0.0, total_);
        auto it = std::upper_bound(segments_.begin(), segments_.end(), t, [](double x, const Segment& s) { return x < s.start; });
        std::size_t i = it == segments_.begin() ? 0 : static_cast<std::size_t>(it - segments_.begin()) - 1;
        const Segment& s = segments_[i];
        Eval e;
        e.segment = i;
        e.tau = s.duration > 0.0 ? std::clamp((t - s.start) / s.duration, 0.0, 1.0) : 0.0;
        e.u = s.arc.parameterAt(s.duration * s.ramp.distanceAt(e.tau));
        e.position = s.arc.position(e.u);
        e.speed = s.ramp.speedAt(e.tau);
        return e;
    }
    const BoostArc& arc(std::size_t i) const { return segments_[i].arc; }

private:
    struct Segment {
        BoostArc arc;
        campath::SpeedRamp ramp;
        double start = 0.0, duration = 0.0;
    };
    std::vector<Segment> segments_;
    double total_ = 0.0;
};

// ---------------------------------------------------------------------------------------------
// Accuracy and motion metrics of one subject against the reference.

struct Quality {
    double posErrMax = 0, posErrRelMax = 0, posErrRelMean = 0;  // units; / L_i
    double lenErrRelMax = 0;
    double fdMax = 0, fdMean = 0;      // |dP/dt| (1 kHz FD, Richardson) vs profile speed, relative
    double arcMax = 0;                 // reference ds/dt at the path's u (1 kHz) vs profile speed
    double stepMax = 0, stepMean = 0;  // 60 fps: | |P_k+1 - P_k| - |R_k+1 - R_k| | / |R_k+1 - R_k|
    double stepVdtMax = 0;             // 60 fps: | |P_k+1 - P_k| - vbar dt | / (vbar dt)
    std::size_t fdSamples = 0, fdSkipped = 0, arcSamples = 0, frames = 0;
};

long double distL(const dvec3& p, const long double q[3]) {
    long double s = 0.0L;
    for (int c = 0; c < 3; ++c) {
        const long double d = static_cast<long double>(p[c]) - q[c];
        s += d * d;
    }
    return std::sqrt(s);
}

// Reference point at the path's own (segment, tau): the contract's fraction of the true length.
void idealPoint(const ReferencePath& ref, std::size_t seg, double tau, long double out[3]) {
    ref.positionAtDistance(seg, ref.distanceFraction(seg, tau) * ref.length(seg), out);
}

Quality measure(const Subject& subject, const ReferencePath& ref, double speedFloor = 0.1) {
    Quality q;
    const std::size_t segs = subject.segmentCount();
    if (segs != ref.segmentCount()) throw std::logic_error("segment count mismatch");
    for (std::size_t i = 0; i < segs; ++i) {
        const long double L = ref.length(i);
        if (L > 0.0L) q.lenErrRelMax = std::max(q.lenErrRelMax, static_cast<double>(std::fabs(subject.length(i) - L) / L));
    }
    // Positions at the same normalised time of each segment (fixed seeded samples).
    double sum = 0.0;
    std::size_t count = 0;
    for (const ReferencePath::SegmentSample& smp : ref.segmentSamples()) {
        const double t = subject.start(smp.segment) + static_cast<double>(smp.tau) * subject.duration(smp.segment);
        const Eval e = subject.at(t);
        const double err = static_cast<double>(distL(e.position, smp.point));
        q.posErrMax = std::max(q.posErrMax, err);
        const double rel = err / static_cast<double>(ref.length(smp.segment));
        q.posErrRelMax = std::max(q.posErrRelMax, rel);
        sum += rel;
        ++count;
    }
    q.posErrRelMean = count ? sum / static_cast<double>(count) : 0.0;

    // Speed at 1 kHz, windows [t - 2h, t + 2h] free of segment ends and ramp corners.
    constexpr double h = 1e-3;
    std::vector<double> corners;
    for (std::size_t i = 0; i < segs; ++i) {
        corners.push_back(subject.start(i));
        corners.push_back(subject.start(i) + static_cast<double>(ref.rampStart(i)) * subject.duration(i));
        corners.push_back(subject.start(i) + static_cast<double>(ref.rampEnd(i)) * subject.duration(i));
    }
    corners.push_back(subject.totalDuration());
    std::sort(corners.begin(), corners.end());
    const std::size_t n = static_cast<std::size_t>(std::floor(subject.totalDuration() / h));
    Eval ring[5];
    long double arcRing[5];
    std::size_t corner = 0;
    double fdSum = 0.0;
    for (std::size_t k = 0; k <= n; ++k) {
        ring[k % 5] = subject.at(static_cast<double>(k) * h);
        arcRing[k % 5] = ref.arcLength(ring[k % 5].segment, ring[k % 5].u);
        if (k < 4) continue;
        const std::size_t c = k - 2;
        const double t = static_cast<double>(c) * h;
        const double lo = t - 2.0 * h - 1e-9, hi = t + 2.0 * h + 1e-9;
        while (corner < corners.size() && corners[corner] < lo) ++corner;
        if (corner < corners.size() && corners[corner] <= hi) continue;
        const Eval& mid = ring[c % 5];
        const Eval& before = ring[(c - 1) % 5];
        const Eval& after = ring[(c + 1) % 5];
        if (before.segment != mid.segment || after.segment != mid.segment) continue;
        const double v = mid.speed, scale = std::max(v, speedFloor);
        const double ds = static_cast<double>(arcRing[(c + 1) % 5] - arcRing[(c - 1) % 5]) / (2.0 * h);
        q.arcMax = std::max(q.arcMax, std::abs(ds - v) / scale);
        ++q.arcSamples;
        const double turn = static_cast<double>(ref.curvature(mid.segment, mid.u)) * v * 4.0 * h;
        if (turn > campath_bench::kMaxFdTurn) {
            ++q.fdSkipped;
            continue;
        }
        const double d1 = glm::length(after.position - before.position) / (2.0 * h);
        const double d2 = glm::length(ring[(c + 2) % 5].position - ring[(c - 2) % 5].position) / (4.0 * h);
        const double e = std::abs((4.0 * d1 - d2) / 3.0 - v) / scale;
        q.fdMax = std::max(q.fdMax, e);
        fdSum += e;
        ++q.fdSamples;
    }
    q.fdMean = q.fdSamples ? fdSum / static_cast<double>(q.fdSamples) : 0.0;

    // 60 fps frame steps against the ideal steps (reference points at the same segment and tau).
    constexpr double dt = 1.0 / 60.0;
    const std::size_t frames = static_cast<std::size_t>(std::floor(subject.totalDuration() / dt));
    Eval prev = subject.at(0.0);
    long double prevRef[3];
    idealPoint(ref, prev.segment, prev.tau, prevRef);
    double stepSum = 0.0;
    for (std::size_t k = 1; k <= frames; ++k) {
        const Eval cur = subject.at(static_cast<double>(k) * dt);
        long double curRef[3];
        idealPoint(ref, cur.segment, cur.tau, curRef);
        const double step = glm::length(cur.position - prev.position);
        long double d2 = 0.0L;
        for (int c = 0; c < 3; ++c) d2 += (curRef[c] - prevRef[c]) * (curRef[c] - prevRef[c]);
        const double ideal = static_cast<double>(std::sqrt(d2));
        const double e = std::abs(step - ideal) / std::max(ideal, speedFloor * dt);
        q.stepMax = std::max(q.stepMax, e);
        stepSum += e;
        const double vbar = 0.5 * (prev.speed + cur.speed);
        q.stepVdtMax = std::max(q.stepVdtMax, std::abs(step - vbar * dt) / (std::max(vbar, speedFloor) * dt));
        ++q.frames;
        prev = cur;
        std::copy(curRef, curRef + 3, prevRef);
    }
    q.stepMean = q.frames ? stepSum / static_cast<double>(q.frames) : 0.0;
    return q;
}

// ---------------------------------------------------------------------------------------------
// Cost: bake time per segment, evaluation time per sample (u(s) and C(u) at random segment and
// distance), memory per segment. Medians over `reps` repetitions.

struct Cost {
    double bakeUsPerSegment = 0, evalNsPerSample = 0;
    double bytesPerSegment = 0, entriesPerSegment = 0;
    std::size_t maxEntries = 0;
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

volatile double gSink = 0.0;

struct Lookup {
    std::size_t segment;
    double fraction;
};
std::vector<Lookup> lookups(std::size_t segments, std::size_t count) {
    campath_bench::Random r(0x5eed0005);
    std::vector<Lookup> out(count);
    for (Lookup& l : out) l = {r.index(segments), r.uniform()};
    return out;
}

// CPU time of this thread (seconds): on a shared machine, wall time also counts the time the
// thread waits for a core; CPU time does not (caches shared with other work still add noise).
double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Repeat `body` (one pass, returns the number of items done) until at least minSeconds of CPU
// time have passed in each repetition's batch; returns the median CPU seconds per item.
double timePerItem(int reps, double minSeconds, const std::function<std::size_t()>& body) {
    std::vector<double> perItem;
    for (int r = 0; r < reps; ++r) {
        std::size_t items = 0;
        const double t0 = threadCpuSeconds();
        double t1;
        do {
            items += body();
            t1 = threadCpuSeconds();
        } while (t1 - t0 < minSeconds);
        perItem.push_back((t1 - t0) / static_cast<double>(items));
    }
    return median(perItem);
}

Cost campathCost(const std::vector<HermiteSegment>& curves, const PathSettings& settings, int reps, double minSeconds,
                 std::size_t lookupCount) {
    Cost c;
    std::vector<campath::ArcLengthTable> tables(curves.size());
    c.bakeUsPerSegment = 1e6 * timePerItem(reps, minSeconds, [&] {
        for (std::size_t i = 0; i < curves.size(); ++i) tables[i] = campath::ArcLengthTable(curves[i], settings);
        return curves.size();
    });
    double entries = 0.0;
    for (const auto& t : tables) {
        entries += static_cast<double>(t.entryCount());
        c.maxEntries = std::max(c.maxEntries, t.entryCount());
    }
    c.entriesPerSegment = entries / static_cast<double>(curves.size());
    c.bytesPerSegment = 32.0 * c.entriesPerSegment + static_cast<double>(sizeof(campath::ArcLengthTable));
    std::vector<Lookup> ls = lookups(curves.size(), lookupCount);
    for (Lookup& l : ls) l.fraction *= tables[l.segment].length();
    c.evalNsPerSample = 1e9 * timePerItem(reps, minSeconds, [&] {
        double acc = 0.0;
        for (const Lookup& l : ls) {
            const double u = tables[l.segment].parameterAt(curves[l.segment], l.fraction);
            acc += curves[l.segment].position(u).x;
        }
        gSink = gSink + acc;
        return ls.size();
    });
    return c;
}

Cost boostCost(const CameraPath& path, BoostConfig config, int reps, double minSeconds, std::size_t lookupCount) {
    Cost c;
    const std::size_t n = path.segmentCount();
    std::vector<BoostArc> arcs(n);
    c.bakeUsPerSegment = 1e6 * timePerItem(reps, minSeconds, [&] {
        for (std::size_t i = 0; i < n; ++i)
            arcs[i] = BoostArc(path.curvePoint(i, 0.0), path.curvePoint(i, 1.0), path.keyTangent(i), path.keyTangent(i + 1), config);
        return n;
    });
    // Stored per segment for the arc length: L (and the table); the curve is stored by the path.
    c.bytesPerSegment = static_cast<double>(arcs.empty() ? 0 : arcs[0].storedDoubles() * sizeof(double));
    c.entriesPerSegment = arcs.empty() ? 0.0 : static_cast<double>(arcs[0].storedDoubles()) - 1.0;
    std::vector<Lookup> ls = lookups(n, lookupCount);
    for (Lookup& l : ls) l.fraction *= arcs[l.segment].length();
    c.evalNsPerSample = 1e9 * timePerItem(reps, minSeconds, [&] {
        double acc = 0.0;
        for (const Lookup& l : ls) acc += arcs[l.segment].position(arcs[l.segment].parameterAt(l.fraction)).x;
        gSink = gSink + acc;
        return ls.size();
    });
    return c;
}

// ---------------------------------------------------------------------------------------------
// View smoothness: angular velocity of the view direction just before and after each interior
// key, by one-sided finite differences in t (step h, extrapolated to the key from h/2 and 3h/2).

struct ViewJump {
    double maxJump = 0, meanJump = 0;  // |omega+ - omega-| (degrees per second)
    double maxRelJump = 0;             // jump / max(|omega-|, |omega+|)
    double maxOmega = 0;               // largest |omega| at a key
    std::size_t keys = 0;
};

dvec3 forwardAt(const CameraPath& path, double t) { return path.evaluate(t).frame.forward; }

// Angular velocity vector (radians per second) that carries a to b in time h.
dvec3 omega(const dvec3& a, const dvec3& b, double h) {
    const dvec3 axis = glm::cross(a, b);
    const double s = glm::length(axis);
    if (!(s > 0.0)) return dvec3(0.0);
    return axis / s * (std::atan2(s, glm::dot(a, b)) / h);
}

ViewJump viewJump(const Document& doc, campath::ViewInterpolation mode) {
    Document d = doc;
    d.settings.viewInterpolation = mode;
    d.settings.arcLength = ArcLengthMethod::Accurate;
    const CameraPath path(d);
    constexpr double h = 1e-4;
    ViewJump j;
    double sum = 0.0;
    const double deg = 180.0 / std::numbers::pi;
    for (std::size_t k = 1; k + 1 < path.keyframeCount(); ++k) {
        if (path.segment(k - 1).duration < 4.0 * h || path.segment(k).duration < 4.0 * h) continue;
        const double t = path.keyframeTime(k);
        const dvec3 m2 = forwardAt(path, t - 2 * h), m1 = forwardAt(path, t - h), c = forwardAt(path, t);
        const dvec3 p1 = forwardAt(path, t + h), p2 = forwardAt(path, t + 2 * h);
        const dvec3 before = 1.5 * omega(m1, c, h) - 0.5 * omega(m2, m1, h);
        const dvec3 after = 1.5 * omega(c, p1, h) - 0.5 * omega(p1, p2, h);
        const double jump = glm::length(after - before) * deg;
        const double mag = std::max(glm::length(before), glm::length(after)) * deg;
        j.maxJump = std::max(j.maxJump, jump);
        j.maxOmega = std::max(j.maxOmega, mag);
        if (mag > 1e-3) j.maxRelJump = std::max(j.maxRelJump, jump / mag);
        sum += jump;
        ++j.keys;
    }
    j.meanJump = j.keys ? sum / static_cast<double>(j.keys) : 0.0;
    return j;
}

// ---------------------------------------------------------------------------------------------
// The sweep.

struct Config {
    std::string method;  // accurate, table, tableLerp, midpoint, variance, boost
    std::string param;   // "N=10", "tol=1e-3", ...
    double value = 0.0;  // N or tolerance (0 for accurate)
    PathSettings settings;
    bool boost = false;
    BoostConfig boostConfig{};
};

std::string fmtParam(const char* name, double v, bool integer) {
    char b[64];
    if (integer) std::snprintf(b, sizeof b, "%s=%d", name, static_cast<int>(v));
    else std::snprintf(b, sizeof b, "%s=%.0e", name, v);
    return b;
}

std::vector<Config> sweep(bool quick) {
    std::vector<Config> out;
    auto add = [&](ArcLengthMethod m, const char* name, const char* pname, double v, bool integer) {
        Config c;
        c.method = name;
        c.value = v;
        c.param = pname ? fmtParam(pname, v, integer) : "-";
        c.settings.arcLength = m;
        if (m == ArcLengthMethod::Table || m == ArcLengthMethod::TableLerp) c.settings.arcLengthSamples = static_cast<int>(v);
        if (m == ArcLengthMethod::Midpoint) c.settings.midpointTolerance = v;
        if (m == ArcLengthMethod::Variance) c.settings.varianceTolerance = v;
        out.push_back(c);
    };
    add(ArcLengthMethod::Accurate, "accurate", nullptr, 0.0, false);
    const std::vector<int> ns = quick ? std::vector<int>{10, 100} : std::vector<int>{5, 10, 20, 50, 100, 1000};
    for (int n : ns) add(ArcLengthMethod::Table, "table", "N", n, true);
    for (int n : ns) add(ArcLengthMethod::TableLerp, "tableLerp", "N", n, true);
    const std::vector<double> mids = quick ? std::vector<double>{1e-2, 1e-4} : std::vector<double>{1e-1, 1e-2, 1e-3, 1e-4, 1e-5};
    for (double t : mids) add(ArcLengthMethod::Midpoint, "midpoint", "tol", t, false);
    std::vector<double> vars;
    if (quick) vars = {1e-4, 1e-8};
    else for (int e = 3; e <= 12; ++e) vars.push_back(std::pow(10.0, -e));
    for (double t : vars) add(ArcLengthMethod::Variance, "variance", "tol", t, false);
    // Boost.Math: out-of-the-box tolerances (gauss_kronrod's default sqrt(eps) ~ 1.5e-8 relative,
    // Newton to half the digits of double) and tight ones (1e-12: at 1e-13 the adaptive rule hits
    // its rounding floor and recurses to max_depth, ~40,000 integrand calls per lookup); naive and
    // with a 16-piece cumulative table.
    const std::vector<std::pair<BoostConfig, const char*>> boosts{
        {{1.49e-8, 26, 0}, "naive tol=1.5e-8,26 bits"},
        {{1e-12, 40, 0}, "naive tol=1e-12,40 bits"},
        {{1e-12, 40, 16}, "16 pieces tol=1e-12,40 bits"}};
    for (const auto& [bc, name] : boosts) {
        if (quick && bc.tol > 1e-9) continue;
        Config c;
        c.method = "boost";
        c.param = name;
        c.value = bc.pieces > 0 ? -bc.pieces : bc.tol;  // a key for lookups, not plotted
        c.boost = true;
        c.boostConfig = bc;
        out.push_back(c);
    }
    return out;
}

struct Row {
    std::string path, method, param;
    double value;
    Quality q;
    Cost c;
};

std::string sci(double v) {
    char b[32];
    if (v == 0.0) return "0";
    std::snprintf(b, sizeof b, "%.1e", v);
    return b;
}
std::string fix(double v, int digits) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}
std::string num(double v) {  // times and bytes: 3 significant digits
    char b[32];
    if (v >= 100.0) std::snprintf(b, sizeof b, "%.0f", v);
    else if (v >= 10.0) std::snprintf(b, sizeof b, "%.1f", v);
    else std::snprintf(b, sizeof b, "%.2f", v);
    return b;
}

std::string loadAverage() {
    std::ifstream f("/proc/loadavg");
    std::string a, b, c;
    f >> a >> b >> c;
    return a + " " + b + " " + c;
}

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    std::string demoFile = CAMPATH_DEMO_FILE, csvFile, viewCsvFile;
    int reps = -1;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--quick") quick = true;
        else if (a == "--demo" && i + 1 < argc) demoFile = argv[++i];
        else if (a == "--csv" && i + 1 < argc) csvFile = argv[++i];
        else if (a == "--view-csv" && i + 1 < argc) viewCsvFile = argv[++i];
        else if (a == "--reps" && i + 1 < argc) reps = std::atoi(argv[++i]);
        else {
            std::fprintf(stderr, "usage: %s [--quick] [--demo FILE] [--csv FILE] [--view-csv FILE] [--reps N]\n", argv[0]);
            return a == "--help" ? 0 : 2;
        }
    }
    if (reps < 1) reps = quick ? 1 : 7;
    const double minSeconds = quick ? 0.002 : 0.05;
    const std::size_t lookupCount = quick ? 1024 : 16384;

    std::vector<NamedPath> paths;
    {
        campath::LoadResult demo = campath::loadSceneFile(demoFile);
        if (!demo.document) {
            std::fprintf(stderr, "arc_length_report: cannot load %s\n", demoFile.c_str());
            return 2;
        }
        paths.push_back({"demo", "assets/demo.json (sine speed profile, as in the file)", *demo.document});
        paths.push_back({"spiral", "conical spiral, 5 turns, radius 8 -> 0.25, 31 keys", spiralDocument()});
        paths.push_back({"cusp", "2 cusps (C'(1/2) = 0), zero tangents, a key at rest, 7 keys", cuspDocument(), true});
        const std::size_t randomKeys = quick ? 40 : 1000;
        paths.push_back({"random" + std::to_string(randomKeys),
                         std::to_string(randomKeys) + " random keys (randomDocument, seed 20240601)",
                         campath_bench::randomDocument(randomKeys, 20240601)});
    }
    for (NamedPath& np : paths)
        for (const Keyframe& k : np.doc.keyframes.keys()) np.zeroTangent = np.zeroTangent || k.tangentLength == 0.0;
    const std::vector<Config> configs = sweep(quick);

    std::printf("# Arc-length report%s\n\n", quick ? " (quick mode)" : "");
    std::printf("Machine: %u hardware threads, load average at start %s (shared: timings are thread CPU time, medians "
                "of %d repetitions, still noisy). Position error: per segment at fixed normalised times, the path's point "
                "against the reference point at the contract's fraction of the true length. Speed: 1 kHz, windows "
                "with a segment end or ramp corner skipped; FD = |dP/dt| (Richardson, 1 and 2 ms) where the path "
                "turns <= %.2f rad in 4 ms, ds/dt = the reference arc length at the path's u, differenced; both "
                "relative to the profile speed (floor 0.1 units/s). 60 fps step: | |P(t+dt) - P(t)| - ideal step | "
                "/ ideal step, the ideal from reference points at the same segment and normalised time. Bake: "
                "arc-length table of every segment; eval: u(s) and C(u) at random (segment, distance); memory: "
                "entries * 32 B + sizeof(ArcLengthTable) = %zu B (Boost: its stored L and table, 8 B each).\n\n",
                std::thread::hardware_concurrency(), loadAverage().c_str(), reps, campath_bench::kMaxFdTurn,
                sizeof(campath::ArcLengthTable));

    std::vector<Row> rows;
    std::vector<std::string> failures;
    auto fail = [&](const std::string& s) { failures.push_back(s); };
    struct ViewRow {
        std::string path;
        ViewJump slerp, smooth;
    };
    std::vector<ViewRow> viewRows;

    for (const NamedPath& np : paths) {
        const ReferencePath ref(np.doc);
        if (!(ref.selfCheck() <= 1e-12)) fail(np.name + ": reference did not converge (self-check " + sci(static_cast<double>(ref.selfCheck())) + ")");
        double totalLength = 0.0;
        for (std::size_t i = 0; i < ref.segmentCount(); ++i) totalLength += static_cast<double>(ref.length(i));
        std::printf("## %s: %s\n\n%zu segments, length %.1f units, duration %.1f s, reference self-check %.1e.\n\n",
                    np.name.c_str(), np.description.c_str(), ref.segmentCount(), totalLength,
                    static_cast<double>(ref.totalDuration()), static_cast<double>(ref.selfCheck()));
        std::printf("| method | param | max pos err | max pos err / L | max len err / L | max speed err FD | "
                    "max speed err ds/dt | max 60 fps step dev | bake us/seg | eval ns | bytes/seg |\n");
        std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
        std::fflush(stdout);
        std::size_t fdSkipped = 0, fdSamples = 0, frames = 0;
        for (const Config& cfg : configs) {
            Row row{np.name, cfg.method, cfg.param, cfg.value, {}, {}};
            Document doc = np.doc;
            if (!cfg.boost) {
                const PathSettings keep = doc.settings;
                doc.settings = cfg.settings;
                doc.settings.easeFraction = keep.easeFraction;
                doc.settings.speedProfile = keep.speedProfile;
                doc.settings.tangentMode = keep.tangentMode;
                doc.settings.viewInterpolation = keep.viewInterpolation;
                const CampathSubject subject(doc);
                row.q = measure(subject, ref);
                row.c = campathCost(curvesOf(subject.path()), subject.path().settings(), reps, minSeconds, lookupCount);
            } else {
                doc.settings.arcLength = ArcLengthMethod::Accurate;
                const CameraPath base(doc);
                const BoostSubject subject(doc, base, cfg.boostConfig);
                row.q = measure(subject, ref);
                row.c = boostCost(base, cfg.boostConfig, reps, minSeconds, lookupCount / 8);
            }
            fdSkipped = row.q.fdSkipped;
            fdSamples = row.q.fdSamples;
            frames = row.q.frames;
            std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", row.method.c_str(), row.param.c_str(),
                        sci(row.q.posErrMax).c_str(), sci(row.q.posErrRelMax).c_str(), sci(row.q.lenErrRelMax).c_str(),
                        sci(row.q.fdMax).c_str(), sci(row.q.arcMax).c_str(), sci(row.q.stepMax).c_str(),
                        num(row.c.bakeUsPerSegment).c_str(), num(row.c.evalNsPerSample).c_str(),
                        num(row.c.bytesPerSegment).c_str());
            std::fflush(stdout);
            rows.push_back(row);
        }
        std::printf("\n%zu position samples, %zu FD speed windows (%zu more too curved for FD at 1 kHz), %zu frames "
                    "at 60 fps.\n\n",
                    ref.segmentSamples().size(), fdSamples, fdSkipped, frames);

        ViewRow vr{np.name, viewJump(np.doc, campath::ViewInterpolation::Slerp), viewJump(np.doc, campath::ViewInterpolation::Smooth)};
        viewRows.push_back(vr);
    }

    // View smoothness.
    std::printf("## View smoothness at interior keys\n\nAngular velocity vector of the view direction just "
                "before and after each interior key (one-sided differences, h = 0.1 ms, extrapolated to the key), "
                "accurate arc length; jump = |omega+ - omega-| in degrees per second.\n\n");
    std::printf("| path | keys | slerp max jump | slerp mean jump | slerp max jump / omega | smooth max jump | "
                "smooth mean jump | smooth max jump / omega | max omega at a key |\n|---|---|---|---|---|---|---|---|---|\n");
    for (const ViewRow& v : viewRows) {
        std::printf("| %s | %zu | %s | %s | %s | %s | %s | %s | %s |\n", v.path.c_str(), v.slerp.keys,
                    num(v.slerp.maxJump).c_str(), num(v.slerp.meanJump).c_str(), fix(v.slerp.maxRelJump, 3).c_str(),
                    sci(v.smooth.maxJump).c_str(), sci(v.smooth.meanJump).c_str(), sci(v.smooth.maxRelJump).c_str(),
                    num(std::max(v.slerp.maxOmega, v.smooth.maxOmega)).c_str());
        if (v.slerp.maxJump > 1.0 && !(v.smooth.maxJump < 0.5 * v.slerp.maxJump && v.smooth.meanJump < 0.5 * v.slerp.meanJump))
            fail(v.path + ": smooth's view jump (max " + sci(v.smooth.maxJump) + ", mean " + sci(v.smooth.meanJump) +
                 " deg/s) is not below half of slerp's (max " + sci(v.slerp.maxJump) + ", mean " + sci(v.slerp.meanJump) + ")");
    }
    std::printf("\n");

    // Assertions (accuracy only).
    auto find = [&](const std::string& path, const std::string& method, double value) -> const Row* {
        for (const Row& r : rows)
            if (r.path == path && r.method == method && r.value == value) return &r;
        return nullptr;
    };
    for (const NamedPath& np : paths) {
        const Row* acc = find(np.name, "accurate", 0.0);
        const Row* t10 = find(np.name, "table", 10);
        if (acc && !(acc->q.posErrRelMax <= 1e-9))
            fail(np.name + ": accurate max position error " + sci(acc->q.posErrRelMax) + " L > 1e-9 L");
        if (acc && t10 && !(acc->q.posErrMax * 1000.0 < t10->q.posErrMax))
            fail(np.name + ": accurate (" + sci(acc->q.posErrMax) + ") does not beat table N=10 (" + sci(t10->q.posErrMax) + ") by 1000x");
        // Every sweep converges: from the coarsest to the finest setting the error never grows (by
        // more than 1 %) and ends at least 5x lower, for the length and the position error. Not
        // the position error of midpoint on paths with zero tangents: its criterion (the midpoint's
        // distance to the chord) cannot see a non-uniform speed along a straight piece, as near a
        // zero tangent where |C'| -> 0, so its position error does not converge there.
        for (const std::string m : {"table", "tableLerp", "midpoint", "variance"}) {
            std::vector<const Row*> sweepRows;
            for (const Row& r : rows)
                if (r.path == np.name && r.method == m) sweepRows.push_back(&r);
            if (sweepRows.size() < 2) continue;  // rows are in sweep order, coarsest first
            auto converges = [&](const char* what, double Quality::*field) {
                for (std::size_t k = 1; k < sweepRows.size(); ++k)
                    if (!(sweepRows[k]->q.*field <= 1.01 * (sweepRows[k - 1]->q.*field)))
                        fail(np.name + ": " + m + " " + what + " grew from " + sweepRows[k - 1]->param + " (" +
                             sci(sweepRows[k - 1]->q.*field) + ") to " + sweepRows[k]->param + " (" + sci(sweepRows[k]->q.*field) + ")");
                if (!(sweepRows.back()->q.*field * 5.0 < sweepRows.front()->q.*field))
                    fail(np.name + ": " + m + " " + what + " did not drop 5x from " + sweepRows.front()->param + " (" +
                         sci(sweepRows.front()->q.*field) + ") to " + sweepRows.back()->param + " (" + sci(sweepRows.back()->q.*field) + ")");
            };
            converges("length error", &Quality::lenErrRelMax);
            if (m != "midpoint" || !np.zeroTangent) converges("position error", &Quality::posErrMax);
        }
        for (const Row& r : rows) {
            if (r.path != np.name || r.method != "tableLerp") continue;
            const Row* nearest = find(np.name, "table", r.value);
            if (nearest && !(r.q.posErrMax < nearest->q.posErrMax))
                fail(np.name + ": tableLerp " + r.param + " (" + sci(r.q.posErrMax) + ") does not beat table (" + sci(nearest->q.posErrMax) + ")");
        }
        // The tight Boost configuration cross-checks the reference (not at cusps, where its Newton
        // iteration converges only linearly and stops early).
        for (const Row& r : rows)
            if (!np.zeroSpeed && r.path == np.name && r.method == "boost" && r.value < 1e-9 && !(r.q.posErrRelMax <= 1e-9))
                fail(np.name + ": boost " + r.param + " max position error " + sci(r.q.posErrRelMax) + " L > 1e-9 L");
    }

    if (!csvFile.empty()) {
        std::ofstream f(csvFile);
        f << "path,method,param,value,pos_err_max,pos_err_rel_max,pos_err_rel_mean,len_err_rel_max,speed_fd_max,"
             "speed_fd_mean,speed_dsdt_max,step60_max,step60_mean,step60_vdt_max,bake_us_per_seg,eval_ns,bytes_per_seg,"
             "entries_per_seg,max_entries\n";
        char b[1024];
        for (const Row& r : rows) {
            std::snprintf(b, sizeof b, "%s,%s,\"%s\",%.3g,%.4e,%.4e,%.4e,%.4e,%.4e,%.4e,%.4e,%.4e,%.4e,%.4e,%.4g,%.4g,%.4g,%.4g,%zu\n",
                          r.path.c_str(), r.method.c_str(), r.param.c_str(), r.value, r.q.posErrMax, r.q.posErrRelMax,
                          r.q.posErrRelMean, r.q.lenErrRelMax, r.q.fdMax, r.q.fdMean, r.q.arcMax, r.q.stepMax, r.q.stepMean,
                          r.q.stepVdtMax, r.c.bakeUsPerSegment, r.c.evalNsPerSample, r.c.bytesPerSegment,
                          r.c.entriesPerSegment, r.c.maxEntries);
            f << b;
        }
        if (!f) fail("cannot write " + csvFile);
    }
    if (!viewCsvFile.empty()) {
        std::ofstream f(viewCsvFile);
        f << "path,mode,keys,max_jump_deg_s,mean_jump_deg_s,max_rel_jump,max_omega_deg_s\n";
        for (const ViewRow& v : viewRows)
            for (const auto& [mode, j] : {std::pair<const char*, const ViewJump&>{"slerp", v.slerp}, {"smooth", v.smooth}})
                f << v.path << ',' << mode << ',' << j.keys << ',' << j.maxJump << ',' << j.meanJump << ',' << j.maxRelJump << ','
                  << j.maxOmega << '\n';
        if (!f) fail("cannot write " + viewCsvFile);
    }

    std::printf("Load average at the end: %s.\n\n", loadAverage().c_str());
    for (const std::string& f : failures) std::fprintf(stderr, "FAIL %s\n", f.c_str());
    std::printf("%s\n", failures.empty() ? "report assertions: OK" : "report assertions: FAILED");
    return failures.empty() ? 0 : 1;
}

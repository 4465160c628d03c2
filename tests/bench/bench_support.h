#pragma once
// Shared by core_bench and core_accuracy: a seeded random camera path, and an independent
// high-precision reference of the path contract (issue 2, section 2) to measure accuracy with.
//
// The reference does not use campath's arc-length, tangent, segment or ramp code: it rebuilds
// each Hermite segment from the keyframes in long double (view tangents
// T_i = lambda_i * normalize(B_i - P_i)), integrates |C'(u)| by composite Gauss-Legendre on many
// equal subintervals, inverts s(u) by bisection, and has its own closed-form speed ramp.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "campath/camera_path.h"
#include "campath/document.h"
#include "campath/path_settings.h"

namespace campath_bench {

// xoshiro256** seeded by SplitMix64. The std distributions are implementation-defined, so values
// are drawn by hand: the same seed gives the same path with every standard library.
class Random {
public:
    explicit Random(std::uint64_t seed);
    std::uint64_t next();
    double uniform();                      // [0, 1)
    double uniform(double lo, double hi);  // [lo, hi)
    std::size_t index(std::size_t n);      // [0, n)

private:
    std::uint64_t state_[4];
};

// A realistic random path of `keyCount` keys (seeded): a wandering flight with step lengths
// 3..20 units, velocities 0.5..12 (about 5 % of keys at rest, never two in a row), tangent
// lengths 0.3..1.5 times the step (about 3 % zero), view directions mostly ahead with noise,
// some sideways, up or down, look distances 2..40, fov 30..90, roll -20..20. lookAt != position
// everywhere, so the "view" tangent direction is always defined.
campath::Document randomDocument(std::size_t keyCount, std::uint64_t seed,
                                 const campath::PathSettings& settings = {});

// `count` times drawn uniformly from [0, duration) (seeded), in random order.
std::vector<double> randomTimes(double duration, std::size_t count, std::uint64_t seed);

// Settings with the given arc-length method (everything else default).
campath::PathSettings settingsFor(campath::ArcLengthMethod method, int samples);

// The independent reference of a whole path (the "view" tangent mode, the document's ease
// fraction and speed profile, linear or sine; the arc-length method is not needed: it is always
// "exact").
class ReferencePath {
public:
    // `subintervals` equal pieces of u per segment, 8-point Gauss-Legendre on each. `velocities`
    // (one per key) replaces the keys' velocities, e.g. by a CameraPath's solved ones (the
    // reference does not solve pinned durations; it checks them). Holds (keyframes[i].hold) rest
    // at key i before segment i (after the last segment at the last key of an open path);
    // settings.closed adds the segment from the last key to the first.
    ReferencePath(const campath::Document& document, int subintervals = 2048,
                  const std::vector<double>* velocities = nullptr);

    std::size_t segmentCount() const { return segments_.size(); }
    long double length(std::size_t i) const { return segments_[i].cumulative.back(); }
    long double duration(std::size_t i) const { return durations_[i]; }
    // When the camera arrives at key i (before its hold).
    long double startTime(std::size_t i) const { return starts_[i]; }
    long double hold(std::size_t i) const { return holds_[i]; }
    long double totalDuration() const { return starts_.back(); }
    // Largest |L(2048 pieces) - L(subintervals / 8 pieces)| / L over the segments: how well the
    // reference quadrature has converged (the reference is trusted only when this is tiny).
    long double selfCheck() const { return selfCheck_; }

    // Fraction of the segment's length travelled at normalised time tau (contract ramp).
    long double distanceFraction(std::size_t i, long double tau) const;
    // Contract speed (units per second) at normalised time tau of segment i.
    long double speedAt(std::size_t i, long double tau) const;
    // Ramp start a and end b of segment i (fractions of its duration).
    long double rampStart(std::size_t i) const { return segments_[i].a; }
    long double rampEnd(std::size_t i) const { return segments_[i].b; }
    // Arc length s_i(u) from the start of segment i to u (u clamped to [0, 1]).
    long double arcLength(std::size_t i, long double u) const { return arcTo(segments_[i], u); }
    // Curvature |C' x C''| / |C'|^3 of segment i at u (0 where C' = 0).
    long double curvature(std::size_t i, long double u) const;
    // Curve point of segment i at the arc distance `distance` from its start (bisection inverse).
    void positionAtDistance(std::size_t i, long double distance, long double out[3]) const;
    // Position at time t (seconds), with the reference's own segment start times.
    void positionAtTime(long double t, long double out[3], std::size_t* segment = nullptr) const;

    // Fixed per-segment test points (seeded; the same for every method compared), computed once:
    // normalised time tau in (0, 1) of segment i and the reference point at the contract's
    // fraction of L_i travelled by then.
    struct SegmentSample {
        std::size_t segment;
        long double tau;
        long double point[3];
    };
    const std::vector<SegmentSample>& segmentSamples() const;

private:
    struct Segment {
        long double p0[3], p1[3], t0[3], t1[3];
        long double va, vb, a, b, mean;
        std::vector<long double> cumulative;  // s at u = j / subintervals, j = 0..subintervals
    };
    long double speed(const Segment& s, long double u) const;        // |C'(u)|
    long double integral(const Segment& s, long double lo, long double hi) const;  // GL8
    long double arcTo(const Segment& s, long double u) const;         // s(u)
    void position(const Segment& s, long double u, long double out[3]) const;
    long double parameterAt(const Segment& s, long double distance) const;

    std::vector<Segment> segments_;
    std::vector<long double> durations_, starts_;
    std::vector<long double> holds_;  // per segment: the hold of its first key
    int subintervals_;
    bool sine_ = false;  // speed profile: w(x) = x (linear) or (1 - cos(pi x)) / 2 (sine)
    long double selfCheck_ = 0.0L;
    mutable std::vector<SegmentSample> samples_;
};

// Accuracy of one arc-length configuration of campath against the reference, on one path.
struct Accuracy {
    std::string method;  // "accurate" or "table"
    int samples = 0;     // table samples (0 for accurate)
    // Per segment, at the same normalised time tau: |evaluate(start_i + tau T_i).position - C(u*)| / L_i,
    // u* the reference parameter at the contract's fraction of L_i. Max and mean.
    double maxPositionError = 0.0, meanPositionError = 0.0;
    // At random absolute times t: |evaluate(t).position - reference(t)| / L_i, with the
    // reference's own start times (what an independent implementation of the contract sees).
    double maxAbsoluteTimeError = 0.0;
    // Largest |L_campath - L_ref| / L_ref over the segments.
    double maxLengthError = 0.0;
    // Speed, sampled at 1 kHz over the whole path (t = k ms); windows [t - 2 ms, t + 2 ms] that
    // contain a segment end or a ramp corner are skipped (the speed has a kink there). Errors are
    // relative: |estimate - v| / max(v, 0.1 units/s).
    //  FD: |dP/dt| by central differences of evaluate() positions, Richardson-extrapolated from
    //      steps of 1 and 2 ms, against pose.speed. The chord of a tight turn is shorter than its
    //      arc, so windows where the path turns by more than kMaxFdTurn radians within the
    //      window (reference curvature * v * 4 ms) are left out: the finite difference cannot
    //      resolve them at 1 kHz (counted in speedSkippedCurved).
    //  Arc: ds/dt, the reference arc length s_i(pose.u) differenced centrally over +-1 ms (exact
    //      for the piecewise-linear profile), against the contract's profile at t (reference
    //      ramp and start times): no truncation error, every corner-free window.
    double maxSpeedError = 0.0, meanSpeedError = 0.0;
    double maxArcSpeedError = 0.0;
    std::size_t positionSamples = 0, speedSamples = 0, speedSkippedCurved = 0, arcSpeedSamples = 0, timeSamples = 0;
};

// Largest turn (radians) over a 4 ms window for which the finite-difference speed is trusted.
inline constexpr double kMaxFdTurn = 0.01;

Accuracy measureAccuracy(const campath::Document& document, const ReferencePath& reference,
                         campath::ArcLengthMethod method, int samples);

// One line "max pos err/L ..., max speed err ..." for benchmark labels.
std::string accuracyLabel(const Accuracy& a);

}  // namespace campath_bench

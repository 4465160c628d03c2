// Accuracy of the arc-length methods ("table" next to "accurate", issue 2) on the same random
// path as core_bench, against an independent long-double reference (bench_support.h).
// Prints a Markdown table for the README and fails (exit 1) when accurate mode misses the
// contract: position within 1e-9 * L_i, speed within relative 1e-6 of the profile.
//
//   core_accuracy [--keys N] [--seed S]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <cmath>

#include "bench_support.h"
#include "campath/camera_path.h"

int main(int argc, char** argv) {
    std::size_t keys = 1000;
    std::uint64_t seed = 20240601;  // the seed core_bench uses
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--keys") && i + 1 < argc) {
            keys = std::strtoull(argv[++i], nullptr, 10);
        } else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) {
            seed = std::strtoull(argv[++i], nullptr, 10);
        } else {
            std::fprintf(stderr, "usage: %s [--keys N] [--seed S]\n", argv[0]);
            return std::strcmp(argv[i], "--help") ? 2 : 0;
        }
    }
    if (keys < 2) {
        std::fprintf(stderr, "core_accuracy: --keys must be >= 2\n");
        return 2;
    }

    const campath::Document doc = campath_bench::randomDocument(keys, seed);
    const campath_bench::ReferencePath ref(doc);
    struct Config {
        campath::ArcLengthMethod method;
        int samples;
    };
    const std::vector<Config> configs{{campath::ArcLengthMethod::Accurate, 10},
                                      {campath::ArcLengthMethod::Table, 10},
                                      {campath::ArcLengthMethod::Table, 100},
                                      {campath::ArcLengthMethod::Table, 1000}};

    std::printf("Random path: %zu keys (seed %llu), %zu segments, duration %.1f s; reference: "
                "8-point Gauss-Legendre on 2048 pieces per segment, long double, bisection inverse "
                "(self-check %.1e)\n\n",
                keys, static_cast<unsigned long long>(seed), ref.segmentCount(),
                static_cast<double>(ref.totalDuration()), static_cast<double>(ref.selfCheck()));
    std::printf("| method | samples | max pos err / L | mean pos err / L | max pos err / L at t | "
                "max length err / L | max speed err, FD | mean speed err, FD | max speed err, ds/dt |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    bool ok = true;
    std::vector<std::string> failures;
    std::string samplesLine;
    for (const Config& c : configs) {
        const campath_bench::Accuracy a = campath_bench::measureAccuracy(doc, ref, c.method, c.samples);
        std::printf("| %s | %s | %.2e | %.2e | %.2e | %.2e | %.2e | %.2e | %.2e |\n", a.method.c_str(),
                    a.samples ? std::to_string(a.samples).c_str() : "-", a.maxPositionError,
                    a.meanPositionError, a.maxAbsoluteTimeError, a.maxLengthError, a.maxSpeedError,
                    a.meanSpeedError, a.maxArcSpeedError);
        samplesLine = "Samples: " + std::to_string(a.positionSamples) + " per-segment positions, " +
                      std::to_string(a.timeSamples) + " absolute times, " + std::to_string(a.arcSpeedSamples) +
                      " speed windows (" + std::to_string(a.speedSkippedCurved) + " too curved for FD at 1 kHz).";
        if (c.method == campath::ArcLengthMethod::Accurate) {
            char line[200];
            if (!(a.maxPositionError <= 1e-9)) {
                std::snprintf(line, sizeof line, "%s: max position error %.3e * L_i > 1e-9 * L_i", a.method.c_str(), a.maxPositionError);
                failures.push_back(line);
            }
            if (!(a.maxSpeedError <= 1e-6)) {
                std::snprintf(line, sizeof line, "%s: max relative speed error (FD) %.3e > 1e-6", a.method.c_str(), a.maxSpeedError);
                failures.push_back(line);
            }
            if (!(a.maxArcSpeedError <= 1e-6)) {
                std::snprintf(line, sizeof line, "%s: max relative speed error (ds/dt) %.3e > 1e-6", a.method.c_str(), a.maxArcSpeedError);
                failures.push_back(line);
            }
            if (!(a.maxLengthError <= 1e-9)) {
                std::snprintf(line, sizeof line, "%s: max length error %.3e * L_i > 1e-9 * L_i", a.method.c_str(), a.maxLengthError);
                failures.push_back(line);
            }
            if (a.speedSamples < 1000 || a.positionSamples < 1000) failures.push_back("accurate: too few samples");
        }
    }
    std::printf("\npos err: per segment, evaluate(start_i + tau T_i) against the reference point at the same "
                "fraction of L_i; at t: random absolute times, reference with its own start times. "
                "Speed (relative, 1 kHz, windows with a segment end or ramp corner skipped): FD = |dP/dt| from "
                "central differences of evaluate() positions (Richardson, 1 and 2 ms) vs pose.speed, where the "
                "path turns by <= %.2f rad in 4 ms; ds/dt = reference arc length at pose.u, differenced, vs "
                "the contract profile.\n%s\n",
                campath_bench::kMaxFdTurn, samplesLine.c_str());
    // Timing (issue 16, docs/timing.md): every third segment pinned to 0.8..1.25 times its free
    // duration, a hold of 1.5 s at (about) every 50th key, open and closed; the reference rebuilds the
    // timeline (lengths, holds, the closing segment) from the solved velocities and checks the
    // pins with its own arc lengths.
    std::printf("\n| timing (accurate) | max pinned duration err (rel) | total duration err (rel) | max pos err / L at t |\n"
                "|---|---|---|---|\n");
    for (const bool closed : {false, true}) {
        campath::Document timed = doc;
        timed.settings.closed = closed;
        const campath::CameraPath free(timed);
        std::vector<campath::Keyframe> keysTimed = timed.keyframes.keys();
        campath_bench::Random r(seed + 16);
        for (std::size_t i = 0; i < free.segmentCount(); ++i)
            if (i % 3 == 1) keysTimed[i].duration = free.segment(i).duration * r.uniform(0.8, 1.25);
        // (Not next to a pinned segment or a key of velocity 0: a segment between two stops never ends.)
        const std::size_t n = keysTimed.size();
        for (std::size_t i = 0; i < n; i += 50)
            if (!keysTimed[i].duration && !keysTimed[(i + n - 1) % n].duration && keysTimed[(i + n - 1) % n].velocity > 0.0 &&
                keysTimed[(i + 1) % n].velocity > 0.0)
                keysTimed[i].hold = 1.5;
        timed.keyframes = campath::KeyframeList(keysTimed);
        const campath::CameraPath path(timed);
        if (campath::hasErrors(path.diagnostics())) {
            failures.push_back(std::string("timing: the ") + (closed ? "closed" : "open") + " test path has errors");
            continue;
        }
        std::vector<double> solved(keysTimed.size());
        for (std::size_t i = 0; i < solved.size(); ++i) solved[i] = path.solvedVelocity(i);
        const campath_bench::ReferencePath timedRef(timed, 2048, &solved);
        double pinErr = 0.0, posErr = 0.0;
        for (std::size_t i = 0; i < timedRef.segmentCount(); ++i)
            if (keysTimed[i].duration)
                pinErr = std::max(pinErr, static_cast<double>(std::fabs(timedRef.duration(i) - *keysTimed[i].duration) /
                                                              *keysTimed[i].duration));
        const double totalErr =
            static_cast<double>(std::fabs(timedRef.totalDuration() - path.duration()) / timedRef.totalDuration());
        for (int k = 0; k < 20000; ++k) {
            const double t = r.uniform() * path.duration();
            long double q[3];
            std::size_t seg = 0;
            timedRef.positionAtTime(t, q, &seg);
            const glm::dvec3 p = path.positionAt(t);
            long double d2 = 0.0L;
            for (int c = 0; c < 3; ++c) d2 += (p[c] - q[c]) * (p[c] - q[c]);
            posErr = std::max(posErr, static_cast<double>(std::sqrt(d2) / timedRef.length(seg)));
        }
        std::printf("| %s | %.2e | %.2e | %.2e |\n", closed ? "closed" : "open", pinErr, totalErr, posErr);
        char line[200];
        if (!(pinErr <= 1e-12)) {
            std::snprintf(line, sizeof line, "timing: pinned duration error %.3e > 1e-12", pinErr);
            failures.push_back(line);
        }
        if (!(totalErr <= 1e-12) || !(posErr <= 1e-9)) {
            std::snprintf(line, sizeof line, "timing: total duration error %.3e or position error %.3e L", totalErr, posErr);
            failures.push_back(line);
        }
    }
    if (!(ref.selfCheck() <= 1e-12)) {
        std::fprintf(stderr, "reference did not converge (self-check %.3e): the check is not trustworthy\n",
                     static_cast<double>(ref.selfCheck()));
        ok = false;
    }
    for (const std::string& f : failures) std::fprintf(stderr, "FAIL %s\n", f.c_str());
    ok = ok && failures.empty();
    std::printf("%s\n", ok ? "accuracy: OK" : "accuracy: FAILED");
    return ok ? 0 : 1;
}

// Speed of the core (issue 2): Google Benchmark programs for the camera path.
//
//   BM_Evaluate/<method>     CameraPath::evaluate(t), one sample per iteration, on a random
//                            1,000-key path, t from a pre-generated random sequence. Target
//                            <= 100 ns per sample in accurate mode. The accuracy of the same
//                            configuration on the same path is attached as counters and label
//                            (see bench_support.h for how it is measured).
//   BM_EvaluatePlayback/<method>
//                            evaluate(t) with t in playback order (60 fps), for comparison: the
//                            path's data stays in cache.
//   BM_EvaluateSmallPath/<method>
//                            evaluate(t), random t, on a 10-key path whose tables stay in the L1
//                            cache: the arithmetic alone, without BM_Evaluate's cache misses.
//   BM_PositionAt/<method>   the same as BM_Evaluate for positionAt(t).
//   BM_SpeedAt/accurate      the same for speedAt(t): the segment lookup and the speed ramp only
//                            (no arc-length inverse, no view): the floor under BM_Evaluate.
//   BM_Rebuild/<method>/n    CameraPath::rebuild of n keys. Target <= 1 ms for n = 1,000.
//   BM_EditKeyframe/<method>/n
//                            change key k of an n-key Document (k random over the path; position,
//                            look-at, velocity and tangent length, toggled so every edit is a real
//                            change) and CameraPath::updateKeyframe(doc, k). Target <= 20 us at
//                            n = 10,000, flat in n (1,000 .. 100,000). Counters p50_us, p99_us,
//                            p999_us, max_us: wall-clock latency of single edits (max includes
//                            preemption on a shared machine).
//
// Run (Release):  core_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "bench_support.h"
#include "campath/camera_path.h"

namespace {

using campath::ArcLengthMethod;
using campath::CameraPath;
using campath::Document;
using campath_bench::Accuracy;

constexpr std::uint64_t kPathSeed = 20240601;
constexpr std::size_t kEvaluateKeys = 1000;
constexpr std::size_t kTimeCount = 1 << 16;  // random sample times, cycled through

struct EvaluateFixture {
    Document doc;
    CameraPath path;
    std::vector<double> times;
    Accuracy accuracy;
};

const campath_bench::ReferencePath& reference() {
    static const campath_bench::ReferencePath ref(campath_bench::randomDocument(kEvaluateKeys, kPathSeed));
    return ref;
}

// One fixture per (method, samples), built on first use and kept for all repetitions.
const EvaluateFixture& evaluateFixture(ArcLengthMethod method, int samples) {
    static std::map<std::pair<int, int>, std::unique_ptr<EvaluateFixture>> cache;
    auto& slot = cache[{static_cast<int>(method), samples}];
    if (!slot) {
        slot = std::make_unique<EvaluateFixture>();
        slot->doc = campath_bench::randomDocument(kEvaluateKeys, kPathSeed, campath_bench::settingsFor(method, samples));
        slot->path.rebuild(slot->doc);
        slot->times = campath_bench::randomTimes(slot->path.duration(), kTimeCount, kPathSeed + 1);
        slot->accuracy = campath_bench::measureAccuracy(slot->doc, reference(), method, samples);
    }
    return *slot;
}

void setAccuracyCounters(benchmark::State& state, const Accuracy& a) {
    state.counters["pos_err_max"] = a.maxPositionError;
    state.counters["speed_err_max"] = a.maxSpeedError;
    state.SetLabel(campath_bench::accuracyLabel(a));
}

// The timed loop of the random-t benchmarks: sample(t) at times[] (kTimeCount of them), cycled.
template <class Sample>
void sampleCycling(benchmark::State& state, const double* times, Sample sample) {
    std::size_t j = 0;
    for (auto _ : state) {
        auto result = sample(times[j]);
        benchmark::DoNotOptimize(result);
        j = (j + 1) & (kTimeCount - 1);
    }
    state.SetItemsProcessed(state.iterations());
}

void evaluateCycling(benchmark::State& state, const CameraPath& path, const double* times) {
    sampleCycling(state, times, [&](double t) { return path.evaluate(t); });
}

void BM_Evaluate(benchmark::State& state, ArcLengthMethod method, int samples) {
    const EvaluateFixture& fx = evaluateFixture(method, samples);
    evaluateCycling(state, fx.path, fx.times.data());
    setAccuracyCounters(state, fx.accuracy);
}

// For comparison: t in playback order (60 fps, wrapping), which keeps the path's data in cache.
void BM_EvaluatePlayback(benchmark::State& state, ArcLengthMethod method, int samples) {
    const EvaluateFixture& fx = evaluateFixture(method, samples);
    const CameraPath& path = fx.path;
    const double duration = path.duration();
    double t = 0.0;
    for (auto _ : state) {
        campath::CameraPose pose = path.evaluate(t);
        benchmark::DoNotOptimize(pose);
        t += 1.0 / 60.0;
        if (t >= duration) t -= duration;
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_EvaluateSmallPath(benchmark::State& state, ArcLengthMethod method, int samples) {
    const Document doc = campath_bench::randomDocument(10, kPathSeed, campath_bench::settingsFor(method, samples));
    const CameraPath path(doc);
    const std::vector<double> times = campath_bench::randomTimes(path.duration(), kTimeCount, kPathSeed + 1);
    evaluateCycling(state, path, times.data());
}

void BM_PositionAt(benchmark::State& state, ArcLengthMethod method, int samples) {
    const EvaluateFixture& fx = evaluateFixture(method, samples);
    sampleCycling(state, fx.times.data(), [&](double t) { return fx.path.positionAt(t); });
    setAccuracyCounters(state, fx.accuracy);
}

void BM_SpeedAt(benchmark::State& state, ArcLengthMethod method, int samples) {
    const EvaluateFixture& fx = evaluateFixture(method, samples);
    sampleCycling(state, fx.times.data(), [&](double t) { return fx.path.speedAt(t); });
}

void BM_Rebuild(benchmark::State& state, ArcLengthMethod method, int samples) {
    const std::size_t n = static_cast<std::size_t>(state.range(0));
    const Document doc = campath_bench::randomDocument(n, kPathSeed, campath_bench::settingsFor(method, samples));
    CameraPath path;
    for (auto _ : state) {
        path.rebuild(doc);
        benchmark::DoNotOptimize(path);
        benchmark::ClobberMemory();
    }
    state.counters["keys"] = static_cast<double>(n);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));  // keys per second
}

struct EditFixture {
    Document doc;
    std::vector<campath::Keyframe> original;
    CameraPath path;
    // Pre-generated edits: key index and the changed key.
    std::vector<std::size_t> index;
    std::vector<campath::Keyframe> edited;
};

constexpr std::size_t kEditCount = 1 << 12;

// runLength > 0: segments are pinned (to 0.8..1.25 times their free duration) in runs of
// runLength consecutive segments with one free segment between runs.
EditFixture& editFixture(ArcLengthMethod method, int samples, std::size_t n, std::size_t runLength = 0) {
    static std::map<std::tuple<int, int, std::size_t, std::size_t>, std::unique_ptr<EditFixture>> cache;
    auto& slot = cache[{static_cast<int>(method), samples, n, runLength}];
    if (!slot) {
        slot = std::make_unique<EditFixture>();
        EditFixture& fx = *slot;
        fx.doc = campath_bench::randomDocument(n, kPathSeed, campath_bench::settingsFor(method, samples));
        if (runLength > 0) {
            const CameraPath free(fx.doc);
            campath_bench::Random pr(kPathSeed + 3);
            std::vector<campath::Keyframe> keys = fx.doc.keyframes.keys();
            for (std::size_t i = 0; i + 1 < n; ++i)
                if (i % (runLength + 1) != runLength) keys[i].duration = free.segment(i).duration * pr.uniform(0.8, 1.25);
            fx.doc.keyframes = campath::KeyframeList(std::move(keys));
        }
        fx.original = fx.doc.keyframes.keys();
        fx.path.rebuild(fx.doc);
        campath_bench::Random r(kPathSeed + 2);
        fx.index.resize(kEditCount);
        fx.edited.resize(kEditCount);
        for (std::size_t e = 0; e < kEditCount; ++e) {
            // Like dragging a key in the editor: position, look-at, velocity and tangent change.
            const std::size_t k = r.index(n);
            campath::Keyframe key = fx.original[k];
            const glm::dvec3 move(r.uniform(-1.0, 1.0), r.uniform(-1.0, 1.0), r.uniform(-1.0, 1.0));
            key.position += move;
            key.lookAt += 0.5 * move + glm::dvec3(r.uniform(-1.0, 1.0), 0.0, r.uniform(-1.0, 1.0));
            key.velocity = key.velocity == 0.0 ? 0.0 : key.velocity * r.uniform(0.8, 1.25);
            key.tangentLength *= r.uniform(0.8, 1.25);
            fx.index[e] = k;
            fx.edited[e] = key;
        }
    }
    return *slot;
}

// range(0) keys; runLength: the runs of pinned segments (editFixture), 0 for none.
void BM_EditKeyframe(benchmark::State& state, ArcLengthMethod method, int samples, std::size_t runLength = 0) {
    const std::size_t n = static_cast<std::size_t>(state.range(0));
    EditFixture& fx = editFixture(method, samples, n, runLength);
    // Each call is timed too, for the latency distribution (the mean hides rare slow edits).
    std::vector<double> latency;
    latency.reserve(1 << 20);
    std::size_t e = 0;
    auto last = std::chrono::steady_clock::now();
    for (auto _ : state) {
        const std::size_t k = fx.index[e];
        // Every edit is a real change: toggle key k between its original and the edited value
        // (re-applying the value a key already has would leave the frame references unchanged).
        const campath::Keyframe& next = fx.doc.keyframes[k] == fx.original[k] ? fx.edited[e] : fx.original[k];
        fx.doc.keyframes.set(k, next);
        fx.path.updateKeyframe(fx.doc, k);
        benchmark::ClobberMemory();
        e = (e + 1) & (kEditCount - 1);
        const auto now = std::chrono::steady_clock::now();
        if (latency.size() < latency.capacity()) latency.push_back(std::chrono::duration<double, std::micro>(now - last).count());
        last = now;
    }
    state.counters["keys"] = static_cast<double>(n);
    if (!latency.empty()) {
        std::sort(latency.begin(), latency.end());
        auto quantile = [&](double q) { return latency[static_cast<std::size_t>(q * static_cast<double>(latency.size() - 1))]; };
        state.counters["p50_us"] = quantile(0.5);
        state.counters["p99_us"] = quantile(0.99);
        state.counters["p999_us"] = quantile(0.999);
        state.counters["max_us"] = latency.back();
    }
    state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK_CAPTURE(BM_Evaluate, accurate, ArcLengthMethod::Accurate, 10);
BENCHMARK_CAPTURE(BM_Evaluate, table10, ArcLengthMethod::Table, 10);
BENCHMARK_CAPTURE(BM_Evaluate, table100, ArcLengthMethod::Table, 100);
BENCHMARK_CAPTURE(BM_EvaluatePlayback, accurate, ArcLengthMethod::Accurate, 10);
BENCHMARK_CAPTURE(BM_EvaluatePlayback, table10, ArcLengthMethod::Table, 10);
BENCHMARK_CAPTURE(BM_EvaluateSmallPath, accurate, ArcLengthMethod::Accurate, 10);
BENCHMARK_CAPTURE(BM_EvaluateSmallPath, table10, ArcLengthMethod::Table, 10);
BENCHMARK_CAPTURE(BM_SpeedAt, accurate, ArcLengthMethod::Accurate, 10);
BENCHMARK_CAPTURE(BM_PositionAt, accurate, ArcLengthMethod::Accurate, 10);
BENCHMARK_CAPTURE(BM_PositionAt, table10, ArcLengthMethod::Table, 10);
BENCHMARK_CAPTURE(BM_PositionAt, table100, ArcLengthMethod::Table, 100);

BENCHMARK_CAPTURE(BM_Rebuild, accurate, ArcLengthMethod::Accurate, 10)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Rebuild, table10, ArcLengthMethod::Table, 10)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Rebuild, table100, ArcLengthMethod::Table, 100)->Arg(1000)->Unit(benchmark::kMicrosecond);

BENCHMARK_CAPTURE(BM_EditKeyframe, accurate, ArcLengthMethod::Accurate, 10)
    ->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EditKeyframe, table10, ArcLengthMethod::Table, 10)
    ->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
// Pinned durations: an edit re-solves the run of pinned segments it touches (O(run length)).
BENCHMARK_CAPTURE(BM_EditKeyframe, accurate_pinned_runs10, ArcLengthMethod::Accurate, 10, 10)
    ->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EditKeyframe, accurate_pinned_runs100, ArcLengthMethod::Accurate, 10, 100)
    ->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EditKeyframe, accurate_pinned_runs1000, ArcLengthMethod::Accurate, 10, 1000)
    ->Arg(10000)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();

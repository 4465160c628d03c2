// The per-frame searches and incremental indexes that keep an editor frame and an edit independent
// of the number of keys (issue 19): each against a brute-force reference on random input.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "model/document_edits.h"
#include "model/editor_state.h"
#include "model/key_markers.h"
#include "model/key_times.h"
#include "model_fixtures.h"
#include "model/path_revision.h"
#include "model/prefix_sums.h"
#include "model/timed_keys.h"
#include "model/timeline_view.h"
#include "model/velocity_samples.h"

using campath::Keyframe;

namespace {

// Non-decreasing times with runs of equal ones.
std::vector<double> randomTimes(std::mt19937& rng, std::size_t n) {
    std::uniform_real_distribution<double> step(0.0, 0.05);
    std::vector<double> times(n);
    double t = 0.0;
    for (double& x : times) x = t += (rng() % 4 == 0 ? 0.0 : step(rng));
    return times;
}

// The walk thinKeyMarkers replaced: every key in view visited in order.
std::vector<std::size_t> thinLinear(const std::vector<double>& keyTimes, double t0, double t1, double pps,
                                    double minPixels, std::size_t keep) {
    std::vector<std::size_t> out;
    if (keyTimes.empty() || !(t0 <= t1) || !(pps > 0.0)) return out;
    const double gap = std::max(0.0, minPixels) / pps;
    const bool keepVisible = keep < keyTimes.size() && keyTimes[keep] >= t0 && keyTimes[keep] <= t1;
    const double keepTime = keepVisible ? keyTimes[keep] : 0.0;
    const std::size_t first =
        static_cast<std::size_t>(std::lower_bound(keyTimes.begin(), keyTimes.end(), t0) - keyTimes.begin());
    double last = -INFINITY;
    for (std::size_t i = first; i < keyTimes.size() && keyTimes[i] <= t1; ++i) {
        if (i == keep) {
            if (!out.empty() && out.back() != keep && keyTimes[i] - keyTimes[out.back()] < gap) out.pop_back();
            out.push_back(i);
            last = keyTimes[i];
            continue;
        }
        if (keyTimes[i] - last < gap) continue;
        if (keepVisible && i < keep && keepTime - keyTimes[i] < gap) continue;
        out.push_back(i);
        last = keyTimes[i];
    }
    return out;
}

// A wavy open path of n keys, every 7th with a hold and every 11th with a pinned duration when `timed`.
campath::Document wavyPath(std::size_t n, bool timed) {
    std::vector<Keyframe> keys(n);
    for (std::size_t i = 0; i < n; ++i) {
        Keyframe& k = keys[i];
        k.position = {2.0 * i, std::sin(0.7 * i), std::cos(0.3 * i)};
        k.lookAt = k.position + glm::dvec3(0.0, 0.0, 5.0);
        k.velocity = 1.0 + 0.5 * std::sin(0.9 * i);
        if (timed && i % 7 == 3) k.hold = 0.5;
        if (timed && i % 11 == 5) k.duration = 1.5;
    }
    return model_test::documentOf(std::move(keys));
}

}  // namespace

TEST_CASE("key times: the path's view and its searches equal keyframeTime and std::lower_bound/upper_bound") {
    app::EditorState s = model_test::editorWith(wavyPath(60, true));
    std::vector<double> copy(s.path.keyframeCount());
    for (std::size_t i = 0; i < copy.size(); ++i) copy[i] = s.path.keyframeTime(i);
    const app::KeyTimes times(s.path);
    REQUIRE(times.size() == copy.size());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> at(-1.0, s.path.duration() + 1.0);
    for (int round = 0; round < 500; ++round) {
        // Probes at random and exactly at key times (ties with equal times).
        const double t = round % 2 ? at(rng) : copy[rng() % copy.size()];
        CAPTURE(t);
        CHECK(times.lowerBound(t) == static_cast<std::size_t>(std::lower_bound(copy.begin(), copy.end(), t) - copy.begin()));
        CHECK(times.upperBound(t) == static_cast<std::size_t>(std::upper_bound(copy.begin(), copy.end(), t) - copy.begin()));
    }
    for (std::size_t i = 0; i < copy.size(); ++i) CHECK(times[i] == copy[i]);
}

TEST_CASE("key markers: the binary-search walk keeps exactly the keys the linear walk keeps") {
    std::mt19937 rng(19);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int round = 0; round < 400; ++round) {
        const std::vector<double> times = randomTimes(rng, rng() % 2000);
        const double total = times.empty() ? 1.0 : times.back();
        const double t0 = unit(rng) * total * 0.6 - 0.1, t1 = t0 + unit(rng) * total;
        const double width = 20.0 + unit(rng) * 1500.0, minPixels = round % 9 == 0 ? 0.0 : unit(rng) * 10.0;
        const double pps = t1 > t0 ? width / (t1 - t0) : 1.0;
        // The kept key: random, at a run of equal times, or none.
        const std::size_t keep = rng() % (times.size() + 2);
        std::vector<std::size_t> out;
        app::thinKeyMarkers(times, t0, t1, pps, minPixels, keep, out);
        CAPTURE(round);
        CHECK(out == thinLinear(times, t0, t1, pps, minPixels, keep));
    }
}

TEST_CASE("timeline hit test: the nearest key within the radius, the later on a tie, as a scan finds it") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int round = 0; round < 400; ++round) {
        const std::vector<double> times = randomTimes(rng, 1 + rng() % 500);
        app::TimelineView v;
        v.t0 = -0.5 + unit(rng), v.t1 = v.t0 + 0.1 + unit(rng) * times.back() * 1.2;
        const double width = 100.0 + unit(rng) * 1200.0, radius = 1.0 + unit(rng) * 10.0;
        // At random x and exactly at a key's x.
        const double x = round % 2 ? unit(rng) * width : app::timelineX(v, width, times[rng() % times.size()]);
        const double t = app::timelineTime(v, width, x), dt = radius / width * (v.t1 - v.t0);
        std::size_t expected = campath::KeyframeList::npos;
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < times.size(); ++i)
            if (times[i] >= t - dt && times[i] <= t + dt && std::abs(times[i] - t) <= best) expected = i, best = std::abs(times[i] - t);
        CAPTURE(round);
        CHECK(app::hitKey(v, width, times, x, radius) == expected);
    }
}

TEST_CASE("prefix sums: prefix(k) equals the sum of the first k entries through random updates") {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> value(0.0, 10.0);
    for (std::size_t n : {0u, 1u, 2u, 7u, 64u, 1000u}) {
        std::vector<double> values(n);
        for (double& v : values) v = value(rng);
        app::PrefixSums sums;
        sums.assign(values);
        REQUIRE(sums.size() == n);
        for (int step = 0; step < 300; ++step) {
            if (n > 0 && step % 3 != 0) {
                const std::size_t i = rng() % n;
                values[i] = step % 10 == 0 ? 0.0 : value(rng);
                sums.set(i, values[i]);
            }
            const std::size_t k = rng() % (n + 2);  // n + 1: past the end
            double expected = 0.0;
            for (std::size_t i = 0; i < std::min(k, n); ++i) expected += values[i];
            CAPTURE(n);
            CAPTURE(k);
            CHECK(sums.prefix(k) == doctest::Approx(expected).epsilon(1e-12));
        }
        for (std::size_t i = 0; i < n; ++i) CHECK(sums.value(i) == values[i]);
    }
}

TEST_CASE("path revision: the keys changed since any revision, from the recent updates, equal a per-key scan") {
    std::mt19937 rng(11);
    for (int round = 0; round < 20; ++round) {
        app::PathRevision r;
        std::size_t keys = 1 + rng() % 50;
        r.markAll(keys);
        std::vector<std::uint64_t> keyRevision(keys, r.current());
        std::uint64_t rebuilt = r.current();
        // Many more updates than the log holds, so both the log and the scan answer.
        for (int step = 0; step < 1500; ++step) {
            if (rng() % 400 == 0) {
                keys = 1 + rng() % 50;
                r.markAll(keys);
                keyRevision.assign(keys, r.current());
                rebuilt = r.current();
            } else {
                const std::size_t k = rng() % (keys + 1);  // keys: out of range, ignored
                r.markKey(k);
                if (k < keys) keyRevision[k] = r.current();
            }
            const std::uint64_t seen = r.current() - 1 - rng() % std::min<std::uint64_t>(r.current() - 1, step % 50 ? 20 : 2000);
            std::optional<app::KeyRange> expected;
            for (std::size_t k = 0; k < keys; ++k)
                if (keyRevision[k] > seen) {
                    if (!expected) expected = app::KeyRange{k, k};
                    expected->last = k;
                }
            const std::optional<app::KeyRange> got = r.keysChangedSince(seen);
            CAPTURE(step);
            CAPTURE(seen);
            CHECK(r.rebuiltSince(seen) == (rebuilt > seen));
            REQUIRE(got.has_value() == expected.has_value());
            if (got) {
                CHECK(got->first == expected->first);
                CHECK(got->last == expected->last);
            }
        }
    }
}

TEST_CASE("timed keys and segment lengths: kept up to date through key edits, equal to a fresh index") {
    app::EditorState s = model_test::editorWith(wavyPath(80, true));
    app::TimedKeyIndex timed;
    app::VelocityPlotSamples samples;
    const double duration = s.path.duration();
    timed.refresh(s.document.keyframes, s.pathRevision);
    app::refreshVelocitySamples(samples, s.path, s.pathRevision, 0.0, duration, 50, true);
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int step = 0; step < 200; ++step) {
        const std::size_t i = rng() % s.document.keyframes.size();
        Keyframe k = s.document.keyframes[i];
        switch (step % 4) {
            case 0: k.position += glm::dvec3(unit(rng) - 0.5, unit(rng), 0.0); break;
            case 1: k.hold = k.hold > 0.0 ? 0.0 : 0.25; break;
            case 2: k.duration = k.duration ? std::nullopt : std::optional<double>(1.0 + unit(rng)); break;
            default: k.velocity = 0.5 + unit(rng); break;
        }
        // Half of the steps refresh at once (one key since), the others after a few edits.
        app::setKeyframe(s, i, k);
        if (step % 2 == 0) continue;
        timed.refresh(s.document.keyframes, s.pathRevision);
        app::refreshVelocitySamples(samples, s.path, s.pathRevision, 0.0, s.path.duration(), 50, true);

        app::TimedKeyIndex fresh;
        fresh.refresh(s.document.keyframes, s.pathRevision);
        std::vector<std::size_t> a, b, expected;
        timed.keysIn(0, s.document.keyframes.size(), a);
        fresh.keysIn(0, s.document.keyframes.size(), b);
        for (std::size_t j = 0; j < s.document.keyframes.size(); ++j)
            if (s.document.keyframes[j].hold > 0.0 || s.document.keyframes[j].duration) expected.push_back(j);
        CAPTURE(step);
        CHECK(a == expected);
        CHECK(b == expected);
        timed.keysIn(10, 30, a);
        CHECK(a == std::vector<std::size_t>(std::lower_bound(expected.begin(), expected.end(), 10),
                                            std::lower_bound(expected.begin(), expected.end(), 30)));
        REQUIRE(samples.segmentLengths.size() == s.path.segmentCount());
        double travelled = 0.0;
        for (std::size_t j = 0; j < s.path.segmentCount(); ++j) {
            CHECK(samples.segmentLengths.value(j) == s.path.segment(j).length);
            CHECK(samples.segmentLengths.prefix(j) == doctest::Approx(travelled).epsilon(1e-12));
            travelled += s.path.segment(j).length;
        }
    }
}

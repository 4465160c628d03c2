// The timeline's GUI-free mathematics (model/timeline_view.h): mapping, ruler, hit tests, and the
// retiming of dragged keys checked against the baked path.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "campath/camera_path.h"
#include "model/timeline_view.h"

using campath::Keyframe;
using Indices = std::vector<std::size_t>;

namespace {

campath::Document path(int n, bool closed, double hold1 = 0.0) {
    std::vector<Keyframe> keys;
    for (int i = 0; i < n; ++i) {
        Keyframe k;
        k.position = {5.0 * i, 0.0, 1.0 * (i % 2)};
        k.lookAt = {5.0 * i, 0.0, -10.0};
        k.velocity = 2.0;
        k.tangentLength = 3.0;
        keys.push_back(k);
    }
    if (n > 1) keys[1].hold = hold1;
    campath::Document d;
    d.keyframes = campath::KeyframeList(keys);
    d.settings.closed = closed;
    return d;
}

std::vector<double> arrivals(const campath::CameraPath& p) {
    std::vector<double> t;
    for (std::size_t i = 0; i < p.keyframeCount(); ++i) t.push_back(p.keyframeTime(i));
    return t;
}

}  // namespace

TEST_CASE("timeline: x <-> time, zoom keeps the anchor, fit") {
    app::TimelineView v;
    app::fitTimeline(v, 10.0);
    CHECK(v.t0 < 0.0);
    CHECK(v.t1 > 10.0);
    for (double t : {-0.2, 0.0, 3.3, 10.0}) CHECK(app::timelineTime(v, 800.0, app::timelineX(v, 800.0, t)) == doctest::Approx(t));
    const double x = app::timelineX(v, 800.0, 4.0);
    app::zoomTimeline(v, 4.0, 2.0);
    CHECK(app::timelineX(v, 800.0, 4.0) == doctest::Approx(x));
    CHECK(v.t1 - v.t0 == doctest::Approx(10.6 / 2.0));
    app::panTimeline(v, 1.0);
    CHECK(app::timelineX(v, 800.0, 5.0) == doctest::Approx(x));
}

TEST_CASE("timeline: ruler steps are 1, 2, 5 x 10^k and at least minPixels apart") {
    struct Case {
        double span, width, minPixels, step;
    };
    const std::vector<Case> cases = {{10.0, 1000.0, 60.0, 1.0}, {10.0, 200.0, 60.0, 5.0}, {1.0, 1000.0, 60.0, 0.1},
                                     {100.0, 1000.0, 60.0, 10.0}, {0.01, 1000.0, 80.0, 0.001}};
    for (const Case& c : cases) CHECK(app::rulerStep(c.span, c.width, c.minPixels) == doctest::Approx(c.step));
    const auto ticks = app::rulerTicks(-0.3, 10.3, 1000.0, 60.0);
    int majors = 0;
    for (const auto& t : ticks) majors += t.major;
    CHECK(majors == 11);  // 0 .. 10 s
    CHECK(app::frameAt(1.5, 30.0) == 45);
    CHECK(app::frameAt(1.0 / 24.0 * 7.0, 24.0) == 7);
}

TEST_CASE("timeline: hit test the nearest marker within the radius, box select by time") {
    app::TimelineView v;
    v.t0 = 0.0, v.t1 = 10.0;  // 100 px per second over 1000 px
    const std::vector<double> times = {0.0, 1.0, 1.03, 5.0, 9.0};
    CHECK(app::hitKey(v, 1000.0, times, 102.0, 5.0) == 2);
    CHECK(app::hitKey(v, 1000.0, times, 99.0, 5.0) == 1);
    CHECK(app::hitKey(v, 1000.0, times, 300.0, 5.0) == campath::KeyframeList::npos);
    CHECK(app::keysInTimeRange(times, 5.5, 0.5) == Indices{1, 2, 3});
    CHECK(app::keysInTimeRange(times, 6.0, 8.0).empty());
}

TEST_CASE("timeline: a drag pins both segments of each moved key to the new times, and the bake holds them") {
    struct Case {
        int n;
        bool closed;
        double hold1;
        Indices moved;
        double dt;
        bool keepRest;
    };
    const std::vector<Case> cases = {
        {5, false, 0.0, {2}, 0.4, false}, {5, false, 0.0, {2}, -0.3, true},  {5, false, 0.0, {1, 3}, 0.2, true},
        {5, false, 1.0, {2}, -0.2, true}, {4, true, 0.0, {3}, 0.3, true},    {4, true, 0.0, {2, 3}, -0.25, false},
        {5, false, 0.0, {4}, 0.5, true},  {5, false, 0.0, {2}, -100.0, true},  // clamped
    };
    for (const Case& c : cases) {
        CAPTURE(c.n);
        CAPTURE(c.closed);
        CAPTURE(c.dt);
        CAPTURE(c.keepRest);
        campath::Document d = path(c.n, c.closed, c.hold1);
        const campath::CameraPath before(d);
        const std::vector<double> a = arrivals(before);
        const app::Retime r = app::retimeKeys(d.keyframes.keys(), a, before.duration(), c.closed, c.moved, c.dt, c.keepRest);
        REQUIRE(r.indices.size() == r.keys.size());
        CHECK(std::abs(r.dt) <= std::abs(c.dt) + 1e-12);
        for (std::size_t j = 0; j < r.indices.size(); ++j) d.keyframes.set(r.indices[j], r.keys[j]);
        const campath::CameraPath after(d);
        // The new times: the moved keys (and with a plain drag the later ones) shifted by dt.
        std::vector<double> want = a;
        bool afterLast = false;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const bool moved = std::find(c.moved.begin(), c.moved.end(), i) != c.moved.end();
            if (moved || (!c.keepRest && afterLast)) want[i] += r.dt;
            if (moved && i == c.moved.back()) afterLast = true;
            if (i > 0) CHECK(want[i] > want[i - 1] + d.keyframes[i - 1].hold);
        }
        const double wantEnd = before.duration() + (c.keepRest ? 0.0 : r.dt);
        // Both segments of every moved key are pinned to the motion time between the new times,
        // and the solver makes them hold in the baked path (its velocities move).
        for (const std::size_t m : c.moved) {
            CHECK(std::find(r.indices.begin(), r.indices.end(), m - 1) != r.indices.end());
            if (m + 1 < a.size() || c.closed) CHECK(std::find(r.indices.begin(), r.indices.end(), m) != r.indices.end());
        }
        for (std::size_t j = 0; j < r.indices.size(); ++j) {
            const std::size_t k = r.indices[j];
            CAPTURE(k);
            const double end = k + 1 < want.size() ? want[k + 1] : wantEnd;
            REQUIRE(d.keyframes[k].duration.has_value());
            CHECK(*d.keyframes[k].duration == doctest::Approx(end - want[k] - d.keyframes[k].hold).epsilon(1e-9));
            CHECK(after.segment(k).pinned);
            CHECK(after.segment(k).duration == doctest::Approx(*d.keyframes[k].duration).epsilon(1e-6));
        }
    }
}

TEST_CASE("timeline: ruler labels name the step's decimals and never overlap") {
    CHECK(app::rulerLabel(12.5, 0.5, 30.0) == "12.5s  f375");
    CHECK(app::rulerLabel(20000.0, 5000.0, 30.0) == "20000s  f600000");
    CHECK(app::rulerLabel(-1e-17, 0.25, 24.0) == "0.00s  f0");
    CHECK(app::rulerLabel(0.3, 0.1, 30.0) == "0.3s  f9");
    CHECK(app::rulerLabel(1.0, std::nan(""), 30.0).empty());
    // Property: over spans from a second to the longest timeline (1e7 s) and ruler widths of a
    // docked panel, consecutive labels of a monospace font (7 px per character) keep a gap.
    std::mt19937 random(19);
    std::uniform_real_distribution<double> exponent(0.0, 7.0), start(-0.2, 1.0), widths(200.0, 2500.0);
    for (int trial = 0; trial < 500; ++trial) {
        const double span = std::pow(10.0, exponent(random)), width = widths(random);
        const double t0 = start(random) * span, t1 = t0 + span;
        const double pixels = app::rulerLabelPixels(t0, t1, width, 70.0, 30.0, 7.0, 8.0);
        REQUIRE(pixels >= 70.0);
        const double step = app::rulerStep(span, width, pixels);
        double lastEnd = -1e300;
        for (const app::RulerTick& tick : app::rulerTicks(t0, t1, width, pixels)) {
            if (!tick.major) continue;
            const double x = (tick.time - t0) / span * width;
            CHECK_MESSAGE(x >= lastEnd + 8.0 - 1e-6, "span " << span << " width " << width << " at " << tick.time);
            lastEnd = x + 7.0 * static_cast<double>(app::rulerLabel(tick.time, step, 30.0).size());
        }
    }
}

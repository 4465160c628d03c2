#include "campath/camera_path.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "campath/detail/huge_pages.h"
#include "campath/detail/parallel_for.h"
#include "campath/detail/timing_solve.h"
#include "campath/bake_budget.h"
#include "campath/tangents.h"

namespace campath {
namespace {

// Above this turn a Slerp segment's view direction is reported as ambiguous.
constexpr double kAmbiguousTurnDegrees = 179.0;

// Below 2x this many segments a rebuild bakes in one thread (a thread costs ~50 us; 1,000
// segments take ~0.7 ms).
constexpr std::size_t kMinSegmentsPerThread = 2000;

// About how many breakpoints an arc-length table of `settings` has (sizes the bake's blocks; the
// 100,000-key test path averages 13 with Accurate).
std::size_t expectedTableEntries(const PathSettings& settings) {
    switch (settings.arcLength) {
    case ArcLengthMethod::Accurate: return 13;
    case ArcLengthMethod::Table:
    case ArcLengthMethod::TableLerp: return static_cast<std::size_t>(std::clamp(settings.arcLengthSamples, 1, kMaxArcLengthSamples)) + 1;
    default: return 16;
    }
}

// Segments slower than this count as never arriving (keeps every sum of durations finite).
constexpr double kMaxSegmentDuration = 1e12;  // seconds, ~31,700 years

// A pinned duration or hold as baked: finite and in (0, kMaxDuration], else 0 (not set).
double sanitizedSeconds(double v) { return std::isfinite(v) && v > 0.0 ? std::min(v, kMaxDuration) : 0.0; }

double clampedNonNegative(double v, double max) { return std::isfinite(v) && v > 0.0 ? std::min(v, max) : 0.0; }

glm::dvec3 clampedCoordinates(const glm::dvec3& v) {
    if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))) return glm::dvec3(0.0);
    return glm::clamp(v, glm::dvec3(-kMaxCoordinate), glm::dvec3(kMaxCoordinate));
}

double sanitizedFov(double fov) {
    if (!std::isfinite(fov)) return 60.0;
    return std::clamp(fov, 1e-3, 180.0 - 1e-3);
}

std::vector<Keyframe> sanitizedKeys(const std::vector<Keyframe>& in, std::size_t begin, std::size_t end) {
    std::vector<Keyframe> out(in.begin() + static_cast<std::ptrdiff_t>(begin),
                              in.begin() + static_cast<std::ptrdiff_t>(end));
    for (Keyframe& k : out) {
        k.position = clampedCoordinates(k.position);
        k.lookAt = clampedCoordinates(k.lookAt);
        k.velocity = clampedNonNegative(k.velocity, kMaxVelocity);
        k.tangentLength = clampedNonNegative(k.tangentLength, kMaxTangentLength);
        k.fov = sanitizedFov(k.fov);
        k.roll = std::isfinite(k.roll) ? std::clamp(k.roll, -kMaxRollDegrees, kMaxRollDegrees) : 0.0;
        k.duration = k.duration ? std::optional<double>(sanitizedSeconds(*k.duration)) : std::nullopt;
        if (k.duration == 0.0) k.duration.reset();
        k.hold = sanitizedSeconds(k.hold);
    }
    return out;
}

}  // namespace

void CameraPath::bakeKey(const std::vector<Keyframe>& keys, std::size_t local, std::size_t i, bool wrap) {
    const Keyframe& k = keys[local];
    BakedKey& b = keys_[i];
    b.position = k.position;
    b.direction = viewDirection(keys, local, wrap);
    // `keys` is the whole list or a window of it (updateKeyframe): a window's first or last key
    // is an end key only where the window reaches the list's end (updateKeyframe's windows hold
    // the three end keys a reflected end tangent reads whenever they reach an end).
    b.tangent = tangent(keys, local, settings_.tangentMode, settings_.tension, wrap, settings_.endTangents);
    b.lookDistance = lookDistance(k);
    lookAts_[i] = k.lookAt;
    KeyTiming& timing = keyTiming_[i];
    timing.userVelocity = k.velocity;
    timing.hold = k.hold;
    b.velocity = k.hold > 0.0 ? 0.0 : k.velocity;
    timing.solved = b.velocity != timing.userVelocity;
    b.fov = k.fov;
    b.roll = k.roll;
    if (i < segments_.size()) segmentTiming_[i].pinned = k.duration.value_or(0.0);
}

void CameraPath::bakeGeometry(std::size_t i, ArcLengthPool::Writer* writer) {
    const std::size_t n = keys_.size();
    const BakedKey& k0 = keys_[i];
    const BakedKey& k1 = keys_[nextKey(i)];
    BakedSegment& s = segments_[i];
    s.curve = HermiteSegment(k0.position, k1.position, k0.tangent, k1.tangent);
    thread_local std::vector<ArcLengthEntry> table;  // this thread's scratch, grown once
    s.arc = ArcLengthTable::build(s.curve, settings_, table);
    if (writer) tables_.setSlot(i, writer->store(table));
    else tables_.assign(i, table);
    const glm::dvec3& before = settings_.closed ? keys_[(i + n - 1) % n].direction : i == 0 ? k0.direction : keys_[i - 1].direction;
    const glm::dvec3& after = settings_.closed ? keys_[(i + 2) % n].direction : i + 2 < n ? keys_[i + 2].direction : k1.direction;
    if (settings_.viewInterpolation == ViewInterpolation::LookAt) {
        const std::size_t i1 = nextKey(i);
        const glm::dvec3& b0 = settings_.closed ? lookAts_[(i + n - 1) % n] : lookAts_[i == 0 ? 0 : i - 1];
        const glm::dvec3& b3 = settings_.closed ? lookAts_[(i + 2) % n] : lookAts_[i + 2 < n ? i + 2 : i1];
        s.view = ViewCurve(s.curve, ViewCurve::lookAtCurve(b0, lookAts_[i], lookAts_[i1], b3), k0.direction, k1.direction);
        return;
    }
    s.view = ViewCurve(settings_.viewInterpolation, before, k0.direction, k1.direction, after);
}

void CameraPath::bakeTiming(std::size_t i) {
    const BakedKey& k0 = keys_[i];
    const BakedKey& k1 = keys_[nextKey(i)];
    BakedSegment& s = segments_[i];
    s.ramp = SpeedRamp(k0.velocity, k1.velocity, settings_.easeFraction, settings_.speedProfile);
    const double mean = s.ramp.meanSpeed();
    const double duration = (s.arc.length > 0.0 && mean > 0.0) ? s.arc.length / mean : 0.0;
    s.neverArrives = mean <= 0.0 || !(duration <= kMaxSegmentDuration);
    s.duration = s.neverArrives ? 0.0 : duration;
    s.inverseDuration = s.duration > 0.0 ? 1.0 / s.duration : 0.0;
    s.lead = keyTiming_[i].hold;
    segmentTiming_[i].tail = !settings_.closed && i + 1 == segments_.size() ? keyTiming_[nextKey(i)].hold : 0.0;
}

double CameraPath::smoothRate(std::size_t k, bool fov) const {
    if (keyTiming_[k].hold > 0.0) return 0.0;
    const std::size_t n = keys_.size(), count = segments_.size();
    const auto value = [&](std::size_t key) { return fov ? keys_[key].fov : keys_[key].roll; };
    const bool hasBefore = settings_.closed || k > 0, hasAfter = k < count;
    const std::size_t before = (k + n - 1) % n;  // the segment into key k starts at key k - 1
    const double tBefore = hasBefore ? segments_[before].duration : 0.0;
    const double tAfter = hasAfter ? segments_[k].duration : 0.0;
    const double xBefore = hasBefore ? value(before) : value(k);
    const double xAfter = hasAfter ? value(nextKey(k)) : value(k);
    const double span = tBefore + tAfter;
    return span > 0.0 ? (xAfter - xBefore) / span : 0.0;
}

void CameraPath::bakeSmoothRates(std::size_t i) {
    const double duration = segments_[i].duration;
    SmoothRates& r = smoothRates_[i];
    r.roll0 = duration * smoothRate(i, false);
    r.roll1 = duration * smoothRate(nextKey(i), false);
    r.fov0 = duration * smoothRate(i, true);
    r.fov1 = duration * smoothRate(nextKey(i), true);
}

void CameraPath::solveRuns(std::size_t first, std::size_t last) {
    const std::size_t count = segments_.size();
    // A closed path's runs may wrap around the seam: start after an unpinned segment.
    std::size_t start = first;
    if (settings_.closed && first == 0 && last == count) {
        std::size_t free = 0;
        while (free < count && segmentTiming_[free].pinned > 0.0) ++free;
        if (free == count) {  // every segment pinned: the loop has as many constraints as keys
            for (SegmentTiming& s : segmentTiming_) {
                s.conflictEnd = 0;
                s.pinFailed = true;
            }
            segmentTiming_[0].conflictEnd = count;
            return;
        }
        start = free + 1;
    }
    const std::size_t span = last - first;
    for (std::size_t step = 0; step < span;) {
        const std::size_t j0 = (start - first + step) % span + first;
        segmentTiming_[j0].conflictEnd = 0;
        segmentTiming_[j0].pinFailed = false;
        if (!(segmentTiming_[j0].pinned > 0.0)) {
            ++step;
            continue;
        }
        std::size_t m = 0;
        while (step + m < span && segmentTiming_[(start - first + step + m) % span + first].pinned > 0.0) ++m;
        PinnedRun run;
        run.easeFraction = settings_.easeFraction;
        std::size_t zeroLength = m;
        for (std::size_t r = 0; r <= m; ++r) {
            const KeyTiming& k = keyTiming_[(j0 + r) % keys_.size()];
            run.velocity.push_back(k.userVelocity);
            run.stop.push_back(k.hold > 0.0 || k.userVelocity == 0.0);
            if (r < m) {
                const std::size_t j = (j0 + r) % count;
                const double length = segments_[j].arc.length;
                if (!(length > 0.0) && zeroLength == m) zeroLength = r;
                run.meanSpeed.push_back(length / segmentTiming_[j].pinned);
            }
        }
        RunSolution solution;
        if (zeroLength < m) {
            solution.conflictBegin = zeroLength;
            solution.conflictEnd = zeroLength + 1;
        } else {
            solution = solvePinnedRun(run);
        }
        for (std::size_t r = 0; r <= m; ++r) {
            const std::size_t i = (j0 + r) % keys_.size();
            const KeyTiming& k = keyTiming_[i];
            keys_[i].velocity = solution.feasible ? solution.velocity[r] : (k.hold > 0.0 ? 0.0 : k.userVelocity);
            keyTiming_[i].solved = keys_[i].velocity != k.userVelocity;
            if (r < m) {
                segmentTiming_[(j0 + r) % count].conflictEnd = 0;
                segmentTiming_[(j0 + r) % count].pinFailed = !solution.feasible;
            }
        }
        if (!solution.feasible)
            segmentTiming_[(j0 + solution.conflictBegin) % count].conflictEnd =
                (j0 + solution.conflictBegin) % count + (solution.conflictEnd - solution.conflictBegin);
        step += m;
    }
}

void CameraPath::bakeAllTiming() {
    const std::size_t count = segments_.size();
    for (std::size_t i = 0; i < keys_.size(); ++i) {
        keys_[i].velocity = keyTiming_[i].hold > 0.0 ? 0.0 : keyTiming_[i].userVelocity;
        keyTiming_[i].solved = keys_[i].velocity != keyTiming_[i].userVelocity;
    }
    if (count > 0) solveRuns(0, count);
    totalDurationInfeasible_ = false;
    if (settings_.duration && count > 0) {
        // Free keys: not next to a pinned segment, not stopped. Their velocities scale by s.
        std::vector<std::uint8_t> fixed(keys_.size(), 0);
        for (std::size_t j = 0; j < count; ++j)
            if (segmentTiming_[j].pinned > 0.0) fixed[j] = fixed[nextKey(j)] = 1;
        double holds = 0.0;
        for (const KeyTiming& k : keyTiming_) holds += k.hold;
        std::vector<ScaledSegment> parts(count);
        for (std::size_t j = 0; j < count; ++j) {
            const BakedKey& k0 = keys_[j];
            const BakedKey& k1 = keys_[nextKey(j)];
            const MeanSpeedCoefficients c = meanSpeedCoefficients(k0.velocity == 0.0, k1.velocity == 0.0, settings_.easeFraction);
            parts[j].length = segments_[j].arc.length;
            (fixed[j] ? parts[j].a : parts[j].b) += c.c0 * k0.velocity;
            (fixed[nextKey(j)] ? parts[j].a : parts[j].b) += c.c1 * k1.velocity;
        }
        const std::optional<double> scale = solveSpeedScale(parts, *settings_.duration - holds);
        totalDurationInfeasible_ = !scale;
        for (std::size_t i = 0; scale && i < keys_.size(); ++i) {
            if (fixed[i]) continue;
            keys_[i].velocity *= *scale;
            keyTiming_[i].solved = keys_[i].velocity != keyTiming_[i].userVelocity;
        }
    }
    std::vector<double> durations(count);
    std::vector<std::uint8_t> flips(count);
    for (std::size_t i = 0; i < count; ++i) {
        bakeTiming(i);
        durations[i] = segments_[i].lead + segments_[i].duration + segmentTiming_[i].tail;
        flips[i] = segments_[i].frames.flips();
    }
    times_.assign(durations, flips);
    for (std::size_t i = 0; i < smoothRates_.size(); ++i) bakeSmoothRates(i);
}

void CameraPath::bakeFrames(std::size_t i) {
    const glm::dvec3& d = keys_[i].direction;
    const glm::dvec3 entry = (i > 0 && inVerticalZone(d)) ? segments_[i - 1].frames.exitRight() : levelRight(d);
    segments_[i].frames = FrameTrack(segments_[i].view, entry);
}

void CameraPath::rebuild(const Document& document) {
    settings_ = document.settings;
    settings_.easeFraction = std::isfinite(settings_.easeFraction) ? std::clamp(settings_.easeFraction, 0.0, 0.5) : 0.25;
    settings_.tension = std::isfinite(settings_.tension) ? std::clamp(settings_.tension, -1.0, 1.0) : 0.0;
    if (settings_.duration && !(sanitizedSeconds(*settings_.duration) > 0.0)) settings_.duration.reset();
    if (settings_.duration) settings_.duration = sanitizedSeconds(*settings_.duration);
    settings_.arcLengthSamples = std::clamp(settings_.arcLengthSamples, 1, kMaxArcLengthSamples);
    const PathSettings defaults;
    if (!(settings_.midpointTolerance > 0.0 && settings_.midpointTolerance <= kMaxMidpointTolerance))
        settings_.midpointTolerance = defaults.midpointTolerance;
    if (!(settings_.varianceTolerance > 0.0 && settings_.varianceTolerance <= kMaxVarianceTolerance))
        settings_.varianceTolerance = defaults.varianceTolerance;
    // Over the bake budget: bake with as many table samples as the budget allows, report it.
    const std::size_t segmentCount = document.keyframes.size() > 1 ? document.keyframes.size() - 1 : 0;
    budget_.clear();
    if (const auto overBudget = checkBakeBudget(settings_, segmentCount)) {
        budget_.push_back(*overBudget);
        settings_.arcLengthSamples = affordableArcLengthSamples(settings_, segmentCount);
    }
    const std::vector<Keyframe> keys = sanitizedKeys(document.keyframes.keys(), 0, document.keyframes.size());
    const std::size_t n = keys.size();
    // resize, not assign: bakeKey, bakeGeometry, bakeTiming, solveRuns and bakeFrames set every
    // field (and a re-bake reuses the arrays' memory); the arc-length tables go to new blocks.
    // Large arrays on huge pages (a fresh 4 KiB page costs a fault: most of a big bake's time).
    const std::size_t bakedSegments = n > 1 ? (settings_.closed ? n : n - 1) : 0;
    reserveHuge(keys_, n);
    reserveHuge(keyTiming_, n);
    reserveHuge(lookAts_, n);
    reserveHuge(segments_, bakedSegments);
    reserveHuge(segmentTiming_, bakedSegments);
    keys_.resize(n);
    keyTiming_.resize(n);
    lookAts_.resize(n);
    segments_.resize(bakedSegments);
    segmentTiming_.resize(segments_.size());
    smoothRates_.assign(settings_.viewInterpolation != ViewInterpolation::Slerp ? segments_.size() : 0, SmoothRates{});
    tables_.reset(segments_.size());
    for (std::size_t i = 0; i < n; ++i) bakeKey(keys, i, i, settings_.closed);
    // Each segment's geometry reads only the baked keys and writes only its own segment: split
    // over threads (the same result as one loop). Frames carry the previous segment's exit.
    // Each thread's tables go to a writer of its own; the pool adopts them in order after.
    struct Part {
        std::size_t begin, end;
        ArcLengthPool::Writer writer;
    };
    std::vector<Part> parts;
    std::mutex partsMutex;
    const std::size_t expectedEntries = expectedTableEntries(settings_);
    parallelFor(segments_.size(), kMinSegmentsPerThread, [&](std::size_t begin, std::size_t end) {
        ArcLengthPool::Writer writer((end - begin) * expectedEntries);
        for (std::size_t i = begin; i < end; ++i) bakeGeometry(i, &writer);
        const std::lock_guard<std::mutex> lock(partsMutex);
        parts.push_back({begin, end, std::move(writer)});
    });
    std::sort(parts.begin(), parts.end(), [](const Part& a, const Part& b) { return a.begin < b.begin; });
    for (Part& part : parts) tables_.adopt(std::move(part.writer), part.begin, part.end);
    for (std::size_t i = 0; i < segments_.size(); ++i) bakeFrames(i);
    bakeAllTiming();
}

void CameraPath::updateKeyframe(const Document& document, std::size_t k) {
    const std::size_t n = keys_.size();
    assert(document.keyframes.size() == n && k < n);
    // A closed path's keys near the seam read neighbours across it: bake it all.
    if (settings_.closed && (k < 3 || k + 3 >= n)) {
        rebuild(document);
        return;
    }
    // Keys whose derived data (direction and tangent fall back to neighbours) may change.
    std::size_t keyBegin = k == 0 ? 0 : k - 1;
    std::size_t keyEnd = std::min(k + 2, n);
    // The window of keys that data depends on: one more key either side. Direction and tangent
    // fallbacks read i - 1 and i + 1 clamped to the list, which the window holds (or clamps the
    // same way at the list ends).
    std::size_t winBegin = keyBegin == 0 ? 0 : keyBegin - 1;
    std::size_t winEnd = std::min(keyEnd + 1, n);
    // A reflected end tangent reads keys 0..2 (n-3..n-1): an edit there re-bakes the end key too,
    // with those keys in the window (which then starts or ends where the list does).
    if (settings_.endTangents == EndTangents::Reflected && settings_.tangentMode == TangentMode::CatmullRom) {
        if (k < 3) keyBegin = winBegin = 0, winEnd = std::max(winEnd, std::min<std::size_t>(3, n));
        if (k + 3 >= n) keyEnd = winEnd = n, winBegin = std::min(winBegin, n >= 3 ? n - 3 : 0);
    }
    const std::vector<Keyframe> window = sanitizedKeys(document.keyframes.keys(), winBegin, winEnd);
    for (std::size_t i = keyBegin; i < keyEnd; ++i) bakeKey(window, i - winBegin, i);
    // Segments that read any changed key: j uses keys j, j+1 and (Smooth, LookAt) j-1, j+2.
    const std::size_t segCount = segments_.size();
    const std::size_t segBegin = keyBegin >= 2 ? keyBegin - 2 : 0;
    const std::size_t segEnd = std::min(keyEnd + 1, segCount);
    for (std::size_t j = segBegin; j < segEnd; ++j) {
        bakeGeometry(j);
        bakeFrames(j);
    }
    // A segment that starts looking straight up continues the previous one's frame: carry the
    // change on while keys stay vertical (usually not at all).
    std::size_t frameEnd = segEnd;
    for (std::size_t j = segEnd; j < segCount && inVerticalZone(keys_[j].direction); ++j) {
        const glm::dvec3 before = segments_[j].frames.exitRight();
        const bool flipBefore = segments_[j].frames.flips();
        bakeFrames(j);
        frameEnd = j + 1;
        if (segments_[j].frames.exitRight() == before && segments_[j].frames.flips() == flipBefore) break;
    }
    // Whole runs of pinned segments that touch a changed key or segment: re-solved, and the
    // segments that read their keys' velocities re-timed.
    std::size_t runBegin = segBegin, runEnd = segEnd;
    while (runBegin > 0 && segmentTiming_[runBegin - 1].pinned > 0.0) --runBegin;
    while (runEnd < segCount && segmentTiming_[runEnd].pinned > 0.0) ++runEnd;
    // The total duration couples every free velocity; on a closed path a run, or the re-timed
    // segments and their smooth rates, may reach across the seam: re-time all (no arc-length
    // table is rebuilt).
    if (settings_.duration || (settings_.closed && (runBegin < 2 || runEnd + 2 > segCount))) {
        bakeAllTiming();
        return;
    }
    // Keys runBegin..runEnd may change velocity: reset them (bakeKey did so for the window).
    for (std::size_t i = runBegin; i <= std::min(runEnd, n - 1); ++i) {
        keys_[i].velocity = keyTiming_[i].hold > 0.0 ? 0.0 : keyTiming_[i].userVelocity;
        keyTiming_[i].solved = keys_[i].velocity != keyTiming_[i].userVelocity;
    }
    solveRuns(runBegin, runEnd);
    const std::size_t timeBegin = runBegin > 0 ? runBegin - 1 : 0;
    const std::size_t timeEnd = std::max(std::min(runEnd + 1, segCount), frameEnd);
    std::vector<double> durations(timeEnd - timeBegin);
    std::vector<std::uint8_t> flips(timeEnd - timeBegin);
    for (std::size_t j = timeBegin; j < timeEnd; ++j) {
        bakeTiming(j);
        durations[j - timeBegin] = segments_[j].lead + segments_[j].duration + segmentTiming_[j].tail;
        flips[j - timeBegin] = segments_[j].frames.flips();
    }
    times_.setRange(timeBegin, durations, flips);
    // Smooth roll and fov rates read the durations of the segments either side.
    for (std::size_t j = timeBegin > 0 ? timeBegin - 1 : 0; j < std::min(timeEnd + 1, smoothRates_.size()); ++j)
        bakeSmoothRates(j);
}

SegmentInfo CameraPath::segment(std::size_t i) const {
    assert(i < segments_.size());
    const BakedSegment& s = segments_[i];
    SegmentInfo info;
    info.length = s.arc.length;
    info.duration = s.duration;
    info.hold = s.lead;
    info.startTime = times_.startTime(i) + s.lead;
    info.pinned = segmentTiming_[i].pinned > 0.0 && !segmentTiming_[i].pinFailed;
    info.v0 = keys_[i].velocity;
    info.v1 = keys_[nextKey(i)].velocity;
    info.viewTurnDegrees = s.view.turnAngle() * (180.0 / std::numbers::pi);
    info.neverArrives = s.neverArrives;
    info.ambiguousTurn = settings_.viewInterpolation == ViewInterpolation::Slerp &&
                         (s.view.ambiguous() || info.viewTurnDegrees > kAmbiguousTurnDegrees);
    return info;
}

double CameraPath::keyframeTime(std::size_t i) const {
    assert(i < keys_.size());
    if (i < segments_.size()) return times_.startTime(i);
    return times_.total() - (segments_.empty() ? 0.0 : segmentTiming_.back().tail);
}

CameraPath::Place CameraPath::locate(double t, bool withParameter) const {
    assert(!segments_.empty());
    const SegmentTimeIndex::Location where = times_.find(std::isnan(t) ? 0.0 : std::max(t, 0.0));
    Place place;
    if (where.segment >= segments_.size()) {  // at or past the end
        place.segment = segments_.size() - 1;
        place.u = 1.0;
        place.tau = 1.0;
        place.sign = times_.flipsBefore(place.segment) ? -1.0 : 1.0;
        return place;
    }
    place.segment = where.segment;
    place.sign = where.flipsBefore ? -1.0 : 1.0;
    const BakedSegment& s = segments_[where.segment];
    const ArcLengthPool::Slot& table = tables_.slot(where.segment);
    if (withParameter) tables_.prefetch(table);
    if (!(s.duration > 0.0)) return place;
    // Before the motion (the hold of the segment's first key) tau clamps to 0, after it (the last
    // key's hold) to 1.
    place.tau = std::clamp((t - where.start - s.lead) * s.inverseDuration, 0.0, 1.0);
    if (withParameter)
        place.u = ArcLengthTable::parameterAt(s.curve, settings_.arcLength, tables_.entries(table), table.count, s.arc,
                                              s.duration * s.ramp.distanceAt(place.tau));
    return place;
}

CameraPose CameraPath::stillPose(std::size_t key) const {
    const BakedKey& k = keys_[key];
    CameraPose pose;
    pose.position = k.position;
    pose.lookAt = k.position + k.lookDistance * k.direction;
    pose.frame = makeFrame(k.direction, levelRight(k.direction), k.roll);
    pose.fov = k.fov;
    pose.roll = k.roll;
    pose.speed = 0.0;
    pose.segment = 0;
    pose.u = 0.0;
    return pose;
}

CameraPose CameraPath::evaluate(double t) const {
    if (keys_.empty()) return CameraPose{};
    if (segments_.empty()) return stillPose(0);
    const Place at = locate(t);
    const double u = at.u;
    const BakedSegment& s = segments_[at.segment];
    const BakedKey& k0 = keys_[at.segment];
    const BakedKey& k1 = keys_[nextKey(at.segment)];
    CameraPose pose;
    pose.segment = at.segment;
    pose.u = u;
    pose.position = s.curve.position(u);
    if (s.view.isSlerp()) {
        pose.fov = (1.0 - u) * k0.fov + u * k1.fov;
        pose.roll = (1.0 - u) * k0.roll + u * k1.roll;
    } else {
        // Cubic Hermite in tau (C1 in time across keys, see smoothRate).
        const double tau = at.tau, rest = 1.0 - tau;
        const double h00 = (1.0 + 2.0 * tau) * rest * rest, h01 = tau * tau * (3.0 - 2.0 * tau);
        const double h10 = tau * rest * rest, h11 = -tau * tau * rest;
        const SmoothRates& r = smoothRates_[at.segment];
        pose.fov = h00 * k0.fov + h01 * k1.fov + h10 * r.fov0 + h11 * r.fov1;
        pose.roll = h00 * k0.roll + h01 * k1.roll + h10 * r.roll0 + h11 * r.roll1;
    }
    pose.speed = s.ramp.speedAt(at.tau);
    glm::dvec3 forward;
    if (s.view.isSlerp() && s.frames.isLevel()) {
        // The usual segment: one great-circle arc, a level frame. Both sines and cosines (view
        // angle, roll) in one two-lane pass; the same values as the general branch.
        SinCos view, roll;
        sinCosPair(u * s.view.arc().angle(), pose.roll * (std::numbers::pi / 180.0), view, roll);
        forward = s.view.arc().at(u, view);
        pose.frame = frameFromUnitRight(forward, (at.sign * s.frames.levelSign()) * levelRight(forward), roll);
    } else {
        forward = s.view.at(u);
        pose.frame = frameFromUnitRight(forward, at.sign * s.frames.rightAt(u, forward), pose.roll);
    }
    pose.lookAt = s.view.followsPoint() ? s.view.lookAtPoint(u)
                                        : pose.position + ((1.0 - u) * k0.lookDistance + u * k1.lookDistance) * forward;
    return pose;
}

glm::dvec3 CameraPath::positionAt(double t) const {
    if (keys_.empty()) return glm::dvec3(0.0);
    if (segments_.empty()) return keys_[0].position;
    const Place at = locate(t);
    return segments_[at.segment].curve.position(at.u);
}

double CameraPath::speedAt(double t) const {
    if (segments_.empty()) return 0.0;
    const Place at = locate(t, false);  // the speed needs tau only, not the arc-length inverse
    return segments_[at.segment].ramp.speedAt(at.tau);
}

Diagnostics CameraPath::diagnostics() const {
    Diagnostics out = budget_;
    if (totalDurationInfeasible_)
        out.push_back(Diagnostic::atField(Diagnostic::Severity::Error, Diagnostic::Code::InfeasibleDuration, "settings.duration",
                                          "cannot be reached by scaling the free velocities (too short for the pinned "
                                          "durations and holds, or no free velocity); the keys' velocities are used"));
    for (std::size_t i = 0; i < segments_.size(); ++i) {
        const SegmentInfo info = segment(i);
        if (const std::size_t end = segmentTiming_[i].conflictEnd; end > 0) {
            std::string names;
            std::vector<std::size_t> related;
            for (std::size_t j = i; j < end; ++j) {
                names += (j == i ? "" : j + 1 == end ? " and " : ", ") + ("keyframes[" + std::to_string(j % segments_.size()) + "].duration");
                related.push_back(j % segments_.size());
            }
            Diagnostic d = Diagnostic::atKeyframe(
                Diagnostic::Severity::Error, Diagnostic::Code::InfeasibleDuration, i, "duration",
                (end - i == 1 ? std::string("cannot hold") : "conflicts: " + names + " cannot all hold") +
                    " with velocities >= 0 (a segment of length 0 or between two stops, velocity 0 or a hold, has "
                    "no duration to pin); the keys' velocities are used");
            d.segment = i;
            d.relatedKeyframes = std::move(related);
            out.push_back(std::move(d));
        }
        if (info.neverArrives) {
            const bool stopped = segments_[i].ramp.meanSpeed() <= 0.0;
            const bool held = keyTiming_[i].hold > 0.0 || keyTiming_[nextKey(i)].hold > 0.0;
            const Diagnostic::Code code = !stopped ? Diagnostic::Code::SegmentTooSlow
                                          : held   ? Diagnostic::Code::SegmentBetweenHolds
                                                   : Diagnostic::Code::SegmentNeverArrives;
            const std::string pair = "keyframes " + std::to_string(i) + " and " + std::to_string(nextKey(i));
            out.push_back(Diagnostic::atSegment(
                Diagnostic::Severity::Error, code, i,
                stopped ? pair + (held ? " both stop (velocity 0 or a hold)" : " both have velocity 0") +
                              ": the camera would never arrive"
                        : pair + " are so slow that the segment would last over 1e12 s"));
        }
        if (info.ambiguousTurn) {
            char angle[32];
            std::snprintf(angle, sizeof angle, "%.1f", info.viewTurnDegrees);
            out.push_back(Diagnostic::atSegment(Diagnostic::Severity::Warning, Diagnostic::Code::AmbiguousTurn, i,
                                                std::string("the view turns ") + angle +
                                                    " degrees; the turn direction is ambiguous (turning about world up)"));
        }
    }
    return out;
}

}  // namespace campath

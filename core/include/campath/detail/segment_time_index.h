#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace campath {

// Per-segment prefix quantities with O(log n) update, prefix and lookup: the durations (summed:
// start times) and a flip bit (XOR-ed: whether the camera frame is upside down relative to the
// level frame after the segments before). A tree of fanout 32: each group of 32 children stores
// their inclusive prefix sums (four cache lines) and prefix XORs, so a lookup compares t with 32
// sums at once per level, and there are few levels (2 for up to 1,024 segments, 4 for 100,000):
// the levels are the lookup's chain of dependent loads (speedAt, i.e. find and the speed ramp, on
// a 1,000-key path: 56 ns with fanout 8, 44 ns with 32; an edit adds 32 per level, ~0.2 us). Each
// group is recomputed from its children, so results do not depend on the edit history.
// Durations must be finite and >= 0.
class SegmentTimeIndex {
public:
    SegmentTimeIndex() = default;
    // Replace all durations and flips (same length); O(n).
    void assign(const std::vector<double>& durations, const std::vector<std::uint8_t>& flips);
    // Set the duration and flip bit of segment i (< size()); O(log n).
    void set(std::size_t i, double duration, bool flip);
    // Set segments begin .. begin + durations.size() - 1 (<= size(); durations and flips of one
    // length) at once: O(count + log n), each group on the way up recomputed once. The same
    // result as set() on each.
    void setRange(std::size_t begin, std::span<const double> durations, std::span<const std::uint8_t> flips);

    std::size_t size() const { return durations_.size(); }
    double duration(std::size_t i) const { return durations_[i]; }
    bool flip(std::size_t i) const { return flips_[i] != 0; }
    // Sum of all durations (0 when empty).
    double total() const { return levels_.empty() ? 0.0 : levels_.back().groups[0].prefix[kFanout - 1]; }
    // Start time of segment i: the sum of durations before it; i may equal size() (gives total()).
    double startTime(std::size_t i) const;
    // XOR of the flip bits of the segments before i; i may equal size().
    bool flipsBefore(std::size_t i) const;

    // Result of find(): segment, its start time and the flips before it.
    struct Location {
        std::size_t segment = 0;
        double start = 0.0;
        bool flipsBefore = false;
    };
    // For 0 <= t < total(): the segment i with startTime(i) <= t < startTime(i) + duration(i)
    // (duration(i) > 0 up to rounding); find(startTime(i)) is i for every i with duration > 0.
    // For t >= total() (or NaN) returns segment == size(), start == total() and the XOR of all
    // flips.
    Location find(double t) const;

private:
    static constexpr std::size_t kFanoutBits = 5;
    static constexpr std::size_t kFanout = std::size_t{1} << kFanoutBits;
    // kFanout children: prefix[j] = sum of children 0..j (unused children count 0), and bit j of
    // flips = XOR of the children's flips 0..j.
    struct alignas(64) Group {
        double prefix[kFanout] = {};
    };
    struct Level {
        std::vector<Group> groups;
        std::vector<std::uint64_t> flips;  // prefix XOR bits per group
    };
    // Recompute group g of level l from its children (segments for l == 0, else level l - 1).
    void rebuildGroup(std::size_t l, std::size_t g);

    std::vector<Level> levels_;  // levels_[0] groups the segments; levels_.back() has one group
    std::vector<double> durations_;
    std::vector<std::uint8_t> flips_;
};

}  // namespace campath

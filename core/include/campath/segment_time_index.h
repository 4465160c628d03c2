#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace campath {

// Per-segment prefix quantities with O(log n) update, prefix and lookup, in one complete binary
// tree: the durations (summed: start times) and a flip bit (XOR-ed: whether the camera frame is
// upside down relative to the level frame after the segments before). Each inner node is
// recomputed from its children, so results do not depend on the edit history. Durations must
// be finite and >= 0.
class SegmentTimeIndex {
public:
    SegmentTimeIndex() = default;
    // Replace all durations and flips (same length); O(n).
    void assign(const std::vector<double>& durations, const std::vector<std::uint8_t>& flips);
    // Set the duration and flip bit of segment i (< size()); O(log n).
    void set(std::size_t i, double duration, bool flip);

    std::size_t size() const { return count_; }
    double duration(std::size_t i) const { return nodes_[leaves_ + i].duration; }
    bool flip(std::size_t i) const { return nodes_[leaves_ + i].flips != 0; }
    // Sum of all durations (0 when empty).
    double total() const { return nodes_.empty() ? 0.0 : nodes_[1].duration; }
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
    // (duration(i) > 0 up to rounding). For t >= total() (or NaN) returns segment == size(),
    // start == total() and the XOR of all flips.
    Location find(double t) const;

private:
    struct Node {
        double duration = 0.0;
        std::uint32_t flips = 0;  // XOR of the leaves below
    };
    std::vector<Node> nodes_;  // nodes_[1] is the root; leaves at [leaves_, leaves_ + count_)
    std::size_t leaves_ = 0;
    std::size_t count_ = 0;
};

}  // namespace campath

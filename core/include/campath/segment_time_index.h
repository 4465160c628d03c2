#pragma once
#include <cstddef>
#include <vector>

namespace campath {

// Segment durations with O(log n) update, prefix (start time) and lookup: a complete binary sum
// tree. Each inner node is recomputed from its children, so results do not depend on the edit
// history. Durations must be finite and >= 0.
class SegmentTimeIndex {
public:
    SegmentTimeIndex() = default;
    // Replace all durations; O(n).
    void assign(const std::vector<double>& durations);
    // Set the duration of segment i (< size()); O(log n).
    void set(std::size_t i, double duration);

    std::size_t size() const { return count_; }
    double duration(std::size_t i) const { return tree_[leaves_ + i]; }
    // Sum of all durations (0 when empty).
    double total() const { return tree_.empty() ? 0.0 : tree_[1]; }
    // Start time of segment i: the sum of durations before it; i may equal size() (gives total()).
    double startTime(std::size_t i) const;
    // For 0 <= t < total(): the segment i with startTime(i) <= t < startTime(i) + duration(i) and
    // duration(i) > 0; writes its start time to `start`. For t >= total() (or no positive
    // duration) returns size() and total().
    std::size_t find(double t, double& start) const;

private:
    std::vector<double> tree_;  // tree_[1] is the root; leaves at [leaves_, leaves_ + count_)
    std::size_t leaves_ = 0;
    std::size_t count_ = 0;
};

}  // namespace campath

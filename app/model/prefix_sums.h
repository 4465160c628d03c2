#pragma once
#include <cstddef>
#include <vector>

namespace app {

// Running sums of a sequence of numbers that changes a few entries at a time (a Fenwick tree):
// the sum of the first k entries and the update of one entry both cost O(log n), so a panel can
// keep, say, the distance travelled at every key of a 100,000-key path up to date through an
// edit of one key without walking all of them.
class PrefixSums {
public:
    // Replace the sequence by `values` (O(n)).
    void assign(const std::vector<double>& values);
    // Number of entries.
    std::size_t size() const { return values_.size(); }
    // Entry i (i < size()).
    double value(std::size_t i) const { return values_[i]; }
    // Set entry i (i < size()) to v; O(log n).
    void set(std::size_t i, double v);
    // Sum of entries 0 .. k-1 (k <= size(); k > size() is taken as size()); O(log n). It may differ
    // from a left-to-right sum by rounding: a few ulps of the total per set() since the last
    // assign() (each set adds its difference to the partial sums).
    double prefix(std::size_t k) const;

private:
    std::vector<double> values_;
    std::vector<double> tree_;  // tree_[j - 1]: sum of entries (j - lowbit(j), j], j = 1 .. n
};

}  // namespace app

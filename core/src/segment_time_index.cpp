#include "campath/segment_time_index.h"

#include <cassert>

namespace campath {

void SegmentTimeIndex::assign(const std::vector<double>& durations) {
    count_ = durations.size();
    leaves_ = 1;
    while (leaves_ < count_) leaves_ *= 2;
    tree_.assign(2 * leaves_, 0.0);
    for (std::size_t i = 0; i < count_; ++i) tree_[leaves_ + i] = durations[i];
    for (std::size_t node = leaves_ - 1; node >= 1; --node) tree_[node] = tree_[2 * node] + tree_[2 * node + 1];
}

void SegmentTimeIndex::set(std::size_t i, double duration) {
    assert(i < count_);
    std::size_t node = leaves_ + i;
    tree_[node] = duration;
    for (node /= 2; node >= 1; node /= 2) tree_[node] = tree_[2 * node] + tree_[2 * node + 1];
}

double SegmentTimeIndex::startTime(std::size_t i) const {
    assert(i <= count_);
    if (i >= count_) return total();
    // Walk down from the root, adding every left subtree passed: the same order of additions
    // as find(), so find(startTime(i)) lands on i exactly.
    double sum = 0.0;
    std::size_t node = 1, first = 0, span = leaves_;
    while (node < leaves_) {
        span /= 2;
        if (i >= first + span) {
            sum += tree_[2 * node];
            node = 2 * node + 1;
            first += span;
        } else {
            node = 2 * node;
        }
    }
    return sum;
}

std::size_t SegmentTimeIndex::find(double t, double& start) const {
    if (count_ == 0 || !(t < total())) {
        start = total();
        return count_;
    }
    double acc = 0.0;
    std::size_t node = 1;
    while (node < leaves_) {
        const std::size_t left = 2 * node;
        if (t < acc + tree_[left]) {
            node = left;
        } else {
            acc += tree_[left];
            node = left + 1;
        }
    }
    start = acc;
    return node - leaves_;
}

}  // namespace campath

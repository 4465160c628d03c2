#include "campath/segment_time_index.h"

#include <cassert>

namespace campath {

void SegmentTimeIndex::assign(const std::vector<double>& durations, const std::vector<std::uint8_t>& flips) {
    assert(durations.size() == flips.size());
    count_ = durations.size();
    leaves_ = 1;
    while (leaves_ < count_) leaves_ *= 2;
    nodes_.assign(2 * leaves_, Node{});
    for (std::size_t i = 0; i < count_; ++i) nodes_[leaves_ + i] = {durations[i], flips[i] ? 1u : 0u};
    for (std::size_t node = leaves_ - 1; node >= 1; --node)
        nodes_[node] = {nodes_[2 * node].duration + nodes_[2 * node + 1].duration,
                        nodes_[2 * node].flips ^ nodes_[2 * node + 1].flips};
}

void SegmentTimeIndex::set(std::size_t i, double duration, bool flip) {
    assert(i < count_);
    std::size_t node = leaves_ + i;
    nodes_[node] = {duration, flip ? 1u : 0u};
    for (node /= 2; node >= 1; node /= 2)
        nodes_[node] = {nodes_[2 * node].duration + nodes_[2 * node + 1].duration,
                        nodes_[2 * node].flips ^ nodes_[2 * node + 1].flips};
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
            sum += nodes_[2 * node].duration;
            node = 2 * node + 1;
            first += span;
        } else {
            node = 2 * node;
        }
    }
    return sum;
}

bool SegmentTimeIndex::flipsBefore(std::size_t i) const {
    assert(i <= count_);
    if (nodes_.empty()) return false;
    if (i >= count_) return nodes_[1].flips != 0;
    std::uint32_t parity = 0;
    for (std::size_t node = leaves_ + i; node > 1; node /= 2)
        if (node & 1) parity ^= nodes_[node - 1].flips;
    return parity != 0;
}

SegmentTimeIndex::Location SegmentTimeIndex::find(double t) const {
    if (count_ == 0 || !(t < total())) return {count_, total(), !nodes_.empty() && nodes_[1].flips != 0};
    // Branch-free descent: at each level go right when t lies past the left subtree.
    double acc = 0.0;
    std::uint32_t parity = 0;
    std::size_t node = 1;
    while (node < leaves_) {
        const Node& left = nodes_[2 * node];
        const double passed = acc + left.duration;
        const bool right = !(t < passed);
        acc = right ? passed : acc;
        parity ^= right ? left.flips : 0u;
        node = 2 * node + static_cast<std::size_t>(right);
    }
    return {node - leaves_, acc, parity != 0};
}

}  // namespace campath

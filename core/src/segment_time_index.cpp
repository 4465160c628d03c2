#include "campath/detail/segment_time_index.h"

#include <algorithm>
#include <cassert>

namespace campath {
namespace {

// Two doubles / two 64-bit masks (GCC and Clang vector extensions: SSE2 on x86-64, emulated
// elsewhere). A comparison gives -1 (true) or 0 per lane.
typedef double Double2 __attribute__((vector_size(16)));
typedef long long Mask2 __attribute__((vector_size(16)));

}  // namespace

void SegmentTimeIndex::rebuildGroup(std::size_t l, std::size_t g) {
    Group& group = levels_[l].groups[g];
    double sum = 0.0;
    std::uint64_t parity = 0, bits = 0;
    for (std::size_t j = 0; j < kFanout; ++j) {
        const std::size_t child = g * kFanout + j;
        double value = 0.0;
        std::uint64_t flip = 0;
        if (l == 0) {
            if (child < durations_.size()) {
                value = durations_[child];
                flip = flips_[child] ? 1u : 0u;
            }
        } else if (child < levels_[l - 1].groups.size()) {
            value = levels_[l - 1].groups[child].prefix[kFanout - 1];
            flip = (levels_[l - 1].flips[child] >> (kFanout - 1)) & 1u;
        }
        sum += value;
        parity ^= flip;
        group.prefix[j] = sum;
        bits |= parity << j;
    }
    levels_[l].flips[g] = bits;
}

void SegmentTimeIndex::assign(const std::vector<double>& durations, const std::vector<std::uint8_t>& flips) {
    assert(durations.size() == flips.size());
    durations_ = durations;
    flips_ = flips;
    levels_.clear();
    if (durations_.empty()) return;
    std::size_t children = durations_.size();
    do {
        const std::size_t groups = (children + kFanout - 1) / kFanout;
        levels_.push_back(Level{std::vector<Group>(groups), std::vector<std::uint64_t>(groups, 0)});
        for (std::size_t g = 0; g < groups; ++g) rebuildGroup(levels_.size() - 1, g);
        children = groups;
    } while (children > 1);
}

void SegmentTimeIndex::set(std::size_t i, double duration, bool flip) {
    assert(i < durations_.size());
    durations_[i] = duration;
    flips_[i] = flip ? 1 : 0;
    std::size_t g = i;
    for (std::size_t l = 0; l < levels_.size(); ++l) {
        g >>= kFanoutBits;
        rebuildGroup(l, g);
    }
}

void SegmentTimeIndex::setRange(std::size_t begin, std::span<const double> durations, std::span<const std::uint8_t> flips) {
    assert(durations.size() == flips.size() && begin + durations.size() <= durations_.size());
    if (durations.empty()) return;
    std::copy(durations.begin(), durations.end(), durations_.begin() + static_cast<std::ptrdiff_t>(begin));
    std::copy(flips.begin(), flips.end(), flips_.begin() + static_cast<std::ptrdiff_t>(begin));
    std::size_t lo = begin, hi = begin + durations.size() - 1;  // inclusive child range
    for (std::size_t l = 0; l < levels_.size(); ++l) {
        lo >>= kFanoutBits;
        hi >>= kFanoutBits;
        for (std::size_t g = lo; g <= hi; ++g) rebuildGroup(l, g);
    }
}

double SegmentTimeIndex::startTime(std::size_t i) const {
    assert(i <= durations_.size());
    if (i >= durations_.size()) return total();
    // The same additions in the same order as find(): acc + prefix[c - 1] at each level.
    double acc = 0.0;
    for (std::size_t l = levels_.size(); l-- > 0;) {
        const std::size_t child = (i >> (kFanoutBits * l)) & (kFanout - 1);
        const std::size_t g = i >> (kFanoutBits * (l + 1));
        if (child > 0) acc = acc + levels_[l].groups[g].prefix[child - 1];
    }
    return acc;
}

bool SegmentTimeIndex::flipsBefore(std::size_t i) const {
    assert(i <= durations_.size());
    if (levels_.empty()) return false;
    if (i >= durations_.size()) return (levels_.back().flips[0] >> (kFanout - 1)) & 1u;
    std::uint64_t parity = 0;
    for (std::size_t l = levels_.size(); l-- > 0;) {
        const std::size_t child = (i >> (kFanoutBits * l)) & (kFanout - 1);
        const std::size_t g = i >> (kFanoutBits * (l + 1));
        if (child > 0) parity ^= (levels_[l].flips[g] >> (child - 1)) & 1u;
    }
    return parity != 0;
}

SegmentTimeIndex::Location SegmentTimeIndex::find(double t) const {
    const std::size_t n = durations_.size();
    if (n == 0 || !(t < total())) return {n, total(), n > 0 && ((levels_.back().flips[0] >> (kFanout - 1)) & 1u)};
    double acc = 0.0;
    std::uint64_t parity = 0;
    std::size_t g = 0;
    for (std::size_t l = levels_.size(); l-- > 0;) {
        const Group& group = levels_[l].groups[g];
        // Children passed: those whose end acc + prefix[j] is <= t (prefix is non-decreasing).
        const Double2 accs = {acc, acc}, ts = {t, t};
        Mask2 count = {0, 0};
        for (std::size_t j = 0; j < kFanout; j += 2) {
            const Double2 prefix = {group.prefix[j], group.prefix[j + 1]};
            count += (accs + prefix <= ts);
        }
        std::size_t passed = static_cast<std::size_t>(-(count[0] + count[1]));
        // t lies before this group's end, up to rounding (its end was summed in another order
        // one level up): stay within the group's children.
        const std::size_t children = l == 0 ? n : levels_[l - 1].groups.size();
        const std::size_t last = std::min(kFanout, children - g * kFanout) - 1;
        passed = std::min(passed, last);
        if (passed > 0) {
            acc = acc + group.prefix[passed - 1];
            parity ^= (levels_[l].flips[g] >> (passed - 1)) & 1u;
        }
        g = g * kFanout + passed;
    }
    return {g, acc, parity != 0};
}

}  // namespace campath

#include "model/prefix_sums.h"

#include <algorithm>

namespace app {

void PrefixSums::assign(const std::vector<double>& values) {
    values_ = values;
    tree_ = values;
    const std::size_t n = tree_.size();
    // O(n) build: each node adds itself to its parent.
    for (std::size_t j = 1; j <= n; ++j) {
        const std::size_t parent = j + (j & (~j + 1));
        if (parent <= n) tree_[parent - 1] += tree_[j - 1];
    }
}

void PrefixSums::set(std::size_t i, double v) {
    if (i >= values_.size()) return;
    const double delta = v - values_[i];
    values_[i] = v;
    if (delta == 0.0) return;
    for (std::size_t j = i + 1; j <= tree_.size(); j += j & (~j + 1)) tree_[j - 1] += delta;
}

double PrefixSums::prefix(std::size_t k) const {
    k = std::min(k, tree_.size());
    double sum = 0.0;
    for (std::size_t j = k; j > 0; j -= j & (~j + 1)) sum += tree_[j - 1];
    return sum;
}

}  // namespace app

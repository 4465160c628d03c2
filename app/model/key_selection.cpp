#include "model/key_selection.h"

#include <algorithm>

namespace app {

bool KeySelection::contains(std::size_t index) const {
    return std::binary_search(indices_.begin(), indices_.end(), index);
}

void KeySelection::clear() {
    if (indices_.empty()) return;
    indices_.clear();
    changed();
}

void KeySelection::selectOnly(std::size_t index) {
    anchor_ = index;
    if (indices_.size() == 1 && indices_[0] == index) return;
    indices_.assign(1, index);
    changed();
}

void KeySelection::add(std::size_t index) {
    const auto it = std::lower_bound(indices_.begin(), indices_.end(), index);
    if (it != indices_.end() && *it == index) return;
    indices_.insert(it, index);
    changed();
}

void KeySelection::remove(std::size_t index) {
    const auto it = std::lower_bound(indices_.begin(), indices_.end(), index);
    if (it == indices_.end() || *it != index) return;
    indices_.erase(it);
    changed();
}

void KeySelection::addRange(std::size_t first, std::size_t last) {
    if (first > last) std::swap(first, last);
    std::vector<std::size_t> merged;
    merged.reserve(indices_.size() + (last - first + 1));
    auto it = indices_.begin();
    for (; it != indices_.end() && *it < first; ++it) merged.push_back(*it);
    for (std::size_t i = first; i <= last; ++i) merged.push_back(i);
    for (; it != indices_.end() && *it <= last; ++it) {}
    merged.insert(merged.end(), it, indices_.end());
    if (merged == indices_) return;
    indices_ = std::move(merged);
    changed();
}

void KeySelection::selectAll(std::size_t count) {
    if (indices_.size() == count) return;  // sorted, unique and (after clampTo) all < count
    indices_.resize(count);
    for (std::size_t i = 0; i < count; ++i) indices_[i] = i;
    changed();
}

void KeySelection::assign(std::vector<std::size_t> indices) {
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    if (indices == indices_) return;
    indices_ = std::move(indices);
    changed();
}

void KeySelection::click(std::size_t index, SelectClick kind) {
    switch (kind) {
        case SelectClick::Replace: selectOnly(index); return;
        case SelectClick::Toggle:
            anchor_ = index;
            if (contains(index)) remove(index);
            else add(index);
            return;
        case SelectClick::Extend:
            if (anchor_ == static_cast<std::size_t>(-1)) {
                selectOnly(index);
                return;
            }
            addRange(anchor_, index);
            return;
    }
}

void KeySelection::clampTo(std::size_t count) {
    if (anchor_ != static_cast<std::size_t>(-1) && anchor_ >= count) anchor_ = static_cast<std::size_t>(-1);
    const auto it = std::lower_bound(indices_.begin(), indices_.end(), count);
    if (it == indices_.end()) return;
    indices_.erase(it, indices_.end());
    changed();
}

void KeySelection::onInserted(std::size_t index) {
    if (anchor_ != static_cast<std::size_t>(-1) && anchor_ >= index) ++anchor_;
    auto it = std::lower_bound(indices_.begin(), indices_.end(), index);
    if (it == indices_.end()) return;
    for (; it != indices_.end(); ++it) ++*it;
    changed();
}

void KeySelection::onErased(std::size_t index) {
    if (anchor_ == index) anchor_ = static_cast<std::size_t>(-1);
    else if (anchor_ != static_cast<std::size_t>(-1) && anchor_ > index) --anchor_;
    auto it = std::lower_bound(indices_.begin(), indices_.end(), index);
    if (it == indices_.end()) return;
    if (*it == index) it = indices_.erase(it);
    for (; it != indices_.end(); ++it) --*it;
    changed();
}

}  // namespace app

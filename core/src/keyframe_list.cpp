#include "campath/keyframe_list.h"

#include <cassert>
#include <utility>

namespace campath {

KeyframeList::KeyframeList(std::vector<Keyframe> keys)
    : keys_(std::move(keys)), current_(keys_.empty() ? npos : 0) {}

void KeyframeList::set(std::size_t index, const Keyframe& key) {
    assert(index < keys_.size());
    keys_[index] = key;
}

bool KeyframeList::setCurrent(std::size_t index) {
    if (index >= keys_.size()) return false;
    current_ = index;
    return true;
}

std::size_t KeyframeList::insert(const Keyframe& key) {
    return insertAt(empty() ? 0 : current_ + 1, key);
}

std::size_t KeyframeList::insertEmpty() {
    Keyframe zero;
    zero.fov = 60.0;
    return insert(zero);
}

std::size_t KeyframeList::insertAt(std::size_t index, const Keyframe& key) {
    assert(index <= keys_.size());
    keys_.insert(keys_.begin() + static_cast<std::ptrdiff_t>(index), key);
    current_ = index;
    return index;
}

bool KeyframeList::removeCurrent() {
    if (empty()) return false;
    keys_.erase(keys_.begin() + static_cast<std::ptrdiff_t>(current_));
    if (keys_.empty())
        current_ = npos;
    else if (current_ >= keys_.size())
        current_ = keys_.size() - 1;
    return true;
}

bool KeyframeList::first() {
    if (empty()) return false;
    current_ = 0;
    return true;
}

bool KeyframeList::previous() {
    if (empty() || current_ == 0) return false;
    --current_;
    return true;
}

bool KeyframeList::next() {
    if (empty() || current_ + 1 >= keys_.size()) return false;
    ++current_;
    return true;
}

bool KeyframeList::last() {
    if (empty()) return false;
    current_ = keys_.size() - 1;
    return true;
}

}  // namespace campath

#pragma once
#include <cstddef>
#include <vector>

#include "campath/keyframe.h"

namespace campath {

// The thesis' keyframe list: an ordered sequence with a current item. A key's number is its
// position in the list and is never stored. When the list is empty there is no current item
// (current() == npos); otherwise current() < size() always holds.
class KeyframeList {
public:
    static constexpr std::size_t npos = static_cast<std::size_t>(-1);

    KeyframeList() = default;
    // Takes the keys in order; the first becomes current (none if empty).
    explicit KeyframeList(std::vector<Keyframe> keys);

    std::size_t size() const { return keys_.size(); }
    bool empty() const { return keys_.empty(); }
    // Index of the current key, or npos when empty.
    std::size_t current() const { return current_; }
    const Keyframe& operator[](std::size_t index) const { return keys_[index]; }
    const std::vector<Keyframe>& keys() const { return keys_; }

    // Replace key `index` (< size()); the current item does not change.
    void set(std::size_t index, const Keyframe& key);
    // Make key `index` current; ignored when index >= size(). Returns whether it was valid.
    bool setCurrent(std::size_t index);

    // Insert `key` after the current one (at 0 in an empty list) and make it current.
    // Returns the new key's index.
    std::size_t insert(const Keyframe& key);
    // Insert an all-zero keyframe (position, lookAt, velocity, tangent length and roll 0; fov 60,
    // the only valid neutral value) after the current one and make it current.
    std::size_t insertEmpty();
    // Insert `key` at `index` (<= size()) and make it current (used by undo).
    std::size_t insertAt(std::size_t index, const Keyframe& key);
    // Remove the current key; the next becomes current, or the previous if it was the last.
    // Returns false (and does nothing) when empty.
    bool removeCurrent();

    // Navigation; each returns false when the list is empty or the move is not possible.
    bool first();
    bool previous();
    bool next();
    bool last();

    friend bool operator==(const KeyframeList&, const KeyframeList&) = default;

private:
    std::vector<Keyframe> keys_;
    std::size_t current_ = npos;
};

}  // namespace campath

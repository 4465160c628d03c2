#pragma once
#include <algorithm>
#include <cstddef>

namespace app {

// Which keys of the baked path changed since the renderer last uploaded its geometry: everything,
// a range of keys [firstKey, lastKey], or nothing. The renderer widens the range to the segments
// and glyphs that depend on those keys.
struct PathChange {
    bool all = true;
    bool keys = false;
    std::size_t firstKey = 0;
    std::size_t lastKey = 0;

    void markAll() { all = true; }
    void markKey(std::size_t k) {
        if (!keys) {
            keys = true;
            firstKey = lastKey = k;
        } else {
            firstKey = std::min(firstKey, k);
            lastKey = std::max(lastKey, k);
        }
    }
    bool any() const { return all || keys; }
    void clear() { all = keys = false; }
};

}  // namespace app

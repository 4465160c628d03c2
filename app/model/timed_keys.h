#pragma once
#include <cstddef>
#include <cstdint>
#include <set>
#include <vector>

#include "campath/keyframe_list.h"
#include "model/path_revision.h"

namespace app {

// The keys that have a hold (> 0) or a pinned duration, for the timeline's hold bars and pinned
// lines: a path of 100,000 keys usually has few of them, so a frame visits those, not every key
// in view. Kept up to date from the path's revisions: after a re-bake every key is read again
// (O(n), like the bake), after the update of a few keys only those (O(log n) each).
class TimedKeyIndex {
public:
    // Bring the index up to `keys` as of `revision` (the document the path was baked from).
    void refresh(const campath::KeyframeList& keys, const PathRevision& revision);
    // The indexed keys in [first, end), ascending, into `out` (replaced).
    void keysIn(std::size_t first, std::size_t end, std::vector<std::size_t>& out) const;

private:
    static bool timed(const campath::Keyframe& k) { return k.hold > 0.0 || k.duration.has_value(); }
    std::uint64_t revision_ = 0;  // PathRevision::current() indexed (0: none)
    std::size_t count_ = 0;       // key count then
    std::set<std::size_t> keys_;
};

}  // namespace app

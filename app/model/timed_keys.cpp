#include "model/timed_keys.h"

#include <algorithm>
#include <optional>

namespace app {

void TimedKeyIndex::refresh(const campath::KeyframeList& keys, const PathRevision& revision) {
    if (revision_ == revision.current() && count_ == keys.size()) return;
    const bool some = revision_ != 0 && count_ == keys.size() && !revision.rebuiltSince(revision_);
    const std::optional<KeyRange> changed = some ? revision.keysChangedSince(revision_) : std::nullopt;
    revision_ = revision.current();
    count_ = keys.size();
    if (some) {
        if (!changed || keys.empty()) return;
        for (std::size_t i = changed->first; i <= std::min(changed->last, keys.size() - 1); ++i) {
            if (timed(keys[i])) keys_.insert(i);
            else keys_.erase(i);
        }
        return;
    }
    keys_.clear();
    for (std::size_t i = 0; i < keys.size(); ++i)
        if (timed(keys[i])) keys_.insert(keys_.end(), i);
}

void TimedKeyIndex::keysIn(std::size_t first, std::size_t end, std::vector<std::size_t>& out) const {
    out.clear();
    for (auto it = keys_.lower_bound(first); it != keys_.end() && *it < end; ++it) out.push_back(*it);
}

}  // namespace app

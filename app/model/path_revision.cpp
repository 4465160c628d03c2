#include "model/path_revision.h"

namespace app {

void PathRevision::markAll(std::size_t keyCount) {
    ++current_;
    rebuilt_ = current_;
    keyRevisions_.assign(keyCount, current_);
}

void PathRevision::markKey(std::size_t key) {
    ++current_;
    if (key < keyRevisions_.size()) keyRevisions_[key] = current_;
}

std::optional<KeyRange> PathRevision::keysChangedSince(std::uint64_t seen) const {
    std::optional<KeyRange> range;
    for (std::size_t k = 0; k < keyRevisions_.size(); ++k) {
        if (keyRevisions_[k] <= seen) continue;
        if (!range) range = KeyRange{k, k};
        range->last = k;
    }
    return range;
}

}  // namespace app

#include "model/path_revision.h"

#include <algorithm>

namespace app {

KeyChange classifyKeyChange(const campath::Keyframe& before, const campath::Keyframe& after) {
    if (before == after) return KeyChange::Geometry;
    campath::Keyframe timed = before;
    timed.velocity = after.velocity;
    timed.hold = after.hold;
    timed.duration = after.duration;
    return timed == after ? KeyChange::TimingOnly : KeyChange::Geometry;
}

void PathRevision::markAll(std::size_t keyCount) {
    ++current_;
    rebuilt_ = current_;
    geometry_ = current_;
    keyRevisions_.assign(keyCount, current_);
    recent_.clear();
    recentFrom_ = current_;
}

void PathRevision::markKey(std::size_t key, KeyChange change) {
    ++current_;
    if (change == KeyChange::Geometry) geometry_ = current_;
    if (key >= keyRevisions_.size()) return;
    keyRevisions_[key] = current_;
    if (recent_.size() >= kRecentUpdates) {  // forget the older half
        recent_.erase(recent_.begin(), recent_.begin() + static_cast<std::ptrdiff_t>(kRecentUpdates / 2));
        recentFrom_ = recent_.front().revision;
    }
    recent_.push_back({current_, key});
}

std::optional<KeyRange> PathRevision::keysChangedSince(std::uint64_t seen) const {
    std::optional<KeyRange> range;
    auto add = [&](std::size_t k) {
        if (!range) range = KeyRange{k, k};
        range->first = std::min(range->first, k);
        range->last = std::max(range->last, k);
    };
    if (rebuilt_ > seen) {  // re-baked since: every key changed
        if (!keyRevisions_.empty()) range = KeyRange{0, keyRevisions_.size() - 1};
        return range;
    }
    if (seen + 1 >= recentFrom_) {
        for (auto it = recent_.rbegin(); it != recent_.rend() && it->revision > seen; ++it) add(it->key);
        return range;
    }
    for (std::size_t k = 0; k < keyRevisions_.size(); ++k)
        if (keyRevisions_[k] > seen) add(k);
    return range;
}

}  // namespace app

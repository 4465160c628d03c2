#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace app {

// The keys first..last (first <= last) of the baked path.
struct KeyRange {
    std::size_t first = 0;
    std::size_t last = 0;
};

// Revision counters of the baked path. Every change of the path (a re-bake, the update of one key)
// is a new revision and records which keys it touched. Consumers (the path renderer, the velocity
// plot's samples) keep the revision they last used and ask what changed since: none of them writes
// the editor state.
class PathRevision {
public:
    // The whole path was re-baked, now with `keyCount` keys: a new revision that changed every key.
    void markAll(std::size_t keyCount);
    // Key `key` (< the key count of the last markAll) was updated: a new revision.
    void markKey(std::size_t key);

    // The newest revision (>= 1, so a consumer that starts at 0 sees a change).
    std::uint64_t current() const { return current_; }
    // True when the whole path was re-baked after revision `seen`.
    bool rebuiltSince(std::uint64_t seen) const { return rebuilt_ > seen; }
    // The smallest range holding every key updated after revision `seen`; nullopt when none was.
    // Use when !rebuiltSince(seen).
    std::optional<KeyRange> keysChangedSince(std::uint64_t seen) const;

private:
    std::uint64_t current_ = 1;
    std::uint64_t rebuilt_ = 1;                // revision of the last markAll
    std::vector<std::uint64_t> keyRevisions_;  // per key: revision of its last change
};

}  // namespace app

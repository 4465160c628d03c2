#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "campath/keyframe.h"

namespace app {

// The keys first..last (first <= last) of the baked path.
struct KeyRange {
    std::size_t first = 0;
    std::size_t last = 0;
};

// What an update of one key changed: Geometry (the curve, the key's pose or glyph) or only its
// timing (velocity, hold, pinned duration: the same curve and glyphs, other speeds).
enum class KeyChange { Geometry, TimingOnly };

// TimingOnly when `before` and `after` differ in nothing but velocity, hold and duration; else
// Geometry (also when they are equal).
KeyChange classifyKeyChange(const campath::Keyframe& before, const campath::Keyframe& after);

// Revision counters of the baked path. Every change of the path (a re-bake, the update of one key)
// is a new revision and records which keys it touched. Consumers (the path renderer, the velocity
// plot's samples) keep the revision they last used and ask what changed since: none of them writes
// the editor state.
class PathRevision {
public:
    // The whole path was re-baked, now with `keyCount` keys: a new revision that changed every key.
    void markAll(std::size_t keyCount);
    // Key `key` (< the key count of the last markAll) was updated, changing `change`: a new revision.
    void markKey(std::size_t key, KeyChange change = KeyChange::Geometry);

    // The newest revision (>= 1, so a consumer that starts at 0 sees a change).
    std::uint64_t current() const { return current_; }
    // True when the whole path was re-baked after revision `seen`.
    bool rebuiltSince(std::uint64_t seen) const { return rebuilt_ > seen; }
    // True when a re-bake or a Geometry key update came after revision `seen` (false: since then
    // only timing changed, the curve and the keys' poses are those of revision `seen`).
    bool geometryChangedSince(std::uint64_t seen) const { return geometry_ > seen; }
    // The smallest range holding every key updated after revision `seen`; nullopt when none was.
    // Use when !rebuiltSince(seen). O(updates since `seen`) while those are among the last
    // kRecentUpdates (a consumer that looks every frame), else O(keys).
    std::optional<KeyRange> keysChangedSince(std::uint64_t seen) const;

    // Key updates remembered one by one (older ones are found by the per-key scan).
    static constexpr std::size_t kRecentUpdates = 256;

private:
    std::uint64_t current_ = 1;
    std::uint64_t rebuilt_ = 1;                // revision of the last markAll
    std::uint64_t geometry_ = 1;               // revision of the last markAll or Geometry markKey
    std::vector<std::uint64_t> keyRevisions_;  // per key: revision of its last change
    struct Update {
        std::uint64_t revision;
        std::size_t key;
    };
    std::vector<Update> recent_;    // the latest markKey calls, oldest first
    std::uint64_t recentFrom_ = 1;  // every markKey of a revision >= this one is in recent_
};

}  // namespace app

#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace app {

// How a click on a key changes the selection (the same in the viewport, the keyframe list, the
// timeline and the velocity curves): Replace (plain click) selects only that key, Extend
// (Shift+click) adds the keys from the anchor to it, Toggle (Ctrl+click) flips that key alone.
enum class SelectClick { Replace, Extend, Toggle };

// The set of selected keys, by index into the document's keyframe list (sorted, no duplicates).
// The current key (KeyframeList::current) is the active key that single-key panels show; the
// selection is what multi-key edits act on (see selectionTargets in document_edits.h). Not part of
// the document: not saved, not undone, kept valid by the structural edits (document_edits.cpp).
class KeySelection {
public:
    // Selected indices, ascending.
    const std::vector<std::size_t>& indices() const { return indices_; }
    std::size_t size() const { return indices_.size(); }
    bool empty() const { return indices_.empty(); }
    // O(log n).
    bool contains(std::size_t index) const;
    // Changes on every change of the set (never 0), for consumers that cache per-key highlights.
    std::uint64_t revision() const { return revision_; }
    // The key a Shift+click extends from (the last key clicked with Replace or Toggle).
    std::size_t anchor() const { return anchor_; }

    void clear();
    // Exactly `index`; it becomes the anchor.
    void selectOnly(std::size_t index);
    // Add or remove one key (no effect when already so).
    void add(std::size_t index);
    void remove(std::size_t index);
    // Add every key first..last (either order, inclusive).
    void addRange(std::size_t first, std::size_t last);
    // Every key 0..count-1 (none when count is 0).
    void selectAll(std::size_t count);
    // Exactly `indices` (any order; duplicates ignored).
    void assign(std::vector<std::size_t> indices);
    // One click on key `index` (see SelectClick); Extend without a valid anchor acts as Replace.
    void click(std::size_t index, SelectClick kind);

    // Keep valid after structural edits: drop indices >= count; a key inserted at `index` shifts
    // later indices up by one; the key at `index` was erased (dropped, later ones shift down).
    void clampTo(std::size_t count);
    void onInserted(std::size_t index);
    void onErased(std::size_t index);

private:
    void changed() { ++revision_; }

    std::vector<std::size_t> indices_;
    std::size_t anchor_ = static_cast<std::size_t>(-1);
    std::uint64_t revision_ = 1;
};

}  // namespace app

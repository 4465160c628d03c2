#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "campath/detail/arc_length_table.h"

namespace campath {

// The arc-length tables of all segments of one path (CameraPath's), in a few large blocks
// instead of one heap block per segment: a segment's table is a slot {block, offset, count,
// capacity} (16 bytes) into them, its breakpoints contiguous in one block.
// - A full bake fills the pool through Writers, one per thread: each appends its segments' tables
//   to blocks of its own (sized from its segment count, up to 2^20 breakpoints = 16 MiB, advised
//   for huge pages), and adopt() takes the blocks over; the last block of each writer is cut to
//   its used size.
// - Re-baking one segment (an edit) writes its new table over the old one when it fits the slot's
//   capacity, else into the pool's edit block with 25 % room to grow; the old place is then
//   unused. When the unused breakpoints exceed half of those in use (and 64 Ki), every table is
//   copied into one new block (compaction: O(breakpoints), amortised over the edits before it).
// Blocks never move once written (their arrays are reserved, never grown), so a slot stays valid
// until the next reset() or compaction. Copies are deep (a copied pool has its own blocks).
class ArcLengthPool {
public:
    // Where one segment's table is.
    struct Slot {
        std::uint32_t block = 0;     // index into the pool's blocks
        std::uint32_t offset = 0;    // first breakpoint within the block
        std::uint32_t count = 0;     // breakpoints (2 .. ArcLengthTable::kMaxEntries)
        std::uint32_t capacity = 0;  // breakpoints the place holds (>= count)
    };

    // Appends tables into blocks of its own (one thread's part of a full bake).
    class Writer {
    public:
        // expectedEntries: about how many breakpoints this writer will store in all (sizes its
        // blocks; more or fewer only cost another block or an unused tail).
        explicit Writer(std::size_t expectedEntries);
        // Copies `table` (2 .. kMaxEntries breakpoints) into the writer's current block (a new
        // block when it does not fit) and returns its slot, with block indices local to this
        // writer (adopt() makes them the pool's).
        Slot store(const std::vector<ArcLengthEntry>& table);

    private:
        friend class ArcLengthPool;
        std::vector<std::vector<ArcLengthEntry>> blocks_;
        std::size_t blockEntries_;
    };

    // Forget every table and block; `segments` empty slots.
    void reset(std::size_t segments);
    // Set slot i (< segmentCount()) as a writer returned it: the writer's blocks are adopted by
    // adopt(). Different threads may set different slots.
    void setSlot(std::size_t i, const Slot& slot) { slots_[i] = slot; }
    // Take over writer's blocks; slots [begin, end) are the ones it stored (set with setSlot) and
    // are re-pointed at the adopted blocks. Not thread-safe: one writer after another.
    void adopt(Writer&& writer, std::size_t begin, std::size_t end);
    // Replace slot i's table by `table` (2 .. kMaxEntries breakpoints): in place when it fits,
    // else in the edit block (see the class comment). Invalidates no other slot except by
    // compaction, which moves every table (slots are indices, so they stay correct).
    void assign(std::size_t i, const std::vector<ArcLengthEntry>& table);

    std::size_t segmentCount() const { return slots_.size(); }
    const Slot& slot(std::size_t i) const { return slots_[i]; }
    // The breakpoints of a slot.
    const ArcLengthEntry* entries(const Slot& slot) const { return blocks_[slot.block].data() + slot.offset; }
    // Ask the cache for the first 512 bytes of a slot's table ahead of a search (a hint, no
    // effect on results): otherwise each step of the binary search may wait for another miss.
    void prefetch(const Slot& slot) const {
        const char* p = reinterpret_cast<const char*>(entries(slot));
        const std::size_t bytes = std::min<std::size_t>(std::size_t{slot.count} * sizeof(ArcLengthEntry), 512);
        for (std::size_t b = 0; b < bytes; b += 64) __builtin_prefetch(p + b);
    }
    // Breakpoints the slots' places hold (their capacities), and those the blocks hold in all
    // (their reserved sizes: the places, unused places, unused block tails).
    std::size_t entriesInUse() const { return inUse_; }
    std::size_t entriesHeld() const;

private:
    // Copy every table into one new exact-size block, in slot order, with no room to grow.
    void compact();

    std::vector<std::vector<ArcLengthEntry>> blocks_;
    std::vector<Slot> slots_;
    std::size_t inUse_ = 0;   // sum of the slots' capacities
    std::size_t unused_ = 0;  // breakpoints of places no slot uses any more (left by assign)
    // The block assign() appends relocated tables to (blocks_.size(): none yet).
    std::size_t editBlock_ = 0;
};

}  // namespace campath

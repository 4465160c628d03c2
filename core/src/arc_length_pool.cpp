#include "campath/detail/arc_length_pool.h"

#include <algorithm>
#include <cassert>

#include "campath/detail/huge_pages.h"

namespace campath {
namespace {

// Largest block: 2^20 breakpoints (16 MiB); offsets within a block fit 32 bits with room.
constexpr std::size_t kMaxBlockEntries = std::size_t{1} << 20;
// Smallest block a writer or the edits start (64 KiB).
constexpr std::size_t kMinBlockEntries = 4096;
// Compaction when the unused places exceed half of the used ones and this many breakpoints.
constexpr std::size_t kMinUnusedForCompaction = std::size_t{1} << 16;

// A new, empty block reserved for `entries` breakpoints (not written: no page is touched yet).
std::vector<ArcLengthEntry> newBlock(std::size_t entries) {
    std::vector<ArcLengthEntry> block;
    reserveHuge(block, entries);
    return block;
}

// Appends `table` to `block` (which has room for it) and returns its offset there.
std::uint32_t append(std::vector<ArcLengthEntry>& block, const std::vector<ArcLengthEntry>& table) {
    assert(block.capacity() - block.size() >= table.size());
    const std::size_t offset = block.size();
    block.insert(block.end(), table.begin(), table.end());
    return static_cast<std::uint32_t>(offset);
}

}  // namespace

ArcLengthPool::Writer::Writer(std::size_t expectedEntries)
    : blockEntries_(std::clamp<std::size_t>(expectedEntries, 64, kMaxBlockEntries)) {}

ArcLengthPool::Slot ArcLengthPool::Writer::store(const std::vector<ArcLengthEntry>& table) {
    assert(table.size() >= 2 && table.size() <= ArcLengthTable::kMaxEntries);
    if (blocks_.empty() || blocks_.back().capacity() - blocks_.back().size() < table.size()) {
        // The first block holds the expected total; blocks after it (the estimate was short) an
        // eighth of it, so that the unused tail cut off by adopt() is small.
        const std::size_t size = blocks_.empty() ? blockEntries_ : std::max(kMinBlockEntries, blockEntries_ / 8);
        blocks_.push_back(newBlock(std::max(size, table.size())));
    }
    Slot slot;
    slot.block = static_cast<std::uint32_t>(blocks_.size() - 1);
    slot.offset = append(blocks_.back(), table);
    slot.count = slot.capacity = static_cast<std::uint32_t>(table.size());
    return slot;
}

void ArcLengthPool::reset(std::size_t segments) {
    blocks_.clear();
    slots_.assign(segments, Slot{});
    inUse_ = unused_ = 0;
    editBlock_ = 0;
}

void ArcLengthPool::adopt(Writer&& writer, std::size_t begin, std::size_t end) {
    assert(begin <= end && end <= slots_.size());
    if (writer.blocks_.empty()) return;
    // The last block's unused tail is given back (a copy of its used part).
    if (writer.blocks_.back().capacity() > writer.blocks_.back().size()) writer.blocks_.back().shrink_to_fit();
    const auto base = static_cast<std::uint32_t>(blocks_.size());
    for (auto& block : writer.blocks_) blocks_.push_back(std::move(block));
    writer.blocks_.clear();
    for (std::size_t i = begin; i < end; ++i) {
        slots_[i].block += base;
        inUse_ += slots_[i].capacity;
    }
    editBlock_ = blocks_.size();  // the adopted blocks are full: edits start a block of their own
}

void ArcLengthPool::assign(std::size_t i, const std::vector<ArcLengthEntry>& table) {
    assert(i < slots_.size() && table.size() >= 2 && table.size() <= ArcLengthTable::kMaxEntries);
    Slot& slot = slots_[i];
    if (slot.capacity >= table.size()) {  // the usual edit: in place
        std::copy(table.begin(), table.end(), blocks_[slot.block].begin() + slot.offset);
        slot.count = static_cast<std::uint32_t>(table.size());
        return;
    }
    // Moves to the edit block, with room to grow by a quarter.
    const std::size_t capacity = std::min(table.size() + (table.size() + 3) / 4, ArcLengthTable::kMaxEntries);
    if (editBlock_ >= blocks_.size() || blocks_[editBlock_].capacity() - blocks_[editBlock_].size() < capacity) {
        blocks_.push_back(newBlock(std::max(kMinBlockEntries, capacity)));
        editBlock_ = blocks_.size() - 1;
    }
    std::vector<ArcLengthEntry>& block = blocks_[editBlock_];
    unused_ += slot.capacity;
    inUse_ += capacity - slot.capacity;
    slot.block = static_cast<std::uint32_t>(editBlock_);
    slot.offset = append(block, table);
    block.resize(block.size() + (capacity - table.size()));  // the room, inside the reserve
    slot.count = static_cast<std::uint32_t>(table.size());
    slot.capacity = static_cast<std::uint32_t>(capacity);
    if (unused_ > inUse_ / 2 && unused_ > kMinUnusedForCompaction) compact();
}

void ArcLengthPool::compact() {
    std::size_t total = 0;
    for (const Slot& s : slots_) total += s.count;
    std::vector<ArcLengthEntry> block = newBlock(total);
    for (Slot& s : slots_) {
        const ArcLengthEntry* from = entries(s);
        const std::size_t offset = block.size();
        block.insert(block.end(), from, from + s.count);
        s.block = 0;
        s.offset = static_cast<std::uint32_t>(offset);
        s.capacity = s.count;
    }
    blocks_.clear();
    blocks_.push_back(std::move(block));
    inUse_ = total;
    unused_ = 0;
    editBlock_ = blocks_.size();
}

std::size_t ArcLengthPool::entriesHeld() const {
    std::size_t held = 0;
    for (const auto& block : blocks_) held += block.capacity();
    return held;
}

}  // namespace campath

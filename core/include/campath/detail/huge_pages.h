#pragma once
#include <cstddef>

namespace campath {

// Ask the kernel to back [data, data + bytes) with transparent huge pages (2 MiB) when it is first
// touched: one page fault per 2 MiB instead of per 4 KiB, which is most of the time a large bake
// or load spends on a VM (a fresh page costs ~2-3 us there). A hint: only the 2 MiB-aligned part
// of the range inside it is advised, ranges under kHugePageAdviceBytes and non-Linux systems are
// left alone, and a refusal (THP disabled, memory not anonymous) changes nothing. Call it before
// the memory is written: pages already resident stay small until the kernel collapses them.
void adviseHugePages(const void* data, std::size_t bytes);

// Smallest range adviseHugePages acts on (8 MiB: a smaller one gains little and may not hold one
// aligned huge page).
inline constexpr std::size_t kHugePageAdviceBytes = std::size_t{8} << 20;

// v.reserve(n), then the vector's storage advised for huge pages (v a std::vector).
template <typename Vector>
void reserveHuge(Vector& v, std::size_t n) {
    v.reserve(n);
    adviseHugePages(v.data(), v.capacity() * sizeof(typename Vector::value_type));
}

}  // namespace campath

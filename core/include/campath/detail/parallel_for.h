#pragma once
#include <cstddef>
#include <functional>

namespace campath {

// Run body(begin, end) over [0, count) split into contiguous chunks, one per worker thread:
// min(hardware threads, kMaxBakeThreads, count / minPerThread) of them (the calling thread is one);
// a count below 2 * minPerThread runs in the calling thread alone. The chunks do not overlap and
// cover [0, count) exactly, so a body that writes only the elements of its chunk gives the same
// result as one sequential call body(0, count). An exception of a chunk is rethrown here (the
// first one, after every chunk has finished).
void parallelFor(std::size_t count, std::size_t minPerThread, const std::function<void(std::size_t, std::size_t)>& body);

// Upper bound on the threads parallelFor uses.
inline constexpr unsigned kMaxBakeThreads = 8;

}  // namespace campath

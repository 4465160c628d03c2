#include "gfx/splat_sort.h"

#include <chrono>
#include <cstring>

#include <glm/geometric.hpp>

namespace app {
namespace {

// The float's bits turned so that unsigned order is float order (negative numbers flipped whole,
// positive ones with the sign bit set), then inverted: ascending keys are descending depths.
std::uint32_t backToFrontKey(float depth) {
    std::uint32_t bits;
    std::memcpy(&bits, &depth, sizeof bits);
    bits = (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);
    return ~bits;
}

}  // namespace

void sortBackToFront(const std::vector<glm::vec3>& positions, const SortView& view, float minDepth,
                     std::vector<std::uint32_t>& order) {
    order.clear();
    if (positions.empty()) return;
    std::vector<std::uint32_t> keys, keysB, indexB;
    keys.reserve(positions.size());
    order.reserve(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const float depth = glm::dot(positions[i] - view.eye, view.forward);
        if (!(depth > minDepth)) continue;
        keys.push_back(backToFrontKey(depth));
        order.push_back(static_cast<std::uint32_t>(i));
    }
    const std::size_t n = keys.size();
    if (n == 0) return;  // every splat behind the camera (nothing to sort; empty buffers have no data())
    keysB.resize(n);
    indexB.resize(n);
    constexpr int kBits = 11;
    constexpr std::uint32_t kBuckets = 1u << kBits;
    std::vector<std::uint32_t> count(kBuckets);
    std::uint32_t* kIn = keys.data();
    std::uint32_t* iIn = order.data();
    std::uint32_t* kOut = keysB.data();
    std::uint32_t* iOut = indexB.data();
    for (int shift = 0; shift < 32; shift += kBits) {
        std::fill(count.begin(), count.end(), 0u);
        for (std::size_t i = 0; i < n; ++i) ++count[(kIn[i] >> shift) & (kBuckets - 1)];
        std::uint32_t sum = 0;
        for (std::uint32_t& c : count) {
            const std::uint32_t c0 = c;
            c = sum;
            sum += c0;
        }
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t slot = count[(kIn[i] >> shift) & (kBuckets - 1)]++;
            kOut[slot] = kIn[i];
            iOut[slot] = iIn[i];
        }
        std::swap(kIn, kOut);
        std::swap(iIn, iOut);
    }
    // Three passes: the result is in the B buffers.
    if (iIn != order.data()) std::memcpy(order.data(), iIn, n * sizeof(std::uint32_t));
}

SplatSorter::SplatSorter(std::vector<glm::vec3> positions, float minDepth)
    : positions_(std::move(positions)), minDepth_(minDepth), thread_([this] { run(); }) {}

SplatSorter::~SplatSorter() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void SplatSorter::request(const SortView& view) {
    {
        std::lock_guard lock(mutex_);
        requested_ = view;
        pending_ = true;
    }
    wake_.notify_all();
}

bool SplatSorter::take(std::vector<std::uint32_t>& order, SortView& view, double& milliseconds) {
    std::lock_guard lock(mutex_);
    if (!ready_) return false;
    order.swap(finished_);
    view = finishedView_;
    milliseconds = finishedMs_;
    ready_ = false;
    return true;
}

bool SplatSorter::busy() const {
    std::lock_guard lock(mutex_);
    return pending_ || working_;
}

void SplatSorter::run() {
    std::vector<std::uint32_t> order;
    for (;;) {
        SortView view;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || pending_; });
            if (stop_) return;
            view = requested_;
            pending_ = false;
            working_ = true;
        }
        const auto start = std::chrono::steady_clock::now();
        sortBackToFront(positions_, view, minDepth_, order);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        std::lock_guard lock(mutex_);
        finished_.swap(order);
        finishedView_ = view;
        finishedMs_ = ms;
        ready_ = true;
        working_ = false;
    }
}

}  // namespace app

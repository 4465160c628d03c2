#pragma once
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include <glm/vec3.hpp>

namespace app {

// The view a sort was made for, in the splats' (file) coordinates: the eye and the view direction,
// whose length is the placement's scale (1 for a rigid view), so that a splat's sort depth
// dot(position - eye, forward) is its distance in front of the camera plane in camera units.
struct SortView {
    glm::vec3 eye{0.0f};
    glm::vec3 forward{0.0f, 0.0f, -1.0f};
};

// Writes to `order` the indices of the positions whose depth is above `minDepth`, farthest first
// (back to front), ties in index order: an LSD radix sort of the depths' order-preserving 32-bit
// keys, 3 passes of 11 bits. O(n); `order` is resized. Positions must be finite.
void sortBackToFront(const std::vector<glm::vec3>& positions, const SortView& view, float minDepth,
                     std::vector<std::uint32_t>& order);

// Sorts on its own thread so that a frame never waits for a sort: request() hands over a view and
// returns at once; take() gives the newest finished order, if one finished since the last take().
// The positions are copied at construction.
class SplatSorter {
public:
    // `minDepth`: splats at or behind this depth are left out of an order (scene units).
    SplatSorter(std::vector<glm::vec3> positions, float minDepth);
    ~SplatSorter();
    SplatSorter(const SplatSorter&) = delete;
    SplatSorter& operator=(const SplatSorter&) = delete;

    // Ask for an order for `view`; replaces a request the worker has not started yet.
    void request(const SortView& view);
    // Moves the newest finished order into `order` (its view into `view`, its time in ms into
    // `milliseconds`) and returns true; false when none finished since the last take().
    bool take(std::vector<std::uint32_t>& order, SortView& view, double& milliseconds);
    // True while a request is waiting or being sorted.
    bool busy() const;
    // The positions it sorts (the copy made at construction; never changed, safe to read from any thread).
    const std::vector<glm::vec3>& positions() const { return positions_; }

private:
    void run();

    std::vector<glm::vec3> positions_;
    float minDepth_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    bool stop_ = false, pending_ = false, working_ = false, ready_ = false;
    SortView requested_, finishedView_;
    std::vector<std::uint32_t> finished_;
    double finishedMs_ = 0.0;
    std::thread thread_;
};

}  // namespace app

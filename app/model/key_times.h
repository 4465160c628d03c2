#pragma once
#include <cstddef>
#include <vector>

#include "campath/camera_path.h"

namespace app {

// The arrival times of a path's keys (seconds, non-decreasing in the key index), read either from
// a vector of them or straight from a baked CameraPath (CameraPath::keyframeTime, O(log n) each),
// so a panel can search and thin its markers without copying n times every frame or edit.
// Holds a pointer: the vector or path must outlive the view and not change while it is used.
class KeyTimes {
public:
    // Times of a vector (non-decreasing).
    KeyTimes(const std::vector<double>& times) : times_(&times) {}  // NOLINT: implicit on purpose
    // Times of every key of a baked path.
    explicit KeyTimes(const campath::CameraPath& path) : path_(&path) {}

    // Number of keys.
    std::size_t size() const { return times_ ? times_->size() : path_->keyframeCount(); }
    bool empty() const { return size() == 0; }
    // Arrival time of key i (i < size()).
    double operator[](std::size_t i) const { return times_ ? (*times_)[i] : path_->keyframeTime(i); }

    // The first key j in [from, to) for which before(j) is false, `to` when none; before must be
    // true for a prefix of [from, to) and false after it (any test monotone in the time).
    // O(log(to - from)) reads of the times.
    template <class Before>
    std::size_t partition(std::size_t from, std::size_t to, const Before& before) const {
        while (from < to) {
            const std::size_t mid = from + (to - from) / 2;
            if (before(mid)) from = mid + 1;
            else to = mid;
        }
        return from;
    }
    // The first key with time >= t (size() when none), and the first with time > t.
    std::size_t lowerBound(double t) const;
    std::size_t upperBound(double t) const;

private:
    const std::vector<double>* times_ = nullptr;
    const campath::CameraPath* path_ = nullptr;
};

}  // namespace app

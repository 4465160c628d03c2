#include "model/key_times.h"

namespace app {

std::size_t KeyTimes::lowerBound(double t) const {
    return partition(0, size(), [&](std::size_t i) { return (*this)[i] < t; });
}

std::size_t KeyTimes::upperBound(double t) const {
    return partition(0, size(), [&](std::size_t i) { return !(t < (*this)[i]); });
}

}  // namespace app

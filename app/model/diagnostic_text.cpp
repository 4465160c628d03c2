#include "model/diagnostic_text.h"

#include <cctype>
#include <string>
#include <vector>

namespace app {
namespace {

using Code = campath::Diagnostic::Code;

// Key i counted from 1, wrapping past the last of `keyCount` keys (the closing segment's end).
std::string keyNumber(std::size_t i, std::size_t keyCount) {
    return std::to_string((keyCount > 0 ? i % keyCount : i) + 1);
}

// "keyframes A and B" for the keys at both ends of segment i, numbered from 1.
std::string segmentKeys(std::size_t i, std::size_t keyCount) {
    return "keyframes " + keyNumber(i, keyCount) + " and " + keyNumber(i + 1, keyCount);
}

// The 0-based indices the core names as "keyframes[N]" in `message`, in order.
std::vector<std::size_t> namedKeyframes(const std::string& message) {
    static const std::string kName = "keyframes[";
    std::vector<std::size_t> out;
    for (std::size_t at = message.find(kName); at != std::string::npos; at = message.find(kName, at + 1)) {
        std::size_t digit = at + kName.size(), index = 0;
        if (digit >= message.size() || !std::isdigit(static_cast<unsigned char>(message[digit]))) continue;
        for (; digit < message.size() && std::isdigit(static_cast<unsigned char>(message[digit])); ++digit)
            index = 10 * index + static_cast<std::size_t>(message[digit] - '0');
        out.push_back(index);
    }
    return out;
}

// InfeasibleDuration of keyframe k's pinned duration: the conflicting keys (the core names them
// in its message) counted from 1.
std::string infeasibleDurationText(std::size_t k, const std::string& message) {
    const std::vector<std::size_t> keys = namedKeyframes(message);
    std::string what = "the pinned duration cannot hold";
    if (keys.size() > 1) {
        what = "the pinned durations of keyframes ";
        for (std::size_t j = 0; j < keys.size(); ++j)
            what += (j == 0 ? "" : j + 1 == keys.size() ? " and " : ", ") + std::to_string(keys[j] + 1);
        what += " cannot all hold";
    }
    return "keyframe " + std::to_string(k + 1) + ", duration: " + what +
           " with velocities >= 0 (a segment of length 0, or between two keys with velocity 0 or a hold, has no "
           "duration to pin); the keys' velocities are used";
}

}  // namespace

std::string diagnosticDisplayText(const campath::Diagnostic& d, std::size_t keyCount) {
    if (d.code == Code::InfeasibleDuration && d.keyframe) return infeasibleDurationText(*d.keyframe, d.message);
    if (d.segment) {
        const std::size_t i = *d.segment;
        std::string message = d.message;
        // The core says "both stop" when a hold is one of the stops.
        if (d.code == Code::SegmentNeverArrives)
            message = segmentKeys(i, keyCount) +
                      (d.message.find("both stop") != std::string::npos ? " both stop (velocity 0 or a hold)"
                                                                        : " both have velocity 0") +
                      ": the camera would never arrive";
        else if (d.code == Code::SegmentTooSlow)
            message = segmentKeys(i, keyCount) + " are so slow that the segment would last over 1e12 s";
        return "segment " + std::to_string(i + 1) + " (keys " + keyNumber(i, keyCount) + "-" +
               keyNumber(i + 1, keyCount) + ")" + (d.field.empty() ? "" : ", " + d.field) + ": " + message;
    }
    if (d.keyframe)
        return "keyframe " + std::to_string(*d.keyframe + 1) + (d.field.empty() ? "" : ", " + d.field) + ": " + d.message;
    return d.text();
}

}  // namespace app

#include "model/diagnostic_text.h"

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

// InfeasibleDuration of keyframe k's pinned duration: the conflicting keys (the diagnostic's
// relatedKeyframes) counted from 1.
std::string infeasibleDurationText(std::size_t k, const std::vector<std::size_t>& keys) {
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
    if (d.code == Code::InfeasibleDuration && d.keyframe) return infeasibleDurationText(*d.keyframe, d.relatedKeyframes);
    if (d.segment) {
        const std::size_t i = *d.segment;
        std::string message = d.message;
        if (d.code == Code::SegmentNeverArrives || d.code == Code::SegmentBetweenHolds)
            message = segmentKeys(i, keyCount) +
                      (d.code == Code::SegmentBetweenHolds ? " both stop (velocity 0 or a hold)" : " both have velocity 0") +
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

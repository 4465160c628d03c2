#include "model/diagnostic_text.h"

#include <string>

namespace app {
namespace {

using Code = campath::Diagnostic::Code;

// "keys A and B" for the keys at both ends of segment i, numbered from 1.
std::string segmentKeys(std::size_t i) {
    return "keyframes " + std::to_string(i + 1) + " and " + std::to_string(i + 2);
}

}  // namespace

std::string diagnosticDisplayText(const campath::Diagnostic& d) {
    if (d.segment) {
        const std::size_t i = *d.segment;
        std::string message = d.message;
        if (d.code == Code::SegmentNeverArrives)
            message = segmentKeys(i) + " both have velocity 0: the camera would never arrive";
        else if (d.code == Code::SegmentTooSlow)
            message = segmentKeys(i) + " are so slow that the segment would last over 1e12 s";
        return "segment " + std::to_string(i + 1) + " (keys " + std::to_string(i + 1) + "-" + std::to_string(i + 2) +
               ")" + (d.field.empty() ? "" : ", " + d.field) + ": " + message;
    }
    if (d.keyframe)
        return "keyframe " + std::to_string(*d.keyframe + 1) + (d.field.empty() ? "" : ", " + d.field) + ": " + d.message;
    return d.text();
}

}  // namespace app

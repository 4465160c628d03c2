#include "model/diagnostic_text.h"

#include <string>

namespace app {
namespace {

// Parse "PREFIX[N]REST" with a decimal N; false when `place` does not have that shape.
bool parseIndexedPlace(const std::string& place, const std::string& prefix, std::size_t& index, std::string& rest) {
    if (place.compare(0, prefix.size() + 1, prefix + "[") != 0) return false;
    const std::size_t close = place.find(']', prefix.size() + 1);
    const std::string digits = place.substr(prefix.size() + 1, close == std::string::npos ? 0 : close - prefix.size() - 1);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 18) return false;
    index = std::stoull(digits);
    rest = place.substr(close + 1);
    return true;
}

void replaceFirst(std::string& text, const std::string& from, const std::string& to) {
    if (const std::size_t at = text.find(from); at != std::string::npos) text.replace(at, from.size(), to);
}

}  // namespace

std::string diagnosticDisplayText(const campath::Diagnostic& d) {
    std::size_t i = 0;
    std::string rest;
    if (parseIndexedPlace(d.place, "segments", i, rest)) {
        std::string message = d.message;
        replaceFirst(message, "keyframes " + std::to_string(i) + " and " + std::to_string(i + 1),
                     "keyframes " + std::to_string(i + 1) + " and " + std::to_string(i + 2));
        return "segment " + std::to_string(i + 1) + " (keys " + std::to_string(i + 1) + "-" + std::to_string(i + 2) +
               ")" + rest + ": " + message;
    }
    if (parseIndexedPlace(d.place, "keyframes", i, rest)) {
        if (!rest.empty() && rest[0] == '.') rest = ", " + rest.substr(1);
        return "keyframe " + std::to_string(i + 1) + rest + ": " + d.message;
    }
    return d.text();
}

}  // namespace app

#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace app {

// "1 keyframe", "2 keyframes", "0 keyframes": `n` and the noun in the number it needs. `plural`
// empty means singular + "s".
std::string countText(std::size_t n, std::string_view singular, std::string_view plural = {});

}  // namespace app

#include "model/count_text.h"

namespace app {

std::string countText(std::size_t n, std::string_view singular, std::string_view plural) {
    std::string out = std::to_string(n) + " ";
    if (n == 1) out += singular;
    else if (plural.empty()) (out += singular) += "s";
    else out += plural;
    return out;
}

}  // namespace app

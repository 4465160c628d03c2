#pragma once
#include <string>

#include "campath/document.h"

namespace app {

// Words for what an edit changed, as the status bar and undo/redo name it: "insert key 5",
// "delete key 4", "velocity of key 2", "position and look-at of key 3", "3 keys",
// "ease fraction", "path settings"; keys counted from 1. "no change" when the documents are equal.
std::string describeChange(const campath::Document& before, const campath::Document& after);

}  // namespace app

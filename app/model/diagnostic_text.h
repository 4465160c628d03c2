#pragma once
#include <string>

#include "campath/diagnostic.h"

namespace app {

// A core diagnostic as the editor shows it: the core counts keyframes and segments from 0
// ("segments[2]: keyframes 2 and 3 ..."), the editor from 1 ("Keyframe 3 of n"). A place
// "segments[i]" becomes "segment i+1 (keys i+1-i+2)", "keyframes[i].field" becomes
// "keyframe i+1, field", and the words "keyframes i and i+1" in the message of segment i are
// renumbered. Anything else (file places, settings) is shown as the core wrote it.
std::string diagnosticDisplayText(const campath::Diagnostic& diagnostic);

}  // namespace app

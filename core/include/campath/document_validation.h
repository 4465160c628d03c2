#pragma once
#include "campath/diagnostic.h"
#include "campath/document.h"

namespace campath {

// Checks every value of `document` against its valid range and returns one error per bad value,
// addressed like "keyframes[3].velocity: must be >= 0". Non-finite numbers are errors. An empty
// result means the document can be baked exactly as written. A document whose arc-length tables
// would exceed the bake budget (campath/bake_budget.h, 1 GiB) is an OverBudget error on
// settings.arcLengthSamples.
Diagnostics validateDocument(const Document& document);

}  // namespace campath

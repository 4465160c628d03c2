#include "campath/document_check.h"

#include "campath/document_validation.h"

namespace campath {

Diagnostics checkDocument(const Document& document, const CameraPath& baked) {
    Diagnostics out = validateDocument(document);
    const Diagnostics bakeProblems = baked.diagnostics();
    out.insert(out.end(), bakeProblems.begin(), bakeProblems.end());
    return out;
}

}  // namespace campath

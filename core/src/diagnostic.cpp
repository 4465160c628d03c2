#include "campath/diagnostic.h"

namespace campath {

std::string Diagnostic::text() const {
    return place.empty() ? message : place + ": " + message;
}

bool hasErrors(const Diagnostics& diagnostics) {
    return firstError(diagnostics) != nullptr;
}

const Diagnostic* firstError(const Diagnostics& diagnostics) {
    for (const Diagnostic& d : diagnostics)
        if (d.severity == Diagnostic::Severity::Error) return &d;
    return nullptr;
}

}  // namespace campath

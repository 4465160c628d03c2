#include "campath/diagnostic.h"

#include <utility>

namespace campath {

Diagnostic Diagnostic::atField(Severity severity, Code code, std::string field, std::string message) {
    Diagnostic d;
    d.severity = severity;
    d.code = code;
    d.field = std::move(field);
    d.message = std::move(message);
    return d;
}

Diagnostic Diagnostic::atKeyframe(Severity severity, Code code, std::size_t index, std::string field,
                                  std::string message) {
    Diagnostic d = atField(severity, code, std::move(field), std::move(message));
    d.keyframe = index;
    return d;
}

Diagnostic Diagnostic::atSegment(Severity severity, Code code, std::size_t index, std::string message) {
    Diagnostic d = atField(severity, code, "", std::move(message));
    d.segment = index;
    return d;
}

Diagnostic Diagnostic::atFile(Code code, std::string file, std::string message) {
    Diagnostic d = atField(Severity::Error, code, "", std::move(message));
    d.file = std::move(file);
    return d;
}

std::string Diagnostic::place() const {
    std::string where;
    if (keyframe) {
        where = "keyframes[" + std::to_string(*keyframe) + "]";
        if (!field.empty()) where += (field[0] == '[' ? "" : ".") + field;
    } else if (segment) {
        where = "segments[" + std::to_string(*segment) + "]";
        if (!field.empty()) where += "." + field;
    } else {
        where = field;
    }
    std::string in = file;
    if (line && column) in += ":" + std::to_string(*line) + ":" + std::to_string(*column);
    if (in.empty()) return where;
    return where.empty() ? in : in + ": " + where;
}

std::string Diagnostic::text() const {
    const std::string p = place();
    return p.empty() ? message : p + ": " + message;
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

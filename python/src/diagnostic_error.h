#pragma once
// campath.Error: a campath::Diagnostic raised in Python as a ValueError subclass whose message is
// Diagnostic::text() and whose attributes are the diagnostic's structured fields.
#include <exception>
#include <string>
#include <string_view>

#include <pybind11/pybind11.h>

#include "campath/diagnostic.h"

namespace campath_python {

// A C++ exception carrying one error diagnostic; the translator of bindError turns it into
// campath.Error.
class DiagnosticError : public std::exception {
public:
    explicit DiagnosticError(campath::Diagnostic diagnostic)
        : diagnostic_(std::move(diagnostic)), text_(diagnostic_.text()) {}
    const campath::Diagnostic& diagnostic() const { return diagnostic_; }
    const char* what() const noexcept override { return text_.c_str(); }

private:
    campath::Diagnostic diagnostic_;
    std::string text_;
};

// The Python name of a diagnostic code: the enumerator in snake_case ("out_of_range").
std::string_view codeName(campath::Diagnostic::Code code);

// Throws DiagnosticError for the first error of `diagnostics` (if any) after issuing every warning
// as a Python UserWarning (its text() as the message).
void raiseDiagnostics(const campath::Diagnostics& diagnostics);

// Raises OSError(message): a failed write (the message names the file and the failing step).
[[noreturn]] void raiseOSError(const std::string& message);

// Defines campath.Error on `m` and registers the translator from DiagnosticError.
void bindError(pybind11::module_& m);

}  // namespace campath_python

#include "diagnostic_error.h"

namespace py = pybind11;

namespace campath_python {
namespace {

// The campath.Error type object, created once by bindError (lives as long as the module).
PyObject* errorType = nullptr;

// Optional index -> int or None.
py::object indexOrNone(const std::optional<std::size_t>& index) {
    return index ? py::object(py::int_(*index)) : py::object(py::none());
}

}  // namespace

std::string_view codeName(campath::Diagnostic::Code code) {
    using Code = campath::Diagnostic::Code;
    switch (code) {
        case Code::Invalid: return "invalid";
        case Code::FileUnreadable: return "file_unreadable";
        case Code::NotARegularFile: return "not_a_regular_file";
        case Code::FileTooLarge: return "file_too_large";
        case Code::MalformedJson: return "malformed_json";
        case Code::UnsupportedEncoding: return "unsupported_encoding";
        case Code::NestingTooDeep: return "nesting_too_deep";
        case Code::WrongType: return "wrong_type";
        case Code::NotFinite: return "not_finite";
        case Code::OutOfRange: return "out_of_range";
        case Code::Missing: return "missing";
        case Code::UnknownKey: return "unknown_key";
        case Code::DuplicateKey: return "duplicate_key";
        case Code::UnknownValue: return "unknown_value";
        case Code::UnsupportedVersion: return "unsupported_version";
        case Code::MissingVersion: return "missing_version";
        case Code::TooMany: return "too_many";
        case Code::OverBudget: return "over_budget";
        case Code::SegmentNeverArrives: return "segment_never_arrives";
        case Code::SegmentBetweenHolds: return "segment_between_holds";
        case Code::SegmentTooSlow: return "segment_too_slow";
        case Code::AmbiguousTurn: return "ambiguous_turn";
        case Code::InfeasibleDuration: return "infeasible_duration";
    }
    return "invalid";
}

void raiseDiagnostics(const campath::Diagnostics& diagnostics) {
    for (const campath::Diagnostic& d : diagnostics)
        if (d.severity == campath::Diagnostic::Severity::Warning &&
            PyErr_WarnEx(PyExc_UserWarning, d.text().c_str(), 2) != 0)
            throw py::error_already_set();
    if (const campath::Diagnostic* e = campath::firstError(diagnostics)) throw DiagnosticError(*e);
}

void raiseOSError(const std::string& message) {
    PyErr_SetString(PyExc_OSError, message.c_str());
    throw py::error_already_set();
}

void bindError(py::module_& m) {
    errorType = PyErr_NewExceptionWithDoc(
        "campath.Error",
        "Bad input (a scene file, a document value, an argument): a ValueError whose message is the\n"
        "diagnostic's one-line text (\"a.json: keyframes[3].velocity: must be >= 0\").\n\n"
        "Attributes: code (str, e.g. \"out_of_range\"), file (str, \"\" when not from a file),\n"
        "keyframe and segment (0-based int or None), field (the scene-file field, relative to the\n"
        "keyframe when keyframe is set: \"velocity\", \"position[1]\", \"settings.easeFraction\"),\n"
        "line and column (1-based int or None, malformed JSON only), message (the words alone).",
        PyExc_ValueError, nullptr);
    if (!errorType) throw py::error_already_set();
    py::handle type(errorType);
    // Class defaults, so an Error raised from Python code has the attributes too.
    type.attr("code") = "invalid";
    type.attr("file") = "";
    type.attr("keyframe") = py::none();
    type.attr("segment") = py::none();
    type.attr("field") = "";
    type.attr("line") = py::none();
    type.attr("column") = py::none();
    type.attr("message") = "";
    m.add_object("Error", type);

    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const DiagnosticError& e) {
            const campath::Diagnostic& d = e.diagnostic();
            py::object error = py::handle(errorType)(e.what());
            error.attr("code") = std::string(codeName(d.code));
            error.attr("file") = d.file;
            error.attr("keyframe") = indexOrNone(d.keyframe);
            error.attr("segment") = indexOrNone(d.segment);
            error.attr("field") = d.field;
            error.attr("line") = indexOrNone(d.line);
            error.attr("column") = indexOrNone(d.column);
            error.attr("message") = d.message;
            PyErr_SetObject(errorType, error.ptr());
        }
    });
}

}  // namespace campath_python

#pragma once
#include <string>
#include <vector>

namespace campath {

// A problem found in input or while baking, addressed by its place ("keyframes[3].velocity").
struct Diagnostic {
    enum class Severity { Warning, Error };
    Severity severity = Severity::Error;
    // Where: a JSON-like path into the document ("segments[2]", "settings.easeFraction"), or a
    // file name with line and column for malformed JSON. May be empty for whole-document problems.
    std::string place;
    // What is wrong, in words meant for a person.
    std::string message;

    // "place: message" (or just the message when place is empty).
    std::string text() const;
    friend bool operator==(const Diagnostic&, const Diagnostic&) = default;
};

using Diagnostics = std::vector<Diagnostic>;

// True when any entry is an error.
bool hasErrors(const Diagnostics& diagnostics);
// The first error, or nullptr.
const Diagnostic* firstError(const Diagnostics& diagnostics);

}  // namespace campath

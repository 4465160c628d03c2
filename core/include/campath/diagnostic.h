#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace campath {

// A problem found in input or while baking, with structured fields (which file, keyframe,
// segment, field; what kind of problem) and a message meant for a person. Programs read the
// fields; place() and text() compose the one-line form the CLI prints
// ("a.json: keyframes[3].velocity: must be >= 0").
struct Diagnostic {
    enum class Severity { Warning, Error };
    // What kind of problem; stable across releases, for programs that react to it.
    enum class Code {
        Invalid,             // a value outside its valid range or otherwise unusable
        FileUnreadable,      // the file cannot be opened or read
        NotARegularFile,     // a folder, device, FIFO or socket where a file was expected
        FileTooLarge,        // over kMaxSceneFileBytes
        MalformedJson,       // the JSON does not parse (line and column are set)
        UnsupportedEncoding, // not UTF-8 (e.g. UTF-16)
        NestingTooDeep,      // deeper than kMaxJsonNesting
        WrongType,           // e.g. a string where a number belongs
        NotFinite,           // NaN or infinite
        OutOfRange,          // a number outside its range
        Missing,             // a required field is absent
        UnknownKey,          // a key this version does not know (a warning)
        DuplicateKey,        // a key given twice in one object (a warning: the last one counts)
        UnknownValue,        // a string that names no option of an enumeration
        UnsupportedVersion,  // a scene file version this build does not read
        MissingVersion,      // no "version" (a warning: read as version 1)
        TooMany,             // more entries than accepted (keyframes)
        OverBudget,          // the document would cost more memory or time than the budget
        SegmentNeverArrives, // both keys' velocity 0: the segment never ends
        SegmentBetweenHolds, // both ends stop (velocity 0 or a hold) and one is a hold: it never ends
        SegmentTooSlow,      // the segment would last over 1e12 s
        AmbiguousTurn,       // the view turns ~180 degrees in a segment: direction ambiguous
        InfeasibleDuration,  // pinned durations (or settings.duration) no velocities >= 0 can meet
    };

    Severity severity = Severity::Error;
    Code code = Code::Invalid;
    // The file the problem is in ("" when the input did not come from a file).
    std::string file;
    // 1-based line and column in `file` (malformed JSON only).
    std::optional<std::size_t> line, column;
    // The keyframe (0-based index into keyframes) or segment (from keyframe i to i + 1) concerned.
    std::optional<std::size_t> keyframe;
    std::optional<std::size_t> segment;
    // The field, relative to the keyframe when `keyframe` is set ("velocity", "position[1]"),
    // else from the document's root ("settings.easeFraction", "version"); "" for the whole thing.
    std::string field;
    // Every keyframe the problem involves, 0-based and in order, where there are several (the
    // keys whose pinned durations conflict, for InfeasibleDuration); empty otherwise.
    std::vector<std::size_t> relatedKeyframes;
    // What is wrong, in words meant for a person ("must be >= 0").
    std::string message;

    // An error or warning about `field` of the document (not of a keyframe).
    static Diagnostic atField(Severity severity, Code code, std::string field, std::string message);
    // An error or warning about `field` of keyframe `index` ("" for the keyframe as a whole).
    static Diagnostic atKeyframe(Severity severity, Code code, std::size_t index, std::string field, std::string message);
    // An error or warning about segment `index`.
    static Diagnostic atSegment(Severity severity, Code code, std::size_t index, std::string message);
    // An error about the file `file` as a whole (unreadable, too large, not a file).
    static Diagnostic atFile(Code code, std::string file, std::string message);

    // The place in the one-line form: "FILE:LINE:COLUMN", "[FILE: ]keyframes[i][.FIELD]",
    // "[FILE: ]segments[i]", "[FILE: ]FIELD", or "" for a whole document without a file.
    std::string place() const;
    // "place: message" (or just the message when place() is empty).
    std::string text() const;
    friend bool operator==(const Diagnostic&, const Diagnostic&) = default;
};

using Diagnostics = std::vector<Diagnostic>;

// True when any entry is an error.
bool hasErrors(const Diagnostics& diagnostics);
// The first error, or nullptr.
const Diagnostic* firstError(const Diagnostics& diagnostics);

}  // namespace campath

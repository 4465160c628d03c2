#include "campath/scene_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <set>
#include <sstream>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "campath/atomic_file.h"
#include "campath/detail/fast_json.h"
#include "campath/detail/huge_pages.h"
#include "campath/document_validation.h"

namespace campath {
namespace {

using nlohmann::json;

using Code = Diagnostic::Code;
constexpr Diagnostic::Severity kError = Diagnostic::Severity::Error;
constexpr Diagnostic::Severity kWarning = Diagnostic::Severity::Warning;

// Where in the document a check looks: a field of keyframe `keyframe`, or a field from the root.
struct Where {
    std::optional<std::size_t> keyframe;
    std::string field;
    // One level down: the object member `key`.
    Where operator/(const std::string& key) const { return {keyframe, field.empty() ? key : field + "." + key}; }
    // One level down: the array element `i`.
    Where at(std::size_t i) const { return {keyframe, field + "[" + std::to_string(i) + "]"}; }
};

// Collects diagnostics while walking the JSON tree; every check names its place.
class Reader {
public:
    explicit Reader(Diagnostics& out) : out_(out) {}

    void report(Diagnostic::Severity severity, const Where& where, Code code, const std::string& message) {
        out_.push_back(where.keyframe ? Diagnostic::atKeyframe(severity, code, *where.keyframe, where.field, message)
                                      : Diagnostic::atField(severity, code, where.field, message));
    }
    void error(const Where& where, Code code, const std::string& message) { report(kError, where, code, message); }
    void warning(const Where& where, Code code, const std::string& message) { report(kWarning, where, code, message); }
    void clear() { out_.clear(); }

    static const char* typeName(const json& j) {
        switch (j.type()) {
            case json::value_t::null: return "null";
            case json::value_t::boolean: return "a boolean";
            case json::value_t::string: return "a string";
            case json::value_t::array: return "an array";
            case json::value_t::object: return "an object";
            case json::value_t::discarded: return "invalid";
            default: return "a number";
        }
    }

    // A finite number; reports and returns false otherwise.
    bool number(const json& j, const Where& where, double& out) {
        if (!j.is_number()) {
            error(where, Code::WrongType, std::string("must be a number, not ") + typeName(j));
            return false;
        }
        out = j.get<double>();
        if (!std::isfinite(out)) {
            error(where, Code::NotFinite, "must be a finite number");
            return false;
        }
        return true;
    }

    bool vec3(const json& j, const Where& where, glm::dvec3& out) {
        if (!j.is_array() || j.size() != 3) {
            error(where, Code::WrongType,
                  j.is_array() ? "must have exactly 3 numbers, has " + std::to_string(j.size())
                               : std::string("must be an array of 3 numbers, not ") + typeName(j));
            return false;
        }
        bool ok = true;
        for (int c = 0; c < 3; ++c)
            ok = number(j[static_cast<std::size_t>(c)], where.at(static_cast<std::size_t>(c)), out[c]) && ok;
        return ok;
    }

    void unknownKeys(const json& object, const Where& where, std::initializer_list<const char*> known) {
        for (const auto& item : object.items()) {
            bool isKnown = false;
            for (const char* k : known) isKnown = isKnown || item.key() == k;
            if (!isKnown) warning(where / item.key(), Code::UnknownKey, "unknown key, ignored");
        }
    }

    template <class E>
    void enumeration(const json& object, const char* key, const Where& where,
                     std::optional<E> (*parse)(std::string_view), const std::string& names, E& out) {
        const auto it = object.find(key);
        if (it == object.end()) return;
        if (!it->is_string()) {
            error(where, Code::WrongType, std::string("must be a string (one of ") + names + "), not " + typeName(*it));
            return;
        }
        const std::string value = it->get<std::string>();
        if (const auto parsed = parse(value))
            out = *parsed;
        else
            error(where, Code::UnknownValue, "unknown value \"" + value + "\" (expected one of " + names + ")");
    }

private:
    Diagnostics& out_;
};

// "is a FIFO (named pipe)", "is a character device", ... for a file that is not a regular file.
std::string fileKindName(mode_t mode) {
    if (S_ISDIR(mode)) return "is a folder";
    if (S_ISFIFO(mode)) return "is a FIFO (named pipe)";
    if (S_ISCHR(mode)) return "is a character device";
    if (S_ISBLK(mode)) return "is a block device";
    if (S_ISSOCK(mode)) return "is a socket";
    return "is not a regular file";
}

// True when `text` looks like UTF-16: a byte order mark (FF FE or FE FF), or a NUL in the first
// two bytes (ASCII text in UTF-16 without a mark: "{" is 7B 00 or 00 7B).
bool looksLikeUtf16(std::string_view text) {
    if (text.size() >= 2) {
        const auto b0 = static_cast<unsigned char>(text[0]), b1 = static_cast<unsigned char>(text[1]);
        if ((b0 == 0xFF && b1 == 0xFE) || (b0 == 0xFE && b1 == 0xFF) || b0 == 0 || b1 == 0) return true;
    }
    return false;
}

// 1-based line and column of byte offset `byte` (nlohmann reports one past the bad character).
std::pair<std::size_t, std::size_t> lineAndColumn(std::string_view text, std::size_t byte) {
    std::size_t line = 1, column = 1;
    const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
    for (std::size_t i = 0; i < end; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return {line, column};
}

// A malformed-JSON error at 1-based (line, column) of `file`.
Diagnostic atPosition(const std::string& file, std::pair<std::size_t, std::size_t> position, std::string message) {
    Diagnostic d = Diagnostic::atFile(Code::MalformedJson, file, std::move(message));
    d.line = position.first;
    d.column = position.second;
    return d;
}

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 1, column 2: " prefix.
std::string parseErrorReason(const std::string& what) {
    const std::size_t colon = what.find(": ");
    return colon == std::string::npos ? what : what.substr(colon + 2);
}

void readSettings(Reader& r, const json& j, PathSettings& s) {
    const Where settings{std::nullopt, "settings"};
    if (!j.is_object()) {
        r.error(settings, Code::WrongType, std::string("must be an object, not ") + Reader::typeName(j));
        return;
    }
    r.unknownKeys(j, settings, {"easeFraction", "speedProfile", "tangentMode", "viewInterpolation", "arcLength",
                                "arcLengthSamples", "midpointTolerance", "varianceTolerance", "tension", "duration",
                                "closed", "endTangents"});
    if (const auto it = j.find("easeFraction"); it != j.end()) {
        double v = 0.0;
        if (r.number(*it, settings / "easeFraction", v)) {
            if (v < 0.0 || v > 0.5) r.error(settings / "easeFraction", Code::OutOfRange, "must be in [0, 0.5]");
            else s.easeFraction = v;
        }
    }
    r.enumeration(j, "speedProfile", settings / "speedProfile", &parseSpeedProfile, speedProfileNames(), s.speedProfile);
    r.enumeration(j, "tangentMode", settings / "tangentMode", &parseTangentMode, tangentModeNames(), s.tangentMode);
    r.enumeration(j, "viewInterpolation", settings / "viewInterpolation", &parseViewInterpolation,
                  viewInterpolationNames(), s.viewInterpolation);
    r.enumeration(j, "arcLength", settings / "arcLength", &parseArcLengthMethod, arcLengthMethodNames(), s.arcLength);
    r.enumeration(j, "endTangents", settings / "endTangents", &parseEndTangents, endTangentsNames(), s.endTangents);
    if (const auto it = j.find("arcLengthSamples"); it != j.end()) {
        double v = 0.0;
        if (r.number(*it, settings / "arcLengthSamples", v)) {
            if (v != std::floor(v) || v < 1 || v > kMaxArcLengthSamples)
                r.error(settings / "arcLengthSamples", Code::OutOfRange,
                        "must be an integer in [1, " + std::to_string(kMaxArcLengthSamples) + "]");
            else
                s.arcLengthSamples = static_cast<int>(v);
        }
    }
    const auto positive = [&](const char* key, double max, const char* range, double& out) {
        const auto it = j.find(key);
        if (it == j.end()) return;
        double v = 0.0;
        if (!r.number(*it, settings / key, v)) return;
        if (!(v > 0.0) || v > max) r.error(settings / key, Code::OutOfRange, std::string("must be in ") + range);
        else out = v;
    };
    positive("midpointTolerance", kMaxMidpointTolerance, "(0, 1e9]", s.midpointTolerance);
    positive("varianceTolerance", kMaxVarianceTolerance, "(0, 1e18]", s.varianceTolerance);
    if (const auto it = j.find("tension"); it != j.end()) {
        double v = 0.0;
        if (r.number(*it, settings / "tension", v)) {
            if (v < -1.0 || v > 1.0) r.error(settings / "tension", Code::OutOfRange, "must be in [-1, 1]");
            else s.tension = v;
        }
    }
    if (const auto it = j.find("duration"); it != j.end()) {
        double v = 0.0;
        if (r.number(*it, settings / "duration", v)) {
            if (!(v > 0.0)) r.error(settings / "duration", Code::OutOfRange, "must be > 0");
            else s.duration = v;
        }
    }
    if (const auto it = j.find("closed"); it != j.end()) {
        if (!it->is_boolean())
            r.error(settings / "closed", Code::WrongType, std::string("must be a boolean, not ") + Reader::typeName(*it));
        else
            s.closed = it->get<bool>();
    }
}

void readKeyframe(Reader& r, const json& j, std::size_t index, Keyframe& k) {
    const Where key{index, ""};
    if (!j.is_object()) {
        r.error(key, Code::WrongType, std::string("must be an object, not ") + Reader::typeName(j));
        return;
    }
    r.unknownKeys(j, key, {"position", "lookAt", "velocity", "tangentLength", "fov", "roll", "duration", "hold"});
    const auto required = [&](const char* name) -> const json* {
        const auto it = j.find(name);
        if (it == j.end()) {
            r.error(key / name, Code::Missing, "missing (required)");
            return nullptr;
        }
        return &*it;
    };
    if (const json* v = required("position")) r.vec3(*v, key / "position", k.position);
    if (const json* v = required("lookAt")) r.vec3(*v, key / "lookAt", k.lookAt);
    if (const json* v = required("velocity"); v && r.number(*v, key / "velocity", k.velocity) && k.velocity < 0.0)
        r.error(key / "velocity", Code::OutOfRange, "must be >= 0");
    if (const json* v = required("tangentLength");
        v && r.number(*v, key / "tangentLength", k.tangentLength) && k.tangentLength < 0.0)
        r.error(key / "tangentLength", Code::OutOfRange, "must be >= 0");
    if (const auto it = j.find("fov"); it != j.end() && r.number(*it, key / "fov", k.fov) && (k.fov <= 0.0 || k.fov >= 180.0))
        r.error(key / "fov", Code::OutOfRange, "must be in (0, 180) degrees");
    if (const auto it = j.find("roll"); it != j.end()) r.number(*it, key / "roll", k.roll);
    if (const auto it = j.find("duration"); it != j.end()) {
        double v = 0.0;
        if (r.number(*it, key / "duration", v)) {
            if (!(v > 0.0)) r.error(key / "duration", Code::OutOfRange, "must be > 0");
            else k.duration = v;
        }
    }
    if (const auto it = j.find("hold"); it != j.end() && r.number(*it, key / "hold", k.hold) && k.hold < 0.0)
        r.error(key / "hold", Code::OutOfRange, "must be >= 0");
}

// "scene": {"file": ..., "upAxis": "y"|"z", "scale": S, "translate": [x, y, z]}; only "file" is required.
void readSceneReference(Reader& r, const json& j, std::optional<SceneReference>& out) {
    const Where scene{std::nullopt, "scene"};
    if (!j.is_object()) {
        r.error(scene, Code::WrongType, std::string("must be an object, not ") + Reader::typeName(j));
        return;
    }
    r.unknownKeys(j, scene, {"file", "upAxis", "scale", "translate"});
    SceneReference ref;
    const auto file = j.find("file");
    if (file == j.end()) {
        r.error(scene / "file", Code::Missing, "missing (required: the model file)");
    } else if (!file->is_string() || file->get<std::string>().empty()) {
        r.error(scene / "file", Code::WrongType, "must be a non-empty string (the model file)");
    } else if (file->get<std::string>().size() > kMaxScenePathBytes) {
        r.error(scene / "file", Code::OutOfRange, "is longer than 4096 bytes");
    } else {
        ref.file = file->get<std::string>();
    }
    r.enumeration(j, "upAxis", scene / "upAxis", &parseUpAxis, "\"y\", \"z\"", ref.upAxis);
    if (const auto it = j.find("scale"); it != j.end() && r.number(*it, scene / "scale", ref.scale) &&
                                         !(ref.scale > 0.0 && ref.scale <= kMaxSceneScale))
        r.error(scene / "scale", Code::OutOfRange, "must be in (0, 1e9]");
    if (const auto it = j.find("translate"); it != j.end()) r.vec3(*it, scene / "translate", ref.translate);
    out = ref;
}

// Builds a JSON tree from SAX events into `target` (as nlohmann's own DOM parser does: a key given
// twice in one object keeps the last value).
class DomBuilder {
public:
    void reset(json& target) {
        target_ = &target;
        stack_.clear();
    }
    // A scalar, or a container to be filled by the events up to its end (open = true).
    void add(json&& value, bool open) {
        json* placed = nullptr;
        if (stack_.empty()) {
            *target_ = std::move(value);
            placed = target_;
        } else if (stack_.back()->is_array()) {
            stack_.back()->push_back(std::move(value));
            placed = &stack_.back()->back();
        } else {
            json& slot = (*stack_.back())[key_];
            slot = std::move(value);
            placed = &slot;
        }
        if (open) stack_.push_back(placed);
    }
    void key(const std::string& name) { key_ = name; }
    void close() {
        if (!stack_.empty()) stack_.pop_back();
    }

private:
    json* target_ = nullptr;
    std::vector<json*> stack_;
    std::string key_;
};

// The fast path of a keyframe: the fields of one element of "keyframes" read straight from the
// SAX events, without building its JSON tree, as long as the element has the canonical shape (an
// object of known keys, each once, numbers, "position" and "lookAt" arrays of exactly 3 numbers)
// and every value passes readKeyframe's checks. The events are logged (a few bytes each) so that
// any other element -- a string, a nested object, a 4th coordinate, an unknown or repeated key, a
// value out of range -- is replayed into a tree and read by readKeyframe: its diagnostics are
// exactly those of the tree reader.
class FastKeyframe {
public:
    enum Field : std::uint8_t { Position, LookAt, Velocity, TangentLength, Fov, Roll, Duration, Hold, kFieldCount, None };
    static constexpr const char* kNames[kFieldCount] = {"position", "lookAt", "velocity", "tangentLength",
                                                         "fov", "roll", "duration", "hold"};
    struct Event {
        enum Kind : std::uint8_t { StartObject, StartArray, End, Key, Integer, Unsigned, Float } kind;
        Field field = None;  // Key
        union {
            json::number_integer_t integer;
            json::number_unsigned_t unsignedValue;
            double floatValue;
        };
    };

    // A new element (an object) begins.
    void begin() {
        key_ = Keyframe{};
        seen_ = 0;
        field_ = None;
        inArray_ = false;
        coordinates_ = 0;
        log_.clear();
        log_.push_back(event(Event::StartObject));
    }
    // Each returns false when the element leaves the fast path (the caller then replays the log).
    bool key(const std::string& name) {
        Field f = None;
        for (int i = 0; i < kFieldCount; ++i)
            if (name == kNames[i]) f = static_cast<Field>(i);
        if (f == None || (seen_ & (1u << f))) return false;
        seen_ |= 1u << f;
        field_ = f;
        Event e = event(Event::Key);
        e.field = f;
        log_.push_back(e);
        return true;
    }
    bool startArray() {
        if (inArray_ || (field_ != Position && field_ != LookAt)) return false;
        inArray_ = true;
        coordinates_ = 0;
        log_.push_back(event(Event::StartArray));
        return true;
    }
    // The end of the array (inArray) or of the element.
    bool end() {
        log_.push_back(event(Event::End));
        if (!inArray_) return true;
        inArray_ = false;
        return coordinates_ == 3;
    }
    template <class Number>
    bool number(Number v) {
        Event e = event(std::is_same_v<Number, double> ? Event::Float
                        : std::is_signed_v<Number> ? Event::Integer : Event::Unsigned);
        if constexpr (std::is_same_v<Number, double>) e.floatValue = v;
        else if constexpr (std::is_signed_v<Number>) e.integer = v;
        else e.unsignedValue = v;
        log_.push_back(e);
        const double d = static_cast<double>(v);  // as json::get<double>()
        if (!std::isfinite(d)) return false;
        if (inArray_) {
            if (coordinates_ >= 3) return false;
            (field_ == Position ? key_.position : key_.lookAt)[coordinates_++] = d;
            return true;
        }
        switch (field_) {
            case Velocity: key_.velocity = d; return d >= 0.0;
            case TangentLength: key_.tangentLength = d; return d >= 0.0;
            case Fov: key_.fov = d; return d > 0.0 && d < 180.0;
            case Roll: key_.roll = d; return true;
            case Duration: key_.duration = d; return d > 0.0;
            case Hold: key_.hold = d; return d >= 0.0;
            default: return false;  // a number for position or lookAt
        }
    }
    // The element as read, when it is complete and valid (every required field given).
    const Keyframe* result() const {
        constexpr unsigned required = (1u << Position) | (1u << LookAt) | (1u << Velocity) | (1u << TangentLength);
        return (seen_ & required) == required ? &key_ : nullptr;
    }
    // The events so far, into `tree` (a DomBuilder reset to the element's json).
    template <class Tree>
    void replay(Tree& tree) const {
        for (const Event& e : log_) {
            switch (e.kind) {
                case Event::StartObject: tree.add(json::object(), true); break;
                case Event::StartArray: tree.add(json::array(), true); break;
                case Event::End: tree.close(); break;
                case Event::Key: tree.key(kNames[e.field]); break;
                case Event::Integer: tree.add(json(e.integer), false); break;
                case Event::Unsigned: tree.add(json(e.unsignedValue), false); break;
                case Event::Float: tree.add(json(e.floatValue), false); break;
            }
        }
    }

private:
    static Event event(typename Event::Kind kind) {
        Event e;
        e.kind = kind;
        e.integer = 0;
        return e;
    }
    Keyframe key_;
    unsigned seen_ = 0;
    Field field_ = None;
    bool inArray_ = false;
    int coordinates_ = 0;
    std::vector<Event> log_;
};

// The streaming parse of a scene (nlohmann's SAX interface): the root object and its small members
// (version, settings, scene, unknown keys) become a JSON tree; each element of the root's
// "keyframes" array is built alone, read into a Keyframe at once (readKeyframe, its diagnostics
// into `keyDiagnostics`) and dropped, so no tree of the whole key list is ever held. Keys given
// twice in one object are DuplicateKey warnings at the duplicate's place ("keyframes[2].velocity").
// Malformed JSON throws nlohmann's parse exceptions, as json::parse does.
class SceneSax {
public:
    // textBytes: the size of the text parsed (bounds the keys reserved).
    SceneSax(Reader& duplicates, Reader& keyReader, std::size_t textBytes)
        : dup_(duplicates), keyReader_(keyReader), textBytes_(textBytes) {
        root_.reset(root);
    }

    json root;                       // the document without the keyframes (an empty array in their place)
    std::vector<Keyframe> keys;      // of the last "keyframes" array, when it has at most kMaxKeyframes
    std::size_t keyCount = 0;        // elements of that array
    bool tooDeep = false;            // a container nested deeper than kMaxJsonNesting stopped the parse

    bool null() { return scalar(json(nullptr)); }
    bool boolean(bool v) { return scalar(json(v)); }
    bool number_integer(json::number_integer_t v) { return number(v); }
    bool number_unsigned(json::number_unsigned_t v) { return number(v); }
    bool number_float(json::number_float_t v, const std::string&) { return number(v); }
    bool string(std::string& v) { return scalar(json(std::move(v))); }
    bool binary(json::binary_t& v) { return scalar(json::binary(std::move(v))); }
    bool start_object(std::size_t) { return start(false); }
    bool start_array(std::size_t) { return start(true); }
    bool end_object() { return end(); }
    bool end_array() { return end(); }
    bool key(std::string& name) {
        keyEvent(name);
        if (inKeyframes()) {
            if (fast_ && !fastKey_.key(name)) leaveFastPath();
            if (!fast_ && frames_.size() > 2) element_.key(name);
        } else {
            root_.key(name);
        }
        return true;
    }
    template <class Exception>
    bool parse_error(std::size_t, const std::string&, const Exception& e) {
        throw e;
    }

private:
    struct Frame {
        bool isArray = false;
        std::size_t elements = 0;            // arrays: elements seen so far
        std::string key;                     // objects: the current key
        std::vector<std::string> keys;       // objects: the keys seen (a set once there are many)
        std::set<std::string> manyKeys;
        bool seen(const std::string& name) {
            if (manyKeys.empty() && keys.size() < 16) {
                if (std::find(keys.begin(), keys.end(), name) != keys.end()) return true;
                keys.push_back(name);
                return false;
            }
            if (manyKeys.empty()) manyKeys.insert(keys.begin(), keys.end());
            return !manyKeys.insert(name).second;
        }
    };

    // Inside the root object's "keyframes" array (frames_[1]), at any depth.
    bool inKeyframes() const { return streaming_ && frames_.size() >= 2; }

    void countElement() {
        if (!frames_.empty() && frames_.back().isArray) ++frames_.back().elements;
    }
    void keyEvent(const std::string& name) {
        if (frames_.empty() || frames_.back().isArray) return;
        Frame& f = frames_.back();
        f.key = name;
        if (f.seen(name)) dup_.warning(place() / name, Code::DuplicateKey, "key given twice in one object; the last value is used");
    }
    // The place of the innermost open object: a keyframe and a field relative to it when under
    // keyframes[i], else a field from the root.
    Where place() const {
        Where where;
        std::size_t first = 0;
        if (frames_.size() >= 3 && !frames_[0].isArray && frames_[0].key == "keyframes" && frames_[1].isArray) {
            where.keyframe = frames_[1].elements - 1;
            first = 2;
        }
        for (std::size_t i = first; i + 1 < frames_.size(); ++i)
            where = frames_[i].isArray ? where.at(frames_[i].elements - 1) : where / frames_[i].key;
        return where;
    }

    // A number: on the fast path of a keyframe (FastKeyframe) when it is on one, else a scalar.
    template <class Number>
    bool number(Number v) {
        if (!fast_) return scalar(json(v));
        countElement();
        if (!fastKey_.number(v)) leaveFastPath();
        return true;
    }
    // The keyframe being read leaves the fast path: its events so far become its tree.
    void leaveFastPath() {
        fast_ = false;
        element_.reset(element);
        fastKey_.replay(element_);
    }

    bool scalar(json&& value) {
        if (fast_) leaveFastPath();
        countElement();
        if (!inKeyframes()) {
            root_.add(std::move(value), false);
        } else if (frames_.size() == 2) {  // a keyframe that is not an object: readKeyframe says so
            element = std::move(value);
            readElement();
        } else {
            element_.add(std::move(value), false);
        }
        return true;
    }
    bool start(bool isArray) {
        // Deeper than kMaxJsonNesting: stop here (sax_parse returns false), refused as NestingTooDeep.
        if (frames_.size() >= static_cast<std::size_t>(kMaxJsonNesting)) {
            tooDeep = true;
            return false;
        }
        countElement();
        const bool keyframesStart = isArray && frames_.size() == 1 && !frames_[0].isArray && frames_[0].key == "keyframes";
        if (keyframesStart) {
            // The root's "keyframes": streamed. Given twice, the last one counts (as a key given twice).
            root_.add(json::array(), false);
            streaming_ = true;
            keys.clear();
            // Room for as many keys as the text could hold (a valid keyframe takes at least 64
            // bytes): pages of it that are never written are never resident.
            reserveHuge(keys, std::min<std::size_t>(textBytes_ / 64, kMaxKeyframes));
            keyCount = 0;
            keyReader_.clear();
        } else if (!inKeyframes()) {
            root_.add(isArray ? json::array() : json::object(), true);
        } else if (frames_.size() == 2 && !isArray) {  // a keyframe object: try the fast path
            fast_ = true;
            fastKey_.begin();
        } else if (fast_ && frames_.size() == 3 && isArray && fastKey_.startArray()) {
            // position or lookAt, on the fast path
        } else {
            if (fast_) leaveFastPath();
            if (frames_.size() == 2) element_.reset(element);
            element_.add(isArray ? json::array() : json::object(), true);
        }
        frames_.push_back({isArray, 0, {}, {}, {}});
        return true;
    }
    bool end() {
        if (inKeyframes()) {
            if (frames_.size() == 2) {
                streaming_ = false;  // the keyframes array ends
            } else if (fast_) {
                if (!fastKey_.end()) leaveFastPath();
                if (frames_.size() == 3) {
                    const Keyframe* read = fast_ ? fastKey_.result() : nullptr;
                    if (fast_ && !read) leaveFastPath();  // a required field is missing: readKeyframe says so
                    fast_ = false;
                    readElement(read);
                }
            } else {
                element_.close();
                if (frames_.size() == 3) readElement();
            }
        } else {
            root_.close();
        }
        if (!frames_.empty()) frames_.pop_back();
        return true;
    }
    // The keyframe just completed, keyframes[keyCount]: `fast` when the fast path read it, else
    // from its tree `element`.
    void readElement(const Keyframe* fast = nullptr) {
        const std::size_t index = keyCount++;
        if (keyCount > kMaxKeyframes) {
            if (!keys.empty()) {  // refused as TooMany with the count; the keys are not kept
                keys = {};
                keyReader_.clear();
            }
            element = json();
            return;
        }
        if (fast) {
            keys.push_back(*fast);
            return;
        }
        keys.emplace_back();
        readKeyframe(keyReader_, element, index, keys.back());
        element = json();
    }

    Reader& dup_;
    Reader& keyReader_;
    std::size_t textBytes_ = 0;
    DomBuilder root_, element_;
    json element;
    FastKeyframe fastKey_;
    bool fast_ = false;  // the keyframe being read is on the fast path (its tree is not built)
    bool streaming_ = false;
    std::vector<Frame> frames_;
};

// One streaming parse: the SceneSax and the diagnostics its readers fill (not movable: the
// readers refer to the lists).
struct SaxRun {
    explicit SaxRun(std::size_t textBytes) : sax(duplicateReader, keyReader, textBytes) {}
    Diagnostics duplicates, keyDiagnostics;
    Reader duplicateReader{duplicates}, keyReader{keyDiagnostics};
    SceneSax sax;
};

}  // namespace

LoadResult parseScene(std::string_view text, std::string_view sourceName) {
    LoadResult result;
    Reader r(result.diagnostics);
    const std::string source(sourceName);
    if (text.size() > kMaxSceneFileBytes) {
        result.diagnostics.push_back(Diagnostic::atFile(
            Code::FileTooLarge, source, "file is larger than 512 MiB (" + std::to_string(text.size()) + " bytes); refused"));
        return result;
    }
    if (looksLikeUtf16(text)) {
        result.diagnostics.push_back(
            Diagnostic::atFile(Code::UnsupportedEncoding, source, "UTF-16 is not supported, save as UTF-8"));
        return result;
    }
    const auto tooDeep = [&] {
        result.diagnostics.push_back(Diagnostic::atFile(
            Code::NestingTooDeep, source, "JSON is nested deeper than " + std::to_string(kMaxJsonNesting) + " levels; refused"));
        return result;
    };
    // The text's events through the fast scanner (detail/fast_json.h); anything it leaves to
    // nlohmann (a syntax error, a \u escape, a number out of range, a nesting too deep) starts over
    // with a fresh SceneSax and nlohmann's parser, whose events and messages are the reference.
    auto run = std::make_unique<SaxRun>(text.size());
    if (detail::fastJsonSax(text, run->sax) == detail::FastJson::NotHandled) {
        run = std::make_unique<SaxRun>(text.size());
        try {
            json::sax_parse(text.begin(), text.end(), &run->sax);
        } catch (const json::parse_error& e) {
            // The parse stops at the first container too deep (SceneSax::start), so nothing after it
            // is seen; a syntax error before that point is reported as such.
            if (run->sax.tooDeep) return tooDeep();
            result.diagnostics.push_back(
                atPosition(source, lineAndColumn(text, e.byte), "malformed JSON: " + parseErrorReason(e.what())));
            return result;
        } catch (const json::exception& e) {
            // Number overflow ("1e999") is reported without a position: find the literal instead.
            const std::string what = e.what();
            const std::size_t q0 = what.find('\''), q1 = what.rfind('\'');
            const std::string literal = q0 != std::string::npos && q1 > q0 ? what.substr(q0 + 1, q1 - q0 - 1) : "";
            const std::size_t at = literal.empty() ? std::string_view::npos : text.find(literal);
            result.diagnostics.push_back(atPosition(source, lineAndColumn(text, at == std::string_view::npos ? 1 : at + 1),
                                                    literal.empty() ? "malformed JSON: " + parseErrorReason(what)
                                                                    : "number out of range: " + literal + " (not a finite double)"));
            return result;
        }
    }
    SceneSax& sax = run->sax;
    if (sax.tooDeep) return tooDeep();
    result.diagnostics.insert(result.diagnostics.end(), run->duplicates.begin(), run->duplicates.end());
    const json& root = sax.root;
    if (!root.is_object()) {
        r.error(Where{}, Code::WrongType, std::string("the scene must be a JSON object, not ") + Reader::typeName(root));
        return result;
    }
    r.unknownKeys(root, Where{}, {"version", "settings", "keyframes", "scene"});
    if (const auto it = root.find("version"); it == root.end()) {
        r.warning(Where{std::nullopt, "version"}, Code::MissingVersion, "missing; reading as version 1");
    } else if (!it->is_number_integer() || it->get<long long>() != kSceneFileVersion) {
        r.error(Where{std::nullopt, "version"}, Code::UnsupportedVersion, "unsupported version " + it->dump() + " (this build reads version 1)");
    }
    Document doc;
    if (const auto it = root.find("settings"); it != root.end()) readSettings(r, *it, doc.settings);
    if (const auto it = root.find("scene"); it != root.end()) readSceneReference(r, *it, doc.scene);
    std::vector<Keyframe> keys;
    const Where keyframes{std::nullopt, "keyframes"};
    if (const auto it = root.find("keyframes"); it == root.end()) {
        r.error(keyframes, Code::Missing, "missing (required; may be an empty array)");
    } else if (!it->is_array()) {
        r.error(keyframes, Code::WrongType, std::string("must be an array, not ") + Reader::typeName(*it));
    } else if (sax.keyCount > kMaxKeyframes) {
        r.error(keyframes, Code::TooMany, "has " + std::to_string(sax.keyCount) + " entries; at most 1000000 are accepted");
    } else {
        // Read while parsing (SceneSax): their diagnostics come after the root's, as they always did.
        result.diagnostics.insert(result.diagnostics.end(), run->keyDiagnostics.begin(), run->keyDiagnostics.end());
        keys = std::move(sax.keys);
        if (keys.capacity() > keys.size()) {  // the estimate's or the growth's spare room
            std::vector<Keyframe> exact;
            reserveHuge(exact, keys.size());
            exact.assign(std::make_move_iterator(keys.begin()), std::make_move_iterator(keys.end()));
            keys = std::move(exact);
        }
    }
    if (hasErrors(result.diagnostics)) return result;
    doc.keyframes = KeyframeList(std::move(keys));
    // The reader checks the same rules; this keeps file and API validation from drifting apart.
    Diagnostics rules = validateDocument(doc);
    if (!rules.empty()) {
        result.diagnostics.insert(result.diagnostics.end(), rules.begin(), rules.end());
        return result;
    }
    result.document = std::move(doc);
    return result;
}

LoadResult loadSceneFile(const std::string& path) {
    LoadResult result;
    const auto refuse = [&](Code code, const std::string& message) {
        result.diagnostics.push_back(Diagnostic::atFile(code, path, message));
        return result;
    };
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return refuse(Code::FileUnreadable, std::string("cannot open: ") + std::strerror(errno));
    // Checked before opening: open() of a FIFO waits for a writer, a device never ends.
    if (!S_ISREG(st.st_mode)) return refuse(Code::NotARegularFile, fileKindName(st.st_mode) + ", not a scene file; refused");
    if (static_cast<std::size_t>(st.st_size) > kMaxSceneFileBytes)
        return refuse(Code::FileTooLarge, "file is larger than 512 MiB (" + std::to_string(st.st_size) + " bytes); refused");
    // O_NONBLOCK: should the path have been replaced by a FIFO since stat(), open() still returns.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
    if (fd < 0) return refuse(Code::FileUnreadable, std::string("cannot open: ") + std::strerror(errno));
    struct stat opened {};
    if (::fstat(fd, &opened) != 0 || !S_ISREG(opened.st_mode)) {
        ::close(fd);
        return refuse(Code::NotARegularFile, fileKindName(opened.st_mode) + ", not a scene file; refused");
    }
    // A hard bound whatever the size said: at most one byte more than the limit is read. The
    // buffer is not zero-filled first (read() writes every byte that is used).
    std::size_t capacity = std::min<std::size_t>(static_cast<std::size_t>(opened.st_size), kMaxSceneFileBytes) + 1;
    std::unique_ptr<char[]> text(new char[capacity]);
    adviseHugePages(text.get(), capacity);
    std::size_t got = 0;
    for (;;) {
        if (got == capacity) {
            if (capacity > kMaxSceneFileBytes) break;
            const std::size_t larger = std::min(capacity * 2, kMaxSceneFileBytes + 1);
            std::unique_ptr<char[]> grown(new char[larger]);
            adviseHugePages(grown.get(), larger);
            std::memcpy(grown.get(), text.get(), got);
            text = std::move(grown);
            capacity = larger;
        }
        const ssize_t n = ::read(fd, text.get() + got, capacity - got);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int e = errno;
            ::close(fd);
            return refuse(Code::FileUnreadable, std::string("cannot read: ") + std::strerror(e));
        }
        if (n == 0) break;
        got += static_cast<std::size_t>(n);
    }
    ::close(fd);
    if (got > kMaxSceneFileBytes)
        return refuse(Code::FileTooLarge, "file is larger than 512 MiB (grew while read); refused");
    result = parseScene(std::string_view(text.get(), got), path);
    // A scene model that is not there is a warning, never a refusal: the path still opens.
    if (result.document && result.document->scene) {
        const std::string model = resolveScenePath(path, result.document->scene->file);
        std::error_code ec;
        if (!std::filesystem::is_regular_file(model, ec))
            result.diagnostics.push_back(Diagnostic::atField(kWarning, Code::FileUnreadable, "scene.file",
                                                             "the model '" + model + "' " +
                                                                 (std::filesystem::exists(model, ec) ? "is not a file" : "does not exist") +
                                                                 "; the grid alone is shown"));
    }
    // Name the file in every message that is placed inside the JSON.
    for (Diagnostic& d : result.diagnostics)
        if (d.file.empty()) d.file = path;
    return result;
}

json sceneToJson(const Document& document) {
    const PathSettings& s = document.settings;
    json settings = {{"easeFraction", s.easeFraction},
                     {"speedProfile", std::string(settingName(s.speedProfile))},
                     {"tangentMode", std::string(settingName(s.tangentMode))},
                     {"viewInterpolation", std::string(settingName(s.viewInterpolation))},
                     {"arcLength", std::string(settingName(s.arcLength))},
                     {"arcLengthSamples", s.arcLengthSamples},
                     {"midpointTolerance", s.midpointTolerance},
                     {"varianceTolerance", s.varianceTolerance}};
    // Keys added after version 1's first release are written only when they differ from their
    // defaults, so a file that does not use them is saved exactly as before.
    if (s.tension != 0.0) settings["tension"] = s.tension;
    if (s.duration) settings["duration"] = *s.duration;
    if (s.closed) settings["closed"] = true;
    if (s.endTangents != EndTangents::Chord) settings["endTangents"] = std::string(settingName(s.endTangents));
    json keys = json::array();
    for (const Keyframe& k : document.keyframes.keys()) {
        keys.push_back({{"position", {k.position.x, k.position.y, k.position.z}},
                        {"lookAt", {k.lookAt.x, k.lookAt.y, k.lookAt.z}},
                        {"velocity", k.velocity},
                        {"tangentLength", k.tangentLength},
                        {"fov", k.fov},
                        {"roll", k.roll}});
        if (k.duration) keys.back()["duration"] = *k.duration;
        if (k.hold != 0.0) keys.back()["hold"] = k.hold;
    }
    json root;
    root["version"] = kSceneFileVersion;
    root["settings"] = std::move(settings);
    root["keyframes"] = std::move(keys);
    if (const auto& scene = document.scene)
        root["scene"] = {{"file", scene->file},
                         {"upAxis", upAxisName(scene->upAxis)},
                         {"scale", scene->scale},
                         {"translate", {scene->translate.x, scene->translate.y, scene->translate.z}}};
    return root;
}

std::string serializeScene(const Document& document) {
    return sceneToJson(document).dump(2) + "\n";
}

SaveResult saveSceneFile(const std::string& path, const Document& document) {
    AtomicWriteOptions options;
    options.keepBackup = true;
    const AtomicWriteResult r = writeFileAtomically(path, serializeScene(document), options);
    return {r.ok, r.message};
}

}  // namespace campath

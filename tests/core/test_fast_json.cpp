// detail/fast_json.h: for every text it reads, the SAX events are nlohmann's, value for value;
// whatever nlohmann refuses it leaves to nlohmann (NotHandled).
#include <bit>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "campath/detail/fast_json.h"

using campath::detail::FastJson;
using campath::detail::fastJsonSax;
using nlohmann::json;

namespace {

// Logs every SAX event as text (floats by their bits, so -0.0 and 0.0 differ).
struct Recorder {
    std::vector<std::string> events;
    bool null() { return log("null"); }
    bool boolean(bool v) { return log(v ? "true" : "false"); }
    bool number_integer(json::number_integer_t v) { return log("i " + std::to_string(v)); }
    bool number_unsigned(json::number_unsigned_t v) { return log("u " + std::to_string(v)); }
    bool number_float(json::number_float_t v, const std::string&) {
        char bits[32];
        std::snprintf(bits, sizeof bits, "f %016llx", static_cast<unsigned long long>(std::bit_cast<std::uint64_t>(v)));
        return log(bits);
    }
    bool string(std::string& v) { return log("s " + v); }
    bool binary(json::binary_t&) { return log("binary"); }
    bool start_object(std::size_t n) { return log("{ " + std::to_string(n)); }
    bool end_object() { return log("}"); }
    bool start_array(std::size_t n) { return log("[ " + std::to_string(n)); }
    bool end_array() { return log("]"); }
    bool key(std::string& k) { return log("k " + k); }
    template <class Exception>
    bool parse_error(std::size_t, const std::string&, const Exception&) {
        return false;
    }
    bool log(std::string e) {
        events.push_back(std::move(e));
        return true;
    }
};

// nlohmann's events for `text`; false when it refuses the text (a parse error or an exception).
bool nlohmannEvents(const std::string& text, std::vector<std::string>& events) {
    Recorder r;
    try {
        const bool ok = json::sax_parse(text.begin(), text.end(), &r);
        events = r.events;
        return ok;
    } catch (const json::exception&) {
        return false;
    }
}

// The contract on one text: Parsed only for text nlohmann accepts, with its events. Returns
// whether the fast reader parsed it.
bool checkAgainstNlohmann(const std::string& text) {
    std::vector<std::string> reference;
    const bool accepted = nlohmannEvents(text, reference);
    Recorder fast;
    const bool parsed = fastJsonSax(text, fast) == FastJson::Parsed;
    if (parsed) {
        CHECK(accepted);
        CHECK(fast.events == reference);
    }
    if (!accepted) CHECK_FALSE(parsed);
    return parsed;
}

}  // namespace

TEST_CASE("fast json: the events of nlohmann, or left to nlohmann") {
    struct Case {
        std::string text;
        bool fast;  // the fast reader must read it (else it may leave it to nlohmann)
    };
    const std::vector<Case> cases = {
        {"{}", true},
        {"[]", true},
        {" \t\r\n{ \"a\" : [ 1 , -2 ] } \n", true},
        {"[0, -0, 0.0, -0.0, 1e5, 1E-5, 2.5e+3, 3.25E-2, 0.1, 123.456e7]", true},
        {"[18446744073709551615, 18446744073709551616, 9223372036854775807, -9223372036854775808]", true},
        {"[-9223372036854775809, 123456789012345678901234567890, -123456789012345678901234567890]", true},
        {"[1.7976931348623157e308, 2.2250738585072014e-308, 0.30000000000000004, 1e-300]", true},
        {"\"just a string\"", true},
        {"42", true},
        {"-7", true},
        {"true", true},
        {"null", true},
        {"[true,false,null,{}]", true},
        {"\"a\\\"b\\\\c\\/d\\b\\f\\n\\r\\t\"", true},
        {"{\"\xC3\xA9\xE2\x82\xAC\xF0\x9D\x84\x9E\x7F\": \"\xF4\x8F\xBF\xBF\xED\x9F\xBF\xEE\x80\x80\"}", true},
        {"{\"a\":{\"b\":{\"c\":[[],[{}],[[[]]]]}}}", true},
        {"{\"a\":1,\"a\":2}", true},
        {"{\"version\": 1, \"keyframes\": [{\"position\": [1.5, -2, 3e2], \"velocity\": 2}], \"scene\": {}}", true},
        // nlohmann reads these; the fast reader may leave them to it
        {"\"\\u00e9\"", false},
        {"\"\\ud834\\udd1e\"", false},
        {"[5e-324, 1e-400]", false},
        {"\xEF\xBB\xBF{}", false},
        // nlohmann refuses these (or throws): never Parsed
        {"", false},
        {"   ", false},
        {"{", false},
        {"[1,]", false},
        {"[,1]", false},
        {"{\"a\" 1}", false},
        {"{\"a\":1,}", false},
        {"{1:2}", false},
        {"01", false},
        {"[01]", false},
        {"1.", false},
        {".5", false},
        {"-", false},
        {"+1", false},
        {"1e", false},
        {"1e+", false},
        {"-a", false},
        {"tru", false},
        {"nul", false},
        {"truex", false},
        {"\"abc", false},
        {"\"a\x01b\"", false},
        {"\"\\x\"", false},
        {"\"\\u12\"", false},
        {"\"\xC0\x80\"", false},
        {"\"\xC3\"", false},
        {"\"\xED\xA0\x80\"", false},
        {"\"\xF4\x90\x80\x80\"", false},
        {"\"\xF8\x88\x80\x80\x80\"", false},
        {"\"\x80\"", false},
        {"[1] 2", false},
        {"{\"a\":1}}", false},
        {"[1}", false},
        {"{]", false},
        {"NaN", false},
        {"Infinity", false},
        {"'a'", false},
        {"1e999", false},
        {"[-1e999]", false},
        {std::string("[1,\0 2]", 7), false},
    };
    for (const Case& c : cases) {
        CAPTURE(c.text);
        const bool parsed = checkAgainstNlohmann(c.text);
        if (c.fast) CHECK(parsed);
    }
}

namespace {

// Random JSON text (valid, no \u escapes, numbers well inside double's range): every kind of
// value, random whitespace, nested up to `depth`.
class RandomJson {
public:
    explicit RandomJson(unsigned seed) : rng_(seed) {}
    std::string text(int depth) {
        std::string out;
        space(out);
        value(out, depth);
        space(out);
        return out;
    }

private:
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
    void space(std::string& out) {
        static const char kSpace[] = {' ', '\t', '\n', '\r'};
        for (int n = pick(3); n > 0; --n) out += kSpace[pick(4)];
    }
    void digits(std::string& out, int n) {
        for (int i = 0; i < n; ++i) out += static_cast<char>('0' + pick(10));
    }
    void number(std::string& out) {
        if (pick(2)) out += '-';
        if (pick(4) == 0) out += '0';
        else {
            out += static_cast<char>('1' + pick(9));
            digits(out, pick(pick(3) == 0 ? 25 : 6));
        }
        if (pick(2)) {
            out += '.';
            digits(out, 1 + pick(18));
        }
        if (pick(3) == 0) {
            out += "eE"[pick(2)];
            if (pick(2)) out += "+-"[pick(2)];
            out += std::to_string(pick(250));
        }
    }
    void string(std::string& out) {
        out += '"';
        for (int n = pick(12); n > 0; --n) {
            switch (pick(6)) {
                case 0: out += '\\'; out += "\"\\/bfnrt"[pick(8)]; break;  // an escape
                case 1: out += "\xC3\xA9"; break;                // U+00E9
                case 2: out += "\xE2\x82\xAC"; break;            // U+20AC
                case 3: out += "\xF0\x9F\x98\x80"; break;        // U+1F600
                default: {  // printable ASCII
                    char ch = static_cast<char>(0x20 + pick(0x5f));
                    if (ch == '"' || ch == '\\') ch = 'q';
                    out += ch;
                    break;
                }
            }
        }
        out += '"';
    }
    void value(std::string& out, int depth) {
        const int kind = depth > 0 ? pick(8) : pick(6);
        switch (kind) {
            case 0: out += "null"; break;
            case 1: out += pick(2) ? "true" : "false"; break;
            case 2:
            case 3: number(out); break;
            case 4:
            case 5: string(out); break;
            case 6: {
                out += '[';
                for (int n = pick(5), i = 0; i < n; ++i) {
                    if (i) out += ',';
                    space(out);
                    value(out, depth - 1);
                    space(out);
                }
                out += ']';
                break;
            }
            default: {
                out += '{';
                for (int n = pick(5), i = 0; i < n; ++i) {
                    if (i) out += ',';
                    space(out);
                    string(out);
                    space(out);
                    out += ':';
                    space(out);
                    value(out, depth - 1);
                    space(out);
                }
                out += '}';
                break;
            }
        }
    }
    std::mt19937 rng_;
};

}  // namespace

TEST_CASE("fast json: random documents read as nlohmann reads them; damaged ones never read differently") {
    RandomJson gen(20261217);
    std::mt19937 rng(7);
    const std::string kDamage = "{}[],:\"\\-+.eE0123456789 tfnx\x01\xC3\x80";
    for (int i = 0; i < 3000; ++i) {
        const std::string text = gen.text(4);
        CAPTURE(text);
        CHECK(checkAgainstNlohmann(text));  // valid and within range: the fast reader must read it
        // One byte replaced, inserted or removed: Parsed only where nlohmann agrees, event for event.
        std::string damaged = text;
        const std::size_t at = std::uniform_int_distribution<std::size_t>(0, damaged.size() - 1)(rng);
        const char c = kDamage[std::uniform_int_distribution<std::size_t>(0, kDamage.size() - 1)(rng)];
        switch (i % 3) {
            case 0: damaged[at] = c; break;
            case 1: damaged.insert(damaged.begin() + static_cast<std::ptrdiff_t>(at), c); break;
            default: damaged.erase(at, 1); break;
        }
        CAPTURE(damaged);
        checkAgainstNlohmann(damaged);
    }
}

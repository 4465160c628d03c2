#pragma once
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace campath::detail {

// Outcome of fastJsonSax: the whole text was read and every event delivered (Parsed), or the
// reader stopped at something it does not decide itself (NotHandled): a syntax error, a \u escape,
// a number strtod would round to 0 or infinity, a SAX handler that returned false. Events may
// already have been delivered then: the caller starts over with a fresh handler and nlohmann's own
// parser, which gives the exact events and error messages.
enum class FastJson { Parsed, NotHandled };

// The SAX events nlohmann::json::sax_parse(text, &sax) delivers for `text` (strict: one value,
// then only whitespace), read by a small hand-written scanner instead of nlohmann's lexer (which
// copies every character into a token buffer and converts numbers with strtod). For the text it
// accepts, the events, their order and their values are those of nlohmann 3.11: numbers without a
// fraction or exponent are number_integer (negative) or number_unsigned, floats and integers
// beyond 64 bits number_float, converted with std::from_chars (correctly rounded, as strtod);
// strings are checked as UTF-8 (RFC 3629, as nlohmann does) with the escapes \" \\ \/ \b \f \n \r
// \t decoded; start_object / start_array get std::size_t(-1) (unknown size). number_float's
// second argument (nlohmann's literal text) is always empty. Sax: nlohmann's SAX interface.
template <class Sax>
FastJson fastJsonSax(std::string_view text, Sax& sax);

// --- implementation

template <class Sax>
class FastJsonReader {
public:
    FastJsonReader(std::string_view text, Sax& sax) : p_(text.data()), end_(text.data() + text.size()), sax_(sax) {}

    bool run() {
        enum class Expect { Value, ValueOrEnd, Key, KeyOrEnd, CommaOrEnd };
        Expect expect = Expect::Value;
        for (;;) {
            skipSpace();
            switch (expect) {
                case Expect::KeyOrEnd:
                    if (p_ < end_ && *p_ == '}') {
                        ++p_;
                        if (!sax_.end_object()) return false;
                        open_.pop_back();
                        expect = Expect::CommaOrEnd;
                        break;
                    }
                    [[fallthrough]];
                case Expect::Key:
                    if (p_ == end_ || *p_ != '"') return false;
                    ++p_;
                    if (!readString() || !sax_.key(string_)) return false;
                    skipSpace();
                    if (p_ == end_ || *p_ != ':') return false;
                    ++p_;
                    expect = Expect::Value;
                    break;
                case Expect::ValueOrEnd:
                    if (p_ < end_ && *p_ == ']') {
                        ++p_;
                        if (!sax_.end_array()) return false;
                        open_.pop_back();
                        expect = Expect::CommaOrEnd;
                        break;
                    }
                    [[fallthrough]];
                case Expect::Value: {
                    if (p_ == end_) return false;
                    const char c = *p_;
                    if (c == '{') {
                        ++p_;
                        if (!sax_.start_object(kUnknownSize)) return false;
                        open_.push_back(kObject);
                        expect = Expect::KeyOrEnd;
                    } else if (c == '[') {
                        ++p_;
                        if (!sax_.start_array(kUnknownSize)) return false;
                        open_.push_back(kArray);
                        expect = Expect::ValueOrEnd;
                    } else {
                        if (!scalar()) return false;
                        expect = Expect::CommaOrEnd;
                    }
                    break;
                }
                case Expect::CommaOrEnd:
                    if (open_.empty()) return p_ == end_;  // the root value is complete: only whitespace may follow
                    if (p_ == end_) return false;
                    if (*p_ == ',') {
                        ++p_;
                        expect = open_.back() == kObject ? Expect::Key : Expect::Value;
                    } else if (*p_ == ']' && open_.back() == kArray) {
                        ++p_;
                        if (!sax_.end_array()) return false;
                        open_.pop_back();
                    } else if (*p_ == '}' && open_.back() == kObject) {
                        ++p_;
                        if (!sax_.end_object()) return false;
                        open_.pop_back();
                    } else {
                        return false;
                    }
                    break;
            }
        }
    }

private:
    static constexpr std::size_t kUnknownSize = static_cast<std::size_t>(-1);
    static constexpr char kObject = 'o', kArray = 'a';

    void skipSpace() {
        while (p_ < end_ && (*p_ == ' ' || *p_ == '\n' || *p_ == '\r' || *p_ == '\t')) ++p_;
    }
    static bool digit(char c) { return c >= '0' && c <= '9'; }

    // A literal, a number or a string at p_ (not end_), delivered to the handler.
    bool scalar() {
        const char c = *p_;
        if (c == '"') {
            ++p_;
            return readString() && sax_.string(string_);
        }
        if (c == '-' || digit(c)) return number();
        const auto literal = [&](const char* word, std::size_t n) {
            if (static_cast<std::size_t>(end_ - p_) < n || std::memcmp(p_, word, n) != 0) return false;
            p_ += n;
            return true;
        };
        if (literal("true", 4)) return sax_.boolean(true);
        if (literal("false", 5)) return sax_.boolean(false);
        if (literal("null", 4)) return sax_.null();
        return false;
    }

    // JSON's number grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
    bool number() {
        const char* begin = p_;
        if (*p_ == '-') ++p_;
        if (p_ == end_ || !digit(*p_)) return false;
        if (*p_ == '0') ++p_;
        else
            while (p_ < end_ && digit(*p_)) ++p_;
        bool integer = true;
        if (p_ < end_ && *p_ == '.') {
            ++p_;
            if (p_ == end_ || !digit(*p_)) return false;
            while (p_ < end_ && digit(*p_)) ++p_;
            integer = false;
        }
        if (p_ < end_ && (*p_ == 'e' || *p_ == 'E')) {
            ++p_;
            if (p_ < end_ && (*p_ == '+' || *p_ == '-')) ++p_;
            if (p_ == end_ || !digit(*p_)) return false;
            while (p_ < end_ && digit(*p_)) ++p_;
            integer = false;
        }
        if (integer) {  // as nlohmann: strtoll / strtoull, and a float when it overflows 64 bits
            if (*begin == '-') {
                std::int64_t v = 0;
                const auto r = std::from_chars(begin, p_, v);
                if (r.ec == std::errc() && r.ptr == p_) return sax_.number_integer(v);
            } else {
                std::uint64_t v = 0;
                const auto r = std::from_chars(begin, p_, v);
                if (r.ec == std::errc() && r.ptr == p_) return sax_.number_unsigned(v);
            }
        }
        double v = 0.0;
        const auto r = std::from_chars(begin, p_, v);
        // Out of range (overflow, or an underflow from_chars refuses): nlohmann decides.
        if (r.ec != std::errc() || r.ptr != p_) return false;
        return sax_.number_float(v, noLiteral_);
    }

    // The string after its opening quote into string_, up to and past its closing quote.
    bool readString() {
        string_.clear();
        for (;;) {
            const char* run = p_;
            while (p_ < end_) {
                const auto b = static_cast<unsigned char>(*p_);
                if (b < 0x20 || b == '"' || b == '\\' || b >= 0x80) break;
                ++p_;
            }
            string_.append(run, static_cast<std::size_t>(p_ - run));
            if (p_ == end_) return false;
            const auto b = static_cast<unsigned char>(*p_);
            if (b == '"') {
                ++p_;
                return true;
            }
            if (b < 0x20) return false;  // a control character: nlohmann says which
            if (b == '\\') {
                if (++p_ == end_) return false;
                char decoded = 0;
                switch (*p_) {
                    case '"': decoded = '"'; break;
                    case '\\': decoded = '\\'; break;
                    case '/': decoded = '/'; break;
                    case 'b': decoded = '\b'; break;
                    case 'f': decoded = '\f'; break;
                    case 'n': decoded = '\n'; break;
                    case 'r': decoded = '\r'; break;
                    case 't': decoded = '\t'; break;
                    default: return false;  // \u (and its surrogate pairs) or an invalid escape
                }
                string_.push_back(decoded);
                ++p_;
                continue;
            }
            const std::size_t n = utf8Length();
            if (n == 0) return false;
            string_.append(p_, n);
            p_ += n;
        }
    }

    // Bytes of the well-formed UTF-8 sequence at p_ (a lead byte >= 0x80), 0 when ill-formed
    // (RFC 3629's table, the one nlohmann checks).
    std::size_t utf8Length() const {
        const auto at = [&](std::size_t i) -> unsigned {
            return p_ + i < end_ ? static_cast<unsigned char>(p_[i]) : 0u;
        };
        const auto in = [](unsigned b, unsigned lo, unsigned hi) { return b >= lo && b <= hi; };
        const unsigned b0 = at(0), b1 = at(1);
        if (in(b0, 0xC2, 0xDF)) return in(b1, 0x80, 0xBF) ? 2 : 0;
        const auto tail = [&](std::size_t from, std::size_t count) {
            for (std::size_t i = from; i < from + count; ++i)
                if (!in(at(i), 0x80, 0xBF)) return false;
            return true;
        };
        if (b0 == 0xE0) return in(b1, 0xA0, 0xBF) && tail(2, 1) ? 3 : 0;
        if (in(b0, 0xE1, 0xEC) || in(b0, 0xEE, 0xEF)) return in(b1, 0x80, 0xBF) && tail(2, 1) ? 3 : 0;
        if (b0 == 0xED) return in(b1, 0x80, 0x9F) && tail(2, 1) ? 3 : 0;
        if (b0 == 0xF0) return in(b1, 0x90, 0xBF) && tail(2, 2) ? 4 : 0;
        if (in(b0, 0xF1, 0xF3)) return in(b1, 0x80, 0xBF) && tail(2, 2) ? 4 : 0;
        if (b0 == 0xF4) return in(b1, 0x80, 0x8F) && tail(2, 2) ? 4 : 0;
        return 0;
    }

    const char* p_;
    const char* end_;
    Sax& sax_;
    std::vector<char> open_;  // the containers open at p_, innermost last (kObject, kArray)
    std::string string_;      // the string or key being read (handed to the handler, then reused)
    const std::string noLiteral_;
};

template <class Sax>
FastJson fastJsonSax(std::string_view text, Sax& sax) {
    FastJsonReader<Sax> reader(text, sax);
    return reader.run() ? FastJson::Parsed : FastJson::NotHandled;
}

}  // namespace campath::detail

#include "scene/ply_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>

namespace app {
namespace {

// Body blocks are read this many bytes at a time.
constexpr std::size_t kBlockBytes = 4u << 20;
// The longest ASCII token accepted (a number with many digits is still far shorter).
constexpr std::size_t kMaxTokenBytes = 256;

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

std::optional<PlyType> typeFromName(const std::string& s) {
    if (s == "char" || s == "int8") return PlyType::Int8;
    if (s == "uchar" || s == "uint8") return PlyType::UInt8;
    if (s == "short" || s == "int16") return PlyType::Int16;
    if (s == "ushort" || s == "uint16") return PlyType::UInt16;
    if (s == "int" || s == "int32") return PlyType::Int32;
    if (s == "uint" || s == "uint32") return PlyType::UInt32;
    if (s == "float" || s == "float32") return PlyType::Float32;
    if (s == "double" || s == "float64") return PlyType::Float64;
    return std::nullopt;
}

std::size_t typeBytes(PlyType t) {
    switch (t) {
        case PlyType::Int8: case PlyType::UInt8: return 1;
        case PlyType::Int16: case PlyType::UInt16: return 2;
        case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
        case PlyType::Float64: return 8;
    }
    return 4;
}

bool isIntegerType(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

// The largest value of an unsigned integer type (colours are scaled by it); 1 for floats.
double colourScale(PlyType t) {
    switch (t) {
        case PlyType::UInt8: case PlyType::Int8: return 255.0;
        case PlyType::UInt16: case PlyType::Int16: return 65535.0;
        case PlyType::UInt32: case PlyType::Int32: return 4294967295.0;
        default: return 1.0;
    }
}

// Reads one binary scalar at `p`; `swap` for big-endian data on this little-endian machine.
template <class T>
T loadAs(const unsigned char* p, bool swap) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, p, sizeof(T));
    if (swap) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
}

double loadValue(const unsigned char* p, PlyType t, bool swap) {
    switch (t) {
        case PlyType::Int8: return static_cast<double>(static_cast<std::int8_t>(p[0]));
        case PlyType::UInt8: return static_cast<double>(p[0]);
        case PlyType::Int16: return loadAs<std::int16_t>(p, swap);
        case PlyType::UInt16: return loadAs<std::uint16_t>(p, swap);
        case PlyType::Int32: return loadAs<std::int32_t>(p, swap);
        case PlyType::UInt32: return loadAs<std::uint32_t>(p, swap);
        case PlyType::Float32: return loadAs<float>(p, swap);
        case PlyType::Float64: return loadAs<double>(p, swap);
    }
    return 0.0;
}

std::uint8_t toByte(double unit) {
    if (!(unit > 0.0)) return 0;  // also NaN
    if (unit >= 1.0) return 255;
    return static_cast<std::uint8_t>(std::lround(unit * 255.0));
}

std::vector<std::string> words(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

// Which properties of the vertex element feed a point, by index into its property list.
struct VertexLayout {
    int x = -1, y = -1, z = -1;
    int red = -1, green = -1, blue = -1, alpha = -1;
    int dc0 = -1, dc1 = -1, dc2 = -1, opacity = -1;
    int scale[3] = {-1, -1, -1};
    int rot[4] = {-1, -1, -1, -1};
    std::vector<int> rest;  // f_rest_0 .. f_rest_{n-1}, n the largest run present from 0
    int shDegree = 0;       // 0..3: the largest degree whose 3 * ((d + 1)^2 - 1) f_rest values are all there
};

VertexLayout layoutOf(const PlyElement& vertex) {
    VertexLayout l;
    for (std::size_t i = 0; i < vertex.properties.size(); ++i) {
        const std::string& n = vertex.properties[i].name;
        const int k = static_cast<int>(i);
        if (n == "x") l.x = k;
        else if (n == "y") l.y = k;
        else if (n == "z") l.z = k;
        else if (n == "red" || n == "r" || n == "diffuse_red") l.red = k;
        else if (n == "green" || n == "g" || n == "diffuse_green") l.green = k;
        else if (n == "blue" || n == "b" || n == "diffuse_blue") l.blue = k;
        else if (n == "alpha" || n == "a") l.alpha = k;
        else if (n == "f_dc_0") l.dc0 = k;
        else if (n == "f_dc_1") l.dc1 = k;
        else if (n == "f_dc_2") l.dc2 = k;
        else if (n == "opacity") l.opacity = k;
        else if (n.size() == 7 && n.rfind("scale_", 0) == 0 && n[6] >= '0' && n[6] <= '2') l.scale[n[6] - '0'] = k;
        else if (n.size() == 5 && n.rfind("rot_", 0) == 0 && n[4] >= '0' && n[4] <= '3') l.rot[n[4] - '0'] = k;
    }
    // f_rest_i by number (exporters write them in order, but the names are what counts).
    for (int i = 0; i < 45; ++i) {
        int found = -1;
        const std::string want = "f_rest_" + std::to_string(i);
        for (std::size_t j = 0; j < vertex.properties.size(); ++j)
            if (vertex.properties[j].name == want) found = static_cast<int>(j);
        if (found < 0) break;
        l.rest.push_back(found);
    }
    for (int d = 3; d >= 1; --d)
        if (l.rest.size() >= static_cast<std::size_t>(3 * ((d + 1) * (d + 1) - 1))) {
            l.shDegree = d;
            break;
        }
    l.rest.resize(static_cast<std::size_t>(3 * ((l.shDegree + 1) * (l.shDegree + 1) - 1)));
    return l;
}

// Appends one splat's Gaussian (activated, docs/splats.md) to `g`. `value(i)` gives property i.
// Non-finite scale or rotation values give the fallback (exp(-4) isotropic, identity); a zero
// quaternion the identity; SH values that are not finite count as 0.
template <class Value>
void appendGaussian(const VertexLayout& l, const Value& value, double opacity, SceneSplats& g) {
    glm::vec3 scale(std::exp(-4.0f));
    if (l.scale[0] >= 0 && l.scale[1] >= 0 && l.scale[2] >= 0)
        for (int a = 0; a < 3; ++a) {
            const double s = std::exp(value(l.scale[a]));
            scale[a] = std::isfinite(s) && s > 0.0 ? static_cast<float>(s) : std::exp(-4.0f);
        }
    glm::quat q(1.0f, 0.0f, 0.0f, 0.0f);
    if (l.rot[0] >= 0 && l.rot[1] >= 0 && l.rot[2] >= 0 && l.rot[3] >= 0) {
        const glm::dvec4 r(value(l.rot[0]), value(l.rot[1]), value(l.rot[2]), value(l.rot[3]));
        const double n = std::sqrt(glm::dot(r, r));
        if (std::isfinite(n) && n > 1e-30) q = glm::quat(float(r.x / n), float(r.y / n), float(r.z / n), float(r.w / n));
    }
    g.scales.push_back(scale);
    g.rotations.push_back(q);
    g.opacities.push_back(static_cast<float>(opacity));
    const auto finiteOr0 = [](double v) { return std::isfinite(v) ? static_cast<float>(v) : 0.0f; };
    g.sh.push_back(finiteOr0(value(l.dc0)));
    g.sh.push_back(finiteOr0(value(l.dc1)));
    g.sh.push_back(finiteOr0(value(l.dc2)));
    const std::size_t perChannel = l.rest.size() / 3;  // K - 1
    for (std::size_t k = 0; k < perChannel; ++k)
        for (std::size_t c = 0; c < 3; ++c) g.sh.push_back(finiteOr0(value(l.rest[c * perChannel + k])));
}

// Turns one vertex's values into a point; false when it is dropped (low splat opacity).
// `value(i)` gives property i as a double. Sets `bad` when the position is not finite.
template <class Value>
bool makePoint(const VertexLayout& l, const PlyElement& vertex, const Value& value, double minOpacity,
               glm::vec3& position, glm::u8vec4& colour, bool& bad, double* splatOpacity = nullptr) {
    const double x = value(l.x), y = value(l.y), z = value(l.z);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
        bad = true;
        return false;
    }
    position = glm::vec3(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
    if (l.dc0 >= 0 && l.dc1 >= 0 && l.dc2 >= 0) {
        constexpr double kSh0 = 0.28209479177387814;  // the zeroth spherical-harmonic basis constant
        double a = 1.0;
        if (l.opacity >= 0) {
            const double o = value(l.opacity);
            a = 1.0 / (1.0 + std::exp(-o));
            if (!(a >= minOpacity)) return false;  // also NaN
        }
        if (splatOpacity) *splatOpacity = a;
        colour = glm::u8vec4(toByte(0.5 + kSh0 * value(l.dc0)), toByte(0.5 + kSh0 * value(l.dc1)),
                             toByte(0.5 + kSh0 * value(l.dc2)), toByte(a));
        return true;
    }
    colour = glm::u8vec4(255);
    if (l.red >= 0 && l.green >= 0 && l.blue >= 0) {
        const auto unit = [&](int i) { return value(i) / colourScale(vertex.properties[i].type); };
        colour = glm::u8vec4(toByte(unit(l.red)), toByte(unit(l.green)), toByte(unit(l.blue)),
                             l.alpha >= 0 ? toByte(unit(l.alpha)) : std::uint8_t{255});
    }
    return true;
}

// Reads whitespace-separated tokens from a file in blocks; a token never spans more than
// kMaxTokenBytes.
class TokenReader {
public:
    TokenReader(std::FILE* f, std::size_t start) : file_(f), buffer_(kBlockBytes), consumed_(start) {}
    // The next token, or an empty view at the end of the file (or on a token that is too long:
    // then tooLong() is true).
    std::string_view next() {
        for (;;) {
            while (pos_ < end_ && isSpace(buffer_[pos_])) ++pos_;
            if (pos_ < end_) {
                std::size_t e = pos_;
                while (e < end_ && !isSpace(buffer_[e])) ++e;
                if (e < end_ || eof_) {
                    std::string_view t(buffer_.data() + pos_, e - pos_);
                    pos_ = e;
                    if (t.size() > kMaxTokenBytes) {
                        tooLong_ = true;
                        return {};
                    }
                    return t;
                }
                if (e - pos_ > kMaxTokenBytes) {
                    tooLong_ = true;
                    return {};
                }
            } else if (eof_) {
                return {};
            }
            refill();
        }
    }
    bool tooLong() const { return tooLong_; }
    std::uint64_t bytesRead() const { return consumed_; }

private:
    static bool isSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t' || c == '\f' || c == '\v'; }
    void refill() {
        const std::size_t keep = end_ - pos_;
        std::memmove(buffer_.data(), buffer_.data() + pos_, keep);
        pos_ = 0;
        end_ = keep;
        const std::size_t got = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_);
        end_ += got;
        consumed_ += got;
        if (got == 0) eof_ = true;
    }
    std::FILE* file_;
    std::vector<char> buffer_;
    std::size_t pos_ = 0, end_ = 0;
    std::uint64_t consumed_;
    bool eof_ = false, tooLong_ = false;
};

bool parseDouble(std::string_view t, double& out) {
    const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
    if (r.ec == std::errc() && r.ptr == t.data() + t.size()) return true;
    // from_chars refuses "nan"/"inf" spellings some writers use ("-nan", "+inf"): read them too,
    // so that they are reported as non-finite rather than as garbage.
    std::string s(t);
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.erase(0, 1);
    if (s == "nan" || s == "inf" || s == "infinity") {
        out = s == "nan" ? std::nan("") : (t[0] == '-' ? -INFINITY : INFINITY);
        return true;
    }
    return false;
}

}  // namespace

const PlyElement* PlyHeader::element(const std::string& name) const {
    for (const PlyElement& e : elements)
        if (e.name == name) return &e;
    return nullptr;
}

bool PlyHeader::hasFaces() const {
    for (const PlyElement& e : elements)
        if ((e.name == "face" || e.name == "tristrips") && e.count > 0) return true;
    return false;
}

bool PlyHeader::isSplat() const {
    const PlyElement* v = element("vertex");
    if (!v) return false;
    const VertexLayout l = layoutOf(*v);
    return l.dc0 >= 0 && l.dc1 >= 0 && l.dc2 >= 0;
}

std::optional<PlyHeader> parsePlyHeader(const std::string& text, std::string* error) {
    const auto fail = [&](std::string message) -> std::optional<PlyHeader> {
        if (error) *error = std::move(message);
        return std::nullopt;
    };
    const std::string_view all(text.data(), std::min(text.size(), kMaxPlyHeaderBytes));
    if (all.substr(0, 3) != "ply" || all.size() < 4 || (all[3] != '\n' && all[3] != '\r'))
        return fail("not a PLY file (it does not start with 'ply')");
    PlyHeader header;
    bool haveFormat = false;
    std::size_t pos = 0;
    for (std::size_t lineNo = 1;; ++lineNo) {
        const std::size_t nl = all.find('\n', pos);
        if (nl == std::string_view::npos)
            return fail(text.size() > kMaxPlyHeaderBytes ? "PLY header has no end_header within 64 KiB"
                                                         : "PLY header ends before end_header (truncated)");
        std::string line(all.substr(pos, nl - pos));
        pos = nl + 1;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::vector<std::string> w = words(line);
        const std::string where = "PLY header line " + std::to_string(lineNo) + ": ";
        if (lineNo == 1) continue;  // "ply"
        if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
        if (w[0] == "end_header") {
            if (!haveFormat) return fail("PLY header has no format line");
            header.headerBytes = pos;
            return header;
        }
        if (w[0] == "format") {
            if (w.size() != 3 || w[2] != "1.0") return fail(where + "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
            if (w[1] == "ascii") header.format = PlyFormat::Ascii;
            else if (w[1] == "binary_little_endian") header.format = PlyFormat::BinaryLittleEndian;
            else if (w[1] == "binary_big_endian") header.format = PlyFormat::BinaryBigEndian;
            else return fail(where + "unknown format '" + w[1] + "'");
            haveFormat = true;
        } else if (w[0] == "element") {
            if (w.size() != 3) return fail(where + "expected 'element NAME COUNT'");
            PlyElement e;
            e.name = w[1];
            const auto r = std::from_chars(w[2].data(), w[2].data() + w[2].size(), e.count);
            if (r.ec != std::errc() || r.ptr != w[2].data() + w[2].size())
                return fail(where + "element count '" + w[2] + "' is not a non-negative integer");
            header.elements.push_back(std::move(e));
        } else if (w[0] == "property") {
            if (header.elements.empty()) return fail(where + "property before any element");
            PlyElement& e = header.elements.back();
            if (e.properties.size() >= kMaxPlyProperties) return fail(where + "more than 1024 properties");
            PlyProperty p;
            if (w.size() == 5 && w[1] == "list") {
                const auto ct = typeFromName(w[2]);
                const auto it = typeFromName(w[3]);
                if (!ct || !it || !isIntegerType(*ct)) return fail(where + "bad list types '" + w[2] + " " + w[3] + "'");
                p.isList = true;
                p.countType = *ct;
                p.type = *it;
                p.name = w[4];
            } else if (w.size() == 3) {
                const auto t = typeFromName(w[1]);
                if (!t) return fail(where + "unknown property type '" + w[1] + "'");
                p.type = *t;
                p.name = w[2];
            } else {
                return fail(where + "expected 'property TYPE NAME' or 'property list COUNTTYPE TYPE NAME'");
            }
            e.properties.push_back(std::move(p));
        } else {
            return fail(where + "unexpected '" + w[0] + "'");
        }
    }
}

std::optional<PlyHeader> readPlyHeader(const std::string& path, std::string* error) {
    File f(std::fopen(path.c_str(), "rb"));
    if (!f) {
        if (error) *error = std::string("cannot open: ") + std::strerror(errno);
        return std::nullopt;
    }
    std::string text(kMaxPlyHeaderBytes + 1, '\0');
    text.resize(std::fread(text.data(), 1, text.size(), f.get()));
    return parsePlyHeader(text, error);
}

bool plyBodyCanHold(const PlyHeader& header, std::uint64_t bodyBytes, std::string* error) {
    std::uint64_t left = bodyBytes;
    for (const PlyElement& e : header.elements) {
        std::uint64_t least = 0;
        for (const PlyProperty& p : e.properties)
            least += header.format == PlyFormat::Ascii ? 2 : typeBytes(p.isList ? p.countType : p.type);
        if (least == 0) continue;
        if (e.count > left / least) {
            if (error)
                *error = "PLY header claims " + std::to_string(e.count) + " " + e.name + " records but the file holds only " +
                         std::to_string(bodyBytes) + " bytes after the header";
            return false;
        }
        left -= e.count * least;
    }
    return true;
}

std::optional<PlyPoints> readPlyPoints(const std::string& path, const PlyHeader& header, std::uint64_t fileBytes,
                                       const PlyPointOptions& options, const std::function<void(double)>& progress,
                                       const std::atomic<bool>* cancel, bool* cancelled, std::string* error) {
    const auto fail = [&](std::string message) -> std::optional<PlyPoints> {
        if (error) *error = std::move(message);
        return std::nullopt;
    };
    if (cancelled) *cancelled = false;
    // Edge cases first: no vertex element, no x/y/z, lists in the vertex element.
    std::size_t vertexIndex = header.elements.size();
    for (std::size_t i = 0; i < header.elements.size(); ++i)
        if (header.elements[i].name == "vertex") vertexIndex = i;
    if (vertexIndex == header.elements.size()) return fail("PLY file has no vertex element");
    const PlyElement& vertex = header.elements[vertexIndex];
    const VertexLayout layout = layoutOf(vertex);
    if (layout.x < 0 || layout.y < 0 || layout.z < 0) return fail("PLY vertex element has no x, y and z properties");
    for (const PlyProperty& p : vertex.properties)
        if (p.isList) return fail("PLY vertex property '" + p.name + "' is a list (not supported)");
    if (vertex.count == 0) return fail("no geometry (the PLY file has 0 vertices)");
    if (fileBytes < header.headerBytes) return fail("PLY file is shorter than its header");
    const std::uint64_t bodyBytes = fileBytes - header.headerBytes;
    const std::uint64_t count = vertex.count;

    // The body must be able to hold what the header claims, before anything is allocated.
    std::size_t stride = 0;
    std::vector<std::size_t> offsets;
    std::uint64_t skipBefore = 0;  // binary: bytes of the elements before the vertices
    if (header.format == PlyFormat::Ascii) {
        // Every ASCII value takes at least two bytes (a digit and a separator).
        const std::uint64_t minPerVertex = 2 * vertex.properties.size();
        if (count > bodyBytes / minPerVertex)
            return fail("PLY header claims " + std::to_string(count) + " vertices but the file holds only " +
                        std::to_string(bodyBytes) + " bytes after the header");
    } else {
        for (std::size_t i = 0; i < vertexIndex; ++i) {
            std::uint64_t s = 0;
            for (const PlyProperty& p : header.elements[i].properties) {
                if (p.isList) return fail("PLY element '" + header.elements[i].name + "' before the vertices has a list (not supported)");
                s += typeBytes(p.type);
            }
            if (s != 0 && header.elements[i].count > bodyBytes / s)
                return fail("PLY header claims more '" + header.elements[i].name + "' records than the file holds");
            skipBefore += s * header.elements[i].count;
        }
        for (const PlyProperty& p : vertex.properties) {
            offsets.push_back(stride);
            stride += typeBytes(p.type);
        }
        if (skipBefore > bodyBytes || count > (bodyBytes - skipBefore) / stride)
            return fail("PLY header claims " + std::to_string(count) + " vertices (" + std::to_string(count * stride) +
                        " bytes) but the file holds only " + std::to_string(bodyBytes - std::min(skipBefore, bodyBytes)) +
                        " bytes after the header");
    }

    if (vertex.count > options.maxPoints)
        return fail("PLY header claims " + std::to_string(vertex.count) + " vertices, over the limit of " +
                    std::to_string(options.maxPoints));

    File f(std::fopen(path.c_str(), "rb"));
    if (!f) return fail(std::string("cannot open: ") + std::strerror(errno));
    PlyPoints out;
    out.splats = layout.dc0 >= 0 && layout.dc1 >= 0 && layout.dc2 >= 0;
    out.points.positions.reserve(count);
    out.points.colours.reserve(count);
    const bool keep = out.splats && options.keepGaussians;
    if (keep) {
        SceneSplats& g = out.gaussians;
        g.shDegree = layout.shDegree;
        g.scales.reserve(count);
        g.rotations.reserve(count);
        g.opacities.reserve(count);
        g.sh.reserve(count * g.coefficients() * 3);
    }
    double opacity = 1.0;
    const auto stopped = [&] { return cancel && cancel->load(std::memory_order_relaxed); };
    const auto report = [&](std::uint64_t readBytes) {
        if (progress) progress(std::min(1.0, static_cast<double>(readBytes) / static_cast<double>(std::max<std::uint64_t>(fileBytes, 1))));
    };
    const auto finiteError = [&](std::uint64_t k) {
        return fail("vertex " + std::to_string(k) + " has a NaN or infinite position");
    };

    glm::vec3 position;
    glm::u8vec4 colour;
    // One vertex record read through `value` (index -> the property's value): kept as a point (and
    // its Gaussian), counted as dropped (below the opacity threshold), or false when its position
    // is not finite.
    const auto takeVertex = [&](const auto& value) {
        bool bad = false;
        if (makePoint(layout, vertex, value, options.splatMinOpacity, position, colour, bad, &opacity)) {
            out.points.positions.push_back(position);
            out.points.colours.push_back(colour);
            if (keep) appendGaussian(layout, value, opacity, out.gaussians);
        } else if (!bad) {
            ++out.dropped;
        }
        return !bad;
    };
    if (header.format == PlyFormat::Ascii) {
        if (std::fseek(f.get(), static_cast<long>(header.headerBytes), SEEK_SET) != 0)
            return fail("cannot seek past the PLY header");
        TokenReader tokens(f.get(), header.headerBytes);
        const auto skipValue = [&](const PlyProperty& p) -> bool {
            if (!p.isList) return !tokens.next().empty();
            double n = 0;
            if (!parseDouble(tokens.next(), n) || !(n >= 0) || n > 1e9) return false;
            for (std::uint64_t j = 0; j < static_cast<std::uint64_t>(n); ++j)
                if (tokens.next().empty()) return false;
            return true;
        };
        for (std::size_t i = 0; i < vertexIndex; ++i)
            for (std::uint64_t r = 0; r < header.elements[i].count; ++r) {
                for (const PlyProperty& p : header.elements[i].properties)
                    if (!skipValue(p)) return fail("PLY file ends (or is malformed) in element '" + header.elements[i].name + "'");
                if ((r & 0xFFFF) == 0 && stopped()) {
                    if (cancelled) *cancelled = true;
                    return std::nullopt;
                }
            }
        std::vector<double> values(vertex.properties.size());
        std::vector<bool> needed(vertex.properties.size(), false);
        for (int k : {layout.x, layout.y, layout.z, layout.red, layout.green, layout.blue, layout.alpha, layout.dc0,
                      layout.dc1, layout.dc2, layout.opacity})
            if (k >= 0) needed[k] = true;
        if (keep) {
            for (int k : layout.scale) if (k >= 0) needed[k] = true;
            for (int k : layout.rot) if (k >= 0) needed[k] = true;
            for (int k : layout.rest) needed[k] = true;
        }
        const auto value = [&](int i) { return values[i]; };
        for (std::uint64_t k = 0; k < count; ++k) {
            for (std::size_t i = 0; i < values.size(); ++i) {
                const std::string_view t = tokens.next();
                if (t.empty())
                    return fail(tokens.tooLong() ? "vertex " + std::to_string(k) + ": a value is too long"
                                                 : "PLY file ends in vertex " + std::to_string(k) + " of " + std::to_string(count) + " (truncated)");
                if (needed[i] && !parseDouble(t, values[i]))
                    return fail("vertex " + std::to_string(k) + ": '" + std::string(t) + "' is not a number");
            }
            if (!takeVertex(value)) return finiteError(k);
            if ((k & 0xFFFF) == 0xFFFF) {
                if (stopped()) {
                    if (cancelled) *cancelled = true;
                    return std::nullopt;
                }
                report(tokens.bytesRead());
            }
        }
    } else {
        if (std::fseek(f.get(), static_cast<long>(header.headerBytes + skipBefore), SEEK_SET) != 0)
            return fail("cannot seek to the PLY vertices");
        const bool swap = header.format == PlyFormat::BinaryBigEndian;
        const std::size_t perBlock = std::max<std::size_t>(1, kBlockBytes / stride);
        std::vector<unsigned char> block(perBlock * stride);
        const unsigned char* record = nullptr;
        const auto value = [&](int i) { return loadValue(record + offsets[i], vertex.properties[i].type, swap); };
        std::uint64_t done = 0;
        while (done < count) {
            if (stopped()) {
                if (cancelled) *cancelled = true;
                return std::nullopt;
            }
            const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(perBlock, count - done));
            if (std::fread(block.data(), stride, n, f.get()) != n)
                return fail("PLY file ends in the vertices (truncated while reading)");
            for (std::size_t j = 0; j < n; ++j) {
                record = block.data() + j * stride;
                if (!takeVertex(value)) return finiteError(done + j);
            }
            done += n;
            report(header.headerBytes + skipBefore + done * stride);
        }
    }
    if (out.points.positions.empty())
        return fail("no geometry (all " + std::to_string(count) + " splats are below the opacity threshold)");
    report(fileBytes);
    return out;
}

}  // namespace app

#include "campath/export/gltf_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <numbers>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include "campath/export/path_import.h"

namespace campath {
namespace {

using Code = Diagnostic::Code;
using nlohmann::json;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// Densest spacing of the samples between key times (seconds).
constexpr double kSampleStep = 1.0 / 60.0;
constexpr int kMaxJsonDepth = 64;
// Most samples added between key times (an hour at 60 per second is 216,000).
constexpr std::size_t kMaxDenseSamples = 250'000;

// The first error of a read, thrown inside the reader and returned as its diagnostic.
struct Refusal {
    Diagnostic diagnostic;
};
[[noreturn]] void refuse(Code code, const std::string& field, const std::string& message) {
    throw Refusal{Diagnostic::atField(Diagnostic::Severity::Error, code, field, message)};
}

std::uint32_t u32(std::string_view s, std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(s[at + static_cast<std::size_t>(i)]);
    return v;
}

const json& member(const json& object, const char* key, const std::string& field) {
    const auto it = object.find(key);
    if (it == object.end()) refuse(Code::Missing, field, "missing");
    return *it;
}

// object[key] as an index into `array` (size `size`).
std::size_t index(const json& object, const char* key, std::size_t size, const std::string& field) {
    const json& v = member(object, key, field);
    if (!v.is_number_integer()) refuse(Code::WrongType, field, "must be an index");
    const long long i = v.get<long long>();
    if (i < 0 || static_cast<unsigned long long>(i) >= size)
        refuse(Code::OutOfRange, field, "index " + std::to_string(i) + " out of range (" + std::to_string(size) + " entries)");
    return static_cast<std::size_t>(i);
}

std::size_t natural(const json& object, const char* key, std::size_t fallback, std::size_t max, const std::string& field) {
    const auto it = object.find(key);
    if (it == object.end()) return fallback;
    if (!it->is_number_integer() || it->get<long long>() < 0 || static_cast<unsigned long long>(it->get<long long>()) > max)
        refuse(Code::OutOfRange, field, "must be an integer in [0, " + std::to_string(max) + "]");
    return static_cast<std::size_t>(it->get<long long>());
}

const json& arrayOf(const json& root, const char* key) {
    static const json empty = json::array();
    const auto it = root.find(key);
    if (it == root.end()) return empty;
    if (!it->is_array()) refuse(Code::WrongType, key, "must be an array");
    return *it;
}

// n finite numbers of object[key] (absent: nullopt).
std::optional<std::vector<double>> numbers(const json& object, const char* key, std::size_t n, const std::string& field) {
    const auto it = object.find(key);
    if (it == object.end()) return std::nullopt;
    if (!it->is_array() || it->size() != n) refuse(Code::WrongType, field, "expected " + std::to_string(n) + " numbers");
    std::vector<double> v;
    for (const json& x : *it) {
        if (!x.is_number()) refuse(Code::WrongType, field, "expected " + std::to_string(n) + " numbers");
        v.push_back(x.get<double>());
        if (!std::isfinite(v.back())) refuse(Code::NotFinite, field, "must be finite");
    }
    return v;
}

std::string base64Decode(std::string_view in, const std::string& field) {
    auto value = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+' || c == '-') return 62;
        if (c == '/' || c == '_') return 63;
        return -1;
    };
    std::string out;
    out.reserve(in.size() / 4 * 3);
    unsigned bits = 0;
    int count = 0;
    for (const char c : in) {
        if (c == '=') break;
        const int v = value(c);
        if (v < 0) refuse(Code::Invalid, field, "not base64 data");
        bits = (bits << 6) | static_cast<unsigned>(v);
        count += 6;
        if (count >= 8) {
            count -= 8;
            out.push_back(static_cast<char>((bits >> count) & 0xFFu));
        }
    }
    return out;
}

class Reader {
public:
    Reader(std::string_view bytes, std::string baseDir) : baseDir_(std::move(baseDir)) { parse(bytes); }

    void read(const std::string& cameraName, std::vector<PoseSample>& out);

private:
    struct Sampler {
        std::vector<double> times;
        std::vector<double> values;  // `width` numbers per output element
        std::size_t width = 0;
        enum { Step, Linear, Cubic } interpolation = Linear;
    };
    struct NodeTrack {  // the animated parts of one node's TRS
        std::optional<std::size_t> translation, rotation, scale;  // into samplers_
    };

    void parse(std::string_view bytes);
    const std::string& buffer(std::size_t i);
    std::vector<double> accessor(std::size_t i, const char* type, std::size_t components);
    Sampler sampler(const json& s, const std::string& field, std::size_t width);
    static std::vector<double> evaluate(const Sampler& s, double t, bool quaternion);
    glm::dmat4 local(std::size_t node, double t) const;

    std::string baseDir_;
    json root_;
    std::string bin_;
    bool hasBin_ = false;
    std::map<std::size_t, std::string> buffers_;
    std::vector<Sampler> samplers_;
    std::map<std::size_t, NodeTrack> tracks_;
    std::optional<std::size_t> yfov_;  // the sampler of the camera's yfov
};

void Reader::parse(std::string_view bytes) {
    std::string_view text = bytes;
    if (bytes.size() >= 4 && bytes.substr(0, 4) == "glTF") {
        if (bytes.size() < 20) refuse(Code::Invalid, "", "truncated GLB header");
        if (u32(bytes, 4) != 2) refuse(Code::UnsupportedVersion, "", "GLB version " + std::to_string(u32(bytes, 4)) + " (only 2 is read)");
        const std::size_t total = u32(bytes, 8);
        if (total > bytes.size()) refuse(Code::Invalid, "", "truncated GLB: the header says " + std::to_string(total) + " bytes");
        const std::size_t jsonLength = u32(bytes, 12);
        if (u32(bytes, 16) != 0x4E4F534Au || 20 + jsonLength > total) refuse(Code::Invalid, "", "GLB without a JSON chunk");
        text = bytes.substr(20, jsonLength);
        const std::size_t binAt = 20 + jsonLength;
        if (binAt + 8 <= total && u32(bytes, binAt + 4) == 0x004E4942u) {
            const std::size_t binLength = u32(bytes, binAt);
            if (binAt + 8 + binLength > total) refuse(Code::Invalid, "", "truncated GLB BIN chunk");
            bin_.assign(bytes.substr(binAt + 8, binLength));
            hasBin_ = true;
        }
    }
    const json::parser_callback_t depth = [](int d, json::parse_event_t, json&) {
        if (d > kMaxJsonDepth) throw std::runtime_error("JSON nested deeper than 64 levels");
        return true;
    };
    try {
        root_ = json::parse(text.begin(), text.end(), depth);
    } catch (const std::exception& e) {
        refuse(Code::MalformedJson, "", std::string("not glTF: ") + e.what());
    }
    if (!root_.is_object()) refuse(Code::WrongType, "", "not glTF: the JSON is not an object");
    const auto asset = root_.find("asset");
    if (asset == root_.end() || !asset->is_object()) refuse(Code::Missing, "asset", "missing: not a glTF 2.0 file");
    const auto version = asset->find("version");
    if (version == asset->end() || !version->is_string() || version->get<std::string>().rfind("2.", 0) != 0)
        refuse(Code::UnsupportedVersion, "asset.version", "not glTF 2.x");
}

const std::string& Reader::buffer(std::size_t i) {
    if (const auto it = buffers_.find(i); it != buffers_.end()) return it->second;
    const json& buffers = arrayOf(root_, "buffers");
    const std::string field = "buffers[" + std::to_string(i) + "]";
    const json& b = buffers[i];
    if (!b.is_object()) refuse(Code::WrongType, field, "must be an object");
    const std::size_t length = natural(b, "byteLength", 0, kMaxImportFileBytes, field + ".byteLength");
    std::string data;
    const auto uri = b.find("uri");
    if (uri == b.end()) {
        if (i != 0 || !hasBin_) refuse(Code::Missing, field + ".uri", "missing (and no GLB BIN chunk)");
        data = bin_;
    } else {
        if (!uri->is_string()) refuse(Code::WrongType, field + ".uri", "must be a string");
        const std::string u = uri->get<std::string>();
        if (u.rfind("data:", 0) == 0) {
            const std::size_t comma = u.find(";base64,");
            if (comma == std::string::npos) refuse(Code::Invalid, field + ".uri", "only base64 data URIs are read");
            data = base64Decode(std::string_view(u).substr(comma + 8), field + ".uri");
        } else {
            // A relative file name, percent-decoded.
            std::string name;
            for (std::size_t k = 0; k < u.size(); ++k) {
                if (u[k] == '%' && k + 2 < u.size() && std::isxdigit(static_cast<unsigned char>(u[k + 1])) &&
                    std::isxdigit(static_cast<unsigned char>(u[k + 2]))) {
                    name.push_back(static_cast<char>(std::stoi(u.substr(k + 1, 2), nullptr, 16)));
                    k += 2;
                } else {
                    name.push_back(u[k]);
                }
            }
            if (name.find("://") != std::string::npos) refuse(Code::Invalid, field + ".uri", "only local files are read");
            Diagnostics d;
            const std::string path = (std::filesystem::path(baseDir_) / name).string();
            std::optional<std::string> bytes = readBoundedFile(path, kMaxImportFileBytes, d);
            if (!bytes) refuse(Code::FileUnreadable, field + ".uri", d.empty() ? "cannot read " + path : d.front().text());
            data = std::move(*bytes);
        }
    }
    if (data.size() < length)
        refuse(Code::Invalid, field + ".byteLength", "says " + std::to_string(length) + " bytes, the data has " + std::to_string(data.size()));
    return buffers_.emplace(i, std::move(data)).first->second;
}

std::vector<double> Reader::accessor(std::size_t i, const char* type, std::size_t components) {
    const json& accessors = arrayOf(root_, "accessors");
    const std::string field = "accessors[" + std::to_string(i) + "]";
    const json& a = accessors[i];
    if (!a.is_object()) refuse(Code::WrongType, field, "must be an object");
    if (a.contains("sparse")) refuse(Code::Invalid, field + ".sparse", "sparse accessors are not imported");
    const json& ct = member(a, "componentType", field + ".componentType");
    if (!ct.is_number_integer() || ct.get<long long>() != 5126) refuse(Code::Invalid, field + ".componentType", "only FLOAT (5126) is imported");
    const json& t = member(a, "type", field + ".type");
    if (!t.is_string() || t.get<std::string>() != type) refuse(Code::Invalid, field + ".type", std::string("must be ") + type);
    const std::size_t count = natural(a, "count", 0, 3 * kMaxImportSamples, field + ".count");
    if (count == 0) refuse(Code::OutOfRange, field + ".count", "must be >= 1");
    const std::size_t viewIndex = index(a, "bufferView", arrayOf(root_, "bufferViews").size(), field + ".bufferView");
    const json& v = root_["bufferViews"][viewIndex];
    const std::string vfield = "bufferViews[" + std::to_string(viewIndex) + "]";
    if (!v.is_object()) refuse(Code::WrongType, vfield, "must be an object");
    const std::size_t bufferIndex = index(v, "buffer", arrayOf(root_, "buffers").size(), vfield + ".buffer");
    const std::size_t viewOffset = natural(v, "byteOffset", 0, kMaxImportFileBytes, vfield + ".byteOffset");
    const std::size_t viewLength = natural(v, "byteLength", 0, kMaxImportFileBytes, vfield + ".byteLength");
    const std::size_t element = 4 * components;
    const std::size_t stride = natural(v, "byteStride", element, 252, vfield + ".byteStride");
    if (stride < element || stride % 4 != 0) refuse(Code::Invalid, vfield + ".byteStride", "smaller than an element or not a multiple of 4");
    const std::size_t offset = natural(a, "byteOffset", 0, kMaxImportFileBytes, field + ".byteOffset");
    if (offset % 4 != 0) refuse(Code::Invalid, field + ".byteOffset", "not a multiple of 4");
    if (offset + stride * (count - 1) + element > viewLength)
        refuse(Code::OutOfRange, field + ".count", std::to_string(count) + " elements do not fit in " + vfield);
    const std::string& data = buffer(bufferIndex);
    if (viewOffset + viewLength > data.size())
        refuse(Code::OutOfRange, vfield + ".byteLength", "runs past the end of buffers[" + std::to_string(bufferIndex) + "]");
    std::vector<double> out;
    out.reserve(count * components);
    for (std::size_t k = 0; k < count; ++k)
        for (std::size_t c = 0; c < components; ++c) {
            float f;
            std::memcpy(&f, data.data() + viewOffset + offset + k * stride + 4 * c, 4);
            if (!std::isfinite(f)) refuse(Code::NotFinite, field, "element " + std::to_string(k) + " is not finite");
            out.push_back(f);
        }
    return out;
}

Reader::Sampler Reader::sampler(const json& s, const std::string& field, std::size_t width) {
    if (!s.is_object()) refuse(Code::WrongType, field, "must be an object");
    Sampler out;
    out.width = width;
    if (const auto it = s.find("interpolation"); it != s.end()) {
        const std::string name = it->is_string() ? it->get<std::string>() : "";
        if (name == "STEP") out.interpolation = Sampler::Step;
        else if (name == "LINEAR") out.interpolation = Sampler::Linear;
        else if (name == "CUBICSPLINE") out.interpolation = Sampler::Cubic;
        else refuse(Code::UnknownValue, field + ".interpolation", "must be STEP, LINEAR or CUBICSPLINE");
    }
    const std::size_t accessors = arrayOf(root_, "accessors").size();
    out.times = accessor(index(s, "input", accessors, field + ".input"), "SCALAR", 1);
    for (std::size_t k = 1; k < out.times.size(); ++k)
        if (!(out.times[k] > out.times[k - 1])) refuse(Code::OutOfRange, field + ".input", "key times must increase");
    const char* type = width == 1 ? "SCALAR" : width == 3 ? "VEC3" : "VEC4";
    out.values = accessor(index(s, "output", accessors, field + ".output"), type, width);
    const std::size_t per = out.interpolation == Sampler::Cubic ? 3 : 1;
    if (out.values.size() != out.times.size() * per * width)
        refuse(Code::Invalid, field + ".output", "has " + std::to_string(out.values.size() / width) + " values for " +
                                                     std::to_string(out.times.size()) + " key times");
    return out;
}

std::vector<double> Reader::evaluate(const Sampler& s, double t, bool quaternion) {
    const std::size_t w = s.width, n = s.times.size();
    const std::size_t per = s.interpolation == Sampler::Cubic ? 3 : 1;
    const auto value = [&](std::size_t k) { return &s.values[(k * per + (per == 3 ? 1 : 0)) * w]; };
    std::vector<double> out(w);
    if (t <= s.times.front() || n == 1) {
        std::copy_n(value(0), w, out.begin());
        return out;
    }
    if (t >= s.times.back()) {
        std::copy_n(value(n - 1), w, out.begin());
        return out;
    }
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(s.times.begin(), s.times.end(), t) - s.times.begin()) - 1;
    const double td = s.times[k + 1] - s.times[k], u = (t - s.times[k]) / td;
    const double* a = value(k);
    const double* b = value(k + 1);
    if (s.interpolation == Sampler::Step) {
        std::copy_n(a, w, out.begin());
    } else if (s.interpolation == Sampler::Linear) {
        if (quaternion) {
            const glm::dquat q0(a[3], a[0], a[1], a[2]), q1(b[3], b[0], b[1], b[2]);
            const glm::dquat q = glm::slerp(q0, q1, u);
            out = {q.x, q.y, q.z, q.w};
        } else {
            for (std::size_t c = 0; c < w; ++c) out[c] = a[c] + (b[c] - a[c]) * u;
        }
    } else {
        const double* outTangent = &s.values[(k * 3 + 2) * w];
        const double* inTangent = &s.values[((k + 1) * 3) * w];
        const double u2 = u * u, u3 = u2 * u;
        for (std::size_t c = 0; c < w; ++c)
            out[c] = (2 * u3 - 3 * u2 + 1) * a[c] + (u3 - 2 * u2 + u) * td * outTangent[c] + (-2 * u3 + 3 * u2) * b[c] +
                     (u3 - u2) * td * inTangent[c];
    }
    if (quaternion) {
        const double len = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
        if (!(len > 0.0)) refuse(Code::Invalid, "animations", "a rotation quaternion is zero");
        for (double& c : out) c /= len;
    }
    return out;
}

glm::dmat4 Reader::local(std::size_t node, double t) const {
    const json& n = root_.at("nodes").at(node);
    const std::string field = "nodes[" + std::to_string(node) + "]";
    const auto track = tracks_.find(node);
    const bool animated = track != tracks_.end();
    if (const auto m = numbers(n, "matrix", 16, field + ".matrix")) {
        if (animated) refuse(Code::Invalid, field + ".matrix", "a node with a matrix must not be animated");
        glm::dmat4 out;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) out[c][r] = (*m)[static_cast<std::size_t>(4 * c + r)];  // column-major
        return out;
    }
    std::vector<double> tr = numbers(n, "translation", 3, field + ".translation").value_or(std::vector<double>{0, 0, 0});
    std::vector<double> ro = numbers(n, "rotation", 4, field + ".rotation").value_or(std::vector<double>{0, 0, 0, 1});
    std::vector<double> sc = numbers(n, "scale", 3, field + ".scale").value_or(std::vector<double>{1, 1, 1});
    if (animated) {
        if (track->second.translation) tr = evaluate(samplers_[*track->second.translation], t, false);
        if (track->second.rotation) ro = evaluate(samplers_[*track->second.rotation], t, true);
        if (track->second.scale) sc = evaluate(samplers_[*track->second.scale], t, false);
    }
    const double qlen = std::sqrt(ro[0] * ro[0] + ro[1] * ro[1] + ro[2] * ro[2] + ro[3] * ro[3]);
    if (!(std::abs(qlen - 1.0) < 1e-3)) refuse(Code::Invalid, field + ".rotation", "not a unit quaternion");
    const glm::dquat q(ro[3] / qlen, ro[0] / qlen, ro[1] / qlen, ro[2] / qlen);
    glm::dmat4 m = glm::mat4_cast(q);
    for (int c = 0; c < 3; ++c) m[c] *= sc[static_cast<std::size_t>(c)];
    m[3] = glm::dvec4(tr[0], tr[1], tr[2], 1.0);
    return m;
}

void Reader::read(const std::string& cameraName, std::vector<PoseSample>& out) {
    const json& nodes = arrayOf(root_, "nodes");
    const json& cameras = arrayOf(root_, "cameras");
    const json& animations = arrayOf(root_, "animations");
    if (nodes.size() > kMaxImportSamples) refuse(Code::TooMany, "nodes", "too many nodes");
    // Parents from the children lists.
    std::vector<std::optional<std::size_t>> parent(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const std::string field = "nodes[" + std::to_string(i) + "]";
        if (!nodes[i].is_object()) refuse(Code::WrongType, field, "must be an object");
        const auto children = nodes[i].find("children");
        if (children == nodes[i].end()) continue;
        if (!children->is_array()) refuse(Code::WrongType, field + ".children", "must be an array");
        for (std::size_t k = 0; k < children->size(); ++k) {
            const json& c = (*children)[k];
            const std::string cf = field + ".children[" + std::to_string(k) + "]";
            if (!c.is_number_integer() || c.get<long long>() < 0 || static_cast<std::size_t>(c.get<long long>()) >= nodes.size())
                refuse(Code::OutOfRange, cf, "not a node index");
            const std::size_t child = static_cast<std::size_t>(c.get<long long>());
            if (parent[child] || child == i) refuse(Code::Invalid, cf, "node " + std::to_string(child) + " has two parents");
            parent[child] = i;
        }
    }
    // The chain from the root to node i (throws on a cycle).
    const auto chain = [&](std::size_t i) {
        std::vector<std::size_t> c{i};
        while (parent[c.back()]) {
            c.push_back(*parent[c.back()]);
            if (c.size() > nodes.size()) refuse(Code::Invalid, "nodes", "the node hierarchy has a cycle");
        }
        std::reverse(c.begin(), c.end());
        return c;
    };
    const auto cameraOf = [&](std::size_t i) -> std::optional<std::size_t> {
        if (!nodes[i].contains("camera")) return std::nullopt;
        return index(nodes[i], "camera", cameras.size(), "nodes[" + std::to_string(i) + "].camera");
    };
    const auto nameOf = [](const json& j) { return j.is_object() && j.contains("name") && j["name"].is_string() ? j["name"].get<std::string>() : ""; };
    // Which nodes and cameras animation a touches.
    const auto touches = [&](std::size_t a, std::size_t node) {
        const json& anim = animations[a];
        if (!anim.is_object() || !anim.contains("channels") || !anim["channels"].is_array()) return false;
        const std::vector<std::size_t> c = chain(node);
        const std::optional<std::size_t> cam = cameraOf(node);
        for (const json& ch : anim["channels"]) {
            if (!ch.is_object() || !ch.contains("target") || !ch["target"].is_object()) continue;
            const json& t = ch["target"];
            if (t.contains("node") && t["node"].is_number_integer() && t["node"].get<long long>() >= 0 &&
                std::find(c.begin(), c.end(), static_cast<std::size_t>(t["node"].get<long long>())) != c.end())
                return true;
            const auto ext = t.find("extensions");
            if (cam && ext != t.end() && ext->is_object() && ext->contains("KHR_animation_pointer")) {
                const json& p = (*ext)["KHR_animation_pointer"];
                if (p.is_object() && p.value("pointer", "") == "/cameras/" + std::to_string(*cam) + "/perspective/yfov") return true;
            }
        }
        return false;
    };

    std::optional<std::size_t> camera, animation;
    bool anyCamera = false;
    for (std::size_t i = 0; i < nodes.size() && !camera; ++i) {
        const std::optional<std::size_t> cam = cameraOf(i);
        if (!cam) continue;
        anyCamera = true;
        if (!cameraName.empty() && nameOf(nodes[i]) != cameraName && nameOf(cameras[*cam]) != cameraName) continue;
        for (std::size_t a = 0; a < animations.size() && !animation; ++a)
            if (touches(a, i)) animation = a;
        if (animation || !cameraName.empty()) camera = i;
    }
    if (!anyCamera) refuse(Code::Missing, "cameras", "no node has a camera");
    if (!camera) {
        if (!cameraName.empty()) refuse(Code::Missing, "nodes", "no camera node named '" + cameraName + "'");
        refuse(Code::Missing, "animations", "no animation moves a camera");
    }
    const std::string cfield = "nodes[" + std::to_string(*camera) + "]";
    if (!animation) refuse(Code::Missing, "animations", "no animation moves the camera " + cfield);
    const std::size_t camIndex = *cameraOf(*camera);
    const json& cam = cameras[camIndex];
    const std::string camField = "cameras[" + std::to_string(camIndex) + "]";
    if (!cam.is_object() || cam.value("type", "") != "perspective")
        refuse(Code::Invalid, camField + ".type", "only perspective cameras are imported");
    const json& perspective = member(cam, "perspective", camField + ".perspective");
    if (!perspective.is_object()) refuse(Code::WrongType, camField + ".perspective", "must be an object");
    const json& yfovJson = member(perspective, "yfov", camField + ".perspective.yfov");
    if (!yfovJson.is_number() || !(yfovJson.get<double>() > 0.0 && yfovJson.get<double>() < std::numbers::pi))
        refuse(Code::OutOfRange, camField + ".perspective.yfov", "must be in (0, pi) radians");
    const double staticYfov = yfovJson.get<double>();

    // The channels of the animation on the chain and the yfov.
    const std::vector<std::size_t> path = chain(*camera);
    const json& anim = animations[*animation];
    const std::string afield = "animations[" + std::to_string(*animation) + "]";
    const json& channels = member(anim, "channels", afield + ".channels");
    const json& samplers = member(anim, "samplers", afield + ".samplers");
    if (!channels.is_array() || !samplers.is_array()) refuse(Code::WrongType, afield, "channels and samplers must be arrays");
    std::vector<double> keyTimes;
    for (std::size_t k = 0; k < channels.size(); ++k) {
        const std::string field = afield + ".channels[" + std::to_string(k) + "]";
        const json& ch = channels[k];
        if (!ch.is_object()) refuse(Code::WrongType, field, "must be an object");
        const json& target = member(ch, "target", field + ".target");
        if (!target.is_object()) refuse(Code::WrongType, field + ".target", "must be an object");
        const std::string what = target.value("path", "");
        std::optional<std::size_t> node;
        if (what == "pointer") {
            const auto ext = target.find("extensions");
            if (ext == target.end() || !ext->is_object() || !ext->contains("KHR_animation_pointer")) continue;
            const json& p = (*ext)["KHR_animation_pointer"];
            if (!p.is_object() || p.value("pointer", "") != "/cameras/" + std::to_string(camIndex) + "/perspective/yfov") continue;
        } else {
            if (!target.contains("node") || (target["node"].is_number_integer() && target["node"].get<long long>() < 0)) continue;
            node = index(target, "node", nodes.size(), field + ".target.node");
            if (std::find(path.begin(), path.end(), *node) == path.end()) continue;
            if (what != "translation" && what != "rotation" && what != "scale") continue;  // weights
        }
        const std::size_t s = index(ch, "sampler", samplers.size(), field + ".sampler");
        const std::size_t width = what == "rotation" ? 4 : what == "pointer" ? 1 : 3;
        samplers_.push_back(sampler(samplers[s], afield + ".samplers[" + std::to_string(s) + "]", width));
        const std::size_t at = samplers_.size() - 1;
        if (what == "pointer") yfov_ = at;
        else if (what == "translation") tracks_[*node].translation = at;
        else if (what == "rotation") tracks_[*node].rotation = at;
        else tracks_[*node].scale = at;
        keyTimes.insert(keyTimes.end(), samplers_.back().times.begin(), samplers_.back().times.end());
        if (keyTimes.size() > kMaxImportSamples)
            refuse(Code::TooMany, field, "more than " + std::to_string(kMaxImportSamples) + " key times");
    }
    if (keyTimes.empty()) refuse(Code::Missing, afield, "no channel moves the camera " + cfield);
    std::sort(keyTimes.begin(), keyTimes.end());
    keyTimes.erase(std::unique(keyTimes.begin(), keyTimes.end()), keyTimes.end());
    // Dense times: every key time, and between two at least every kSampleStep while the total
    // allows (at most kMaxDenseSamples added: a long animation is sampled more sparsely).
    std::vector<double> times;
    const double span = keyTimes.back() - keyTimes.front();
    if (!(span <= kMaxDuration)) refuse(Code::OutOfRange, afield, "the animation lasts more than 1e12 s");
    const std::size_t budget = std::min(kMaxImportSamples - keyTimes.size(), kMaxDenseSamples);
    const double extra = span > 0.0 ? span / kSampleStep : 0.0;
    const double step = extra <= static_cast<double>(budget) ? kSampleStep : span / static_cast<double>(std::max<std::size_t>(budget, 1));
    for (std::size_t k = 0; k < keyTimes.size(); ++k) {
        times.push_back(keyTimes[k]);
        if (k + 1 == keyTimes.size()) break;
        const double gap = keyTimes[k + 1] - keyTimes[k];
        const std::size_t inner = gap > step ? static_cast<std::size_t>(std::ceil(gap / step)) - 1 : 0;
        for (std::size_t j = 1; j <= inner && times.size() < kMaxImportSamples - 1; ++j)
            times.push_back(keyTimes[k] + gap * static_cast<double>(j) / static_cast<double>(inner + 1));
    }

    out.clear();
    out.reserve(times.size());
    for (const double t : times) {
        glm::dmat4 world(1.0);
        for (const std::size_t n : path) world = world * local(n, t);
        const glm::dvec3 x(world[0]), y(world[1]), z(world[2]);
        const double sx = glm::length(x), sy = glm::length(y), sz = glm::length(z);
        if (!(sx > 1e-12 && sy > 1e-12 && sz > 1e-12))
            refuse(Code::Invalid, cfield, "the camera's world transform is singular (scale 0)");
        const glm::dvec3 xn = x / sx, yn = y / sy, zn = z / sz;
        if (std::abs(glm::dot(xn, yn)) > 1e-4 || std::abs(glm::dot(xn, zn)) > 1e-4 || std::abs(glm::dot(yn, zn)) > 1e-4 ||
            glm::dot(glm::cross(xn, yn), zn) < 0.0)
            refuse(Code::Invalid, cfield, "the camera's world transform is not a rotation (shear or mirror) at t = " + std::to_string(t));
        PoseSample p;
        p.time = t;
        p.position = glm::dvec3(world[3]);
        p.forward = -zn;
        p.up = glm::normalize(yn - glm::dot(yn, p.forward) * p.forward);
        const double yfov = yfov_ ? evaluate(samplers_[*yfov_], t, false)[0] : staticYfov;
        p.fov = yfov * kRadToDeg;
        out.push_back(p);
    }
}

}  // namespace

Diagnostics readGltfCameraAnimation(std::string_view bytes, const std::string& baseDir, const std::string& camera,
                                    std::vector<PoseSample>& out) {
    out.clear();
    try {
        Reader reader(bytes, baseDir);
        reader.read(camera, out);
    } catch (const Refusal& r) {
        out.clear();
        return {r.diagnostic};
    } catch (const nlohmann::json::exception& e) {
        out.clear();
        return {Diagnostic::atField(Diagnostic::Severity::Error, Code::WrongType, "", std::string("unexpected glTF content: ") + e.what())};
    }
    return {};
}

}  // namespace campath

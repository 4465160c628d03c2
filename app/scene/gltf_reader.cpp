#include "scene/gltf_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <new>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "scene/texture_image.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A reason the file cannot be read; caught at the top and returned as the error.
struct GltfError {
    std::string message;
};

struct Cancelled {};

[[noreturn]] void fail(std::string message) { throw GltfError{std::move(message)}; }

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// Typed access to the JSON: a wrong type is an error naming the place.
const json& member(const json& j, const char* key, const std::string& where) {
    if (!j.is_object() || !j.contains(key)) fail(where + " has no '" + key + "'");
    return j[key];
}

std::uint64_t asIndex(const json& v, const std::string& where) {
    if (!v.is_number_integer() || v.get<std::int64_t>() < 0) fail(where + " must be a non-negative integer");
    return v.get<std::uint64_t>();
}

std::uint64_t indexOr(const json& j, const char* key, std::uint64_t fallback, const std::string& where) {
    if (!j.is_object() || !j.contains(key)) return fallback;
    return asIndex(j[key], where + "." + key);
}

const json& arrayItem(const json& root, const char* name, std::uint64_t i, const std::string& from) {
    if (!root.contains(name) || !root[name].is_array() || i >= root[name].size())
        fail(from + " names " + name + "[" + std::to_string(i) + "], which does not exist");
    return root[name][i];
}

double numberOr(const json& j, std::size_t i, double fallback) {
    if (!j.is_array() || i >= j.size() || !j[i].is_number()) return fallback;
    return j[i].get<double>();
}

std::string percentDecode(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
            out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += s[i];
        }
    }
    return out;
}

// Decodes the base64 payload of a data: URI; false when it is not base64.
bool decodeDataUri(const std::string& uri, std::vector<unsigned char>& out) {
    const std::size_t comma = uri.find(',');
    if (comma == std::string::npos || uri.find(";base64") == std::string::npos || uri.find(";base64") > comma) return false;
    out.clear();
    out.reserve((uri.size() - comma) / 4 * 3);
    unsigned value = 0;
    int bits = 0;
    for (std::size_t i = comma + 1; i < uri.size(); ++i) {
        const char c = uri[i];
        int d;
        if (c >= 'A' && c <= 'Z') d = c - 'A';
        else if (c >= 'a' && c <= 'z') d = c - 'a' + 26;
        else if (c >= '0' && c <= '9') d = c - '0' + 52;
        else if (c == '+' || c == '-') d = 62;
        else if (c == '/' || c == '_') d = 63;
        else if (c == '=') break;
        else return false;
        value = (value << 6) | static_cast<unsigned>(d);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<unsigned char>((value >> bits) & 0xFF));
        }
    }
    return true;
}

std::size_t componentBytes(int componentType) {
    switch (componentType) {
        case 5120: case 5121: return 1;
        case 5122: case 5123: return 2;
        case 5125: case 5126: return 4;
        default: return 0;
    }
}

int typeComponents(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4") return 4;
    if (type == "MAT2") return 4;
    if (type == "MAT3") return 9;
    if (type == "MAT4") return 16;
    return 0;
}

// A checked view of one accessor's elements inside its buffer.
struct Accessor {
    const unsigned char* base = nullptr;
    std::size_t stride = 0;
    std::size_t count = 0;
    int components = 0;
    int componentType = 5126;
    bool normalized = false;

    // Component c of element i as a double (normalized integers mapped to [0, 1] or [-1, 1]).
    double get(std::size_t i, int c) const {
        const unsigned char* p = base + i * stride + static_cast<std::size_t>(c) * componentBytes(componentType);
        switch (componentType) {
            case 5120: { std::int8_t v; std::memcpy(&v, p, 1); return normalized ? std::max(v / 127.0, -1.0) : v; }
            case 5121: return normalized ? p[0] / 255.0 : p[0];
            case 5122: { std::int16_t v; std::memcpy(&v, p, 2); return normalized ? std::max(v / 32767.0, -1.0) : v; }
            case 5123: { std::uint16_t v; std::memcpy(&v, p, 2); return normalized ? v / 65535.0 : v; }
            case 5125: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
            default: { float v; std::memcpy(&v, p, 4); return v; }
        }
    }
    std::uint32_t index(std::size_t i) const {
        const unsigned char* p = base + i * stride;
        if (componentType == 5121) return p[0];
        if (componentType == 5123) { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
    }
    glm::vec3 vec3(std::size_t i) const {
        if (componentType == 5126) {
            float v[3];
            std::memcpy(v, base + i * stride, 12);
            return {v[0], v[1], v[2]};
        }
        return {static_cast<float>(get(i, 0)), static_cast<float>(get(i, 1)), static_cast<float>(get(i, 2))};
    }
};

class GltfFile {
public:
    GltfFile(const std::string& path, const SceneLoadOptions& options, const SceneProgress& progress,
             const std::atomic<bool>* cancel, std::vector<std::string>* warnings)
        : path_(path), dir_(fs::path(path).parent_path()), options_(options), progress_(progress), cancel_(cancel),
          warnings_(warnings) {}

    void open() {
        std::error_code ec;
        const std::uint64_t size = fs::file_size(path_, ec);
        if (ec) fail("cannot read its size: " + ec.message());
        File f(std::fopen(path_.c_str(), "rb"));
        if (!f) fail(std::string("cannot open: ") + std::strerror(errno));
        unsigned char head[12] = {};
        const std::size_t got = std::fread(head, 1, 12, f.get());
        if (got >= 4 && std::memcmp(head, "glTF", 4) == 0) {
            openGlb(f.get(), head, got, size);
        } else {
            if (size > kMaxGltfJsonBytes) fail("glTF JSON of " + std::to_string(size) + " bytes is over the limit of 64 MiB");
            std::string text(static_cast<std::size_t>(size), '\0');
            std::rewind(f.get());
            if (std::fread(text.data(), 1, text.size(), f.get()) != text.size()) fail("cannot read the file");
            parseJson(text);
        }
        loadBuffers();
    }

    SceneModel build(const glm::dmat4& placement) {
        SceneModel model;
        const json& scenes = root_.contains("scenes") ? root_["scenes"] : json();
        std::vector<std::uint64_t> roots;
        if (scenes.is_array() && !scenes.empty()) {
            const std::uint64_t s = indexOr(root_, "scene", 0, "the document");
            const json& scene = arrayItem(root_, "scenes", s, "'scene'");
            if (scene.contains("nodes"))
                for (const json& n : scene["nodes"]) roots.push_back(asIndex(n, "scenes[" + std::to_string(s) + "].nodes[]"));
        } else if (root_.contains("nodes") && root_["nodes"].is_array()) {
            // No scene: every node that is no one's child is a root.
            std::vector<bool> child(root_["nodes"].size(), false);
            for (const json& n : root_["nodes"])
                if (n.contains("children"))
                    for (const json& c : n["children"])
                        if (c.is_number_unsigned() && c.get<std::uint64_t>() < child.size()) child[c.get<std::size_t>()] = true;
            for (std::size_t i = 0; i < child.size(); ++i)
                if (!child[i]) roots.push_back(i);
        }
        // The node tree walked without recursion; a cycle (or a DAG blown up) is cut by a visit budget.
        struct Use { std::uint64_t mesh; glm::dmat4 transform; };
        std::vector<Use> uses;
        std::vector<std::pair<std::uint64_t, glm::dmat4>> stack;
        for (std::uint64_t r : roots) stack.push_back({r, placement});
        std::size_t visits = 0;
        const std::size_t nodeCount = root_.contains("nodes") && root_["nodes"].is_array() ? root_["nodes"].size() : 0;
        while (!stack.empty()) {
            auto [n, parent] = stack.back();
            stack.pop_back();
            if (++visits > std::max<std::size_t>(1'000'000, 4 * nodeCount)) fail("the node hierarchy has a cycle");
            const std::string where = "nodes[" + std::to_string(n) + "]";
            const json& node = arrayItem(root_, "nodes", n, "a scene or node");
            const glm::dmat4 global = parent * localTransform(node, where);
            if (node.contains("mesh")) uses.push_back({asIndex(node["mesh"], where + ".mesh"), global});
            if (node.contains("children"))
                for (const json& c : node["children"]) stack.push_back({asIndex(c, where + ".children[]"), global});
        }
        // Budgets before any geometry is allocated.
        std::size_t triangles = 0;
        for (const Use& u : uses) {
            const json& mesh = arrayItem(root_, "meshes", u.mesh, "a node");
            const json& prims = member(mesh, "primitives", "meshes[" + std::to_string(u.mesh) + "]");
            if (!prims.is_array()) fail("meshes[" + std::to_string(u.mesh) + "].primitives is not an array");
            for (const json& prim : prims) {
                const std::uint64_t mode = indexOr(prim, "mode", 4, "a primitive");
                const std::uint64_t n = prim.contains("indices") ? accessorCount(asIndex(prim["indices"], "indices"))
                                                                 : accessorCount(asIndex(member(member(prim, "attributes", "a primitive"), "POSITION", "attributes"), "POSITION"));
                triangles += mode == 4 ? n / 3 : (mode == 5 || mode == 6) ? (n >= 3 ? n - 2 : 0) : 0;
                if (triangles > options_.maxTriangles)
                    fail("over " + std::to_string(options_.maxTriangles) + " triangles (the triangle budget)");
            }
        }
        bool warnedLines = false;
        for (std::size_t u = 0; u < uses.size(); ++u) {
            checkCancel();
            const json& mesh = root_["meshes"][uses[u].mesh];
            const json& prims = mesh["primitives"];
            for (std::size_t p = 0; p < prims.size(); ++p) {
                const std::string where = "meshes[" + std::to_string(uses[u].mesh) + "].primitives[" + std::to_string(p) + "]";
                const std::uint64_t mode = indexOr(prims[p], "mode", 4, where);
                if (mode == 4 || mode == 5 || mode == 6) {
                    SceneMesh m = triangles_(prims[p], mode, uses[u].transform, where, model);
                    if (mesh.contains("name") && mesh["name"].is_string()) m.name = mesh["name"].get<std::string>();
                    if (!m.indices.empty()) model.meshes.push_back(std::move(m));
                } else if (mode == 0) {
                    points_(prims[p], uses[u].transform, where, model);
                } else if (mode <= 3) {
                    if (!warnedLines && warnings_) warnings_->push_back("lines are left out (only triangles and points are drawn)");
                    warnedLines = true;
                } else {
                    fail(where + ": mode " + std::to_string(mode) + " is not a glTF primitive mode");
                }
            }
            report(0.5 + 0.5 * static_cast<double>(u + 1) / static_cast<double>(uses.size()));
        }
        if (model.emptyGeometry()) fail("no geometry (no triangles or points)");
        return model;
    }

private:
    void checkCancel() const {
        if (cancel_ && cancel_->load(std::memory_order_relaxed)) throw Cancelled{};
    }
    void report(double f) const {
        if (progress_) progress_(std::min(1.0, f));
    }

    void openGlb(std::FILE* f, const unsigned char* head, std::size_t got, std::uint64_t size) {
        if (got < 12) fail("truncated glb (shorter than its 12-byte header)");
        std::uint32_t version, length;
        std::memcpy(&version, head + 4, 4);
        std::memcpy(&length, head + 8, 4);
        if (version != 2) fail("glb version " + std::to_string(version) + " (only glTF 2.0 is read)");
        if (length > size) fail("truncated glb: its header says " + std::to_string(length) + " bytes, the file has " + std::to_string(size));
        std::uint64_t pos = 12;
        bool haveJson = false;
        while (pos + 8 <= length) {
            unsigned char ch[8];
            if (std::fread(ch, 1, 8, f) != 8) fail("truncated glb chunk header");
            std::uint32_t chunkLength, chunkType;
            std::memcpy(&chunkLength, ch, 4);
            std::memcpy(&chunkType, ch + 4, 4);
            pos += 8;
            if (chunkLength > length - pos) fail("truncated glb: a chunk of " + std::to_string(chunkLength) + " bytes runs past the end");
            if (!haveJson) {
                if (chunkType != 0x4E4F534A) fail("glb does not start with a JSON chunk");
                if (chunkLength > kMaxGltfJsonBytes) fail("glb JSON chunk over the limit of 64 MiB");
                std::string text(chunkLength, '\0');
                if (std::fread(text.data(), 1, text.size(), f) != text.size()) fail("truncated glb JSON chunk");
                parseJson(text);
                haveJson = true;
            } else if (chunkType == 0x004E4942 && !haveBin_) {
                bin_.resize(chunkLength);
                // In blocks, so that a big file can be cancelled and shows progress.
                constexpr std::size_t kBlock = 16u << 20;
                for (std::size_t done = 0; done < bin_.size();) {
                    checkCancel();
                    const std::size_t n = std::min(kBlock, bin_.size() - done);
                    if (std::fread(bin_.data() + done, 1, n, f) != n) fail("truncated glb binary chunk");
                    done += n;
                    report(0.5 * static_cast<double>(done) / static_cast<double>(bin_.size()));
                }
                haveBin_ = true;
            } else if (std::fseek(f, static_cast<long>(chunkLength), SEEK_CUR) != 0) {
                fail("cannot skip a glb chunk");
            }
            pos += chunkLength;
        }
        if (!haveJson) fail("glb has no JSON chunk");
    }

    void parseJson(const std::string& text) {
        root_ = json::parse(text, nullptr, false);
        if (root_.is_discarded()) fail("malformed glTF JSON");
        if (!root_.is_object()) fail("glTF JSON is not an object");
        const json& asset = member(root_, "asset", "the glTF");
        const json& version = member(asset, "version", "asset");
        if (!version.is_string() || version.get<std::string>().rfind("2.", 0) != 0)
            fail("glTF version " + version.dump() + " (only 2.x is read)");
        if (root_.contains("extensionsRequired"))
            for (const json& e : root_["extensionsRequired"])
                if (e.is_string() && e != "KHR_materials_emissive_strength" && e != "KHR_texture_transform")
                    fail("needs extension " + e.get<std::string>() + ", which this reader does not support");
    }

    void loadBuffers() {
        if (!root_.contains("buffers")) return;
        const json& buffers = root_["buffers"];
        if (!buffers.is_array()) fail("'buffers' is not an array");
        buffers_.resize(buffers.size());
        for (std::size_t i = 0; i < buffers.size(); ++i) {
            const std::string where = "buffers[" + std::to_string(i) + "]";
            const std::uint64_t length = asIndex(member(buffers[i], "byteLength", where), where + ".byteLength");
            std::vector<unsigned char>& data = buffers_[i];
            if (!buffers[i].contains("uri")) {
                if (i != 0 || !haveBin_) fail(where + " has no uri and there is no glb binary chunk");
                data = std::move(bin_);
            } else {
                const std::string uri = buffers[i]["uri"].is_string() ? buffers[i]["uri"].get<std::string>() : "";
                if (uri.rfind("data:", 0) == 0) {
                    if (!decodeDataUri(uri, data)) fail(where + ": the data: URI is not base64");
                } else {
                    const fs::path file = dir_ / percentDecode(uri);
                    std::error_code ec;
                    if (!fs::is_regular_file(file, ec)) fail(where + ": '" + uri + "' not found");
                    const std::uint64_t size = fs::file_size(file, ec);
                    if (ec || size > options_.maxFileBytes) fail(where + ": '" + uri + "' cannot be read or is too large");
                    if (size < length) fail(where + ": '" + uri + "' is " + std::to_string(size) + " bytes, shorter than its byteLength " + std::to_string(length));
                    File f(std::fopen(file.c_str(), "rb"));
                    if (!f) fail(where + ": cannot open '" + uri + "'");
                    data.resize(static_cast<std::size_t>(length));
                    if (std::fread(data.data(), 1, data.size(), f.get()) != data.size()) fail(where + ": cannot read '" + uri + "'");
                }
            }
            if (data.size() < length)
                fail(where + " is " + std::to_string(data.size()) + " bytes, shorter than its byteLength " + std::to_string(length));
        }
    }

    // A bufferView's bytes, checked against its buffer.
    const unsigned char* view(std::uint64_t v, std::uint64_t& length, std::uint64_t& stride, const std::string& from) {
        const json& bv = arrayItem(root_, "bufferViews", v, from);
        const std::string where = "bufferViews[" + std::to_string(v) + "]";
        const std::uint64_t b = asIndex(member(bv, "buffer", where), where + ".buffer");
        if (b >= buffers_.size()) fail(where + " names buffers[" + std::to_string(b) + "], which does not exist");
        const std::uint64_t offset = indexOr(bv, "byteOffset", 0, where);
        length = asIndex(member(bv, "byteLength", where), where + ".byteLength");
        stride = indexOr(bv, "byteStride", 0, where);
        if (offset > buffers_[b].size() || length > buffers_[b].size() - offset) fail(where + " runs past the end of its buffer");
        return buffers_[b].data() + offset;
    }

    std::uint64_t accessorCount(std::uint64_t a) {
        return asIndex(member(arrayItem(root_, "accessors", a, "a primitive"), "count", "accessors[" + std::to_string(a) + "]"), "count");
    }

    Accessor accessor(std::uint64_t a) {
        const std::string where = "accessors[" + std::to_string(a) + "]";
        const json& acc = arrayItem(root_, "accessors", a, "a primitive");
        if (acc.contains("sparse")) fail(where + " is sparse (not supported)");
        Accessor r;
        r.count = static_cast<std::size_t>(asIndex(member(acc, "count", where), where + ".count"));
        r.componentType = static_cast<int>(asIndex(member(acc, "componentType", where), where + ".componentType"));
        const json& type = member(acc, "type", where);
        r.components = type.is_string() ? typeComponents(type.get<std::string>()) : 0;
        r.normalized = acc.contains("normalized") && acc["normalized"].is_boolean() && acc["normalized"].get<bool>();
        const std::size_t cb = componentBytes(r.componentType);
        if (cb == 0 || r.components == 0) fail(where + ": unknown componentType or type");
        if (!acc.contains("bufferView")) fail(where + " has no bufferView (not supported)");
        std::uint64_t length = 0, stride = 0;
        const unsigned char* data = view(asIndex(acc["bufferView"], where + ".bufferView"), length, stride, where);
        const std::uint64_t offset = indexOr(acc, "byteOffset", 0, where);
        const std::uint64_t element = cb * static_cast<std::uint64_t>(r.components);
        r.stride = static_cast<std::size_t>(stride ? stride : element);
        if (stride && stride < element) fail(where + ": byteStride is smaller than an element");
        if (r.count > 0 && (offset > length || element > length - offset || (r.count - 1) > (length - offset - element) / r.stride))
            fail(where + ": " + std::to_string(r.count) + " elements run past the end of their bufferView");
        r.base = data + offset;
        return r;
    }

    glm::vec4 baseColour(const json& prim) {
        if (!prim.contains("material")) return glm::vec4(1.0f);
        const json& mat = arrayItem(root_, "materials", asIndex(prim["material"], "material"), "a primitive");
        glm::vec4 c(1.0f);
        if (mat.contains("pbrMetallicRoughness") && mat["pbrMetallicRoughness"].contains("baseColorFactor")) {
            const json& f = mat["pbrMetallicRoughness"]["baseColorFactor"];
            for (int k = 0; k < 4; ++k) {
                const double v = numberOr(f, static_cast<std::size_t>(k), 1.0);
                c[k] = std::isfinite(v) ? static_cast<float>(std::clamp(v, 0.0, 1.0)) : 1.0f;
            }
        }
        return c;
    }

    std::optional<std::size_t> texture(const json& prim, SceneModel& model) {
        if (!prim.contains("material")) return std::nullopt;
        const json& mat = arrayItem(root_, "materials", asIndex(prim["material"], "material"), "a primitive");
        if (!mat.contains("pbrMetallicRoughness") || !mat["pbrMetallicRoughness"].contains("baseColorTexture")) return std::nullopt;
        const std::uint64_t t = asIndex(member(mat["pbrMetallicRoughness"]["baseColorTexture"], "index", "baseColorTexture"), "baseColorTexture.index");
        const json& tex = arrayItem(root_, "textures", t, "a material");
        if (!tex.contains("source")) return std::nullopt;
        const std::uint64_t img = asIndex(tex["source"], "textures[].source");
        if (const auto it = images_.find(img); it != images_.end()) return it->second;
        const json& image = arrayItem(root_, "images", img, "a texture");
        std::string name = "images[" + std::to_string(img) + "]", why;
        std::optional<SceneTexture> decoded;
        const std::size_t budget = options_.maxTextureBytes - std::min(options_.maxTextureBytes, textureBytes_);
        if (image.contains("bufferView")) {
            std::uint64_t length = 0, stride = 0;
            const unsigned char* data = view(asIndex(image["bufferView"], name + ".bufferView"), length, stride, name);
            decoded = decodeTexture(data, static_cast<std::size_t>(length), budget, &why);
            if (decoded) decoded->source = name;
        } else if (image.contains("uri") && image["uri"].is_string()) {
            const std::string uri = image["uri"].get<std::string>();
            if (uri.rfind("data:", 0) == 0) {
                std::vector<unsigned char> bytes;
                if (decodeDataUri(uri, bytes)) decoded = decodeTexture(bytes.data(), bytes.size(), budget, &why);
                else why = "the data: URI is not base64";
                if (decoded) decoded->source = name;
            } else {
                name = "'" + uri + "'";
                decoded = loadTextureFile((dir_ / percentDecode(uri)).string(), budget, &why);
            }
        } else {
            why = "has neither a uri nor a bufferView";
        }
        std::optional<std::size_t> index;
        if (decoded) {
            textureBytes_ += decoded->rgba.size();
            index = model.textures.size();
            model.textures.push_back(std::move(*decoded));
        } else if (warnings_) {
            warnings_->push_back("texture " + name + ": " + why + " (the mesh keeps its base colour)");
        }
        images_[img] = index;
        return index;
    }

    // The vertex positions of a primitive, placed by `xf`; NaN or infinity is an error.
    Accessor positions(const json& prim, const std::string& where) {
        const json& attributes = member(prim, "attributes", where);
        const Accessor pos = accessor(asIndex(member(attributes, "POSITION", where + ".attributes"), "POSITION"));
        if (pos.components != 3) fail(where + ": POSITION is not VEC3");
        return pos;
    }

    SceneMesh triangles_(const json& prim, std::uint64_t mode, const glm::dmat4& xf, const std::string& where, SceneModel& model) {
        SceneMesh m;
        const Accessor pos = positions(prim, where);
        const json& attributes = member(prim, "attributes", where);
        const glm::mat4 xff(xf);
        m.positions.resize(pos.count);
        glm::vec3 lo(INFINITY), hi(-INFINITY);
        for (std::size_t i = 0; i < pos.count; ++i) {
            const glm::vec3 p = pos.vec3(i);
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                fail(where + ": vertex " + std::to_string(i) + " has a NaN or infinite position");
            const glm::vec3 w(xff * glm::vec4(p, 1.0f));
            m.positions[i] = w;
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
        checkCancel();
        // Indices: given, or 0..n-1; strips and fans unrolled to triangles.
        std::vector<std::uint32_t> raw;
        if (prim.contains("indices")) {
            const Accessor idx = accessor(asIndex(prim["indices"], where + ".indices"));
            if (idx.components != 1 || (idx.componentType != 5121 && idx.componentType != 5123 && idx.componentType != 5125))
                fail(where + ": indices must be unsigned byte, short or int scalars");
            raw.resize(idx.count);
            for (std::size_t i = 0; i < idx.count; ++i) {
                raw[i] = idx.index(i);
                if (raw[i] >= pos.count)
                    fail(where + ": index " + std::to_string(i) + " is " + std::to_string(raw[i]) + ", out of range (" +
                         std::to_string(pos.count) + " vertices)");
            }
        } else {
            raw.resize(pos.count);
            for (std::size_t i = 0; i < raw.size(); ++i) raw[i] = static_cast<std::uint32_t>(i);
        }
        if (mode == 4) {
            raw.resize(raw.size() / 3 * 3);
            m.indices = std::move(raw);
        } else {
            for (std::size_t i = 0; i + 2 < raw.size(); ++i) {
                if (mode == 5) m.indices.insert(m.indices.end(), i % 2 ? std::initializer_list<std::uint32_t>{raw[i + 1], raw[i], raw[i + 2]}
                                                                      : std::initializer_list<std::uint32_t>{raw[i], raw[i + 1], raw[i + 2]});
                else m.indices.insert(m.indices.end(), {raw[0], raw[i + 1], raw[i + 2]});
            }
        }
        if (m.indices.empty()) return m;
        model.bounds.add(glm::dvec3(lo));
        model.bounds.add(glm::dvec3(hi));

        m.normals.resize(pos.count);
        if (attributes.contains("NORMAL")) {
            const Accessor n = accessor(asIndex(attributes["NORMAL"], "NORMAL"));
            if (n.components != 3 || n.count != pos.count) fail(where + ": NORMAL is not VEC3 with one per vertex");
            const glm::mat3 nx(glm::transpose(glm::inverse(glm::dmat3(xf))));
            for (std::size_t i = 0; i < n.count; ++i) {
                const glm::vec3 w = nx * n.vec3(i);
                const float len = glm::length(w);
                m.normals[i] = std::isfinite(len) && len > 1e-20f ? w / len : glm::vec3(0, 0, 1);
            }
        } else {
            // Smooth normals: the area-weighted face normals around each vertex (in world space).
            std::fill(m.normals.begin(), m.normals.end(), glm::vec3(0.0f));
            for (std::size_t f = 0; f + 2 < m.indices.size(); f += 3) {
                const glm::vec3& a = m.positions[m.indices[f]];
                const glm::vec3 c = glm::cross(m.positions[m.indices[f + 1]] - a, m.positions[m.indices[f + 2]] - a);
                for (int k = 0; k < 3; ++k) m.normals[m.indices[f + k]] += c;
            }
            for (glm::vec3& n : m.normals) {
                const float len = glm::length(n);
                n = std::isfinite(len) && len > 1e-30f ? n / len : glm::vec3(0, 0, 1);
            }
        }
        if (attributes.contains("TEXCOORD_0")) {
            const Accessor t = accessor(asIndex(attributes["TEXCOORD_0"], "TEXCOORD_0"));
            if (t.components != 2 || t.count != pos.count) fail(where + ": TEXCOORD_0 is not VEC2 with one per vertex");
            m.uvs.resize(t.count);
            for (std::size_t i = 0; i < t.count; ++i) {
                const double u = t.get(i, 0), v = t.get(i, 1);
                m.uvs[i] = glm::vec2(std::isfinite(u) ? static_cast<float>(u) : 0.0f, std::isfinite(v) ? static_cast<float>(1.0 - v) : 0.0f);
            }
        }
        if (attributes.contains("COLOR_0")) {
            const Accessor c = accessor(asIndex(attributes["COLOR_0"], "COLOR_0"));
            if ((c.components != 3 && c.components != 4) || c.count != pos.count) fail(where + ": COLOR_0 is not VEC3/VEC4 with one per vertex");
            m.colours.resize(c.count);
            for (std::size_t i = 0; i < c.count; ++i) {
                glm::vec4 v(1.0f);
                for (int k = 0; k < c.components; ++k) {
                    const double x = c.get(i, k);
                    v[k] = std::isfinite(x) ? static_cast<float>(std::clamp(x, 0.0, 1.0)) : 1.0f;
                }
                m.colours[i] = v;
            }
        }
        m.baseColour = baseColour(prim);
        if (!m.uvs.empty()) m.texture = texture(prim, model);
        return m;
    }

    void points_(const json& prim, const glm::dmat4& xf, const std::string& where, SceneModel& model) {
        const Accessor pos = positions(prim, where);
        if (model.points.positions.size() + pos.count > options_.maxPoints) fail("over " + std::to_string(options_.maxPoints) + " points (the budget)");
        const glm::vec4 base = baseColour(prim);
        std::optional<Accessor> colours;
        const json& attributes = member(prim, "attributes", where);
        if (attributes.contains("COLOR_0")) {
            colours = accessor(asIndex(attributes["COLOR_0"], "COLOR_0"));
            if ((colours->components != 3 && colours->components != 4) || colours->count != pos.count) fail(where + ": COLOR_0 does not match POSITION");
        }
        const glm::mat4 xff(xf);
        for (std::size_t i = 0; i < pos.count; ++i) {
            const glm::vec3 p = pos.vec3(i);
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                fail(where + ": point " + std::to_string(i) + " has a NaN or infinite position");
            const glm::vec3 w(xff * glm::vec4(p, 1.0f));
            glm::vec4 c = base;
            if (colours)
                for (int k = 0; k < colours->components; ++k) c[k] *= static_cast<float>(colours->get(i, k));
            glm::u8vec4 b;
            for (int k = 0; k < 4; ++k) b[k] = static_cast<std::uint8_t>(std::lround(255.0f * (std::isfinite(c[k]) ? std::clamp(c[k], 0.0f, 1.0f) : 1.0f)));
            model.points.positions.push_back(w);
            model.points.colours.push_back(b);
            model.bounds.add(glm::dvec3(w));
        }
    }

    static glm::dmat4 localTransform(const json& node, const std::string& where) {
        if (node.contains("matrix")) {
            const json& m = node["matrix"];
            if (!m.is_array() || m.size() != 16) fail(where + ".matrix must have 16 numbers");
            glm::dmat4 r;
            for (int i = 0; i < 16; ++i) r[i / 4][i % 4] = numberOr(m, static_cast<std::size_t>(i), 0.0);  // column-major
            return r;
        }
        glm::dvec3 t(0.0), s(1.0);
        glm::dquat q(1.0, 0.0, 0.0, 0.0);
        if (node.contains("translation")) t = {numberOr(node["translation"], 0, 0), numberOr(node["translation"], 1, 0), numberOr(node["translation"], 2, 0)};
        if (node.contains("scale")) s = {numberOr(node["scale"], 0, 1), numberOr(node["scale"], 1, 1), numberOr(node["scale"], 2, 1)};
        if (node.contains("rotation")) {
            const json& r = node["rotation"];
            q = glm::dquat(numberOr(r, 3, 1), numberOr(r, 0, 0), numberOr(r, 1, 0), numberOr(r, 2, 0));  // glTF stores x, y, z, w
        }
        glm::dmat4 m = glm::mat4_cast(q);
        m[0] *= s.x;
        m[1] *= s.y;
        m[2] *= s.z;
        m[3] = glm::dvec4(t, 1.0);
        return m;
    }

    std::string path_;
    fs::path dir_;
    const SceneLoadOptions& options_;
    const SceneProgress& progress_;
    const std::atomic<bool>* cancel_;
    std::vector<std::string>* warnings_;
    json root_;
    std::vector<unsigned char> bin_;
    bool haveBin_ = false;
    std::vector<std::vector<unsigned char>> buffers_;
    std::map<std::uint64_t, std::optional<std::size_t>> images_;
    std::size_t textureBytes_ = 0;
};

}  // namespace

std::optional<SceneModel> readGltf(const std::string& path, const glm::dmat4& placement, const SceneLoadOptions& options,
                                   const SceneProgress& progress, const std::atomic<bool>* cancel, bool* cancelled,
                                   std::string* error, std::vector<std::string>* warnings) {
    if (cancelled) *cancelled = false;
    const auto failed = [&](std::string message) -> std::optional<SceneModel> {
        if (error) *error = std::move(message);
        return std::nullopt;
    };
    try {
        GltfFile file(path, options, progress, cancel, warnings);
        file.open();
        SceneModel model = file.build(placement);
        if (progress) progress(1.0);
        return model;
    } catch (const GltfError& e) {
        return failed(e.message);
    } catch (const Cancelled&) {
        if (cancelled) *cancelled = true;
        return std::nullopt;
    } catch (const json::exception& e) {
        return failed(std::string("malformed glTF: ") + e.what());
    } catch (const std::bad_alloc&) {
        return failed("out of memory while reading the glTF");
    } catch (const std::exception& e) {
        return failed(std::string("cannot be read: ") + e.what());
    }
}

}  // namespace app

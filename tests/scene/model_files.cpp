#include "model_files.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <stb/stb_image_write.h>

namespace scenetest {
namespace {

using nlohmann::json;

void append(std::vector<unsigned char>& buf, const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + n);
}

void pad4(std::vector<unsigned char>& buf, unsigned char with) {
    while (buf.size() % 4) buf.push_back(with);
}

// The glTF JSON and its binary buffer for `spec`; `uri` empty for a glb's own buffer.
json buildGltf(const GltfSpec& spec, std::vector<unsigned char>& bin, const std::string& uri, bool embedImage) {
    json j;
    j["asset"] = {{"version", "2.0"}, {"generator", "camera-editor scene tests"}};
    j["scene"] = 0;
    if (spec.noMeshes) {
        j["scenes"] = json::array({{{"nodes", {0}}}});
        j["nodes"] = json::array({{{"name", "empty"}}});
        return j;
    }
    j["scenes"] = json::array({{{"nodes", {0}}}});
    j["nodes"] = json::array({
        {{"name", "parent"}, {"translation", {spec.translation.x, spec.translation.y, spec.translation.z}}, {"children", {1}}},
        {{"name", "child"}, {"scale", {spec.scale.x, spec.scale.y, spec.scale.z}}, {"mesh", 0}},
    });
    json views = json::array(), accessors = json::array();
    const auto addView = [&](const void* data, std::size_t bytes, int target) {
        pad4(bin, 0);
        const std::size_t offset = bin.size();
        append(bin, data, bytes);
        json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
        if (target) v["target"] = target;
        views.push_back(v);
        return views.size() - 1;
    };
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& p : spec.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    json attributes;
    {
        const auto v = addView(spec.positions.data(), spec.positions.size() * 12, 34962);
        json a = {{"bufferView", v}, {"componentType", 5126}, {"count", spec.positions.size()}, {"type", "VEC3"}};
        if (std::isfinite(lo.x + lo.y + lo.z + hi.x + hi.y + hi.z)) {
            a["min"] = {lo.x, lo.y, lo.z};
            a["max"] = {hi.x, hi.y, hi.z};
        }
        accessors.push_back(a);
        attributes["POSITION"] = accessors.size() - 1;
    }
    if (!spec.normals.empty()) {
        const auto v = addView(spec.normals.data(), spec.normals.size() * 12, 34962);
        accessors.push_back({{"bufferView", v}, {"componentType", 5126}, {"count", spec.normals.size()}, {"type", "VEC3"}});
        attributes["NORMAL"] = accessors.size() - 1;
    }
    if (!spec.uvs.empty()) {
        const auto v = addView(spec.uvs.data(), spec.uvs.size() * 8, 34962);
        accessors.push_back({{"bufferView", v}, {"componentType", 5126}, {"count", spec.uvs.size()}, {"type", "VEC2"}});
        attributes["TEXCOORD_0"] = accessors.size() - 1;
    }
    const auto iv = addView(spec.indices.data(), spec.indices.size() * 4, 34963);
    accessors.push_back({{"bufferView", iv}, {"componentType", 5125}, {"count", spec.indices.size()}, {"type", "SCALAR"}});
    const std::size_t indexAccessor = accessors.size() - 1;

    json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {spec.baseColour.r, spec.baseColour.g, spec.baseColour.b, spec.baseColour.a}}}}};
    if (embedImage || !spec.imageUri.empty()) {
        json image;
        if (embedImage) {
            image["bufferView"] = addView(spec.embeddedPng.data(), spec.embeddedPng.size(), 0);
            image["mimeType"] = "image/png";
        } else {
            image["uri"] = spec.imageUri;
        }
        j["images"] = json::array({image});
        j["textures"] = json::array({{{"source", 0}}});
        material["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    }
    j["materials"] = json::array({material});
    j["meshes"] = json::array({{{"name", "mesh"}, {"primitives", json::array({{{"attributes", attributes}, {"indices", indexAccessor}, {"material", 0}}})}}});
    pad4(bin, 0);
    json buffer = {{"byteLength", bin.size()}};
    if (!uri.empty()) buffer["uri"] = uri;
    j["buffers"] = json::array({buffer});
    j["bufferViews"] = views;
    j["accessors"] = accessors;
    return j;
}

void writeBytes(const std::string& path, const void* data, std::size_t n) {
    std::ofstream out(path, std::ios::binary);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(n));
    if (!out) throw std::runtime_error("cannot write " + path);
}

void put32(std::vector<unsigned char>& b, std::uint32_t v) { append(b, &v, 4); }

void writeFloat(std::ostream& out, float v, bool big) {
    unsigned char b[4];
    std::memcpy(b, &v, 4);
    if (big) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
    out.write(reinterpret_cast<const char*>(b), 4);
}

void writeU32(std::ostream& out, std::uint32_t v, bool big) {
    unsigned char b[4];
    std::memcpy(b, &v, 4);
    if (big) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
    out.write(reinterpret_cast<const char*>(b), 4);
}

const char* formatName(PlyEncoding e) {
    return e == PlyEncoding::Ascii ? "ascii" : e == PlyEncoding::BinaryLittle ? "binary_little_endian" : "binary_big_endian";
}

}  // namespace

std::vector<unsigned char> pngBytes(int w, int h, glm::u8vec4 rgba) {
    std::vector<unsigned char> pixels(static_cast<std::size_t>(w) * h * 4);
    for (std::size_t i = 0; i < pixels.size(); i += 4) std::memcpy(&pixels[i], &rgba, 4);
    std::vector<unsigned char> out;
    stbi_write_png_to_func(
        [](void* ctx, void* data, int size) { append(*static_cast<std::vector<unsigned char>*>(ctx), data, static_cast<std::size_t>(size)); },
        &out, w, h, 4, pixels.data(), w * 4);
    return out;
}

void writeGlb(const std::string& path, const GltfSpec& spec) {
    std::vector<unsigned char> bin;
    const json j = buildGltf(spec, bin, "", !spec.embeddedPng.empty());
    std::vector<unsigned char> text;
    const std::string s = j.dump();
    append(text, s.data(), s.size());
    pad4(text, ' ');
    std::vector<unsigned char> glb;
    put32(glb, 0x46546C67);  // "glTF"
    put32(glb, 2);
    put32(glb, static_cast<std::uint32_t>(12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size())));
    put32(glb, static_cast<std::uint32_t>(text.size()));
    put32(glb, 0x4E4F534A);  // "JSON"
    append(glb, text.data(), text.size());
    if (!bin.empty()) {
        put32(glb, static_cast<std::uint32_t>(bin.size()));
        put32(glb, 0x004E4942);  // "BIN\0"
        append(glb, bin.data(), bin.size());
    }
    writeBytes(path, glb.data(), glb.size());
}

void writeGltf(const std::string& path, const GltfSpec& spec, const std::string& binName, bool writeBin) {
    std::vector<unsigned char> bin;
    const json j = buildGltf(spec, bin, binName, false);
    writeText(path, j.dump(2));
    if (writeBin) {
        const std::string dir = path.substr(0, path.find_last_of('/') + 1);
        writeBytes(dir + binName, bin.data(), bin.size());
    }
}

GltfSpec gridSpec(int cols, int rows) {
    GltfSpec s;
    const std::size_t n = static_cast<std::size_t>(cols + 1) * (rows + 1);
    s.positions.reserve(n);
    s.normals.reserve(n);
    s.uvs.reserve(n);
    for (int r = 0; r <= rows; ++r)
        for (int c = 0; c <= cols; ++c) {
            const float y = 0.1f * std::sin(0.05f * c) * std::cos(0.05f * r);
            s.positions.push_back({static_cast<float>(c), y, static_cast<float>(r)});
            s.normals.push_back(glm::normalize(glm::vec3(-0.005f * std::cos(0.05f * c) * std::cos(0.05f * r), 1.0f,
                                                          0.005f * std::sin(0.05f * c) * std::sin(0.05f * r))));
            s.uvs.push_back({static_cast<float>(c) / cols, static_cast<float>(r) / rows});
        }
    s.indices.reserve(static_cast<std::size_t>(cols) * rows * 6);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const std::uint32_t a = static_cast<std::uint32_t>(r * (cols + 1) + c), b = a + 1,
                                d = a + static_cast<std::uint32_t>(cols + 1), e = d + 1;
            s.indices.insert(s.indices.end(), {a, d, b, b, d, e});
        }
    s.baseColour = {0.8f, 0.7f, 0.5f, 1.0f};
    return s;
}

void writeObjCube(const std::string& objPath, const std::string& mtlName, glm::vec3 kd) {
    const std::string dir = objPath.substr(0, objPath.find_last_of('/') + 1);
    writeText(dir + mtlName, "newmtl red\nKd " + std::to_string(kd.r) + " " + std::to_string(kd.g) + " " +
                                 std::to_string(kd.b) + "\n");
    std::string obj = "mtllib " + mtlName + "\no cube\n";
    for (int i = 0; i < 8; ++i)
        obj += "v " + std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string((i >> 2) & 1) + "\n";
    obj += "usemtl red\n";
    // Six quads (vertex i has x = bit 0, y = bit 1, z = bit 2; 1-based in OBJ).
    obj += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
    writeText(objPath, obj);
}

void writePlyMesh(const std::string& path, PlyEncoding enc, const std::vector<glm::vec3>& positions,
                  const std::vector<std::uint32_t>& indices) {
    std::ofstream out(path, std::ios::binary);
    out << "ply\nformat " << formatName(enc) << " 1.0\ncomment scene test mesh\nelement vertex " << positions.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << indices.size() / 3
        << "\nproperty list uchar uint vertex_indices\nend_header\n";
    const bool big = enc == PlyEncoding::BinaryBig;
    for (const glm::vec3& p : positions) {
        if (enc == PlyEncoding::Ascii) out << p.x << " " << p.y << " " << p.z << "\n";
        else for (int k = 0; k < 3; ++k) writeFloat(out, p[k], big);
    }
    for (std::size_t f = 0; f + 2 < indices.size(); f += 3) {
        if (enc == PlyEncoding::Ascii) {
            out << "3 " << indices[f] << " " << indices[f + 1] << " " << indices[f + 2] << "\n";
        } else {
            out.put(3);
            for (int k = 0; k < 3; ++k) writeU32(out, indices[f + k], big);
        }
    }
}

void writePlyPoints(const std::string& path, PlyEncoding enc, const std::vector<glm::vec3>& positions,
                    const std::vector<glm::u8vec4>& colours, bool floatColours) {
    std::ofstream out(path, std::ios::binary);
    const char* ct = floatColours ? "float" : "uchar";
    out << "ply\r\nformat " << formatName(enc) << " 1.0\r\nelement vertex " << positions.size()
        << "\r\nproperty float x\r\nproperty float y\r\nproperty float z\r\nproperty " << ct << " red\r\nproperty " << ct
        << " green\r\nproperty " << ct << " blue\r\nend_header\n";
    const bool big = enc == PlyEncoding::BinaryBig;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const glm::vec3& p = positions[i];
        const glm::u8vec4 c = colours[i];
        if (enc == PlyEncoding::Ascii) {
            out << p.x << " " << p.y << " " << p.z;
            for (int k = 0; k < 3; ++k) {
                if (floatColours) out << " " << c[k] / 255.0f;
                else out << " " << static_cast<int>(c[k]);
            }
            out << "\n";
        } else {
            for (int k = 0; k < 3; ++k) writeFloat(out, p[k], big);
            for (int k = 0; k < 3; ++k) {
                if (floatColours) writeFloat(out, c[k] / 255.0f, big);
                else out.put(static_cast<char>(c[k]));
            }
        }
    }
}

namespace {
std::vector<Splat> gSplats;
Splat fromVector(std::size_t i) { return gSplats[i]; }
}  // namespace

void writeSplatPly(const std::string& path, const std::vector<Splat>& splats) {
    gSplats = splats;
    writeSplatPlyStream(path, splats.size(), fromVector);
}

void writeSplatPlyStream(const std::string& path, std::size_t count, Splat (*make)(std::size_t)) {
    std::ofstream out(path, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex " << count << "\n";
    for (const char* n : {"x", "y", "z", "nx", "ny", "nz", "f_dc_0", "f_dc_1", "f_dc_2"}) out << "property float " << n << "\n";
    for (int i = 0; i < 45; ++i) out << "property float f_rest_" << i << "\n";
    out << "property float opacity\n";
    for (int i = 0; i < 3; ++i) out << "property float scale_" << i << "\n";
    for (int i = 0; i < 4; ++i) out << "property float rot_" << i << "\n";
    out << "end_header\n";
    std::vector<float> block;
    block.reserve(62 * 4096);
    for (std::size_t i = 0; i < count; ++i) {
        const Splat s = make(i);
        const float head[9] = {s.position.x, s.position.y, s.position.z, 0, 0, 1, s.dc.x, s.dc.y, s.dc.z};
        block.insert(block.end(), head, head + 9);
        block.insert(block.end(), 45, 0.01f);
        block.push_back(s.opacity);
        block.insert(block.end(), {-4.0f, -4.0f, -4.0f, 1.0f, 0.0f, 0.0f, 0.0f});
        if (block.size() >= 62 * 4096 || i + 1 == count) {
            out.write(reinterpret_cast<const char*>(block.data()), static_cast<std::streamsize>(block.size() * 4));
            block.clear();
        }
    }
    if (!out) throw std::runtime_error("cannot write " + path);
}

void writeText(const std::string& path, const std::string& text) { writeBytes(path, text.data(), text.size()); }

}  // namespace scenetest

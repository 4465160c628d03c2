#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model_files.h"
#include "scene/ply_reader.h"
#include "scene/scene_load.h"

namespace {

namespace fs = std::filesystem;
using namespace scenetest;
using app::SceneLoadResult;

// A fresh folder for one test's files, removed at the end.
struct TempDir {
    fs::path dir;
    TempDir() {
        static int counter = 0;
        dir = fs::temp_directory_path() / ("scene-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        fs::create_directories(dir);
    }
    ~TempDir() { fs::remove_all(dir); }
    std::string operator/(const std::string& name) const { return (dir / name).string(); }
};

// A unit quad in the xy plane: 4 vertices, 2 triangles, with UVs.
GltfSpec quad() {
    GltfSpec s;
    s.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    s.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    s.indices = {0, 1, 2, 0, 2, 3};
    s.baseColour = {0.25f, 0.5f, 1.0f, 1.0f};
    return s;
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// Writes quad() as DIR/q.gltf with DIR/q.bin, then lets `patch` change the JSON.
std::string patchedGltf(const TempDir& t, const std::function<void(nlohmann::json&)>& patch) {
    writeGltf(t / "q.gltf", quad(), "q.bin");
    nlohmann::json j = nlohmann::json::parse(slurp(t / "q.gltf"));
    patch(j);
    writeText(t / "q.gltf", j.dump());
    return t / "q.gltf";
}

std::string base64(const std::string& bytes) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 | (unsigned char)bytes[i + 2];
        out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
    }
    if (i + 1 == bytes.size()) {
        const unsigned v = (unsigned char)bytes[i] << 16;
        out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == bytes.size()) {
        const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
        out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
    }
    return out;
}

const std::vector<glm::vec3> kTetra = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {0, 0, 4}};
const std::vector<std::uint32_t> kTetraFaces = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
const std::vector<glm::vec3> kCloud = {{-1, -2, -3}, {4, 5, 6}, {0, 0, 0}, {1.5f, 2.5f, -0.5f}, {2, -1, 1}};
const std::vector<glm::u8vec4> kCloudColours = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {10, 20, 30, 255}, {255, 255, 255, 255}};

// A model file the test writes, and what loading it must give.
struct GoodCase {
    const char* name;
    std::function<std::string(const TempDir&)> write;  // writes the file(s), returns the path to load
    std::size_t meshes, triangles, points, textures;
    glm::dvec3 min, max;
};

void checkVec(const glm::dvec3& got, const glm::dvec3& want) {
    for (int k = 0; k < 3; ++k) CHECK(got[k] == doctest::Approx(want[k]).epsilon(1e-5));
}

}  // namespace

TEST_CASE("loadScene reads each format: counts and bounds after node transforms") {
    const std::vector<GoodCase> cases = {
        {"glb with node transforms and an embedded PNG",
         [](const TempDir& t) {
             GltfSpec s = quad();
             s.translation = {10, 0, 0};
             s.scale = {2, 3, 4};
             s.embeddedPng = pngBytes(2, 2, {255, 0, 0, 255});
             writeGlb(t / "quad.glb", s);
             return t / "quad.glb";
         },
         1, 2, 0, 1, {10, 0, 0}, {12, 3, 0}},
        {"gltf with an external .bin and a PNG texture",
         [](const TempDir& t) {
             GltfSpec s = quad();
             s.translation = {0, 5, 0};
             s.imageUri = "albedo.png";
             const auto png = pngBytes(4, 2, {0, 255, 0, 255});
             writeText(t / "albedo.png", std::string(png.begin(), png.end()));
             writeGltf(t / "quad.gltf", s, "quad.bin");
             return t / "quad.gltf";
         },
         1, 2, 0, 1, {0, 5, 0}, {1, 6, 0}},
        {"glb grid without a texture",
         [](const TempDir& t) {
             GltfSpec s = gridSpec(10, 5);
             for (auto& p : s.positions) p.y = 0;
             writeGlb(t / "grid.glb", s);
             return t / "grid.glb";
         },
         1, 100, 0, 0, {0, 0, 0}, {10, 0, 5}},
        {"gltf with its buffer in a data: URI, a matrix node and a rotation",
         [](const TempDir& t) {
             patchedGltf(t, [&](nlohmann::json& j) {
                 j["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(slurp(t / "q.bin"));
                 j["nodes"][0].erase("translation");
                 j["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1};  // translate (5, 6, 7)
                 j["nodes"][1]["rotation"] = {0, 0, 0.70710678, 0.70710678};                   // 90 degrees about z
             });
             fs::remove(t / "q.bin");
             return t / "q.gltf";
         },
         1, 2, 0, 0, {4, 6, 7}, {5, 7, 7}},
        {"gltf with a triangle strip and point primitives",
         [](const TempDir& t) {
             return patchedGltf(t, [](nlohmann::json& j) {
                 nlohmann::json strip = j["meshes"][0]["primitives"][0];
                 strip.erase("indices");
                 strip["mode"] = 5;  // 4 vertices: 2 triangles
                 nlohmann::json points = strip;
                 points["mode"] = 0;
                 j["meshes"][0]["primitives"].push_back(strip);
                 j["meshes"][0]["primitives"].push_back(points);
             });
         },
         2, 4, 4, 0, {0, 0, 0}, {1, 1, 0}},
        {"COLLADA (through Assimp)",
         [](const TempDir& t) {
             writeText(t / "tri.dae", R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="9">0 0 0 2 0 0 0 3 0</float_array>
      <technique_common><accessor source="#pa" count="3" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><translate>1 1 1</translate>
    <instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)");
             return t / "tri.dae";
         },
         1, 1, 0, 0, {1, 1, 1}, {3, 4, 1}},
        {"OBJ with MTL (quads triangulated)",
         [](const TempDir& t) {
             writeObjCube(t / "cube.obj", "cube.mtl", {1, 0, 0});
             return t / "cube.obj";
         },
         1, 12, 0, 0, {0, 0, 0}, {1, 1, 1}},
        {"ASCII PLY mesh",
         [](const TempDir& t) {
             writePlyMesh(t / "tetra.ply", PlyEncoding::Ascii, kTetra, kTetraFaces);
             return t / "tetra.ply";
         },
         1, 4, 0, 0, {0, 0, 0}, {2, 3, 4}},
        {"binary little-endian PLY mesh",
         [](const TempDir& t) {
             writePlyMesh(t / "tetra.ply", PlyEncoding::BinaryLittle, kTetra, kTetraFaces);
             return t / "tetra.ply";
         },
         1, 4, 0, 0, {0, 0, 0}, {2, 3, 4}},
        {"binary big-endian PLY mesh",
         [](const TempDir& t) {
             writePlyMesh(t / "tetra.ply", PlyEncoding::BinaryBig, kTetra, kTetraFaces);
             return t / "tetra.ply";
         },
         1, 4, 0, 0, {0, 0, 0}, {2, 3, 4}},
        {"ASCII STL",
         [](const TempDir& t) {
             writeText(t / "tri.stl",
                       "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 2 0 0\nvertex 0 3 0\nendloop\nendfacet\nendsolid t\n");
             return t / "tri.stl";
         },
         1, 1, 0, 0, {0, 0, 0}, {2, 3, 0}},
        {"ASCII PLY point cloud (uchar colours, CRLF header)",
         [](const TempDir& t) {
             writePlyPoints(t / "cloud.ply", PlyEncoding::Ascii, kCloud, kCloudColours);
             return t / "cloud.ply";
         },
         0, 0, 5, 0, {-1, -2, -3}, {4, 5, 6}},
        {"binary little-endian PLY point cloud",
         [](const TempDir& t) {
             writePlyPoints(t / "cloud.ply", PlyEncoding::BinaryLittle, kCloud, kCloudColours);
             return t / "cloud.ply";
         },
         0, 0, 5, 0, {-1, -2, -3}, {4, 5, 6}},
        {"binary big-endian PLY point cloud with float colours",
         [](const TempDir& t) {
             writePlyPoints(t / "cloud.ply", PlyEncoding::BinaryBig, kCloud, kCloudColours, true);
             return t / "cloud.ply";
         },
         0, 0, 5, 0, {-1, -2, -3}, {4, 5, 6}},
        {"3D Gaussian Splatting PLY (one splat under the opacity threshold)",
         [](const TempDir& t) {
             writeSplatPly(t / "splats.ply", {{{0, 0, 0}, {0, 0, 0}, 5.0f},
                                              {{1, 2, 3}, {1.7724f, -1.7724f, 0}, 5.0f},
                                              {{-1, 0, 7}, {0, 0, 0}, 0.0f},
                                              {{100, 100, 100}, {0, 0, 0}, -10.0f}});
             return t / "splats.ply";
         },
         0, 0, 3, 0, {-1, 0, 0}, {1, 2, 7}},
    };
    for (const GoodCase& c : cases) {
        const std::string name = c.name;
        CAPTURE(name);
        TempDir t;
        const std::string path = c.write(t);
        const SceneLoadResult r = app::loadScene(path);
        INFO(r.errorText());
        REQUIRE(r.ok());
        CHECK(r.diagnostics.empty());
        const app::SceneModel& m = *r.model;
        CHECK(m.file == path);
        CHECK(m.meshCount() == c.meshes);
        CHECK(m.triangleCount() == c.triangles);
        CHECK(m.pointCount() == c.points);
        CHECK(m.textureCount() == c.textures);
        REQUIRE_FALSE(m.bounds.empty());
        checkVec(m.bounds.min, c.min);
        checkVec(m.bounds.max, c.max);
        const app::SceneBounds again = app::computeBounds(m);
        checkVec(again.min, m.bounds.min);
        checkVec(again.max, m.bounds.max);
        for (const app::SceneMesh& mesh : m.meshes) {
            CHECK(mesh.normals.size() == mesh.positions.size());  // generated where the file has none
            for (const glm::vec3& n : mesh.normals) CHECK(glm::length(n) == doctest::Approx(1.0).epsilon(1e-4));
            for (std::uint32_t i : mesh.indices) CHECK(i < mesh.positions.size());
        }
        CHECK(m.points.colours.size() == m.points.positions.size());
    }
}

TEST_CASE("material colours, textures and point colours are what the files say") {
    TempDir t;
    SUBCASE("glb: base colour factor and the embedded texture's pixels") {
        GltfSpec s = quad();
        s.embeddedPng = pngBytes(2, 2, {255, 0, 0, 255});
        writeGlb(t / "q.glb", s);
        const auto r = app::loadScene(t / "q.glb");
        REQUIRE(r.ok());
        const app::SceneMesh& mesh = r.model->meshes.at(0);
        CHECK(mesh.baseColour.r == doctest::Approx(0.25));
        CHECK(mesh.baseColour.b == doctest::Approx(1.0));
        REQUIRE(mesh.texture);
        const app::SceneTexture& tex = r.model->textures.at(*mesh.texture);
        CHECK(tex.width == 2);
        CHECK(tex.height == 2);
        REQUIRE(tex.rgba.size() == 16);
        CHECK(tex.rgba[0] == 255);
        CHECK(tex.rgba[1] == 0);
        CHECK(tex.rgba[3] == 255);
        CHECK(mesh.uvs.size() == mesh.positions.size());
    }
    SUBCASE("OBJ: the MTL's Kd") {
        writeObjCube(t / "c.obj", "c.mtl", {0.0f, 0.5f, 1.0f});
        const auto r = app::loadScene(t / "c.obj");
        REQUIRE(r.ok());
        CHECK(r.model->meshes.at(0).baseColour.g == doctest::Approx(0.5));
        CHECK(r.model->meshes.at(0).baseColour.b == doctest::Approx(1.0));
    }
    SUBCASE("PLY point cloud: uchar and float colours") {
        for (bool floats : {false, true}) {
            writePlyPoints(t / "p.ply", PlyEncoding::BinaryLittle, kCloud, kCloudColours, floats);
            const auto r = app::loadScene(t / "p.ply");
            REQUIRE(r.ok());
            CHECK(r.model->points.colours.at(0) == glm::u8vec4(255, 0, 0, 255));
            CHECK(r.model->points.colours.at(3) == glm::u8vec4(10, 20, 30, 255));
            CHECK(r.model->points.positions.at(3) == glm::vec3(1.5f, 2.5f, -0.5f));
            CHECK_FALSE(r.model->splats);
        }
    }
    SUBCASE("splats: 0.5 + 0.2820948 f_dc clamped, alpha sigmoid(opacity)") {
        writeSplatPly(t / "s.ply", {{{0, 0, 0}, {0, 0, 0}, 0.0f}, {{1, 2, 3}, {1.7724f, -1.7724f, 10.0f}, 100.0f}});
        const auto r = app::loadScene(t / "s.ply");
        REQUIRE(r.ok());
        CHECK(r.model->splats);
        CHECK(r.model->points.colours.at(0) == glm::u8vec4(128, 128, 128, 128));
        CHECK(r.model->points.colours.at(1) == glm::u8vec4(255, 0, 255, 255));
    }
}

TEST_CASE("options: up axis z, scale and translate place the model") {
    TempDir t;
    writePlyMesh(t / "tetra.ply", PlyEncoding::BinaryLittle, kTetra, kTetraFaces);
    writePlyPoints(t / "cloud.ply", PlyEncoding::BinaryLittle, kCloud, kCloudColours);
    app::SceneLoadOptions o;
    o.upAxis = app::SceneUpAxis::Z;
    o.scale = 2.0;
    o.translate = {1, 0, 0};
    o.pointSize = 3.0f;
    // (x, y, z) -> (x, z, -y), then * 2, then + (1, 0, 0).
    const auto mesh = app::loadScene(t / "tetra.ply", o);
    REQUIRE(mesh.ok());
    checkVec(mesh.model->bounds.min, {1, 0, -6});
    checkVec(mesh.model->bounds.max, {5, 8, 0});
    const auto cloud = app::loadScene(t / "cloud.ply", o);
    REQUIRE(cloud.ok());
    checkVec(cloud.model->bounds.min, {-1, -6, -10});
    checkVec(cloud.model->bounds.max, {9, 12, 4});
    REQUIRE(cloud.model->points.pointSize);
    CHECK(*cloud.model->points.pointSize == 3.0f);

    for (const auto& [bad, message] : std::vector<std::pair<std::function<void(app::SceneLoadOptions&)>, const char*>>{
             {[](app::SceneLoadOptions& x) { x.scale = 0; }, "scale"},
             {[](app::SceneLoadOptions& x) { x.scale = std::nan(""); }, "scale"},
             {[](app::SceneLoadOptions& x) { x.translate.y = INFINITY; }, "translate"},
             {[](app::SceneLoadOptions& x) { x.pointSize = -1.0f; }, "pointSize"},
         }) {
        app::SceneLoadOptions x;
        bad(x);
        const auto r = app::loadScene(t / "cloud.ply", x);
        CHECK_FALSE(r.ok());
        CHECK(r.errorText().find(message) != std::string::npos);
    }
}

namespace {

// A file (or folder) that must not load, and a phrase its one-line error must contain.
struct BadCase {
    const char* name;
    std::function<std::string(const TempDir&)> write;
    const char* phrase;
};

std::string truncated(const std::string& path, double keep) {
    const auto size = fs::file_size(path);
    fs::resize_file(path, static_cast<std::uintmax_t>(static_cast<double>(size) * keep));
    return path;
}

}  // namespace

TEST_CASE("bad input is one line naming the file and what is wrong, never a crash") {
    const std::vector<BadCase> cases = {
        {"a missing file", [](const TempDir& t) { return t / "nothing.glb"; }, "no such file"},
        {"a directory", [](const TempDir& t) { fs::create_directories(t / "dir.glb"); return t / "dir.glb"; }, "directory"},
        {"a zero-byte file", [](const TempDir& t) { writeText(t / "empty.glb", ""); return t / "empty.glb"; }, "empty"},
        {"a zero-byte PLY", [](const TempDir& t) { writeText(t / "empty.ply", ""); return t / "empty.ply"; }, "empty"},
        {"an unknown extension", [](const TempDir& t) { writeText(t / "model.xyz123", "hello"); return t / "model.xyz123"; }, "not supported"},
        {"a glb truncated to half",
         [](const TempDir& t) {
             writeGlb(t / "q.glb", gridSpec(20, 20));
             return truncated(t / "q.glb", 0.5);
         },
         "truncated"},
        {"a glb cut inside its header", [](const TempDir& t) { writeGlb(t / "q.glb", quad()); return truncated(t / "q.glb", 0.05); }, "truncated"},
        {"a glb of garbage",
         [](const TempDir& t) { writeText(t / "g.glb", std::string("glTF\x02\0\0\0garbage garbage garbage", 31)); return t / "g.glb"; },
         "truncated"},
        {"a gltf of broken JSON", [](const TempDir& t) { writeText(t / "b.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [ {"); return t / "b.gltf"; }, "malformed"},
        {"a gltf whose .bin is missing",
         [](const TempDir& t) { writeGltf(t / "q.gltf", quad(), "missing.bin", false); return t / "q.gltf"; },
         "'missing.bin' not found"},
        {"a glb with an index out of range",
         [](const TempDir& t) {
             GltfSpec s = quad();
             s.indices[4] = 99;
             writeGlb(t / "q.glb", s);
             return t / "q.glb";
         },
         "range"},
        {"a glb with a NaN position",
         [](const TempDir& t) {
             GltfSpec s = quad();
             s.positions[2].y = std::numeric_limits<float>::quiet_NaN();
             writeGlb(t / "q.glb", s);
             return t / "q.glb";
         },
         "NaN or infinite"},
        {"a glb with an infinite position",
         [](const TempDir& t) {
             GltfSpec s = quad();
             s.positions[1].x = INFINITY;
             writeGlb(t / "q.glb", s);
             return t / "q.glb";
         },
         "NaN or infinite"},
        {"a glb with no meshes", [](const TempDir& t) { GltfSpec s; s.noMeshes = true; writeGlb(t / "e.glb", s); return t / "e.glb"; }, "no geometry"},
        {"an OBJ with no faces", [](const TempDir& t) { writeText(t / "e.obj", "# nothing\n"); return t / "e.obj"; }, ""},
        {"a PLY that is not PLY", [](const TempDir& t) { writeText(t / "x.ply", "hello world\n"); return t / "x.ply"; }, "not a PLY file"},
        {"a PLY header without end_header",
         [](const TempDir& t) { writeText(t / "x.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"); return t / "x.ply"; },
         "end_header"},
        {"a PLY with an unknown format", [](const TempDir& t) { writeText(t / "x.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n"); return t / "x.ply"; }, "format"},
        {"a PLY with a negative count", [](const TempDir& t) { writeText(t / "x.ply", "ply\nformat ascii 1.0\nelement vertex -5\nend_header\n"); return t / "x.ply"; }, "count"},
        {"a binary PLY claiming 10^9 vertices in 36 bytes",
         [](const TempDir& t) {
             writePlyPoints(t / "c.ply", PlyEncoding::BinaryLittle, kCloud, kCloudColours);
             std::string text;
             {
                 std::ifstream in(t / "c.ply", std::ios::binary);
                 text.assign(std::istreambuf_iterator<char>(in), {});
             }
             text.replace(text.find("vertex 5"), 8, "vertex 1000000000");
             writeText(t / "c.ply", text);
             return t / "c.ply";
         },
         "holds only"},
        {"an ASCII PLY claiming more vertices than its bytes",
         [](const TempDir& t) {
             writeText(t / "c.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n");
             return t / "c.ply";
         },
         "holds only"},
        {"an ASCII PLY cut short", [](const TempDir& t) {
             writeText(t / "c.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0.0 0.0 0.0\n1.0 1.0 1.0\n2.0 2.0\n");
             return t / "c.ply";
         }, "truncated"},
        {"a binary PLY point cloud cut short", [](const TempDir& t) {
             writePlyPoints(t / "c.ply", PlyEncoding::BinaryBig, kCloud, kCloudColours);
             fs::resize_file(t / "c.ply", fs::file_size(t / "c.ply") - 3);
             return t / "c.ply";
         }, "holds only"},
        {"a PLY point cloud with a NaN position", [](const TempDir& t) {
             writeText(t / "c.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 nan 1\n");
             return t / "c.ply";
         }, "NaN or infinite"},
        {"a binary PLY point cloud with an infinite position", [](const TempDir& t) {
             writePlyPoints(t / "c.ply", PlyEncoding::BinaryLittle, {{0, 0, 0}, {INFINITY, 0, 0}}, {{1, 1, 1, 1}, {1, 1, 1, 1}});
             return t / "c.ply";
         }, "NaN or infinite"},
        {"a PLY with a word where a number belongs", [](const TempDir& t) {
             writeText(t / "c.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 zero 0\n");
             return t / "c.ply";
         }, "not a number"},
        {"a PLY with no vertices", [](const TempDir& t) {
             writeText(t / "c.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header\n");
             return t / "c.ply";
         }, "no geometry"},
        {"a PLY without x y z", [](const TempDir& t) {
             writeText(t / "c.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float u\nproperty float v\nend_header\n0 0\n");
             return t / "c.ply";
         }, "x, y and z"},
        {"a splat PLY whose splats are all transparent", [](const TempDir& t) {
             writeSplatPly(t / "s.ply", {{{0, 0, 0}, {0, 0, 0}, -20.0f}});
             return t / "s.ply";
         }, "opacity"},
        {"a PLY mesh with a face index out of range", [](const TempDir& t) {
             writePlyMesh(t / "m.ply", PlyEncoding::Ascii, kTetra, {0, 1, 2, 0, 1, 7});
             return t / "m.ply";
         }, ""},
        {"a gltf accessor running past its bufferView",
         [](const TempDir& t) { return patchedGltf(t, [](nlohmann::json& j) { j["accessors"][0]["count"] = 1000; }); }, "run past the end"},
        {"a gltf bufferView running past its buffer",
         [](const TempDir& t) { return patchedGltf(t, [](nlohmann::json& j) { j["bufferViews"][0]["byteLength"] = 1 << 20; }); }, "past the end of its buffer"},
        {"a gltf .bin shorter than its byteLength",
         [](const TempDir& t) { return patchedGltf(t, [](nlohmann::json& j) { j["buffers"][0]["byteLength"] = 1 << 20; }); }, "shorter than its byteLength"},
        {"a gltf naming a mesh that does not exist",
         [](const TempDir& t) { return patchedGltf(t, [](nlohmann::json& j) { j["nodes"][1]["mesh"] = 7; }); }, "meshes[7]"},
        {"a gltf whose nodes form a cycle",
         [](const TempDir& t) { return patchedGltf(t, [](nlohmann::json& j) { j["nodes"][1]["children"] = {0}; }); }, "cycle"},
        {"a gltf needing Draco",
         [](const TempDir& t) { return patchedGltf(t, [](nlohmann::json& j) { j["extensionsRequired"] = {"KHR_draco_mesh_compression"}; }); }, "KHR_draco_mesh_compression"},
        {"a gltf of version 1.0",
         [](const TempDir& t) { return patchedGltf(t, [](nlohmann::json& j) { j["asset"]["version"] = "1.0"; }); }, "version"},
        {"a gltf with a string where a number belongs",
         [](const TempDir& t) { return patchedGltf(t, [](nlohmann::json& j) { j["accessors"][0]["count"] = "four"; }); }, "non-negative integer"},
        {"a gltf whose JSON is an array", [](const TempDir& t) { writeText(t / "a.gltf", "[1, 2]"); return t / "a.gltf"; }, "not an object"},
        {"a COLLADA file that is not XML", [](const TempDir& t) { writeText(t / "a.dae", "<COLLADA><oops"); return t / "a.dae"; }, "cannot be read"},
        {"an FBX of garbage", [](const TempDir& t) { writeText(t / "a.fbx", std::string(200, 'x')); return t / "a.fbx"; }, "cannot be read"},
        {"a binary STL cut short", [](const TempDir& t) { writeText(t / "a.stl", std::string(80, ' ') + std::string("\x10\0\0\0", 4) + std::string(20, '\0')); return t / "a.stl"; }, "cannot be read"},
        {"a PLY mesh claiming 10^9 faces",
         [](const TempDir& t) {
             writePlyMesh(t / "m.ply", PlyEncoding::BinaryLittle, kTetra, kTetraFaces);
             std::string text = slurp(t / "m.ply");
             text.replace(text.find("face 4"), 6, "face 1000000000");
             writeText(t / "m.ply", text);
             return t / "m.ply";
         },
         "1000000000 face records but the file holds only"},
        {"an ASCII PLY mesh claiming 10^12 faces",
         [](const TempDir& t) {
             writePlyMesh(t / "m.ply", PlyEncoding::Ascii, kTetra, kTetraFaces);
             std::string text = slurp(t / "m.ply");
             text.replace(text.find("face 4"), 6, "face 1000000000000");
             writeText(t / "m.ply", text);
             return t / "m.ply";
         },
         "face records but the file holds only"},
        {"a PLY mesh cut short", [](const TempDir& t) {
             writePlyMesh(t / "m.ply", PlyEncoding::BinaryLittle, kTetra, kTetraFaces);
             return truncated(t / "m.ply", 0.8);
         }, ""},
    };
    for (const BadCase& c : cases) {
        const std::string name = c.name;
        CAPTURE(name);
        TempDir t;
        const std::string path = c.write(t);
        const SceneLoadResult r = app::loadScene(path);
        CHECK_FALSE(r.ok());
        CHECK_FALSE(r.cancelled);
        const std::string text = r.errorText();
        INFO(text);
        CHECK(text.rfind(path + ": ", 0) == 0);
        CHECK(text.find('\n') == std::string::npos);
        CHECK(text.size() > path.size() + 4);
        CHECK(text.find(c.phrase) != std::string::npos);
    }
}

TEST_CASE("a missing texture is a warning: the mesh loads with its base colour") {
    TempDir t;
    GltfSpec s = quad();
    s.imageUri = "no-such-image.png";
    writeGltf(t / "q.gltf", s, "q.bin");
    const auto r = app::loadScene(t / "q.gltf");
    REQUIRE(r.ok());
    CHECK(r.model->textureCount() == 0);
    CHECK_FALSE(r.model->meshes.at(0).texture);
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].severity == campath::Diagnostic::Severity::Warning);
    CHECK(r.diagnostics[0].text().find("no-such-image.png") != std::string::npos);
    CHECK(r.diagnostics[0].text().rfind(t / "q.gltf", 0) == 0);

    SUBCASE("a texture file that is not an image is a warning too") {
        writeText(t / "no-such-image.png", "not a png");
        const auto r2 = app::loadScene(t / "q.gltf");
        REQUIRE(r2.ok());
        CHECK(r2.diagnostics.size() == 1);
    }
}

TEST_CASE("cancel stops a load; progress ends at 1") {
    TempDir t;
    writeSplatPly(t / "s.ply", {{{0, 0, 0}, {0, 0, 0}, 5.0f}});
    writeGlb(t / "g.glb", gridSpec(4, 4));
    for (const std::string& file : std::vector<std::string>{t / "s.ply", t / "g.glb"}) {
        CAPTURE(file);
        std::atomic<bool> cancel{true};
        const auto r = app::loadScene(file, {}, {}, &cancel);
        CHECK(r.cancelled);
        CHECK_FALSE(r.ok());
        CHECK(r.diagnostics.empty());
        double last = -1;
        bool monotone = true;
        const auto ok = app::loadScene(file, {}, [&](double f) { monotone = monotone && f >= last; last = f; });
        CHECK(ok.ok());
        CHECK(monotone);
        CHECK(last == 1.0);
    }
}

TEST_CASE("PLY header parser: formats, lists, limits") {
    struct HeaderCase {
        const char* text;
        bool ok;
        const char* phrase;  // in the error, when not ok
    };
    const std::vector<HeaderCase> cases = {
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n", true, ""},
        {"ply\r\nformat binary_big_endian 1.0\r\ncomment hi\r\nobj_info x\r\nelement vertex 3\r\nproperty double x\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\nend_header\r\n", true, ""},
        {"PLY\nformat ascii 1.0\nend_header\n", false, "not a PLY"},
        {"ply\nend_header\n", false, "no format"},
        {"ply\nformat ascii 2.0\nend_header\n", false, "format"},
        {"ply\nformat ascii 1.0\nproperty float x\nend_header\n", false, "before any element"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n", false, "unknown property type"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty list float float x\nend_header\n", false, "list types"},
        {"ply\nformat ascii 1.0\nelement vertex 1x\nend_header\n", false, "count"},
        {"ply\nformat ascii 1.0\nelement vertex 99999999999999999999999\nend_header\n", false, "count"},
        {"ply\nformat ascii 1.0\nbogus\nend_header\n", false, "unexpected"},
        {"ply\nformat ascii 1.0\n", false, "truncated"},
    };
    for (const HeaderCase& c : cases) {
        CAPTURE(c.text);
        std::string error;
        const auto h = app::parsePlyHeader(c.text, &error);
        CHECK(h.has_value() == c.ok);
        if (!c.ok) CHECK(error.find(c.phrase) != std::string::npos);
    }
    const auto h = app::parsePlyHeader(cases[1].text, nullptr);
    REQUIRE(h);
    CHECK(h->format == app::PlyFormat::BinaryBigEndian);
    CHECK(h->hasFaces());
    CHECK(h->elements.at(1).properties.at(0).isList);
    CHECK(h->headerBytes == std::string(cases[1].text).size());
    std::string huge = "ply\nformat ascii 1.0\n";
    while (huge.size() <= app::kMaxPlyHeaderBytes) huge += "comment padding padding padding padding\n";
    std::string error;
    CHECK_FALSE(app::parsePlyHeader(huge + "end_header\n", &error));
    CHECK(error.find("64 KiB") != std::string::npos);
}

TEST_CASE("mutated and truncated files of our own readers never crash (glb, gltf, PLY points, splats)") {
    TempDir t;
    GltfSpec s = quad();
    s.embeddedPng = pngBytes(2, 2, {255, 0, 0, 255});
    writeGlb(t / "q.glb", s);
    writeGltf(t / "q.gltf", quad(), "q.bin");
    writePlyPoints(t / "p.ply", PlyEncoding::BinaryBig, kCloud, kCloudColours);
    writePlyPoints(t / "a.ply", PlyEncoding::Ascii, kCloud, kCloudColours);
    writeSplatPly(t / "s.ply", {{{0, 0, 0}, {0, 0, 0}, 5.0f}, {{1, 2, 3}, {1, 1, 1}, 5.0f}});
    std::uint64_t seed = 0x9E3779B97F4A7C15ull;
    const auto next = [&] {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        return seed;
    };
    for (const std::string name : {"q.glb", "q.gltf", "p.ply", "a.ply", "s.ply"}) {
        CAPTURE(name);
        const std::string original = slurp(t / name);
        const std::string ext = name.substr(name.find('.'));
        std::size_t loaded = 0, refused = 0;
        // Every truncation (in steps for the bigger files) and 300 random byte mutations.
        for (std::size_t cut = 0; cut < original.size(); cut += 1 + original.size() / 200) {
            writeText(t / ("cut" + ext), original.substr(0, cut));
            const auto r = app::loadScene(t / ("cut" + ext));
            (r.ok() ? loaded : refused)++;
            if (!r.ok()) CHECK(r.errorText().find('\n') == std::string::npos);
        }
        for (int m = 0; m < 300; ++m) {
            std::string bytes = original;
            const int edits = 1 + static_cast<int>(next() % 4);
            for (int e = 0; e < edits; ++e) bytes[next() % bytes.size()] = static_cast<char>(next() & 0xFF);
            writeText(t / ("mut" + ext), bytes);
            const auto r = app::loadScene(t / ("mut" + ext));
            (r.ok() ? loaded : refused)++;
            if (r.ok()) {
                for (const app::SceneMesh& mesh : r.model->meshes)
                    for (std::uint32_t i : mesh.indices) REQUIRE(i < mesh.positions.size());
                for (const glm::vec3& p : r.model->points.positions) REQUIRE(std::isfinite(p.x + p.y + p.z));
            } else {
                CHECK(r.errorText().find('\n') == std::string::npos);
            }
        }
        CHECK(refused > 0);
        MESSAGE(name << ": " << loaded << " loaded, " << refused << " refused");
    }
}

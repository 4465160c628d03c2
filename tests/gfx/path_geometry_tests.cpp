// The path overlay's GPU geometry (app/gfx/path_geometry, path_renderer): vertices the vertex shader
// builds from the key records, read back by transform feedback, against the CPU curve
// (CameraPath::curvePoint) and glyphs (appendFrustum); incremental uploads against a full upload.
// Needs a display (tests/support/with_xvfb.sh).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "campath/camera_path.h"
#include "campath/document.h"
#include "gfx/path_geometry.h"
#include "gfx/path_renderer.h"
#include "gl_offscreen.h"
#include "model/path_revision.h"

namespace {

using campath::Document;
using campath::Keyframe;

// float's unit roundoff (2^-24) and machine epsilon (2^-23).
constexpr double kEps = 1.0 / 8388608.0;

struct Scene {
    const char* name;
    int keys;
    glm::dvec3 origin;  // added to every key: precision far from the origin
    campath::TangentMode tangents;
    campath::EndTangents ends;
    bool closed;
    double tension;
};

const Scene kScenes[] = {
    {"open, view tangents", 12, glm::dvec3(0.0), campath::TangentMode::View, campath::EndTangents::Chord, false, 0.0},
    {"closed, Catmull-Rom", 9, glm::dvec3(0.0), campath::TangentMode::CatmullRom, campath::EndTangents::Chord, true, 0.0},
    {"open, Catmull-Rom, reflected ends, tension", 10, glm::dvec3(3.0, -2.0, 5.0), campath::TangentMode::CatmullRom,
     campath::EndTangents::Reflected, false, 0.4},
    {"far from the origin (1e5)", 12, glm::dvec3(1.0e5, -3.0e4, 2.0e5), campath::TangentMode::View,
     campath::EndTangents::Chord, false, 0.0},
    {"far from the origin, closed (4e6)", 8, glm::dvec3(-4.0e6, 1.0e3, 4.0e6), campath::TangentMode::CatmullRom,
     campath::EndTangents::Chord, true, 0.0},
};

// Keys around a wobbly ring with varied tangent lengths, fov, roll and look-at points.
Document sceneDocument(const Scene& scene, unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-1.0, 1.0);
    std::vector<Keyframe> keys;
    for (int i = 0; i < scene.keys; ++i) {
        const double a = 6.283185307179586 * i / scene.keys;
        Keyframe k;
        k.position = scene.origin + glm::dvec3(12.0 * std::cos(a) + jitter(rng), 2.0 + 1.5 * jitter(rng),
                                               9.0 * std::sin(a) + jitter(rng));
        k.lookAt = scene.origin + glm::dvec3(jitter(rng), 1.0 + jitter(rng), jitter(rng));
        k.velocity = 2.0 + jitter(rng);
        k.tangentLength = 4.0 + 2.0 * jitter(rng);
        k.fov = 60.0 + 35.0 * jitter(rng);
        k.roll = 25.0 * jitter(rng);
        keys.push_back(k);
    }
    Document d;
    d.keyframes = campath::KeyframeList(keys);
    d.settings.tangentMode = scene.tangents;
    d.settings.endTangents = scene.ends;
    d.settings.closed = scene.closed;
    d.settings.tension = scene.tension;
    return d;
}

// The overlay vertex shader with vWorld captured by transform feedback.
class Capture {
public:
    explicit Capture(std::string& error) {
        const std::string vs = app::overlayVertexShader();
        const char* source = vs.c_str();
        GLuint shader = glCreateShader(GL_VERTEX_SHADER);
        glShaderSource(shader, 1, &source, nullptr);
        glCompileShader(shader);
        GLint ok = 0;
        glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            char log[2048];
            glGetShaderInfoLog(shader, sizeof log, nullptr, log);
            error = log;
            return;
        }
        program_ = glCreateProgram();
        glAttachShader(program_, shader);
        const char* varyings[] = {"vWorld"};
        glTransformFeedbackVaryings(program_, 1, varyings, GL_INTERLEAVED_ATTRIBS);
        glLinkProgram(program_);
        glDeleteShader(shader);
        glGetProgramiv(program_, GL_LINK_STATUS, &ok);
        if (!ok) {
            error = "link failed";
            return;
        }
        glGenVertexArrays(1, &vao_);
        glGenBuffers(2, buffers_);
        glGenTextures(1, &texture_);
    }
    ~Capture() {
        glDeleteProgram(program_);
        glDeleteVertexArrays(1, &vao_);
        glDeleteBuffers(2, buffers_);
        glDeleteTextures(1, &texture_);
    }

    // World positions of vertices 0 .. count-1 of `mode` from `records` (kKeyFloats per key).
    std::vector<glm::vec3> run(const std::vector<float>& records, int keys, int segments, app::OverlayMode mode,
                               int count, float glyphDepth) {
        glBindBuffer(GL_TEXTURE_BUFFER, buffers_[0]);
        glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(records.size() * sizeof(float)), records.data(),
                     GL_STATIC_DRAW);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_BUFFER, texture_);
        glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, buffers_[0]);
        glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffers_[1]);
        glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(count * 3 * sizeof(float)), nullptr,
                     GL_STREAM_READ);
        glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffers_[1]);
        glUseProgram(program_);
        glUniform1i(glGetUniformLocation(program_, "uKeys"), 0);
        glUniform1i(glGetUniformLocation(program_, "uMode"), static_cast<int>(mode));
        glUniform1i(glGetUniformLocation(program_, "uKeyCount"), keys);
        glUniform1i(glGetUniformLocation(program_, "uSegmentCount"), segments);
        glUniform1f(glGetUniformLocation(program_, "uGlyphDepth"), glyphDepth);
        const glm::mat4 identity(1.0f);
        glUniformMatrix4fv(glGetUniformLocation(program_, "uViewProjection"), 1, GL_FALSE, &identity[0][0]);
        glBindVertexArray(vao_);
        glEnable(GL_RASTERIZER_DISCARD);
        glBeginTransformFeedback(GL_POINTS);
        glDrawArrays(GL_POINTS, 0, count);
        glEndTransformFeedback();
        glDisable(GL_RASTERIZER_DISCARD);
        std::vector<glm::vec3> out(static_cast<std::size_t>(count));
        glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, static_cast<GLsizeiptr>(count * 3 * sizeof(float)),
                           out.data());
        return out;
    }

private:
    GLuint program_ = 0, vao_ = 0, buffers_[2] = {0, 0}, texture_ = 0;
};

double worst(const glm::dvec3& a, const glm::vec3& b) {
    const glm::dvec3 d = a - glm::dvec3(b);
    return std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
}

// One GL context for every case (GLFW allows one init at a time).
splattest::GlOffscreen& gl() {
    static std::string error;
    static splattest::GlOffscreen context(320, 240, error);
    if (!context.ok()) FAIL("no GL context: " << error);
    return context;
}

}  // namespace

TEST_CASE("gpu path: every sample is CameraPath::curvePoint within the float error bound") {
    gl();
    std::string error;
    Capture capture(error);
    REQUIRE_MESSAGE(error.empty(), error);
    for (const Scene& scene : kScenes) {
        CAPTURE(std::string(scene.name));
        const Document document = sceneDocument(scene);
        const campath::CameraPath path(document);
        const int keys = static_cast<int>(document.keyframes.size());
        const int segments = static_cast<int>(path.segmentCount());
        REQUIRE(segments == (scene.closed ? keys : keys - 1));
        std::vector<float> records;
        app::packKeyRecords(path, document, 0, keys - 1, app::PathRenderer::kGlyphDepth, records);
        const int S = app::kPathSamplesPerSegment;
        const std::vector<glm::vec3> gpu =
            capture.run(records, keys, segments, app::OverlayMode::Path, S * segments + 1, 0.8f);
        double worstUlps = 0.0;  // the error in units of float's spacing at the segment's scale
        for (int s = 0; s < segments; ++s) {
            const glm::dvec3 p0 = path.curvePoint(s, 0.0), p1 = path.curvePoint(s, 1.0);
            const double t0 = glm::length(path.keyTangent(s));
            const double t1 = glm::length(path.keyTangent((s + 1) % keys));
            const double scale = std::max(glm::length(p0), glm::length(p1));
            const double chord = glm::length(p1 - p0);
            // Inputs rounded to float (0.5 ulp of P0, P1, T0, T1), D = P1 - P0 exact or one ulp of P
            // off, Horner on a, b, c (|a| <= 2|D| + |T0| + |T1|, |b| <= 3|D| + 2|T0| + |T1|, 3 roundings
            // per term) and the final add: eps (4 |P| + 16 |D| + 12 (|T0| + |T1|)) bounds it.
            const double tolerance = kEps * (4.0 * scale + 16.0 * chord + 12.0 * (t0 + t1));
            for (int j = 0; j <= S; ++j) {
                if (j == S && s + 1 < segments) continue;  // the next segment's sample 0
                const glm::dvec3 cpu = path.curvePoint(s, static_cast<double>(j) / S);
                const double e = worst(cpu, gpu[static_cast<std::size_t>(S * s + j)]);
                CAPTURE(s);
                CAPTURE(j);
                CHECK(e <= tolerance);
                worstUlps = std::max(worstUlps, e / (kEps * scale));
            }
            // Sample 0 is the key's position as a float, exactly (the strips join without gaps).
            CHECK(gpu[static_cast<std::size_t>(S * s)] == glm::vec3(p0));
        }
        CHECK(gpu.back() == glm::vec3(path.curvePoint(segments - 1, 1.0)));
        MESSAGE(std::string(scene.name) << ": worst GPU sample error " << worstUlps << " float eps of |P|");
    }
}

TEST_CASE("gpu glyphs, look-at lines and dots: the CPU glyph (appendFrustum) and the key points") {
    gl();
    std::string error;
    Capture capture(error);
    REQUIRE_MESSAGE(error.empty(), error);
    const double depth = app::PathRenderer::kGlyphDepth;
    for (const Scene& scene : kScenes) {
        CAPTURE(std::string(scene.name));
        const Document document = sceneDocument(scene);
        const campath::CameraPath path(document);
        const std::vector<Keyframe>& keys = document.keyframes.keys();
        const int n = static_cast<int>(keys.size());
        std::vector<float> records;
        app::packKeyRecords(path, document, 0, n - 1, depth, records);
        const int segments = static_cast<int>(path.segmentCount());
        const std::vector<glm::vec3> glyphs = capture.run(records, n, segments, app::OverlayMode::Glyphs,
                                                          n * app::kGlyphVertices, static_cast<float>(depth));
        const std::vector<glm::vec3> look =
            capture.run(records, n, segments, app::OverlayMode::LookAt, n * app::kLookVertices, 0.8f);
        const std::vector<glm::vec3> dots = capture.run(records, n, segments, app::OverlayMode::Dots, n, 0.8f);
        for (int k = 0; k < n; ++k) {
            CAPTURE(k);
            std::vector<float> cpu;
            app::appendFrustum(cpu, keys[k].position, app::glyphFrame(keys, k), keys[k].fov, depth);
            REQUIRE(cpu.size() == 3 * app::kGlyphVertices);
            // Unit vectors and the half height rounded to float, a handful of products and adds at
            // the scale of the eye: eps (8 |eye| + 16 depth).
            const double tolerance = kEps * (8.0 * glm::length(keys[k].position) + 16.0 * depth);
            for (int j = 0; j < app::kGlyphVertices; ++j) {
                const glm::dvec3 c(cpu[3 * j], cpu[3 * j + 1], cpu[3 * j + 2]);
                CAPTURE(j);
                CHECK(worst(c, glyphs[static_cast<std::size_t>(k * app::kGlyphVertices + j)]) <= tolerance);
            }
            CHECK(look[2 * k] == glm::vec3(keys[k].position));
            CHECK(look[2 * k + 1] == glm::vec3(keys[k].lookAt));
            CHECK(dots[k] == glm::vec3(keys[k].position));
        }
    }
}

TEST_CASE("gpu uploads: a timing-only edit uploads nothing; a moved key draws as a full upload does") {
    splattest::GlOffscreen& context = gl();
    const glm::mat4 viewProjection = glm::perspective(glm::radians(60.0f), 4.0f / 3.0f, 0.1f, 200.0f) *
                                     glm::lookAt(glm::vec3(0, 25, 28), glm::vec3(0, 1, 0), glm::vec3(0, 1, 0));
    const app::ViewToggles toggles;
    const auto render = [&](app::PathRenderer& renderer, const campath::CameraPath& path, const Document& document) {
        context.clear(0.1f, 0.1f, 0.1f);
        renderer.draw(viewProjection, static_cast<float>(context.width()), static_cast<float>(context.height()),
                      glm::dvec3(0, 25, 28), toggles, path, document, std::nullopt);
        return context.read();
    };
    for (const Scene& scene : {kScenes[1], kScenes[2]}) {  // closed (wraps) and reflected ends (reach 2 keys)
        const int n = scene.keys;
        for (const int k : {0, 1, 2, n / 2, n - 3, n - 2, n - 1}) {
            CAPTURE(std::string(scene.name));
            CAPTURE(k);
            Document document = sceneDocument(scene);
            campath::CameraPath path(document);
            app::PathRevision revision;
            revision.markAll(document.keyframes.size());
            std::string error;
            app::PathRenderer renderer;
            REQUIRE_MESSAGE(renderer.init(error), error);
            renderer.update(path, document, revision);
            const std::size_t full = renderer.uploadedBytes();
            CHECK(full == static_cast<std::size_t>(n) * app::PathRenderer::kBufferBytesPerKey);

            Keyframe key = document.keyframes[k];
            key.velocity += 1.5;
            key.hold = 0.5;
            document.keyframes.set(k, key);
            path.updateKeyframe(document, k);
            revision.markKey(k, app::KeyChange::TimingOnly);
            renderer.update(path, document, revision);
            CHECK(renderer.uploadedBytes() == full);

            key.position += glm::dvec3(3.0, 2.0, -2.5);
            key.lookAt += glm::dvec3(-1.0, 0.5, 0.0);
            key.roll += 30.0;
            document.keyframes.set(k, key);
            path.updateKeyframe(document, k);
            revision.markKey(k, app::KeyChange::Geometry);
            renderer.update(path, document, revision);
            const std::size_t incremental = renderer.uploadedBytes() - full;
            CHECK(incremental > 0);
            CHECK(incremental <= 5 * app::PathRenderer::kBufferBytesPerKey);  // keys k-2 .. k+2
            const std::vector<unsigned char> updated = render(renderer, path, document);

            app::PathRenderer fresh;
            REQUIRE_MESSAGE(fresh.init(error), error);
            app::PathRevision freshRevision;
            freshRevision.markAll(document.keyframes.size());
            fresh.update(path, document, freshRevision);
            const std::vector<unsigned char> reference = render(fresh, path, document);
            const std::size_t differing = static_cast<std::size_t>(
                std::mismatch(updated.begin(), updated.end(), reference.begin()).first - updated.begin());
            CHECK(updated == reference);
            if (updated != reference) MESSAGE("first differing byte " << differing);
            // The moved key must show: the picture differs from the one before the move.
            Document unmoved = sceneDocument(scene);
            const campath::CameraPath unmovedPath(unmoved);
            app::PathRenderer before;
            REQUIRE_MESSAGE(before.init(error), error);
            app::PathRevision beforeRevision;
            beforeRevision.markAll(unmoved.keyframes.size());
            before.update(unmovedPath, unmoved, beforeRevision);
            CHECK(render(before, unmovedPath, unmoved) != reference);
            renderer.destroy();
            fresh.destroy();
            before.destroy();
        }
    }
}

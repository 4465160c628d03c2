#include "path_renderer.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "campath/camera_frame.h"
#include "campath/tangents.h"
#include "gl_program.h"

namespace app {
namespace {

const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uViewProjection;
void main() { gl_Position = uViewProjection * vec4(aPosition, 1.0); }
)";

const char* kLineFragment = R"(#version 330 core
uniform vec3 uColour;
out vec4 fragColour;
void main() { fragColour = vec4(uColour, 1.0); }
)";

constexpr int kGlyphVertices = 20;   // 10 line segments per keyframe glyph
constexpr int kLookVertices = 2;     // one line per key
constexpr double kDegrees = 3.14159265358979323846 / 180.0;

void push(std::vector<float>& v, const glm::dvec3& p) {
    v.push_back(static_cast<float>(p.x));
    v.push_back(static_cast<float>(p.y));
    v.push_back(static_cast<float>(p.z));
}

void pushLine(std::vector<float>& v, const glm::dvec3& a, const glm::dvec3& b) {
    push(v, a);
    push(v, b);
}

// A camera frustum glyph: apex at the eye, an image rectangle `depth` ahead, a triangle on top.
void appendFrustum(std::vector<float>& v, const glm::dvec3& eye, const campath::CameraFrame& f, double fovDegrees,
                   double depth) {
    const double halfHeight = depth * std::min(std::tan(std::clamp(fovDegrees, 1.0, 170.0) * 0.5 * kDegrees), 1.2);
    const double halfWidth = halfHeight * 1.5;
    const glm::dvec3 centre = eye + f.forward * depth;
    const glm::dvec3 r = f.right * halfWidth, u = f.up * halfHeight;
    const glm::dvec3 c[4] = {centre - r - u, centre + r - u, centre + r + u, centre - r + u};
    for (int i = 0; i < 4; ++i) pushLine(v, eye, c[i]);
    for (int i = 0; i < 4; ++i) pushLine(v, c[i], c[(i + 1) % 4]);
    const glm::dvec3 tip = centre + f.up * (halfHeight * 1.7);
    pushLine(v, c[3], tip);
    pushLine(v, tip, c[2]);
}

campath::CameraFrame keyFrame(const std::vector<campath::Keyframe>& keys, std::size_t i) {
    const glm::dvec3 forward = campath::viewDirection(keys, i);
    glm::dvec3 reference = glm::cross(forward, glm::dvec3(0, 1, 0));
    if (glm::length(reference) < 1e-6) reference = glm::dvec3(1, 0, 0);
    return campath::makeFrame(forward, reference, keys[i].roll);
}

}  // namespace

bool PathRenderer::init(std::string& error) {
    program_ = buildProgram(kLineVertex, kLineFragment, error);
    if (!program_) return false;
    viewProjectionLoc_ = glGetUniformLocation(program_, "uViewProjection");
    colourLoc_ = glGetUniformLocation(program_, "uColour");
    GLuint* vaos[] = {&pathVao_, &glyphVao_, &lookVao_, &dynamicVao_};
    GLuint* vbos[] = {&pathVbo_, &glyphVbo_, &lookVbo_, &dynamicVbo_};
    for (int i = 0; i < 4; ++i) {
        glGenVertexArrays(1, vaos[i]);
        glGenBuffers(1, vbos[i]);
        glBindVertexArray(*vaos[i]);
        glBindBuffer(GL_ARRAY_BUFFER, *vbos[i]);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    }
    glBindVertexArray(0);
    GLfloat range[2] = {1.0f, 1.0f};
    glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
    maxLineWidth_ = std::max(1.0f, range[1]);
    while (glGetError() != GL_NO_ERROR) {
    }
    return true;
}

void PathRenderer::destroy() {
    GLuint vaos[] = {pathVao_, glyphVao_, lookVao_, dynamicVao_};
    GLuint vbos[] = {pathVbo_, glyphVbo_, lookVbo_, dynamicVbo_};
    glDeleteVertexArrays(4, vaos);
    glDeleteBuffers(4, vbos);
    glDeleteProgram(program_);
    program_ = 0;
}

void PathRenderer::uploadSegments(const campath::CameraPath& path, std::size_t first, std::size_t last) {
    scratch_.clear();
    for (std::size_t i = first; i <= last; ++i) {
        for (int j = 0; j < kPathSamplesPerSegment; ++j)
            push(scratch_, path.curvePoint(i, static_cast<double>(j) / kPathSamplesPerSegment));
        if (i + 1 == segmentCount_) push(scratch_, path.curvePoint(i, 1.0));
    }
    const GLintptr offset = static_cast<GLintptr>(first * kPathSamplesPerSegment * 3 * sizeof(float));
    glBindBuffer(GL_ARRAY_BUFFER, pathVbo_);
    glBufferSubData(GL_ARRAY_BUFFER, offset, static_cast<GLsizeiptr>(scratch_.size() * sizeof(float)), scratch_.data());
}

void PathRenderer::uploadKeys(const campath::CameraPath& path, const campath::Document& document, std::size_t first,
                              std::size_t last) {
    (void)path;
    const std::vector<campath::Keyframe>& keys = document.keyframes.keys();
    scratch_.clear();
    for (std::size_t i = first; i <= last; ++i)
        appendFrustum(scratch_, keys[i].position, keyFrame(keys, i), keys[i].fov, kGlyphDepth);
    glBindBuffer(GL_ARRAY_BUFFER, glyphVbo_);
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(first * kGlyphVertices * 3 * sizeof(float)),
                    static_cast<GLsizeiptr>(scratch_.size() * sizeof(float)), scratch_.data());
    scratch_.clear();
    for (std::size_t i = first; i <= last; ++i) pushLine(scratch_, keys[i].position, keys[i].lookAt);
    glBindBuffer(GL_ARRAY_BUFFER, lookVbo_);
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(first * kLookVertices * 3 * sizeof(float)),
                    static_cast<GLsizeiptr>(scratch_.size() * sizeof(float)), scratch_.data());
}

void PathRenderer::update(const campath::CameraPath& path, const campath::Document& document, PathChange& change) {
    if (!change.any()) return;
    const std::size_t keys = document.keyframes.size();
    const std::size_t segments = path.segmentCount();
    if (change.all || keys != keyCount_ || segments != segmentCount_) {
        keyCount_ = keys;
        segmentCount_ = segments;
        glBindBuffer(GL_ARRAY_BUFFER, pathVbo_);
        glBufferData(GL_ARRAY_BUFFER,
                     static_cast<GLsizeiptr>((segments * kPathSamplesPerSegment + 1) * 3 * sizeof(float)), nullptr,
                     GL_DYNAMIC_DRAW);
        glBindBuffer(GL_ARRAY_BUFFER, glyphVbo_);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>((keys * kGlyphVertices + 1) * 3 * sizeof(float)),
                     nullptr, GL_DYNAMIC_DRAW);
        glBindBuffer(GL_ARRAY_BUFFER, lookVbo_);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>((keys * kLookVertices + 1) * 3 * sizeof(float)),
                     nullptr, GL_DYNAMIC_DRAW);
        if (segments > 0) uploadSegments(path, 0, segments - 1);
        if (keys > 0) uploadKeys(path, document, 0, keys - 1);
    } else if (change.keys && keys > 0) {
        // A key's position feeds the tangents of its neighbours (Catmull-Rom) and the view fallback,
        // so segments k-2 .. k+1 and glyphs k-1 .. k+1 may change.
        const std::size_t lastKey = std::min(change.lastKey, keys - 1);
        const std::size_t firstKey = std::min(change.firstKey, lastKey);
        if (segments > 0) {
            const std::size_t first = firstKey >= 2 ? firstKey - 2 : 0;
            const std::size_t last = std::min(lastKey + 1, segments - 1);
            if (first <= last) uploadSegments(path, first, last);
        }
        uploadKeys(path, document, firstKey >= 1 ? firstKey - 1 : 0, std::min(lastKey + 1, keys - 1));
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    change.clear();
}

void PathRenderer::drawLines(GLuint vao, GLenum mode, GLint first, GLsizei count, const float colour[3],
                             float width) const {
    if (count <= 0) return;
    glUniform3fv(colourLoc_, 1, colour);
    glLineWidth(std::min(width, maxLineWidth_));
    glBindVertexArray(vao);
    glDrawArrays(mode, first, count);
}

void PathRenderer::draw(const glm::mat4& viewProjection, const glm::dvec3& eye, const ViewToggles& toggles,
                        const campath::CameraPath& path,
                        const campath::Document& document, const std::optional<campath::CameraPose>& pathCamera) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glUseProgram(program_);
    glUniformMatrix4fv(viewProjectionLoc_, 1, GL_FALSE, glm::value_ptr(viewProjection));
    const std::size_t keys = std::min(keyCount_, document.keyframes.size());
    const std::size_t current = document.keyframes.current();

    if (toggles.path && segmentCount_ > 0)
        drawLines(pathVao_, GL_LINE_STRIP, 0, static_cast<GLsizei>(segmentCount_ * kPathSamplesPerSegment + 1),
                  kPathColour, 2.0f);
    if (toggles.lookAtLines) drawLines(lookVao_, GL_LINES, 0, static_cast<GLsizei>(keys * kLookVertices), kLookAtColour, 1.0f);
    if (toggles.keyframes) {
        // All glyphs but the current one, which is drawn highlighted (unless the eye sits in it).
        const std::size_t split = std::min(current, keys);
        drawLines(glyphVao_, GL_LINES, 0, static_cast<GLsizei>(split * kGlyphVertices), kKeyColour, 1.0f);
        if (split + 1 < keys)
            drawLines(glyphVao_, GL_LINES, static_cast<GLint>((split + 1) * kGlyphVertices),
                      static_cast<GLsizei>((keys - split - 1) * kGlyphVertices), kKeyColour, 1.0f);
        const double nearEye = kGlyphDepth * 1.5;
        if (current < keys && glm::length(document.keyframes[current].position - eye) > nearEye) {
            glDisable(GL_DEPTH_TEST);  // the current key stays visible behind walls
            drawLines(glyphVao_, GL_LINES, static_cast<GLint>(current * kGlyphVertices), kGlyphVertices,
                      kCurrentKeyColour, 2.5f);
            glEnable(GL_DEPTH_TEST);
        }
    }

    // Per-frame geometry: tangent handles and the path camera (a few dozen vertices).
    scratch_.clear();
    GLsizei handleVertices = 0;
    if (toggles.tangentHandles && current < keys && current < path.keyframeCount()) {
        const glm::dvec3 p = document.keyframes[current].position;
        const glm::dvec3 t = path.keyTangent(current) / 3.0;  // Bezier control points P -+ T/3
        pushLine(scratch_, p - t, p + t);
        handleVertices = 2;
    }
    GLsizei cameraVertices = 0;
    if (pathCamera && glm::length(pathCamera->position - eye) > kGlyphDepth * 3.0) {
        appendFrustum(scratch_, pathCamera->position, pathCamera->frame, pathCamera->fov, kGlyphDepth * 2.0);
        pushLine(scratch_, pathCamera->position, pathCamera->lookAt);
        cameraVertices = kGlyphVertices + 2;
    }
    if (!scratch_.empty()) {
        glBindBuffer(GL_ARRAY_BUFFER, dynamicVbo_);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scratch_.size() * sizeof(float)), scratch_.data(),
                     GL_STREAM_DRAW);
        glDisable(GL_DEPTH_TEST);
        drawLines(dynamicVao_, GL_LINES, 0, handleVertices, kTangentColour, 2.0f);
        glEnable(GL_DEPTH_TEST);
        drawLines(dynamicVao_, GL_LINES, handleVertices, cameraVertices, kPathCameraColour, 2.0f);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
    }
    glLineWidth(1.0f);
    glBindVertexArray(0);
}

}  // namespace app

#include "gfx/path_renderer.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "campath/camera_frame.h"
#include "campath/tangents.h"
#include "gfx/gl_program.h"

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
// Segments (or keys) built into scratch_ per glBufferSubData: bounds the upload buffer (~200 KB)
// whatever the path's size, instead of a CPU copy of the whole geometry.
constexpr std::size_t kUploadChunk = 1024;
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
    glGenVertexArrays(1, &dotVao_);
    glGenBuffers(1, &dotVbo_);
    glGenBuffers(1, &dotIbo_);
    glBindVertexArray(dotVao_);
    glBindBuffer(GL_ARRAY_BUFFER, dotVbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, dotIbo_);
    glBindVertexArray(pathVao_);
    glGenBuffers(1, &pathIbo_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, pathIbo_);  // part of the path VAO's state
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
    glDeleteBuffers(1, &pathIbo_);
    glDeleteBuffers(1, &dotVbo_);
    glDeleteBuffers(1, &dotIbo_);
    glDeleteVertexArrays(1, &dotVao_);
    glDeleteProgram(program_);
    program_ = 0;
}

void PathRenderer::uploadSegments(const campath::CameraPath& path, std::size_t first, std::size_t last) {
    glBindBuffer(GL_ARRAY_BUFFER, pathVbo_);
    const int S = kPathSamplesPerSegment;
    for (std::size_t chunk = first; chunk <= last; chunk += kUploadChunk) {
        const std::size_t end = std::min(last, chunk + kUploadChunk - 1);
        scratch_.clear();
        for (std::size_t i = chunk; i <= end; ++i) {
            for (int j = 0; j < S; ++j) push(scratch_, path.curvePoint(i, static_cast<double>(j) / S));
            if (i + 1 == segmentCount_) push(scratch_, path.curvePoint(i, 1.0));
            const float* start = &scratch_[(i - chunk) * S * 3];
            const float* middle = start + (S / 2) * 3;
            pathProbes_[2 * i] = glm::vec3(start[0], start[1], start[2]);
            pathProbes_[2 * i + 1] = glm::vec3(middle[0], middle[1], middle[2]);
            if (i + 1 == segmentCount_) {
                const float* e = start + S * 3;
                pathProbes_[2 * i + 2] = glm::vec3(e[0], e[1], e[2]);
            }
        }
        const GLintptr offset = static_cast<GLintptr>(chunk * S * 3 * sizeof(float));
        glBufferSubData(GL_ARRAY_BUFFER, offset, static_cast<GLsizeiptr>(scratch_.size() * sizeof(float)),
                        scratch_.data());
    }
}

void PathRenderer::uploadKeys(const campath::CameraPath& path, const campath::Document& document, std::size_t first,
                              std::size_t last) {
    (void)path;
    const std::vector<campath::Keyframe>& keys = document.keyframes.keys();
    keyPositions_.resize(keys.size());
    for (std::size_t i = first; i <= last; ++i) keyPositions_[i] = glm::vec3(keys[i].position);
    glBindBuffer(GL_ARRAY_BUFFER, dotVbo_);
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(first * 3 * sizeof(float)),
                    static_cast<GLsizeiptr>((last - first + 1) * 3 * sizeof(float)), &keyPositions_[first].x);
    for (std::size_t chunk = first; chunk <= last; chunk += kUploadChunk) {
        const std::size_t end = std::min(last, chunk + kUploadChunk - 1);
        scratch_.clear();
        for (std::size_t i = chunk; i <= end; ++i)
            appendFrustum(scratch_, keys[i].position, keyFrame(keys, i), keys[i].fov, kGlyphDepth);
        glBindBuffer(GL_ARRAY_BUFFER, glyphVbo_);
        glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(chunk * kGlyphVertices * 3 * sizeof(float)),
                        static_cast<GLsizeiptr>(scratch_.size() * sizeof(float)), scratch_.data());
        scratch_.clear();
        for (std::size_t i = chunk; i <= end; ++i) pushLine(scratch_, keys[i].position, keys[i].lookAt);
        glBindBuffer(GL_ARRAY_BUFFER, lookVbo_);
        glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(chunk * kLookVertices * 3 * sizeof(float)),
                        static_cast<GLsizeiptr>(scratch_.size() * sizeof(float)), scratch_.data());
    }
}

void PathRenderer::update(const campath::CameraPath& path, const campath::Document& document,
                          const PathRevision& revision) {
    if (revision.current() == uploadedRevision_) return;
    const std::size_t keys = document.keyframes.size();
    const std::size_t segments = path.segmentCount();
    const bool rebuilt = revision.rebuiltSince(uploadedRevision_);
    const std::optional<KeyRange> changed = rebuilt ? std::nullopt : revision.keysChangedSince(uploadedRevision_);
    uploadedRevision_ = revision.current();
    if (rebuilt || keys != keyCount_ || segments != segmentCount_) {
        keyCount_ = keys;
        segmentCount_ = segments;
        pathProbes_.assign(2 * segments + 1, glm::vec3(0.0f));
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
        glBindBuffer(GL_ARRAY_BUFFER, dotVbo_);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>((keys + 1) * 3 * sizeof(float)), nullptr, GL_DYNAMIC_DRAW);
        if (segments > 0) uploadSegments(path, 0, segments - 1);
        if (keys > 0) uploadKeys(path, document, 0, keys - 1);
    } else if (changed && keys > 0) {
        // A key's position feeds the tangents of its neighbours (Catmull-Rom) and the view fallback,
        // so segments k-2 .. k+1 and glyphs k-1 .. k+1 may change.
        const std::size_t lastKey = std::min(changed->last, keys - 1);
        const std::size_t firstKey = std::min(changed->first, lastKey);
        if (segments > 0) {
            const std::size_t first = firstKey >= 2 ? firstKey - 2 : 0;
            const std::size_t last = std::min(lastKey + 1, segments - 1);
            if (first <= last) uploadSegments(path, first, last);
        }
        uploadKeys(path, document, firstKey >= 1 ? firstKey - 1 : 0, std::min(lastKey + 1, keys - 1));
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void PathRenderer::drawLines(GLuint vao, GLenum mode, GLint first, GLsizei count, const float colour[3],
                             float width) const {
    if (count <= 0) return;
    glUniform3fv(colourLoc_, 1, colour);
    glLineWidth(std::min(width, maxLineWidth_));
    glBindVertexArray(vao);
    glDrawArrays(mode, first, count);
}

namespace {

constexpr GLuint kRestart = 0xFFFFFFFFu;

// Clip-space position and whether it is in front of the eye.
struct Projected {
    glm::vec2 pixel{0.0f};
    glm::vec4 clip{0.0f};
    bool front = false;
};

Projected projectPoint(const glm::mat4& viewProjection, const glm::vec3& p, float width, float height) {
    Projected r;
    r.clip = viewProjection * glm::vec4(p, 1.0f);
    r.front = r.clip.w > 1e-3f;
    if (r.front) r.pixel = glm::vec2((r.clip.x / r.clip.w) * 0.5f * width, (r.clip.y / r.clip.w) * 0.5f * height);
    return r;
}

// All of the points are off the same side of the view volume.
bool allOutside(const Projected* p, int n) {
    for (int axis = 0; axis < 3; ++axis) {
        bool below = true, above = true;
        for (int i = 0; i < n; ++i) {
            const float v = axis == 0 ? p[i].clip.x : axis == 1 ? p[i].clip.y : p[i].clip.w;
            const float w = p[i].clip.w;
            if (axis == 2) {
                below = below && w <= 1e-3f;
                above = false;
            } else {
                below = below && v < -1.1f * w;
                above = above && v > 1.1f * w;
            }
        }
        if (below || above) return true;
    }
    return false;
}

}  // namespace

GLsizei PathRenderer::selectPathLines(const glm::mat4& viewProjection, float width, float height,
                                     std::size_t current) {
    pathIndices_.clear();
    const int S = kPathSamplesPerSegment;
    const bool thin = segmentCount_ > kAllPathLinesUpTo;
    if (thin) pathCells_.reset(width, height, kPathCellPixels, kPathCellPixels);
    const float hx = 0.5f * width, hy = 0.5f * height;  // Projected::pixel is centred
    bool open = false;  // a strip is running
    Projected p[3];
    if (segmentCount_ > 0) p[2] = projectPoint(viewProjection, pathProbes_[0], width, height);
    for (std::size_t i = 0; i < segmentCount_; ++i) {
        const std::size_t base = i * S;
        p[0] = p[2];  // segment i starts where segment i - 1 ends (the same sample)
        p[1] = projectPoint(viewProjection, pathProbes_[2 * i + 1], width, height);
        p[2] = projectPoint(viewProjection, pathProbes_[2 * i + 2], width, height);
        if (allOutside(p, 3)) {
            if (open) pathIndices_.push_back(kRestart);
            open = false;
            continue;
        }
        const bool front = p[0].front && p[1].front && p[2].front;
        // The density test first: most segments of a dense path end there, before their line count.
        if (thin && front) {
            const bool near = (current >= i ? current - i : i - current) <= kLookAtWindow;
            const float ax = p[0].pixel.x + hx, ay = p[0].pixel.y + hy, mx = p[1].pixel.x + hx,
                        my = p[1].pixel.y + hy, bx = p[2].pixel.x + hx, by = p[2].pixel.y + hy;
            // Probed at the three samples and halfway between them (a full walk along the lines
            // costs more than the lines it saves).
            const bool covered = pathCells_.taken(ax, ay) && pathCells_.taken(mx, my) && pathCells_.taken(bx, by) &&
                                 pathCells_.taken(0.5f * (ax + mx), 0.5f * (ay + my)) &&
                                 pathCells_.taken(0.5f * (mx + bx), 0.5f * (my + by));
            if (!near && covered) {
                if (open) pathIndices_.push_back(kRestart);
                open = false;
                continue;
            }
            pathCells_.takeLine(ax, ay, mx, my);
            pathCells_.takeLine(mx, my, bx, by);
        }
        int lines = S;
        if (front) {
            const float pixels = glm::length(p[1].pixel - p[0].pixel) + glm::length(p[2].pixel - p[1].pixel);
            lines = std::clamp(static_cast<int>(std::ceil(pixels / kPathPixelsPerLine)), 1, S);
            while (S % lines) ++lines;  // a divisor of S: the samples are evenly spaced
        }
        if (!open) pathIndices_.push_back(static_cast<GLuint>(base));
        for (int j = 1; j <= lines; ++j) pathIndices_.push_back(static_cast<GLuint>(base + j * (S / lines)));
        open = true;
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, pathIbo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(pathIndices_.size() * sizeof(GLuint)),
                 pathIndices_.data(), GL_STREAM_DRAW);
    return static_cast<GLsizei>(pathIndices_.size());
}

void PathRenderer::selectGlyphs(const glm::mat4& viewProjection, float width, float height, std::size_t current) {
    rangeFirst_.clear();
    rangeCount_.clear();
    dotIndices_.clear();
    const int glyphColumns = static_cast<int>(width) / kGlyphCellPixels + 1;
    const int glyphRows = static_cast<int>(height) / kGlyphCellPixels + 1;
    const int dotColumns = static_cast<int>(width) / kDotCellPixels + 1;
    const int dotRows = static_cast<int>(height) / kDotCellPixels + 1;
    glyphCells_.assign(static_cast<std::size_t>(glyphColumns * glyphRows), 0);
    dotCells_.assign(static_cast<std::size_t>(dotColumns * dotRows), 0);
    const float pixelsPerUnit = viewProjection[1][1] * 0.5f * height;  // at depth w = 1
    for (std::size_t i = 0; i < keyCount_ && i < keyPositions_.size(); ++i) {
        if (i == current) continue;
        const Projected p = projectPoint(viewProjection, keyPositions_[i], width, height);
        if (!p.front) continue;
        const float w = p.clip.w;
        const float size = static_cast<float>(kGlyphDepth) * pixelsPerUnit / w;
        const float reach = w * (1.0f + 2.0f * size / std::max(1.0f, height));  // a glyph reaches past its centre
        if (std::abs(p.clip.x) > reach || std::abs(p.clip.y) > reach) continue;
        const float x = std::clamp(p.pixel.x + 0.5f * width, 0.0f, width - 1.0f);
        const float y = std::clamp(p.pixel.y + 0.5f * height, 0.0f, height - 1.0f);
        const bool all = keyCount_ <= kAllGlyphsUpTo;
        if (all || size >= kMinGlyphPixels) {
            unsigned char& cell = glyphCells_[static_cast<std::size_t>(static_cast<int>(y) / kGlyphCellPixels * glyphColumns +
                                                                       static_cast<int>(x) / kGlyphCellPixels)];
            if (!cell || all) {
                cell = 1;
                const GLint first = static_cast<GLint>(i * kGlyphVertices);
                if (!rangeFirst_.empty() && rangeFirst_.back() + rangeCount_.back() == first) {
                    rangeCount_.back() += kGlyphVertices;
                } else {
                    rangeFirst_.push_back(first);
                    rangeCount_.push_back(kGlyphVertices);
                }
                continue;
            }
        }
        unsigned char& dot = dotCells_[static_cast<std::size_t>(static_cast<int>(y) / kDotCellPixels * dotColumns +
                                                                static_cast<int>(x) / kDotCellPixels)];
        if (!dot) {
            dot = 1;
            dotIndices_.push_back(static_cast<GLuint>(i));
        }
    }
}

void PathRenderer::setSelectedKeys(const std::vector<std::size_t>& keys, std::uint64_t revision) {
    if (revision == selectedRevision_) return;
    selectedRevision_ = revision;
    selectedFirst_.clear();
    selectedCount_.clear();
    for (const std::size_t k : keys) {  // ascending, so the runs are too (draw relies on it)
        selectedFirst_.push_back(static_cast<GLint>(k * kGlyphVertices));
        selectedCount_.push_back(static_cast<GLsizei>(kGlyphVertices));
    }
}

void PathRenderer::draw(const glm::mat4& viewProjection, float viewportWidth, float viewportHeight,
                        const glm::dvec3& eye, const ViewToggles& toggles, const campath::CameraPath& path,
                        const campath::Document& document, const std::optional<campath::CameraPose>& pathCamera) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glUseProgram(program_);
    glUniformMatrix4fv(viewProjectionLoc_, 1, GL_FALSE, glm::value_ptr(viewProjection));
    const std::size_t keys = std::min(keyCount_, document.keyframes.size());
    const std::size_t current = document.keyframes.current();

    if (toggles.path && segmentCount_ > 0) {
        glBindVertexArray(pathVao_);
        const GLsizei count = selectPathLines(viewProjection, viewportWidth, viewportHeight, current);
        if (count > 1) {
            glUniform3fv(colourLoc_, 1, kPathColour);
            glLineWidth(std::min(2.0f, maxLineWidth_));
            glEnable(GL_PRIMITIVE_RESTART);
            glPrimitiveRestartIndex(kRestart);
            glDrawElements(GL_LINE_STRIP, count, GL_UNSIGNED_INT, nullptr);
            glDisable(GL_PRIMITIVE_RESTART);
        }
    }
    if (toggles.lookAtLines && keys > 0) {
        std::size_t first = 0, last = keys - 1;
        if (keys > kAllLookAtLinesUpTo && current < keys) {
            first = current > kLookAtWindow ? current - kLookAtWindow : 0;
            last = std::min(keys - 1, current + kLookAtWindow);
        }
        drawLines(lookVao_, GL_LINES, static_cast<GLint>(first * kLookVertices),
                  static_cast<GLsizei>((last - first + 1) * kLookVertices), kLookAtColour, 1.0f);
    }
    if (toggles.keyframes) {
        selectGlyphs(viewProjection, viewportWidth, viewportHeight, current);
        if (!dotIndices_.empty()) {
            glUniform3fv(colourLoc_, 1, kKeyColour);
            glPointSize(4.0f);
            glBindVertexArray(dotVao_);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(dotIndices_.size() * sizeof(GLuint)),
                         dotIndices_.data(), GL_STREAM_DRAW);
            glDrawElements(GL_POINTS, static_cast<GLsizei>(dotIndices_.size()), GL_UNSIGNED_INT, nullptr);
        }
        if (!rangeFirst_.empty()) {
            glUniform3fv(colourLoc_, 1, kKeyColour);
            glLineWidth(1.0f);
            glBindVertexArray(glyphVao_);
            glMultiDrawArrays(GL_LINES, rangeFirst_.data(), rangeCount_.data(), static_cast<GLsizei>(rangeFirst_.size()));
        }
        // The current key is highlighted unless the eye sits in it (its frustum would fill the view:
        // the editor opens with the free camera at key 1).
        const bool eyeInCurrent = current < keys && glm::length(document.keyframes[current].position - eye) <= kGlyphDepth * 1.5;
        // The selected keys in the selection colour (over the plain glyphs; the current key's
        // highlight on top). The runs are ascending: those of keys that exist, split around the
        // current key's run when the eye sits in it.
        if (!selectedFirst_.empty()) {
            const auto end = std::lower_bound(selectedFirst_.begin(), selectedFirst_.end(),
                                              static_cast<GLint>(keys * kGlyphVertices));
            auto skip = end;
            if (eyeInCurrent) {
                skip = std::lower_bound(selectedFirst_.begin(), end, static_cast<GLint>(current * kGlyphVertices));
                if (skip != end && *skip != static_cast<GLint>(current * kGlyphVertices)) skip = end;
            }
            glUniform3fv(colourLoc_, 1, kSelectedKeyColour);
            glLineWidth(std::min(2.0f, maxLineWidth_));
            glBindVertexArray(glyphVao_);
            const auto drawRuns = [&](std::vector<GLint>::const_iterator from, std::vector<GLint>::const_iterator to) {
                const std::size_t first = static_cast<std::size_t>(from - selectedFirst_.cbegin());
                if (to > from)
                    glMultiDrawArrays(GL_LINES, selectedFirst_.data() + first, selectedCount_.data() + first,
                                      static_cast<GLsizei>(to - from));
            };
            drawRuns(selectedFirst_.cbegin(), skip);
            drawRuns(skip == end ? end : skip + 1, end);
        }
        // The current key: highlighted, visible behind walls, unless the eye sits in it.
        if (current < keys && !eyeInCurrent) {
            glDisable(GL_DEPTH_TEST);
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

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

// Keys packed into scratch_ per glBufferSubData: bounds the upload buffer (64 KB) whatever the
// path's size, instead of a CPU copy of all records.
constexpr std::size_t kUploadChunk = 1024;

// Call fn(first, last) for the indices lo..hi of a list of n (n > 0): clamped to [0, n) when
// !wrap, taken modulo n (at most two runs; all of them once when the range covers n) when wrap.
template <class Fn>
void forRange(long long lo, long long hi, std::size_t n, bool wrap, Fn fn) {
    const long long count = static_cast<long long>(n);
    if (hi < lo) return;
    if (!wrap) {
        lo = std::max(lo, 0LL);
        hi = std::min(hi, count - 1);
        if (lo <= hi) fn(static_cast<std::size_t>(lo), static_cast<std::size_t>(hi));
        return;
    }
    if (hi - lo + 1 >= count) {
        fn(std::size_t{0}, n - 1);
        return;
    }
    lo = ((lo % count) + count) % count;
    hi = ((hi % count) + count) % count;
    if (lo <= hi) {
        fn(static_cast<std::size_t>(lo), static_cast<std::size_t>(hi));
    } else {
        fn(static_cast<std::size_t>(lo), n - 1);
        fn(std::size_t{0}, static_cast<std::size_t>(hi));
    }
}

}  // namespace

bool PathRenderer::init(std::string& error) {
    program_ = buildProgram(overlayVertexShader().c_str(), overlayFragmentShader(), error);
    if (!program_) return false;
    lineProgram_ = buildProgram(kLineVertex, overlayFragmentShader(), error);
    if (!lineProgram_) return false;
    viewProjectionLoc_ = glGetUniformLocation(program_, "uViewProjection");
    colourLoc_ = glGetUniformLocation(program_, "uColour");
    modeLoc_ = glGetUniformLocation(program_, "uMode");
    keyCountLoc_ = glGetUniformLocation(program_, "uKeyCount");
    segmentCountLoc_ = glGetUniformLocation(program_, "uSegmentCount");
    glUseProgram(program_);
    glUniform1i(glGetUniformLocation(program_, "uKeys"), 0);
    glUniform1f(glGetUniformLocation(program_, "uGlyphDepth"), static_cast<float>(kGlyphDepth));
    glUseProgram(0);
    lineViewProjectionLoc_ = glGetUniformLocation(lineProgram_, "uViewProjection");
    lineColourLoc_ = glGetUniformLocation(lineProgram_, "uColour");
    glGenBuffers(1, &keyBuffer_);
    glBindBuffer(GL_TEXTURE_BUFFER, keyBuffer_);
    glBufferData(GL_TEXTURE_BUFFER, kBufferBytesPerKey, nullptr, GL_DYNAMIC_DRAW);
    glGenTextures(1, &keyTexture_);
    glBindTexture(GL_TEXTURE_BUFFER, keyTexture_);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, keyBuffer_);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxKeyTexels_);
    glGenVertexArrays(1, &keyVao_);
    glGenVertexArrays(1, &dynamicVao_);
    glGenBuffers(1, &dynamicVbo_);
    glBindVertexArray(dynamicVao_);
    glBindBuffer(GL_ARRAY_BUFFER, dynamicVbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glGenVertexArrays(1, &dotVao_);
    glGenBuffers(1, &dotIbo_);
    glBindVertexArray(dotVao_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, dotIbo_);  // part of the dot VAO's state
    glGenVertexArrays(1, &pathVao_);
    glBindVertexArray(pathVao_);
    glGenBuffers(1, &pathIbo_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, pathIbo_);  // part of the path VAO's state
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    GLfloat range[2] = {1.0f, 1.0f};
    glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
    maxLineWidth_ = std::max(1.0f, range[1]);
    while (glGetError() != GL_NO_ERROR) {
    }
    return true;
}

void PathRenderer::destroy() {
    GLuint vaos[] = {pathVao_, keyVao_, dynamicVao_, dotVao_};
    GLuint buffers[] = {keyBuffer_, dynamicVbo_, pathIbo_, dotIbo_};
    glDeleteVertexArrays(4, vaos);
    glDeleteBuffers(4, buffers);
    glDeleteTextures(1, &keyTexture_);
    glDeleteProgram(program_);
    glDeleteProgram(lineProgram_);
    program_ = lineProgram_ = 0;
}

void PathRenderer::refreshProbes(const campath::CameraPath& path, std::size_t first, std::size_t last) {
    for (std::size_t i = first; i <= last; ++i) {
        pathProbes_[2 * i] = glm::vec3(path.curvePoint(i, 0.0));
        pathProbes_[2 * i + 1] = glm::vec3(path.curvePoint(i, 0.5));
        if (i + 1 == segmentCount_) pathProbes_[2 * i + 2] = glm::vec3(path.curvePoint(i, 1.0));
    }
}

void PathRenderer::uploadKeys(const campath::CameraPath& path, const campath::Document& document, std::size_t first,
                              std::size_t last) {
    const std::vector<campath::Keyframe>& keys = document.keyframes.keys();
    for (std::size_t i = first; i <= last; ++i) keyPositions_[i] = glm::vec3(keys[i].position);
    glBindBuffer(GL_TEXTURE_BUFFER, keyBuffer_);
    for (std::size_t chunk = first; chunk <= last; chunk += kUploadChunk) {
        const std::size_t end = std::min(last, chunk + kUploadChunk - 1);
        packKeyRecords(path, document, chunk, end, kGlyphDepth, scratch_);
        const GLsizeiptr bytes = static_cast<GLsizeiptr>(scratch_.size() * sizeof(float));
        glBufferSubData(GL_TEXTURE_BUFFER, static_cast<GLintptr>(chunk * kBufferBytesPerKey), bytes, scratch_.data());
        uploadedBytes_ += static_cast<std::size_t>(bytes);
    }
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void PathRenderer::update(const campath::CameraPath& path, const campath::Document& document,
                          const PathRevision& revision) {
    if (revision.current() == uploadedRevision_) return;
    const std::size_t keys = document.keyframes.size();
    const std::size_t segments = path.segmentCount();
    const bool rebuilt = revision.rebuiltSince(uploadedRevision_);
    const bool sameShape = keys == documentKeys_ && segments == documentSegments_;
    const bool geometry = revision.geometryChangedSince(uploadedRevision_);
    const std::optional<KeyRange> changed =
        rebuilt || !geometry ? std::nullopt : revision.keysChangedSince(uploadedRevision_);
    uploadedRevision_ = revision.current();
    if (!rebuilt && sameShape && !geometry) return;  // timing only: the geometry on the GPU holds
    if (rebuilt || !sameShape) {
        documentKeys_ = keys;
        documentSegments_ = segments;
        // Keys past what the texture buffer holds are not drawn (GL guarantees 65,536 texels;
        // llvmpipe and desktop drivers hold 2^27 and more, far above the document limit).
        const std::size_t maxKeys = static_cast<std::size_t>(std::max(maxKeyTexels_, 0)) / kKeyTexels;
        keyCount_ = std::min(keys, maxKeys);
        segmentCount_ = keys > maxKeys ? (keyCount_ > 0 ? keyCount_ - 1 : 0) : segments;
        pathProbes_.assign(segmentCount_ > 0 ? 2 * segmentCount_ + 1 : 0, glm::vec3(0.0f));
        keyPositions_.assign(keyCount_, glm::vec3(0.0f));
        glBindBuffer(GL_TEXTURE_BUFFER, keyBuffer_);
        glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(std::max<std::size_t>(keyCount_, 1) * kBufferBytesPerKey),
                     nullptr, GL_DYNAMIC_DRAW);
        glBindBuffer(GL_TEXTURE_BUFFER, 0);
        if (segmentCount_ > 0) refreshProbes(path, 0, segmentCount_ - 1);
        if (keyCount_ > 0) uploadKeys(path, document, 0, keyCount_ - 1);
    } else if (changed && keyCount_ > 0) {
        // A key's position feeds the tangents of its neighbours (Catmull-Rom; the reflected end
        // tangent reads the three end keys) and their view direction: records k-2 .. k+2, and the
        // segments that read them. A closed path wraps (its last segment ends at key 0).
        const bool closed = segments == keys && keyCount_ == keys;
        const long long lo = static_cast<long long>(changed->first) - 2;
        const long long hi = static_cast<long long>(std::min(changed->last, keys - 1)) + 2;
        forRange(lo, hi, keyCount_, closed, [&](std::size_t first, std::size_t last) {
            uploadKeys(path, document, first, last);
        });
        if (segmentCount_ > 0)
            forRange(lo - 1, hi, segmentCount_, closed, [&](std::size_t first, std::size_t last) {
                refreshProbes(path, first, last);
            });
    }
}

void PathRenderer::drawOverlay(OverlayMode what, GLenum mode, GLint first, GLsizei count, const float colour[3],
                               float width) const {
    if (count <= 0) return;
    glUniform1i(modeLoc_, static_cast<int>(what));
    glUniform3fv(colourLoc_, 1, colour);
    glLineWidth(std::min(width, maxLineWidth_));
    glBindVertexArray(keyVao_);
    glDrawArrays(mode, first, count);
}

void PathRenderer::drawDynamic(GLint first, GLsizei count, const float colour[3], float width) const {
    if (count <= 0) return;
    glUniform3fv(lineColourLoc_, 1, colour);
    glLineWidth(std::min(width, maxLineWidth_));
    glBindVertexArray(dynamicVao_);
    glDrawArrays(GL_LINES, first, count);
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
    glUniform1i(keyCountLoc_, static_cast<GLint>(keyCount_));
    glUniform1i(segmentCountLoc_, static_cast<GLint>(segmentCount_));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, keyTexture_);
    const std::size_t keys = std::min(keyCount_, document.keyframes.size());
    const std::size_t current = document.keyframes.current();

    if (toggles.path && segmentCount_ > 0) {
        glBindVertexArray(pathVao_);
        const GLsizei count = selectPathLines(viewProjection, viewportWidth, viewportHeight, current);
        if (count > 1) {
            glUniform1i(modeLoc_, static_cast<int>(OverlayMode::Path));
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
        drawOverlay(OverlayMode::LookAt, GL_LINES, static_cast<GLint>(first * kLookVertices),
                  static_cast<GLsizei>((last - first + 1) * kLookVertices), kLookAtColour, 1.0f);
    }
    if (toggles.keyframes) {
        selectGlyphs(viewProjection, viewportWidth, viewportHeight, current);
        if (!dotIndices_.empty()) {
            glUniform1i(modeLoc_, static_cast<int>(OverlayMode::Dots));
            glUniform3fv(colourLoc_, 1, kKeyColour);
            glPointSize(4.0f);
            glBindVertexArray(dotVao_);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(dotIndices_.size() * sizeof(GLuint)),
                         dotIndices_.data(), GL_STREAM_DRAW);
            glDrawElements(GL_POINTS, static_cast<GLsizei>(dotIndices_.size()), GL_UNSIGNED_INT, nullptr);
        }
        glUniform1i(modeLoc_, static_cast<int>(OverlayMode::Glyphs));
        if (!rangeFirst_.empty()) {
            glUniform3fv(colourLoc_, 1, kKeyColour);
            glLineWidth(1.0f);
            glBindVertexArray(keyVao_);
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
            glBindVertexArray(keyVao_);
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
            drawOverlay(OverlayMode::Glyphs, GL_LINES, static_cast<GLint>(current * kGlyphVertices), kGlyphVertices,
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
        appendLine(scratch_, p - t, p + t);
        handleVertices = 2;
    }
    GLsizei cameraVertices = 0;
    if (pathCamera && glm::length(pathCamera->position - eye) > kGlyphDepth * 3.0) {
        appendFrustum(scratch_, pathCamera->position, pathCamera->frame, pathCamera->fov, kGlyphDepth * 2.0);
        appendLine(scratch_, pathCamera->position, pathCamera->lookAt);
        cameraVertices = kGlyphVertices + 2;
    }
    if (!scratch_.empty()) {
        glUseProgram(lineProgram_);
        glUniformMatrix4fv(lineViewProjectionLoc_, 1, GL_FALSE, glm::value_ptr(viewProjection));
        glBindBuffer(GL_ARRAY_BUFFER, dynamicVbo_);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scratch_.size() * sizeof(float)), scratch_.data(),
                     GL_STREAM_DRAW);
        glDisable(GL_DEPTH_TEST);
        drawDynamic(0, handleVertices, kTangentColour, 2.0f);
        glEnable(GL_DEPTH_TEST);
        drawDynamic(handleVertices, cameraVertices, kPathCameraColour, 2.0f);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
    }
    glLineWidth(1.0f);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
}

}  // namespace app

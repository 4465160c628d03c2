#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glad/gl.h>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "campath/camera_path.h"
#include "campath/document.h"
#include "gfx/path_geometry.h"
#include "model/path_revision.h"
#include "model/screen_cells.h"
#include "model/view_toggles.h"

namespace app {

// Colours of the path overlay (linear RGB in [0, 1]); kPathColour is exact in screenshots (no
// lighting, no blending) so tests can look for it.
inline constexpr float kPathColour[3] = {1.0f, 0.55f, 0.0f};
inline constexpr float kKeyColour[3] = {0.55f, 0.85f, 1.0f};
inline constexpr float kCurrentKeyColour[3] = {1.0f, 0.92f, 0.1f};
// Glyphs of the selected keys (violet: apart from the plain glyphs' light blue and the current yellow).
inline constexpr float kSelectedKeyColour[3] = {0.6f, 0.4f, 1.0f};
inline constexpr float kLookAtColour[3] = {0.80f, 0.80f, 0.88f};
inline constexpr float kTangentColour[3] = {0.2f, 1.0f, 0.45f};
inline constexpr float kPathCameraColour[3] = {1.0f, 0.2f, 0.85f};

// The path polyline addresses kPathSamplesPerSegment curve samples per segment (path_geometry.h;
// the GPU evaluates them). Each frame draws only as many of them as the segment needs on screen (one
// line per kPathPixelsPerLine pixels of its projected length) and skips segments out of view:
// software GL pays about a microsecond per line.
inline constexpr float kPathPixelsPerLine = 10.0f;
// Paths of more than kAllPathLinesUpTo segments are thinned by screen density: a segment whose
// samples (its ends, middle and the points halfway between them) fall in kPathCellPixels cells
// already covered by the segments drawn before it is left out,
// except the segments within kLookAtWindow keys of the current one. A dense path (thousands of
// turns over the same ring on screen) then costs as many lines as the screen has cells on it.
inline constexpr std::size_t kAllPathLinesUpTo = 1000;
inline constexpr float kPathCellPixels = 4.0f;
// Keyframes whose glyph would be smaller than kMinGlyphPixels on screen are drawn as a dot; at most
// one glyph is drawn per kGlyphCellPixels square of the screen and one dot per kDotCellPixels.
// Paths of up to kAllGlyphsUpTo keys always draw every glyph in view.
inline constexpr float kMinGlyphPixels = 14.0f;
inline constexpr std::size_t kAllGlyphsUpTo = 150;
inline constexpr int kGlyphCellPixels = 32;
inline constexpr int kDotCellPixels = 5;
// Paths with more keys than this draw look-at lines only for the keys near the current one
// (kLookAtWindow on each side): a thousand lines to the same point are only clutter.
inline constexpr std::size_t kAllLookAtLinesUpTo = 200;
inline constexpr std::size_t kLookAtWindow = 40;

// Draws the camera path overlay: the path as a polyline of CameraPath::curvePoint samples, a
// frustum glyph per key, look-at lines, the current key's highlight and tangent handles, and the
// path camera. The GPU keeps one 64-byte record per key (path_geometry.h) and builds every vertex
// from it; records are uploaded only where the geometry changed (not after a timing-only edit), so
// a frame costs a few draw calls whatever the number of keys.
class PathRenderer {
public:
    bool init(std::string& error);
    void destroy();
    // Upload what changed since the revision uploaded last (everything, or the records of the keys
    // around those updated since); nothing when `revision` is still that one or when only timing
    // changed since (PathRevision::geometryChangedSince).
    void update(const campath::CameraPath& path, const campath::Document& document, const PathRevision& revision);
    // Draw with depth testing into the bound viewport (its size in pixels), seen from
    // `eye`. `pathCamera`: the pose to draw as the moving camera (nullopt: none). Glyphs outside the
    // view, smaller than a few pixels, or around the eye are left out.
    void draw(const glm::mat4& viewProjection, float viewportWidth, float viewportHeight, const glm::dvec3& eye,
              const ViewToggles& toggles,
              const campath::CameraPath& path,
              const campath::Document& document, const std::optional<campath::CameraPose>& pathCamera);

    // The selected keys (a colour override list: their glyphs are drawn again in the selection
    // colour after the others, the current key's highlight on top). Kept until set again; pass
    // the selection's revision so an unchanged selection costs nothing. Indices >= the key count
    // are skipped when drawing.
    void setSelectedKeys(const std::vector<std::size_t>& keys, std::uint64_t revision);

    // Bytes of key records uploaded since init (for tests and benchmarks: a timing-only edit adds 0).
    std::size_t uploadedBytes() const { return uploadedBytes_; }
    // Bytes of GL buffer storage the overlay holds per key (the record; the per-frame index lists
    // are not counted).
    static constexpr std::size_t kBufferBytesPerKey = kKeyFloats * sizeof(float);

    // Size of a keyframe glyph (depth of its frustum, scene units).
    static constexpr double kGlyphDepth = 0.8;

private:
    // The CPU-side level-of-detail probes of segments first..last (< segmentCount_).
    void refreshProbes(const campath::CameraPath& path, std::size_t first, std::size_t last);
    // Choose this frame's polyline vertices (indices into the path buffer) and upload them.
    GLsizei selectPathLines(const glm::mat4& viewProjection, float viewportWidth, float viewportHeight,
                            std::size_t current);
    // Choose this frame's glyphs (runs of vertices of the glyph buffer).
    void selectGlyphs(const glm::mat4& viewProjection, float viewportWidth, float viewportHeight, std::size_t current);
    // Upload the records of keys first..last (< keyCount_) and their keyPositions_.
    void uploadKeys(const campath::CameraPath& path, const campath::Document& document, std::size_t first,
                    std::size_t last);
    // Draw `count` overlay vertices from `first` in `mode` (the overlay program is in use).
    void drawOverlay(OverlayMode what, GLenum mode, GLint first, GLsizei count, const float colour[3],
                     float width) const;
    // Draw `count` vertices of the per-frame buffer (the line program is in use).
    void drawDynamic(GLint first, GLsizei count, const float colour[3], float width) const;

    GLuint program_ = 0;  // the overlay: attributeless, reads the key records
    GLint viewProjectionLoc_ = -1, colourLoc_ = -1, modeLoc_ = -1, keyCountLoc_ = -1, segmentCountLoc_ = -1;
    GLuint lineProgram_ = 0;  // plain positions (the per-frame geometry)
    GLint lineViewProjectionLoc_ = -1, lineColourLoc_ = -1;
    GLuint keyBuffer_ = 0, keyTexture_ = 0;  // the key records, as an RGBA32F texture buffer
    GLint maxKeyTexels_ = 0;                 // GL_MAX_TEXTURE_BUFFER_SIZE
    GLuint pathVao_ = 0, pathIbo_ = 0;       // no attributes: the VAOs hold the index buffers
    GLuint keyVao_ = 0;                      // no attributes, no indices (glyphs, look-at lines)
    GLuint dynamicVao_ = 0, dynamicVbo_ = 0;
    // Keys and segments drawn (the document's, unless more than the texture buffer holds: then the
    // first keys that fit and the segments between them).
    std::size_t segmentCount_ = 0;
    std::size_t keyCount_ = 0;
    std::size_t documentKeys_ = 0, documentSegments_ = 0;  // counts of the uploaded path
    std::size_t uploadedBytes_ = 0;
    std::uint64_t uploadedRevision_ = 0;  // PathRevision::current() of the geometry in the buffers (0: none)
    std::vector<float> scratch_;  // reused upload buffer (at most kUploadChunk keys at a time)
    // The curve samples the per-frame level of detail reads: segment i's start (2i) and middle
    // (2i + 1), and the end of the last segment (2 segmentCount_), as floats. The GPU evaluates
    // all samples from the key records.
    std::vector<glm::vec3> pathProbes_;
    std::vector<GLuint> pathIndices_;      // this frame's polyline (line strips with restarts)
    std::vector<glm::vec3> keyPositions_;  // for per-frame glyph culling
    std::uint64_t selectedRevision_ = 0;
    std::vector<GLint> selectedFirst_;     // glyph-buffer runs of the selected keys
    std::vector<GLsizei> selectedCount_;
    std::vector<GLint> rangeFirst_;        // this frame's glyphs, as runs of glyph-buffer vertices
    std::vector<GLsizei> rangeCount_;
    std::vector<GLuint> dotIndices_;       // this frame's dots (keys too small for a glyph)
    std::vector<unsigned char> glyphCells_, dotCells_;  // screen occupancy of this frame
    ScreenCells pathCells_;                             // screen cells the path lines cover this frame
    GLuint dotVao_ = 0, dotIbo_ = 0;
    float maxLineWidth_ = 1.0f;
};

}  // namespace app

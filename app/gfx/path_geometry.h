#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "campath/camera_frame.h"
#include "campath/camera_path.h"
#include "campath/document.h"

namespace app {

// The path overlay's geometry as the GPU builds it: one record per key in a texture buffer
// (RGBA32F texels) and a vertex shader that makes every vertex from gl_VertexID, attributeless:
// - path:   vertex 16 * segment + j is the Hermite curve of the segment at u = j / 16, evaluated
//           from its two keys' positions and baked tangents (CameraPath::curvePoint's curve);
//           vertex 16 * segmentCount is the end of the last segment;
// - glyphs: vertex 20 * key + j is point j of the key's frustum glyph (appendFrustum's order);
// - look-at lines: vertex 2 * key is the key's position, 2 * key + 1 its lookAt point;
// - dots:   vertex key is the key's position.

// Curve samples per segment the path vertex indices address (u = j / kPathSamplesPerSegment).
inline constexpr int kPathSamplesPerSegment = 16;
// Vertices of a keyframe glyph (10 lines) and of a look-at line.
inline constexpr int kGlyphVertices = 20;
inline constexpr int kLookVertices = 2;
// RGBA32F texels per key record (64 bytes):
//   0: position.xyz, glyph half height (scene units)
//   1: baked Hermite tangent T_i.xyz (zero when the path has no such key), lookAt.x
//   2: glyph forward.xyz (unit), lookAt.y
//   3: glyph up.xyz (unit, right = cross(forward, up)), lookAt.z
inline constexpr int kKeyTexels = 4;
inline constexpr int kKeyFloats = 4 * kKeyTexels;

// What the vertex shader draws (its uMode uniform).
enum class OverlayMode : int { Path = 0, Glyphs = 1, LookAt = 2, Dots = 3 };

// The orientation a key's glyph shows: looking along the key's view direction, rolled by its roll.
campath::CameraFrame glyphFrame(const std::vector<campath::Keyframe>& keys, std::size_t i);

// Half height of a frustum glyph `depth` deep (scene units) for a vertical fov in degrees (clamped
// to [1, 170]; at most 1.2 depth); its half width is 1.5 times that.
double glyphHalfHeight(double fovDegrees, double depth);

// Append the line a-b to `out` as two float xyz points (6 floats; GL_LINES vertices).
void appendLine(std::vector<float>& out, const glm::dvec3& a, const glm::dvec3& b);

// Append the 20 vertices (10 lines, 3 floats each) of a camera frustum glyph: apex at the eye, an
// image rectangle `depth` ahead, a triangle on top. The CPU twin of the shader's glyph (used for the
// moving path camera, and by the tests as the reference).
void appendFrustum(std::vector<float>& out, const glm::dvec3& eye, const campath::CameraFrame& frame, double fovDegrees,
                   double depth);

// Write the records of keys first..last (first <= last < document key count) into out
// (kKeyFloats floats per key; out is resized to hold them). `glyphDepth`: the glyph's depth.
void packKeyRecords(const campath::CameraPath& path, const campath::Document& document, std::size_t first,
                    std::size_t last, double glyphDepth, std::vector<float>& out);

// GLSL 330 core sources of the overlay program. The vertex shader reads the records from the
// samplerBuffer uKeys and the ints uMode (OverlayMode), uKeyCount, uSegmentCount (the next key
// after segment s is s + 1, or 0 when s + 1 == uKeyCount: a closed path) and the float
// uGlyphDepth; it writes gl_Position = uViewProjection * world and the world position to vWorld
// (for transform feedback). The fragment shader fills with uColour.
std::string overlayVertexShader();
const char* overlayFragmentShader();

}  // namespace app

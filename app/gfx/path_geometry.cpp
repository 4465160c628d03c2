#include "gfx/path_geometry.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "campath/tangents.h"

namespace app {
namespace {

constexpr double kDegrees = 3.14159265358979323846 / 180.0;


void put(float* texel, const glm::dvec3& v, double w) {
    texel[0] = static_cast<float>(v.x);
    texel[1] = static_cast<float>(v.y);
    texel[2] = static_cast<float>(v.z);
    texel[3] = static_cast<float>(w);
}

}  // namespace

void appendLine(std::vector<float>& out, const glm::dvec3& a, const glm::dvec3& b) {
    for (const glm::dvec3& p : {a, b}) {
        out.push_back(static_cast<float>(p.x));
        out.push_back(static_cast<float>(p.y));
        out.push_back(static_cast<float>(p.z));
    }
}

campath::CameraFrame glyphFrame(const std::vector<campath::Keyframe>& keys, std::size_t i) {
    const glm::dvec3 forward = campath::viewDirection(keys, i);
    glm::dvec3 reference = glm::cross(forward, glm::dvec3(0, 1, 0));
    if (glm::length(reference) < 1e-6) reference = glm::dvec3(1, 0, 0);
    return campath::makeFrame(forward, reference, keys[i].roll);
}

double glyphHalfHeight(double fovDegrees, double depth) {
    return depth * std::min(std::tan(std::clamp(fovDegrees, 1.0, 170.0) * 0.5 * kDegrees), 1.2);
}

void appendFrustum(std::vector<float>& v, const glm::dvec3& eye, const campath::CameraFrame& f, double fovDegrees,
                   double depth) {
    const double halfHeight = glyphHalfHeight(fovDegrees, depth);
    const double halfWidth = halfHeight * 1.5;
    const glm::dvec3 centre = eye + f.forward * depth;
    const glm::dvec3 r = f.right * halfWidth, u = f.up * halfHeight;
    const glm::dvec3 c[4] = {centre - r - u, centre + r - u, centre + r + u, centre - r + u};
    for (int i = 0; i < 4; ++i) appendLine(v, eye, c[i]);
    for (int i = 0; i < 4; ++i) appendLine(v, c[i], c[(i + 1) % 4]);
    const glm::dvec3 tip = centre + f.up * (halfHeight * 1.7);
    appendLine(v, c[3], tip);
    appendLine(v, tip, c[2]);
}

void packKeyRecords(const campath::CameraPath& path, const campath::Document& document, std::size_t first,
                    std::size_t last, double glyphDepth, std::vector<float>& out) {
    out.resize((last - first + 1) * kKeyFloats);
    const std::vector<campath::Keyframe>& keys = document.keyframes.keys();
    const std::size_t baked = path.keyframeCount() == keys.size() ? keys.size() : 0;
    for (std::size_t i = first; i <= last; ++i) {
        const campath::Keyframe& k = keys[i];
        const campath::CameraFrame f = glyphFrame(keys, i);
        const glm::dvec3 tangent = i < baked ? path.keyTangent(i) : glm::dvec3(0.0);
        float* r = &out[(i - first) * kKeyFloats];
        put(r, k.position, glyphHalfHeight(k.fov, glyphDepth));
        put(r + 4, tangent, k.lookAt.x);
        put(r + 8, f.forward, k.lookAt.y);
        put(r + 12, f.up, k.lookAt.z);
    }
}

std::string overlayVertexShader() {
    const std::string S = std::to_string(kPathSamplesPerSegment);
    const std::string G = std::to_string(kGlyphVertices);
    return R"(#version 330 core
uniform samplerBuffer uKeys;
uniform mat4 uViewProjection;
uniform int uMode;
uniform int uKeyCount;
uniform int uSegmentCount;
uniform float uGlyphDepth;
out vec3 vWorld;

vec4 texel(int key, int t) { return texelFetch(uKeys, key * )" +
           std::to_string(kKeyTexels) + R"( + t); }

// Segment s at u = j / S: the cubic Hermite from key s (P0, T0) to the next key (P1, T1), in the
// power form about P0 with D = P1 - P0 (exact in float for nearby keys), so the polynomial works
// on small numbers and only the final add rounds at the scale of the position.
vec3 pathPoint(int id) {
    int s = id / )" + S + R"(;
    int j = id - s * )" + S + R"(;
    if (s >= uSegmentCount) { s = uSegmentCount - 1; j = )" + S + R"(; }
    int next = s + 1 == uKeyCount ? 0 : s + 1;
    vec3 p0 = texel(s, 0).xyz;
    vec3 p1 = texel(next, 0).xyz;
    if (j == 0) return p0;
    if (j == )" + S + R"() return p1;
    float u = float(j) / )" + S + R"(.0;
    vec3 t0 = texel(s, 1).xyz;
    vec3 t1 = texel(next, 1).xyz;
    vec3 d = p1 - p0;
    vec3 a = t0 + t1 - 2.0 * d;
    vec3 b = 3.0 * d - 2.0 * t0 - t1;
    return p0 + ((a * u + b) * u + t0) * u;
}

// Point j of key k's glyph: 0 the eye, 1..4 the image corners (-r-u, +r-u, +r+u, -r+u), 5 the tip.
const int kGlyphPoint[)" + G + R"(] = int[)" + G + R"(](0, 1, 0, 2, 0, 3, 0, 4, 1, 2, 2, 3, 3, 4, 4, 1, 4, 5, 5, 3);
vec3 glyphPoint(int id) {
    int k = id / )" + G + R"(;
    int code = kGlyphPoint[id - k * )" + G + R"(];
    vec4 t0 = texel(k, 0);
    if (code == 0) return t0.xyz;
    vec3 forward = texel(k, 2).xyz;
    vec3 up = texel(k, 3).xyz;
    float halfHeight = t0.w;
    vec3 centre = t0.xyz + forward * uGlyphDepth;
    if (code == 5) return centre + up * (halfHeight * 1.7);
    float sx = (code == 2 || code == 3) ? 1.0 : -1.0;
    float sy = code >= 3 ? 1.0 : -1.0;
    return centre + cross(forward, up) * (sx * halfHeight * 1.5) + up * (sy * halfHeight);
}

vec3 lookPoint(int id) {
    int k = id / 2;
    if (id == 2 * k) return texel(k, 0).xyz;
    return vec3(texel(k, 1).w, texel(k, 2).w, texel(k, 3).w);
}

void main() {
    vec3 p;
    if (uMode == 0) p = pathPoint(gl_VertexID);
    else if (uMode == 1) p = glyphPoint(gl_VertexID);
    else if (uMode == 2) p = lookPoint(gl_VertexID);
    else p = texel(gl_VertexID, 0).xyz;
    vWorld = p;
    gl_Position = uViewProjection * vec4(p, 1.0);
}
)";
}

const char* overlayFragmentShader() {
    return R"(#version 330 core
uniform vec3 uColour;
out vec4 fragColour;
void main() { fragColour = vec4(uColour, 1.0); }
)";
}

}  // namespace app

#include "gfx/splat_renderer.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>

#include "gfx/gl_program.h"

namespace app {
namespace {

// Pass 1, one vertex per splat in back-to-front order (GL_POINTS, rasterizer off, transform
// feedback into projected_): everything a splat needs for its pixels, computed once: the
// projection to a 2D conic (docs/splats.md), its extent and its SH colour.
const char* kProjectVertex = R"(#version 330 core
uniform samplerBuffer uData;   // 3 texels a splat: (x, y, z, opacity), (S00, S01, S02, S11), (S12, S22, -, -)
uniform samplerBuffer uSh;     // uShTexels texels a splat: 3 * (degree + 1)^2 floats, coefficient-major
uniform usamplerBuffer uOrder; // splat indices, back to front
uniform mat4 uView;
uniform mat4 uProj;
uniform vec2 uFocal;           // fx, fy in pixels
uniform vec2 uTanFov;          // tan(fovx / 2), tan(fovy / 2)
uniform vec2 uViewport;        // width, height in pixels
uniform vec2 uOrigin;          // the viewport's lower left corner in window pixels
uniform vec3 uEye;
uniform mat3 uShFrame;
uniform int uShDegree;
uniform int uShTexels;
out vec4 oCentre;              // window coordinates of the mean (pixel centres at i + 0.5), NDC depth, radius (px; 0: culled)
out vec4 oConic;               // (A, B, C) of the quadratic form A dx^2 + 2 B dx dy + C dy^2, opacity
out vec4 oColour;              // rgb, k^2 = 2 ln(255 opacity): alpha >= 1/255 where d^T conic d <= k^2

// Colour from the SH at the unit direction `d` (file axes), coefficients packed 3 floats each into
// texels: coefficient k channel c is float 3k + c. Named texels, no arrays: software GL keeps
// them in registers.
vec3 shColour(int base, vec3 d) {
    vec4 s0 = texelFetch(uSh, base);
    vec3 c = 0.28209479177387814 * s0.xyz;
    if (uShDegree > 0) {
        vec4 s1 = texelFetch(uSh, base + 1), s2 = texelFetch(uSh, base + 2);
        float x = d.x, y = d.y, z = d.z;
        c += -0.4886025119029199 * y * vec3(s0.w, s1.xy) + 0.4886025119029199 * z * vec3(s1.zw, s2.x) -
             0.4886025119029199 * x * s2.yzw;
        if (uShDegree > 1) {
            vec4 s3 = texelFetch(uSh, base + 3), s4 = texelFetch(uSh, base + 4), s5 = texelFetch(uSh, base + 5),
                 s6 = texelFetch(uSh, base + 6);
            float xx = x * x, yy = y * y, zz = z * z, xy = x * y, yz = y * z, xz = x * z;
            c += 1.0925484305920792 * xy * s3.xyz + -1.0925484305920792 * yz * vec3(s3.w, s4.xy) +
                 0.31539156525252005 * (2.0 * zz - xx - yy) * vec3(s4.zw, s5.x) +
                 -1.0925484305920792 * xz * s5.yzw + 0.5462742152960396 * (xx - yy) * s6.xyz;
            if (uShDegree > 2) {
                vec4 s7 = texelFetch(uSh, base + 7), s8 = texelFetch(uSh, base + 8), s9 = texelFetch(uSh, base + 9),
                     s10 = texelFetch(uSh, base + 10), s11 = texelFetch(uSh, base + 11);
                c += -0.5900435899266435 * y * (3.0 * xx - yy) * vec3(s6.w, s7.xy) +
                     2.890611442640554 * xy * z * vec3(s7.zw, s8.x) +
                     -0.4570457994644658 * y * (4.0 * zz - xx - yy) * s8.yzw +
                     0.3731763325901154 * z * (2.0 * zz - 3.0 * xx - 3.0 * yy) * s9.xyz +
                     -0.4570457994644658 * x * (4.0 * zz - xx - yy) * vec3(s9.w, s10.xy) +
                     1.445305721320277 * z * (xx - yy) * vec3(s10.zw, s11.x) +
                     -0.5900435899266435 * x * (xx - 3.0 * yy) * s11.yzw;
            }
        }
    }
    return clamp(c + 0.5, 0.0, 1.0);
}

void main() {
    oCentre = vec4(0.0);
    oConic = vec4(0.0);
    oColour = vec4(0.0);
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    int index = int(texelFetch(uOrder, gl_VertexID).r);
    vec4 t0 = texelFetch(uData, 3 * index);
    vec4 t1 = texelFetch(uData, 3 * index + 1);
    vec4 t2 = texelFetch(uData, 3 * index + 2);
    vec4 cam = uView * vec4(t0.xyz, 1.0);
    float d = -cam.z;  // view depth
    if (d <= 0.2) return;  // the reference's near cull
    vec4 clip = uProj * cam;
    vec3 ndc = clip.xyz / clip.w;
    // Jacobian of the perspective projection at the mean (window pixels per camera unit), with the
    // mean's direction clamped to 1.3 x the half field of view as in the reference implementation.
    vec2 lim = 1.3 * uTanFov;
    vec2 t = clamp(cam.xy / d, -lim, lim);
    mat3 J = mat3(uFocal.x / d, 0.0, 0.0,
                  0.0, uFocal.y / d, 0.0,
                  uFocal.x * t.x / d, uFocal.y * t.y / d, 0.0);
    mat3 S = mat3(t1.x, t1.y, t1.z,
                  t1.y, t1.w, t2.x,
                  t1.z, t2.x, t2.y);
    mat3 M = J * mat3(uView);
    mat3 cov = M * S * transpose(M);
    float a = cov[0][0] + 0.3, b = cov[0][1], c = cov[1][1] + 0.3;  // + the 0.3 px^2 low-pass
    float det = a * c - b * b;
    if (det <= 0.0) return;
    float mid = 0.5 * (a + c);
    float lambda = mid + sqrt(max(0.1, mid * mid - det));
    float radius = ceil(3.0 * sqrt(lambda));
    // Pixels where opacity * exp(power) < 1/255 are skipped anyway: they lie outside the ellipse
    // d^T conic d = k^2 with k^2 = 2 ln(255 opacity), whose bounding box is k sqrt(a) by k sqrt(c).
    // The quad is that box within the +-radius square: the same pixels pass, fewer are shaded.
    float k2 = 2.0 * log(255.0 * t0.w);
    if (k2 <= 0.0) return;  // never reaches 1/255
    vec2 halfSize = min(vec2(radius), sqrt(k2 * vec2(a, c)) + 1.0);
    vec2 centre = uOrigin + (ndc.xy * 0.5 + 0.5) * uViewport;
    // A box wholly outside the viewport shades no pixel: culled here, so pass 2 emits no quad.
    if (any(lessThan(centre + halfSize, uOrigin)) || any(greaterThan(centre - halfSize, uOrigin + uViewport))) return;
    oCentre = vec4(centre, ndc.z, radius);
    oConic = vec4(vec3(c, -b, a) / det, t0.w);
    oColour = vec4(shColour(index * uShTexels, uShFrame * normalize(t0.xyz - uEye)), k2);
}
)";

// Pass 2, one vertex a splat (GL_POINTS, splat k of the order): hands pass 1's texels to the
// geometry shader, which emits the quad of the box pass 1 found around the centre, or nothing for
// a culled splat (radius 0: behind the near plane, off the viewport, never reaching 1/255). One
// vertex and one primitive a culled splat instead of four vertices and two triangles: software GL
// pays per vertex and per triangle (docs/splats.md, "Speed").
const char* kSplatVertex = R"(#version 330 core
uniform samplerBuffer uProjected;  // pass 1's output, 3 texels a splat in drawing order
out vec4 gCentre;
out vec4 gConic;
out vec4 gColour;
void main() {
    int k = gl_VertexID;
    gCentre = texelFetch(uProjected, 3 * k);
    gConic = texelFetch(uProjected, 3 * k + 1);
    gColour = texelFetch(uProjected, 3 * k + 2);
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
)";

const char* kSplatGeometry = R"(#version 330 core
layout(points) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 uViewport;
uniform vec2 uOrigin;
in vec4 gCentre[];
in vec4 gConic[];
in vec4 gColour[];
flat out vec3 vConic;
flat out vec4 vColour;
flat out vec3 vCentre;  // window position of the mean, the reference's square radius (px)
void main() {
    vec4 centre = gCentre[0];
    if (centre.w <= 0.0) return;  // culled in pass 1
    // The quad is the ellipse d^T conic d = k^2 (alpha = 1/255) boxed along its own axes, the
    // eigenvectors of the 2D covariance (the conic's inverse), each half side at most the square's
    // half diagonal (the fragment shader cuts the square): far fewer fragments than an axis-aligned
    // box for an elongated, turned splat, and the same pixels pass.
    float A = gConic[0].x, B = gConic[0].y, C = gConic[0].z;
    float det = A * C - B * B;
    float ca = C / det, cb = -B / det, cc = A / det;  // the 2D covariance
    float mid = 0.5 * (ca + cc);
    float disc = sqrt(max(mid * mid - (ca * cc - cb * cb), 0.0));
    float l1 = mid + disc, l2 = max(mid - disc, 0.0);
    vec2 u = abs(cb) > 1e-9 * (ca + cc) ? normalize(vec2(cb, l1 - ca)) : (ca >= cc ? vec2(1.0, 0.0) : vec2(0.0, 1.0));
    vec2 v = vec2(-u.y, u.x);
    vec2 r = min(sqrt(gColour[0].w * vec2(l1, l2)), vec2(1.4142136 * centre.w)) + 0.5;
    for (int i = 0; i < 4; ++i) {
        vec2 corner = vec2((i & 1) == 0 ? -1.0 : 1.0, (i & 2) == 0 ? -1.0 : 1.0);
        vec2 pixel = centre.xy + corner.x * r.x * u + corner.y * r.y * v;
        gl_Position = vec4((pixel - uOrigin) / uViewport * 2.0 - 1.0, centre.z, 1.0);
        vConic = gConic[0].xyz;
        vColour = vec4(gColour[0].rgb, gConic[0].w);
        vCentre = centre.xyw;
        EmitVertex();
    }
    EndPrimitive();
}
)";

// Premultiplied output for glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA): back-to-front "over".
const char* kSplatFragment = R"(#version 330 core
flat in vec3 vConic;
flat in vec4 vColour;
flat in vec3 vCentre;
out vec4 fragColour;
void main() {
    vec2 d = gl_FragCoord.xy - vCentre.xy;
    if (max(abs(d.x), abs(d.y)) > vCentre.z) discard;  // the reference's square of +-radius pixels
    float power = -0.5 * (vConic.x * d.x * d.x + vConic.z * d.y * d.y) - vConic.y * d.x * d.y;
    if (power > 0.0) discard;
    float alpha = min(0.99, vColour.a * exp(power));
    if (alpha < 1.0 / 255.0) discard;
    fragColour = vec4(vColour.rgb * alpha, alpha);
}
)";

// Depth pass (setWriteDepth): the same quads, writing the splat centre's depth where alpha reaches
// kSplatDepthAlpha, so that overlays drawn later are hidden behind solid splat surfaces.
const char* kDepthFragment = R"(#version 330 core
flat in vec3 vConic;
flat in vec4 vColour;
flat in vec3 vCentre;
out vec4 fragColour;
void main() {
    vec2 d = gl_FragCoord.xy - vCentre.xy;
    float power = -0.5 * (vConic.x * d.x * d.x + vConic.z * d.y * d.y) - vConic.y * d.x * d.y;
    if (power > 0.0 || vColour.a * exp(power) < 0.5) discard;
    fragColour = vec4(0.0);
}
)";

// Reduced resolution: lowFbo_'s premultiplied splats over the caller's viewport, linearly
// filtered (one triangle covering the viewport).
const char* kCompositeVertex = R"(#version 330 core
void main() {
    vec2 p = vec2((gl_VertexID & 1) == 0 ? -1.0 : 3.0, (gl_VertexID & 2) == 0 ? -1.0 : 3.0);
    gl_Position = vec4(p, 0.0, 1.0);
}
)";

const char* kCompositeFragment = R"(#version 330 core
uniform sampler2D uLow;
uniform vec2 uOrigin;  // the viewport's lower left corner and size in window pixels
uniform vec2 uSize;
out vec4 fragColour;
void main() { fragColour = texture(uLow, (gl_FragCoord.xy - uOrigin) / uSize); }
)";

// Points mode: one dot per splat at its mean, colour 0.5 + C0 * f_dc (degree 0), no sort.
const char* kPointVertex = R"(#version 330 core
uniform samplerBuffer uData;
uniform samplerBuffer uSh;
uniform int uShTexels;
uniform mat4 uView;
uniform mat4 uProj;
out vec3 vColour;
void main() {
    vec4 t0 = texelFetch(uData, 3 * gl_VertexID);
    vec3 dc = texelFetch(uSh, gl_VertexID * uShTexels).xyz;
    vColour = clamp(0.5 + 0.28209479177387814 * dc, 0.0, 1.0);
    gl_Position = uProj * uView * vec4(t0.xyz, 1.0);
    gl_PointSize = 2.0;
}
)";

const char* kPointFragment = R"(#version 330 core
in vec3 vColour;
out vec4 fragColour;
void main() { fragColour = vec4(vColour, 1.0); }
)";

// Compiles `vertexSource` and links it alone, capturing oCentre, oConic, oColour interleaved by
// transform feedback. 0 and `error` on failure.
GLuint buildFeedbackProgram(const char* vertexSource, std::string& error) {
    const GLuint vs = glCreateShader(GL_VERTEX_SHADER);
    glShaderSource(vs, 1, &vertexSource, nullptr);
    glCompileShader(vs);
    GLint ok = 0;
    glGetShaderiv(vs, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        glGetShaderInfoLog(vs, sizeof log, nullptr, log);
        error = std::string("splat projection shader: ") + log;
        glDeleteShader(vs);
        return 0;
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    const char* varyings[3] = {"oCentre", "oConic", "oColour"};
    glTransformFeedbackVaryings(program, 3, varyings, GL_INTERLEAVED_ATTRIBS);
    glLinkProgram(program);
    glDeleteShader(vs);
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        error = std::string("splat projection link: ") + log;
        glDeleteProgram(program);
        return 0;
    }
    return program;
}

// Compiles and links vertex, geometry and fragment shaders; 0 and `error` on failure.
GLuint buildGeometryProgram(const char* vertexSource, const char* geometrySource, const char* fragmentSource,
                            std::string& error) {
    const GLenum kinds[3] = {GL_VERTEX_SHADER, GL_GEOMETRY_SHADER, GL_FRAGMENT_SHADER};
    const char* sources[3] = {vertexSource, geometrySource, fragmentSource};
    GLuint shaders[3] = {0, 0, 0};
    const auto cleanup = [&] {
        for (GLuint sh : shaders)
            if (sh) glDeleteShader(sh);
    };
    for (int i = 0; i < 3; ++i) {
        shaders[i] = glCreateShader(kinds[i]);
        glShaderSource(shaders[i], 1, &sources[i], nullptr);
        glCompileShader(shaders[i]);
        GLint ok = 0;
        glGetShaderiv(shaders[i], GL_COMPILE_STATUS, &ok);
        if (!ok) {
            char log[2048] = {};
            glGetShaderInfoLog(shaders[i], sizeof log, nullptr, log);
            error = std::string("splat shader ") + std::to_string(i) + ": " + log;
            cleanup();
            return 0;
        }
    }
    const GLuint program = glCreateProgram();
    for (GLuint sh : shaders) glAttachShader(program, sh);
    glLinkProgram(program);
    cleanup();
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        error = std::string("splat program link: ") + log;
        glDeleteProgram(program);
        return 0;
    }
    return program;
}

// The view turned by more than this (cosine of 0.25 degrees) or moved by more than this fraction of
// the scene's radius since the order in use: ask for a new order.
constexpr float kResortCos = 0.99999048f;
constexpr float kResortMove = 0.002f;

}  // namespace

SplatRenderer::~SplatRenderer() {
    detailSorter_.reset();
    sorter_.reset();
}

bool SplatRenderer::init(std::string& error) {
    projectProgram_ = buildFeedbackProgram(kProjectVertex, error);
    if (!projectProgram_) return false;
    splatProgram_ = buildGeometryProgram(kSplatVertex, kSplatGeometry, kSplatFragment, error);
    if (!splatProgram_) return false;
    pointProgram_ = buildProgram(kPointVertex, kPointFragment, error);
    if (!pointProgram_) return false;
    compositeProgram_ = buildProgram(kCompositeVertex, kCompositeFragment, error);
    if (!compositeProgram_) return false;
    glUseProgram(compositeProgram_);
    glUniform1i(glGetUniformLocation(compositeProgram_, "uLow"), 4);
    cOrigin_ = glGetUniformLocation(compositeProgram_, "uOrigin");
    cSize_ = glGetUniformLocation(compositeProgram_, "uSize");
    glUseProgram(0);
    depthProgram_ = buildGeometryProgram(kSplatVertex, kSplatGeometry, kDepthFragment, error);
    if (!depthProgram_) return false;
    const auto loc = [&](const char* name) { return glGetUniformLocation(projectProgram_, name); };
    uView_ = loc("uView");
    uProj_ = loc("uProj");
    uFocal_ = loc("uFocal");
    uTanFov_ = loc("uTanFov");
    uViewport_ = loc("uViewport");
    uOrigin_ = loc("uOrigin");
    uEye_ = loc("uEye");
    uShFrame_ = loc("uShFrame");
    uShDegree_ = loc("uShDegree");
    uShTexels_ = loc("uShTexels");
    glUseProgram(projectProgram_);
    glUniform1i(loc("uData"), 0);
    glUniform1i(loc("uSh"), 1);
    glUniform1i(loc("uOrder"), 2);
    glUseProgram(splatProgram_);
    glUniform1i(glGetUniformLocation(splatProgram_, "uProjected"), 3);
    sViewport_ = glGetUniformLocation(splatProgram_, "uViewport");
    sOrigin_ = glGetUniformLocation(splatProgram_, "uOrigin");
    glUseProgram(depthProgram_);
    glUniform1i(glGetUniformLocation(depthProgram_, "uProjected"), 3);
    dViewport_ = glGetUniformLocation(depthProgram_, "uViewport");
    dOrigin_ = glGetUniformLocation(depthProgram_, "uOrigin");
    glUseProgram(pointProgram_);
    glUniform1i(glGetUniformLocation(pointProgram_, "uData"), 0);
    glUniform1i(glGetUniformLocation(pointProgram_, "uSh"), 1);
    pView_ = glGetUniformLocation(pointProgram_, "uView");
    pProj_ = glGetUniformLocation(pointProgram_, "uProj");
    glUseProgram(0);

    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &orderBuffer_);
    glGenTextures(1, &orderTexture_);
    glGenBuffers(1, &projectedBuffer_);
    glGenTextures(1, &projectedTexture_);
    glGenBuffers(1, &dataBuffer_);
    glGenBuffers(1, &shBuffer_);
    glGenTextures(1, &dataTexture_);
    glGenTextures(1, &shTexture_);
    return true;
}

void SplatRenderer::destroy() {
    detailSorter_.reset();
    sorter_.reset();
    if (compositeProgram_) glDeleteProgram(compositeProgram_);
    compositeProgram_ = 0;
    if (lowFbo_) glDeleteFramebuffers(1, &lowFbo_);
    if (lowColour_) glDeleteTextures(1, &lowColour_);
    if (lowDepth_) glDeleteRenderbuffers(1, &lowDepth_);
    lowFbo_ = lowColour_ = lowDepth_ = 0;
    lowWidth_ = lowHeight_ = 0;
    if (projectProgram_) glDeleteProgram(projectProgram_);
    if (depthProgram_) glDeleteProgram(depthProgram_);
    depthProgram_ = 0;
    if (splatProgram_) glDeleteProgram(splatProgram_);
    if (pointProgram_) glDeleteProgram(pointProgram_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
    const GLuint buffers[4] = {orderBuffer_, dataBuffer_, shBuffer_, projectedBuffer_};
    glDeleteBuffers(4, buffers);
    const GLuint textures[4] = {dataTexture_, shTexture_, orderTexture_, projectedTexture_};
    glDeleteTextures(4, textures);
    projectProgram_ = projectedBuffer_ = projectedTexture_ = 0;
    splatProgram_ = pointProgram_ = vao_ = orderBuffer_ = dataBuffer_ = shBuffer_ = dataTexture_ = shTexture_ = 0;
    orderTexture_ = 0;
    count_ = 0;
}

void SplatRenderer::clear() {
    sorter_.reset();
    count_ = 0;
    order_.clear();
    ranks_.clear();
    subset_.clear();
    detailSorter_.reset();
    detailIndex_.clear();
    detailOrder_.clear();
    detailKeep_ = 0;
    haveDetailOrder_ = haveDetailRequest_ = detailDirty_ = fullOrderBehind_ = false;
    bufferSource_ = OrderSource::All;
    bufferSize_ = bufferKeep_ = 0;
    haveOrder_ = haveRequest_ = false;
    stats_ = {};
}

bool SplatRenderer::upload(const ScenePoints& points, const SceneSplats& gaussians, std::string& error) {
    clear();
    const std::size_t n = points.positions.size();
    if (n == 0) return true;
    if (gaussians.count() != 0 && (gaussians.count() != n || !gaussians.consistent())) {
        error = "splat data is inconsistent (" + std::to_string(gaussians.count()) + " Gaussians for " +
                std::to_string(n) + " positions)";
        return false;
    }
    if (gaussians.shDegree < 0 || gaussians.shDegree > 3) {
        error = "spherical-harmonic degree " + std::to_string(gaussians.shDegree) + " is not in 0..3";
        return false;
    }
    const bool full = gaussians.count() == n;
    shDegree_ = full ? gaussians.shDegree : 0;
    const int shFloats = 3 * (shDegree_ + 1) * (shDegree_ + 1);
    shTexels_ = (shFloats + 3) / 4;
    GLint maxTexels = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
    if (static_cast<double>(n) * std::max(3, shTexels_) > static_cast<double>(maxTexels)) {
        error = std::to_string(n) + " splats need more than the GL texture buffer limit of " + std::to_string(maxTexels) +
                " texels";
        return false;
    }
    // Per splat: position and opacity, then the 3D covariance Sigma = R S S^T R^T (equation 6).
    std::vector<float> data(n * 12);
    std::vector<float> sh(n * static_cast<std::size_t>(shTexels_) * 4, 0.0f);
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 p = points.positions[i];
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        float* d = &data[i * 12];
        d[0] = p.x, d[1] = p.y, d[2] = p.z;
        glm::mat3 cov;
        if (full) {
            d[3] = gaussians.opacities[i];
            const glm::mat3 r = glm::mat3_cast(glm::normalize(gaussians.rotations[i]));
            const glm::vec3 s = gaussians.scales[i];
            const glm::mat3 m = r * glm::mat3(s.x, 0, 0, 0, s.y, 0, 0, 0, s.z);
            cov = m * glm::transpose(m);
            const std::size_t k = gaussians.coefficients();
            std::copy_n(&gaussians.sh[i * k * 3], k * 3, &sh[i * static_cast<std::size_t>(shTexels_) * 4]);
        } else {
            // Plain points: opaque isotropic splats of 0.01 units, colour from the point's sRGB.
            const glm::u8vec4 c = i < points.colours.size() ? points.colours[i] : glm::u8vec4(255);
            d[3] = c.a / 255.0f;
            cov = glm::mat3(1e-4f);
            for (int ch = 0; ch < 3; ++ch) sh[i * shTexels_ * 4 + ch] = (c[ch] / 255.0f - 0.5f) / 0.28209479177387814f;
        }
        d[4] = cov[0][0], d[5] = cov[0][1], d[6] = cov[0][2], d[7] = cov[1][1];
        d[8] = cov[1][2], d[9] = cov[2][2], d[10] = 0.0f, d[11] = 0.0f;
    }
    shFrame_ = full ? gaussians.shFrame : glm::mat3(1.0f);
    sceneRadius_ = std::max(1e-6f, 0.5f * glm::length(hi - lo));
    glBindBuffer(GL_TEXTURE_BUFFER, dataBuffer_);
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_TEXTURE_BUFFER, shBuffer_);
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(sh.size() * sizeof(float)), sh.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    glBindTexture(GL_TEXTURE_BUFFER, dataTexture_);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, dataBuffer_);
    glBindTexture(GL_TEXTURE_BUFFER, shTexture_);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, shBuffer_);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    if (glGetError() != GL_NO_ERROR) {
        error = "could not allocate the GPU buffers for " + std::to_string(n) + " splats";
        return false;
    }
    // The order (a texture buffer the vertex shader reads).
    glBindBuffer(GL_TEXTURE_BUFFER, orderBuffer_);
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(n * sizeof(std::uint32_t)), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    glBindTexture(GL_TEXTURE_BUFFER, orderTexture_);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_R32UI, orderBuffer_);
    glBindBuffer(GL_TEXTURE_BUFFER, projectedBuffer_);
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(n * 12 * sizeof(float)), nullptr, GL_DYNAMIC_COPY);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    glBindTexture(GL_TEXTURE_BUFFER, projectedTexture_);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, projectedBuffer_);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    orderCapacity_ = n;
    count_ = n;
    ranks_ = splatDetailRanks(points, gaussians);
    bufferKeep_ = n;
    bufferSize_ = 0;
    stats_.splats = n;
    sorter_ = std::make_unique<SplatSorter>(points.positions, kSplatNearCull);
    return true;
}

bool SplatRenderer::ensureLowRes(int width, int height) {
    if (lowFbo_ && width == lowWidth_ && height == lowHeight_) return true;
    if (!lowFbo_) {
        glGenFramebuffers(1, &lowFbo_);
        glGenTextures(1, &lowColour_);
        glGenRenderbuffers(1, &lowDepth_);
    }
    glBindTexture(GL_TEXTURE_2D, lowColour_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, lowDepth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);  // the callers' depth format
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_FRAMEBUFFER, lowFbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, lowColour_, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, lowDepth_);
    const bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    lowWidth_ = ok ? width : 0;
    lowHeight_ = ok ? height : 0;
    return ok;
}

double SplatRenderer::gpuBytesPerSplat() const {
    // data, SH, order, pass 1's output.
    return 12.0 * sizeof(float) + 4.0 * sizeof(float) * shTexels_ + 1.0 * sizeof(std::uint32_t) + 12.0 * sizeof(float);
}

SortView SplatRenderer::sortViewOf(const glm::mat4& modelView) {
    // modelView = view * placement may scale and turn: the eye is the camera origin taken back
    // through the whole matrix (not -R^T t, which holds for a rigid matrix only), and forward is
    // minus the camera-z row, so dot(p - eye, forward) = -(modelView * p).z, the view depth in
    // camera units, whatever the placement's scale (the sorter's near cull matches the shader's).
    SortView v;
    v.eye = glm::vec3(glm::inverse(modelView)[3]);
    v.forward = -glm::vec3(modelView[0][2], modelView[1][2], modelView[2][2]);
    return v;
}

void SplatRenderer::uploadOrder(OrderSource source, std::size_t keep) {
    const bool changed = source == OrderSource::Detail ? detailDirty_ : orderDirty_;
    if (!changed && source == bufferSource_ && keep == bufferKeep_) return;
    const std::vector<std::uint32_t>* list = &order_;
    if (source == OrderSource::Filtered) {
        splatDetailSubset(order_, ranks_, keep, subset_);
        list = &subset_;
    } else if (source == OrderSource::Detail) {
        list = &detailOrder_;
    }
    glBindBuffer(GL_TEXTURE_BUFFER, orderBuffer_);
    glBufferSubData(GL_TEXTURE_BUFFER, 0, static_cast<GLsizeiptr>(list->size() * sizeof(std::uint32_t)), list->data());
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    bufferSize_ = list->size();
    bufferKeep_ = keep;
    bufferSource_ = source;
    (source == OrderSource::Detail ? detailDirty_ : orderDirty_) = false;
}

void SplatRenderer::ensureDetailSorter(std::size_t keep) {
    if (detailSorter_ && detailKeep_ == keep) return;
    detailSorter_.reset();
    const std::vector<glm::vec3>& all = sorter_->positions();
    detailIndex_.clear();
    std::vector<glm::vec3> positions;
    positions.reserve(keep);
    detailIndex_.reserve(keep);
    for (std::size_t i = 0; i < count_; ++i)
        if (ranks_[i] < keep) {
            detailIndex_.push_back(static_cast<std::uint32_t>(i));
            positions.push_back(all[i]);
        }
    detailSorter_ = std::make_unique<SplatSorter>(std::move(positions), kSplatNearCull);
    detailKeep_ = keep;
    detailOrder_.clear();
    haveDetailOrder_ = haveDetailRequest_ = detailDirty_ = false;
}

void SplatRenderer::takeDetailOrder() {
    SortView v;
    double ms = 0.0;
    if (!detailSorter_ || !detailSorter_->take(detailLocal_, v, ms)) return;
    detailOrder_.resize(detailLocal_.size());
    for (std::size_t j = 0; j < detailLocal_.size(); ++j) detailOrder_[j] = detailIndex_[detailLocal_[j]];
    detailView_ = v;
    haveDetailOrder_ = true;
    detailDirty_ = true;
    stats_.lastSortMs = ms;
    ++stats_.sorts;
}

void SplatRenderer::takeOrder() {
    SortView v;
    double ms = 0.0;
    if (sorter_ && sorter_->take(order_, v, ms)) {
        orderView_ = v;
        haveOrder_ = true;
        orderDirty_ = true;
        stats_.lastSortMs = ms;
        ++stats_.sorts;
    }
}

void SplatRenderer::sortNow(const glm::mat4& view) {
    if (count_ == 0) return;
    waitForSort();  // a late worker order must not replace this one
    requestedView_ = sortViewOf(view);
    sorter_->request(requestedView_);
    haveRequest_ = true;
    waitForSort();
}

void SplatRenderer::waitForSort() {
    if (detailSorter_) {
        while (detailSorter_->busy()) std::this_thread::yield();
        takeDetailOrder();
    }
    if (!sorter_) return;
    while (sorter_->busy()) std::this_thread::yield();
    takeOrder();
}

void SplatRenderer::draw(const glm::mat4& view, const glm::mat4& projection, int width, int height, SplatMode mode,
                         float resolution, float detail) {
    if (count_ == 0 || width <= 0 || height <= 0) return;
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, dataTexture_);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_BUFFER, shTexture_);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_BUFFER, orderTexture_);
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(vao_);
    if (mode == SplatMode::Points) {
        glUseProgram(pointProgram_);
        glUniformMatrix4fv(pView_, 1, GL_FALSE, glm::value_ptr(view));
        glUniformMatrix4fv(pProj_, 1, GL_FALSE, glm::value_ptr(projection));
        glUniform1i(glGetUniformLocation(pointProgram_, "uShTexels"), shTexels_);
        glEnable(GL_PROGRAM_POINT_SIZE);
        glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(count_));
        glDisable(GL_PROGRAM_POINT_SIZE);
        stats_.drawn = count_;
    } else {
        // Order: take a finished one, ask for a new one when the view has gone far enough from
        // the one in use (and from the one already asked for).
        takeOrder();
        const SortView now = sortViewOf(view);
        const auto far = [&](const SortView& a) {
            const float turn = glm::dot(a.forward, now.forward) / (glm::length(a.forward) * glm::length(now.forward));
            return turn < kResortCos || glm::length(a.eye - now.eye) > kResortMove * sceneRadius_;
        };
        const std::size_t keep = splatDetailKeep(count_, detail);
        OrderSource source = OrderSource::All;
        if (keep < count_) {
            // A detail frame: its subset is sorted by a worker of its own (far fewer splats, so
            // the order keeps up with the flight); until its first order, order_ thinned.
            ensureDetailSorter(keep);
            takeDetailOrder();
            if (!haveDetailRequest_ || far(detailRequestedView_)) {
                detailSorter_->request(now);
                detailRequestedView_ = now;
                haveDetailRequest_ = true;
            }
            fullOrderBehind_ = true;
            source = haveDetailOrder_ ? OrderSource::Detail : OrderSource::Filtered;
            stats_.orderStale = haveDetailOrder_ ? far(detailView_) : !haveOrder_ || far(orderView_);
        } else {
            if (fullOrderBehind_) {
                // The first full frame after detail frames: nobody sorted all splats for this
                // view; wait for that order instead of drawing one from before the flight.
                if (haveOrder_ && far(orderView_)) sortNow(view);
                fullOrderBehind_ = false;
            }
            if (!haveRequest_ || far(requestedView_)) {
                sorter_->request(now);  // replaces a request the worker has not started
                requestedView_ = now;
                haveRequest_ = true;
            }
            stats_.orderStale = !haveOrder_ || far(orderView_);
        }
        uploadOrder(source, keep);
        if (!(source == OrderSource::Detail ? haveDetailOrder_ : haveOrder_) || bufferSize_ == 0) {
            stats_.drawn = 0;
            glBindVertexArray(0);
            return;
        }
        const GLsizei drawn = static_cast<GLsizei>(bufferSize_);
        // Reduced resolution: the splats go into lowFbo_ (cleared to transparent, the caller's
        // depth copied in), then over the caller's pixels as one premultiplied, linearly filtered
        // quad; with setWriteDepth the splats' depth is copied back.
        GLint outer[4] = {0, 0, width, height}, outerFbo = 0;
        const bool reduced = resolution > 0.0f && resolution < 1.0f;
        bool copyDepth = false;
        bool scissored = false;  // the caller's scissor test was on
        if (reduced) {
            glGetIntegerv(GL_VIEWPORT, outer);
            glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &outerFbo);
            const int lw = std::max(1, static_cast<int>(std::ceil(width * resolution)));
            const int lh = std::max(1, static_cast<int>(std::ceil(height * resolution)));
            if (!ensureLowRes(lw, lh)) {
                glUseProgram(0);
                glBindVertexArray(0);
                return;
            }
            // A depth blit needs the same format on both sides: only from a depth-24 stencil-8
            // attachment (the viewport's and render's); else nothing hides the splats.
            // (The window's own framebuffer, 0, names its buffers GL_DEPTH and GL_STENCIL.)
            GLint depthBits = 0, stencilBits = 0;
            glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, outerFbo != 0 ? GL_DEPTH_ATTACHMENT : GL_DEPTH,
                                                  GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
            glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, outerFbo != 0 ? GL_STENCIL_ATTACHMENT : GL_STENCIL,
                                                  GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencilBits);
            copyDepth = depthBits == 24 && stencilBits == 8;
            // The caller's scissor is in its framebuffer's pixels: off for the reduced image's
            // clear and draws, back on for the composite.
            scissored = glIsEnabled(GL_SCISSOR_TEST) == GL_TRUE;
            glDisable(GL_SCISSOR_TEST);
            glBindFramebuffer(GL_FRAMEBUFFER, lowFbo_);
            glViewport(0, 0, lw, lh);
            GLfloat clear[4] = {0, 0, 0, 0};
            glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
            GLboolean depthMaskNow = GL_TRUE;
            glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMaskNow);
            glDepthMask(GL_TRUE);
            glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
            glClearColor(clear[0], clear[1], clear[2], clear[3]);
            glDepthMask(depthMaskNow);
            if (copyDepth) {
                glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(outerFbo));
                glBlitFramebuffer(outer[0], outer[1], outer[0] + outer[2], outer[1] + outer[3], 0, 0, lw, lh,
                                  GL_DEPTH_BUFFER_BIT, GL_NEAREST);
                glBindFramebuffer(GL_FRAMEBUFFER, lowFbo_);
            }
            width = lw;
            height = lh;
        }
        glUseProgram(projectProgram_);
        glUniformMatrix4fv(uView_, 1, GL_FALSE, glm::value_ptr(view));
        glUniformMatrix4fv(uProj_, 1, GL_FALSE, glm::value_ptr(projection));
        const float tanX = 1.0f / projection[0][0], tanY = 1.0f / projection[1][1];
        glUniform2f(uFocal_, 0.5f * width / tanX, 0.5f * height / tanY);
        glUniform2f(uTanFov_, tanX, tanY);
        glUniform2f(uViewport_, static_cast<float>(width), static_cast<float>(height));
        GLint box[4] = {0, 0, width, height};
        glGetIntegerv(GL_VIEWPORT, box);
        glUniform2f(uOrigin_, static_cast<float>(box[0]), static_cast<float>(box[1]));
        glUniform3fv(uEye_, 1, glm::value_ptr(now.eye));
        glUniformMatrix3fv(uShFrame_, 1, GL_FALSE, glm::value_ptr(shFrame_));
        glUniform1i(uShDegree_, shDegree_);
        glUniform1i(uShTexels_, shTexels_);
        glEnable(GL_RASTERIZER_DISCARD);
        glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, projectedBuffer_);
        glBeginTransformFeedback(GL_POINTS);
        glDrawArrays(GL_POINTS, 0, drawn);
        glEndTransformFeedback();
        glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
        glDisable(GL_RASTERIZER_DISCARD);

        glUseProgram(splatProgram_);
        glActiveTexture(GL_TEXTURE3);
        glBindTexture(GL_TEXTURE_BUFFER, projectedTexture_);
        glActiveTexture(GL_TEXTURE0);
        glUniform2f(sViewport_, static_cast<float>(width), static_cast<float>(height));
        glUniform2f(sOrigin_, static_cast<float>(box[0]), static_cast<float>(box[1]));
        GLboolean depthMask = GL_TRUE;
        glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
        const GLboolean blend = glIsEnabled(GL_BLEND);
        glDepthMask(GL_FALSE);
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        glDrawArrays(GL_POINTS, 0, drawn);
        if (writeDepth_) {
            GLboolean colourMask[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
            glGetBooleanv(GL_COLOR_WRITEMASK, colourMask);
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
            glDepthMask(GL_TRUE);
            const GLboolean depthTest = glIsEnabled(GL_DEPTH_TEST);
            glEnable(GL_DEPTH_TEST);  // depth is written only with the test on
            glDisable(GL_BLEND);
            glUseProgram(depthProgram_);
            glUniform2f(dViewport_, static_cast<float>(width), static_cast<float>(height));
            glUniform2f(dOrigin_, static_cast<float>(box[0]), static_cast<float>(box[1]));
            glDrawArrays(GL_POINTS, 0, drawn);
            glColorMask(colourMask[0], colourMask[1], colourMask[2], colourMask[3]);
            if (!depthTest) glDisable(GL_DEPTH_TEST);
        }
        if (reduced) {
            glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(outerFbo));
            glViewport(outer[0], outer[1], outer[2], outer[3]);
            if (scissored) glEnable(GL_SCISSOR_TEST);
            const GLboolean depthTest = glIsEnabled(GL_DEPTH_TEST);
            glDisable(GL_DEPTH_TEST);
            glDepthMask(GL_FALSE);
            glEnable(GL_BLEND);
            glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
            glUseProgram(compositeProgram_);
            glUniform2f(cOrigin_, static_cast<float>(outer[0]), static_cast<float>(outer[1]));
            glUniform2f(cSize_, static_cast<float>(outer[2]), static_cast<float>(outer[3]));
            glActiveTexture(GL_TEXTURE4);
            glBindTexture(GL_TEXTURE_2D, lowColour_);
            glActiveTexture(GL_TEXTURE0);
            glDrawArrays(GL_TRIANGLES, 0, 3);
            if (depthTest) glEnable(GL_DEPTH_TEST);
            if (writeDepth_ && copyDepth) {
                glBindFramebuffer(GL_READ_FRAMEBUFFER, lowFbo_);
                glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(outerFbo));
                glBlitFramebuffer(0, 0, width, height, outer[0], outer[1], outer[0] + outer[2], outer[1] + outer[3],
                                  GL_DEPTH_BUFFER_BIT, GL_NEAREST);
                glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(outerFbo));
            }
        }
        glDepthMask(depthMask);
        if (!blend) glDisable(GL_BLEND);
        stats_.drawn = bufferSize_;
    }
    glUseProgram(0);
    glBindVertexArray(0);
}

}  // namespace app

#include "gfx/scene_renderer.h"

#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "gfx/gl_program.h"

namespace app {
namespace {

// Lighting of a face depends only on its normal, so it is computed per vertex; per pixel remain
// the contact darkening and the fog (software GL pays for every fragment instruction).
const char* kBoxVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColour;
uniform mat4 uViewProjection;
out vec3 vWorld;
out vec3 vLit;
void main() {
    vec3 sun = normalize(vec3(0.45, 0.85, 0.30));
    float diffuse = max(dot(aNormal, sun), 0.0);
    float sky = 0.5 + 0.5 * aNormal.y;
    vWorld = aPosition;
    vLit = aColour * (0.30 * sky + 0.15 + 0.70 * diffuse);
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
)";

const char* kBoxFragment = R"(#version 330 core
in vec3 vWorld;
in vec3 vLit;
uniform vec3 uEye;
uniform vec3 uSky;
out vec4 fragColour;
void main() {
    float contact = mix(0.55, 1.0, smoothstep(0.0, 1.6, vWorld.y));
    float fog = clamp((length(vWorld - uEye) - 25.0) * (1.0 / 140.0), 0.0, 0.85);
    fragColour = vec4(mix(vLit * contact, uSky, fog), 1.0);
}
)";

const char* kGroundVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uViewProjection;
uniform float uHalfSize;
uniform float uGroundY;
out vec3 vWorld;
void main() {
    vWorld = aPosition * uHalfSize + vec3(0.0, uGroundY, 0.0);
    gl_Position = uViewProjection * vec4(vWorld, 1.0);
}
)";

const char* kGroundFragment = R"(#version 330 core
in vec3 vWorld;
uniform vec3 uEye;
uniform vec3 uSky;
uniform float uSpacing;   // minor grid lines; major every 5
uniform vec2 uFog;        // start, 1 / range
out vec4 fragColour;
// Coverage of grid lines `spacing` apart and `width` pixels wide; `perPixel`: 1 / fwidth(p)
// (one reciprocal per fragment instead of a division per use).
float gridLine(vec2 p, float spacing, float width, vec2 perPixel) {
    vec2 g = abs(fract(p * (1.0 / spacing) - 0.5) - 0.5) * (spacing / width) * perPixel;
    return 1.0 - min(min(g.x, g.y), 1.0);
}
void main() {
    vec2 p = vWorld.xz;
    vec2 perPixel = 1.0 / fwidth(p);
    vec3 base = vec3(0.46, 0.50, 0.44);
    float minor = gridLine(p, uSpacing, 1.0, perPixel);
    float major = gridLine(p, 5.0 * uSpacing, 1.6, perPixel);
    vec3 c = mix(base, vec3(0.36, 0.39, 0.35), minor * 0.6);
    c = mix(c, vec3(0.22, 0.24, 0.22), major * 0.8);
    // Axes through the origin: x red, z blue.
    float ax = 1.0 - min(abs(p.y) * perPixel.y * (1.0 / 1.5), 1.0);
    float az = 1.0 - min(abs(p.x) * perPixel.x * (1.0 / 1.5), 1.0);
    c = mix(c, vec3(0.75, 0.25, 0.22), ax);
    c = mix(c, vec3(0.22, 0.35, 0.78), az);
    float fog = clamp((length(vWorld - uEye) - uFog.x) * uFog.y, 0.0, 0.85);
    fragColour = vec4(mix(c, uSky, fog), 1.0);
}
)";

// The sky: one triangle over the whole viewport on the far plane. Drawn after the scene with the
// depth test, so it shades only the pixels nothing else covered: cheaper for software GL than
// clearing the viewport to the sky colour on top of the window's clear.
const char* kSkyVertex = R"(#version 330 core
void main() {
    vec2 corner = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
    gl_Position = vec4(corner, 1.0, 1.0);
}
)";

const char* kSkyFragment = R"(#version 330 core
uniform vec3 uSky;
out vec4 fragColour;
void main() { fragColour = vec4(uSky, 1.0); }
)";

void addFace(std::vector<float>& v, const glm::vec3 corners[4], const glm::vec3& n, const glm::vec3& c) {
    const int order[6] = {0, 1, 2, 0, 2, 3};
    for (int i : order) {
        const glm::vec3& p = corners[i];
        v.insert(v.end(), {p.x, p.y, p.z, n.x, n.y, n.z, c.r, c.g, c.b});
    }
}

void addBox(std::vector<float>& v, const SceneBox& b) {
    const glm::vec3 lo(b.min), hi(b.max);
    const glm::vec3 c = b.colour;
    const glm::vec3 px[4] = {{hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {hi.x, lo.y, hi.z}};
    const glm::vec3 nx[4] = {{lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z}};
    const glm::vec3 py[4] = {{lo.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z}};
    const glm::vec3 ny[4] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z}};
    const glm::vec3 pz[4] = {{lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
    const glm::vec3 nz[4] = {{lo.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, lo.y, lo.z}};
    addFace(v, px, {1, 0, 0}, c);
    addFace(v, nx, {-1, 0, 0}, c);
    addFace(v, py, {0, 1, 0}, c);
    addFace(v, ny, {0, -1, 0}, c);
    addFace(v, pz, {0, 0, 1}, c);
    addFace(v, nz, {0, 0, -1}, c);
}

}  // namespace

bool SceneRenderer::init(const DemoScene& scene, std::string& error) {
    boxProgram_ = buildProgram(kBoxVertex, kBoxFragment, error);
    if (!boxProgram_) return false;
    groundProgram_ = buildProgram(kGroundVertex, kGroundFragment, error);
    if (!groundProgram_) return false;
    skyProgram_ = buildProgram(kSkyVertex, kSkyFragment, error);
    if (!skyProgram_) return false;
    glGenVertexArrays(1, &skyVao_);  // no attributes: the vertices come from gl_VertexID

    std::vector<float> boxes;
    for (const SceneBox& b : scene.boxes) addBox(boxes, b);
    boxVertices_ = static_cast<GLsizei>(boxes.size() / 9);
    glGenVertexArrays(1, &boxVao_);
    glGenBuffers(1, &boxVbo_);
    glBindVertexArray(boxVao_);
    glBindBuffer(GL_ARRAY_BUFFER, boxVbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(boxes.size() * sizeof(float)), boxes.data(), GL_STATIC_DRAW);
    const GLsizei stride = 9 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));

    groundHalfSize_ = static_cast<float>(scene.groundHalfSize);
    const float h = 1.0f;  // scaled by uHalfSize
    const float ground[] = {-h, 0, -h, -h, 0, h, h, 0, h, -h, 0, -h, h, 0, h, h, 0, -h};
    glGenVertexArrays(1, &groundVao_);
    glGenBuffers(1, &groundVbo_);
    glBindVertexArray(groundVao_);
    glBindBuffer(GL_ARRAY_BUFFER, groundVbo_);
    glBufferData(GL_ARRAY_BUFFER, sizeof(ground), ground, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glBindVertexArray(0);
    return true;
}

void SceneRenderer::destroy() {
    glDeleteBuffers(1, &boxVbo_);
    glDeleteBuffers(1, &groundVbo_);
    glDeleteVertexArrays(1, &boxVao_);
    glDeleteVertexArrays(1, &groundVao_);
    glDeleteVertexArrays(1, &skyVao_);
    glDeleteProgram(boxProgram_);
    glDeleteProgram(groundProgram_);
    glDeleteProgram(skyProgram_);
    boxProgram_ = groundProgram_ = skyProgram_ = boxVao_ = boxVbo_ = groundVao_ = groundVbo_ = skyVao_ = 0;
}

void SceneRenderer::draw(const glm::mat4& viewProjection, const glm::vec3& eye, bool boxes,
                         const std::optional<GroundPlane>& ground) const {
    const GroundPlane g = ground ? *ground : GroundPlane{0.0, groundHalfSize_, 1.0};
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    if (boxes) drawBoxes(viewProjection, eye);
    glUseProgram(groundProgram_);
    glUniformMatrix4fv(glGetUniformLocation(groundProgram_, "uViewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
    glUniform1f(glGetUniformLocation(groundProgram_, "uHalfSize"), static_cast<float>(g.halfSize));
    glUniform1f(glGetUniformLocation(groundProgram_, "uGroundY"), static_cast<float>(g.y));
    glUniform1f(glGetUniformLocation(groundProgram_, "uSpacing"), static_cast<float>(g.spacing));
    glUniform2f(glGetUniformLocation(groundProgram_, "uFog"), static_cast<float>(g.fogStart()),
                static_cast<float>(1.0 / g.fogRange()));
    glUniform3fv(glGetUniformLocation(groundProgram_, "uEye"), 1, glm::value_ptr(eye));
    glUniform3fv(glGetUniformLocation(groundProgram_, "uSky"), 1, kSky);
    glBindVertexArray(groundVao_);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glBindVertexArray(0);
}

void SceneRenderer::drawBoxes(const glm::mat4& viewProjection, const glm::vec3& eye) const {
    // Boxes first: the ground's dearer shader then skips the pixels the boxes already cover.
    glUseProgram(boxProgram_);
    glUniformMatrix4fv(glGetUniformLocation(boxProgram_, "uViewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
    glUniform3fv(glGetUniformLocation(boxProgram_, "uEye"), 1, glm::value_ptr(eye));
    glUniform3fv(glGetUniformLocation(boxProgram_, "uSky"), 1, kSky);
    glBindVertexArray(boxVao_);
    glDrawArrays(GL_TRIANGLES, 0, boxVertices_);
}

void SceneRenderer::drawSky() const {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);  // the far plane passes where the depth is still the cleared 1
    glDepthMask(GL_FALSE);
    glUseProgram(skyProgram_);
    glUniform3fv(glGetUniformLocation(skyProgram_, "uSky"), 1, kSky);
    glBindVertexArray(skyVao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
}

}  // namespace app

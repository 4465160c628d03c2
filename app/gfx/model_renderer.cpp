#include "gfx/model_renderer.h"

#include <cstring>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gfx/gl_program.h"

namespace app {
namespace {

// Lighting per vertex (the normal decides it, as in the test scene's box shader); per pixel the
// texture and the sRGB encoding of the linear result (glTF colours and factors are linear).
const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColour;
layout(location = 3) in vec2 aUv;
uniform mat4 uViewProjection;
uniform mat4 uModel;
uniform mat3 uNormalMatrix;
uniform vec4 uBaseColour;
out vec4 vColour;
out vec2 vUv;
out float vLight;
void main() {
    vec3 n = normalize(uNormalMatrix * aNormal);
    vec3 sun = normalize(vec3(0.45, 0.85, 0.30));
    // Two-sided: a face seen from behind is lit as its front (models are often not closed).
    float diffuse = abs(dot(n, sun));
    float sky = 0.5 + 0.5 * n.y;
    vLight = 0.30 * sky + 0.15 + 0.70 * diffuse;
    vColour = uBaseColour * aColour;
    vUv = aUv;
    gl_Position = uViewProjection * (uModel * vec4(aPosition, 1.0));
}
)";

const char* kMeshFragment = R"(#version 330 core
in vec4 vColour;
in vec2 vUv;
in float vLight;
uniform sampler2D uTexture;
uniform bool uTextured;
out vec4 fragColour;
void main() {
    vec4 c = vColour;
    if (uTextured) c *= texture(uTexture, vUv);  // GL_SRGB8_ALPHA8: decoded to linear by the sampler
    vec3 lit = clamp(c.rgb * vLight, 0.0, 1.0);
    fragColour = vec4(pow(lit, vec3(1.0 / 2.2)), 1.0);
}
)";

const char* kPointVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColour;
uniform mat4 uViewProjection;
uniform mat4 uModel;
uniform float uPointSize;
out vec3 vColour;
void main() {
    vColour = aColour.rgb;
    gl_PointSize = uPointSize;
    gl_Position = uViewProjection * (uModel * vec4(aPosition, 1.0));
}
)";

const char* kPointFragment = R"(#version 330 core
in vec3 vColour;
out vec4 fragColour;
void main() { fragColour = vec4(vColour, 1.0); }  // sRGB-encoded already, as the file stores it
)";

// Interleaved mesh vertex: position, normal, linear RGBA, uv.
struct MeshVertex {
    float position[3];
    float normal[3];
    float colour[4];
    float uv[2];
};

GLuint uploadTexture(const SceneTexture& t) {
    GLuint id = 0;
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    // SceneTexture rows run from the image's top; GL's first row is t = 0, the UVs' bottom (v = 0).
    const std::size_t row = static_cast<std::size_t>(t.width) * 4;
    std::vector<std::uint8_t> flipped(t.rgba.size());
    for (int y = 0; y < t.height; ++y)
        std::memcpy(flipped.data() + static_cast<std::size_t>(y) * row,
                    t.rgba.data() + static_cast<std::size_t>(t.height - 1 - y) * row, row);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, flipped.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glBindTexture(GL_TEXTURE_2D, 0);
    return id;
}

// Vertex attributes of MeshVertex from the bound GL_ARRAY_BUFFER into the bound VAO.
void meshAttributes() {
    const GLsizei stride = sizeof(MeshVertex);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(MeshVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(MeshVertex, colour)));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(MeshVertex, uv)));
}

// Point attributes (positions, then `n` RGBA8 colours) from the bound GL_ARRAY_BUFFER into the bound VAO.
void pointAttributes(std::size_t n) {
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(glm::u8vec4),
                          reinterpret_cast<void*>(n * sizeof(glm::vec3)));
}

// A VAO over `vbo` (attributes by `attributes`) with `indices` as its element buffer, stored in
// `vao` and `ebo`.
template <class Attributes>
void indexedVao(GLuint vbo, const std::vector<std::uint32_t>& indices, GLuint& vao, GLuint& ebo, Attributes attributes) {
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &ebo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                 indices.data(), GL_STATIC_DRAW);
    attributes();
    glBindVertexArray(0);
}

}  // namespace

bool ModelRenderer::init(std::string& error) {
    meshProgram_ = buildProgram(kMeshVertex, kMeshFragment, error);
    if (!meshProgram_) return false;
    pointProgram_ = buildProgram(kPointVertex, kPointFragment, error);
    return pointProgram_ != 0;
}

void ModelRenderer::dropBuffers() {
    for (GpuMesh& m : meshes_) {
        glDeleteBuffers(1, &m.vbo);
        glDeleteBuffers(1, &m.ebo);
        glDeleteVertexArrays(1, &m.vao);
        glDeleteBuffers(1, &m.lodEbo);
        glDeleteVertexArrays(1, &m.lodVao);
    }
    meshes_.clear();
    if (!textures_.empty()) glDeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
    textures_.clear();
    glDeleteBuffers(1, &pointVbo_);
    glDeleteVertexArrays(1, &pointVao_);
    glDeleteBuffers(1, &pointLodVbo_);
    glDeleteVertexArrays(1, &pointLodVao_);
    pointVbo_ = pointVao_ = pointLodVbo_ = pointLodVao_ = 0;
    pointCount_ = pointLodCount_ = 0;
    simplified_ = false;
    modelPointSize_ = 0.0f;
}

void ModelRenderer::destroy() {
    dropBuffers();
    glDeleteProgram(meshProgram_);
    glDeleteProgram(pointProgram_);
    meshProgram_ = pointProgram_ = 0;
    uploaded_ = false;
}

void ModelRenderer::upload(const std::shared_ptr<const SceneModel>& model, std::uint64_t revision) {
    if (uploaded_ && revision == revision_) return;
    uploaded_ = true;
    revision_ = revision;
    dropBuffers();
    if (!model) return;
    for (const SceneTexture& t : model->textures) textures_.push_back(uploadTexture(t));
    std::vector<MeshVertex> vertices;
    const SceneLod& lod = model->lod;
    simplified_ = lod.active();
    for (std::size_t meshIndex = 0; meshIndex < model->meshes.size(); ++meshIndex) {
        const SceneMesh& mesh = model->meshes[meshIndex];
        if (mesh.indices.empty() || mesh.positions.empty()) continue;
        vertices.resize(mesh.positions.size());
        for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
            MeshVertex& v = vertices[i];
            const glm::vec3 n = i < mesh.normals.size() ? mesh.normals[i] : glm::vec3(0, 1, 0);
            const glm::vec4 c = i < mesh.colours.size() ? mesh.colours[i] : glm::vec4(1.0f);
            const glm::vec2 uv = i < mesh.uvs.size() ? mesh.uvs[i] : glm::vec2(0.0f);
            std::memcpy(v.position, &mesh.positions[i], sizeof v.position);
            v.normal[0] = n.x, v.normal[1] = n.y, v.normal[2] = n.z;
            v.colour[0] = c.r, v.colour[1] = c.g, v.colour[2] = c.b, v.colour[3] = c.a;
            v.uv[0] = uv.x, v.uv[1] = uv.y;
        }
        GpuMesh g;
        g.indexCount = static_cast<GLsizei>(mesh.indices.size());
        g.baseColour = mesh.baseColour;
        if (mesh.texture && !mesh.uvs.empty() && *mesh.texture < textures_.size()) g.texture = textures_[*mesh.texture];
        glGenVertexArrays(1, &g.vao);
        glGenBuffers(1, &g.vbo);
        glGenBuffers(1, &g.ebo);
        glBindVertexArray(g.vao);
        glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(MeshVertex)), vertices.data(),
                     GL_STATIC_DRAW);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                     mesh.indices.data(), GL_STATIC_DRAW);
        meshAttributes();
        glBindVertexArray(0);
        if (lod.simplifiesMeshes() && meshIndex < lod.meshIndices.size()) {
            // Empty: simplified away while moving (lodIndexCount 0 draws nothing).
            const std::vector<std::uint32_t>& simple = lod.meshIndices[meshIndex];
            if (!simple.empty()) indexedVao(g.vbo, simple, g.lodVao, g.lodEbo, meshAttributes);
            g.lodIndexCount = static_cast<GLsizei>(simple.size());
        } else {
            g.lodVao = 0;
            g.lodIndexCount = -1;  // not simplified: the full mesh while moving too
        }
        meshes_.push_back(g);
    }
    const ScenePoints& p = model->points;
    if (!p.positions.empty()) {
        // Positions then colours in one buffer (two blocks: no interleaving pass over millions).
        const std::size_t n = p.positions.size();
        const GLsizeiptr positionBytes = static_cast<GLsizeiptr>(n * sizeof(glm::vec3));
        const GLsizeiptr colourBytes = static_cast<GLsizeiptr>(n * sizeof(glm::u8vec4));
        glGenVertexArrays(1, &pointVao_);
        glGenBuffers(1, &pointVbo_);
        glBindVertexArray(pointVao_);
        glBindBuffer(GL_ARRAY_BUFFER, pointVbo_);
        glBufferData(GL_ARRAY_BUFFER, positionBytes + colourBytes, nullptr, GL_STATIC_DRAW);
        glBufferSubData(GL_ARRAY_BUFFER, 0, positionBytes, p.positions.data());
        if (p.colours.size() == n) {
            glBufferSubData(GL_ARRAY_BUFFER, positionBytes, colourBytes, p.colours.data());
        } else {
            const std::vector<glm::u8vec4> grey(n, glm::u8vec4(200, 200, 200, 255));
            glBufferSubData(GL_ARRAY_BUFFER, positionBytes, colourBytes, grey.data());
        }
        pointAttributes(n);
        glBindVertexArray(0);
        if (lod.simplifiesPoints()) {
            // A compact copy of the subset (16 bytes a point: a few MB): software GL draws it faster
            // than the same points gathered by index from the full buffer.
            const std::size_t k = lod.pointIndices.size();
            std::vector<glm::vec3> positions(k);
            std::vector<glm::u8vec4> colours(k, glm::u8vec4(200, 200, 200, 255));
            for (std::size_t i = 0; i < k; ++i) {
                positions[i] = p.positions[lod.pointIndices[i]];
                if (p.colours.size() == n) colours[i] = p.colours[lod.pointIndices[i]];
            }
            glGenVertexArrays(1, &pointLodVao_);
            glGenBuffers(1, &pointLodVbo_);
            glBindVertexArray(pointLodVao_);
            glBindBuffer(GL_ARRAY_BUFFER, pointLodVbo_);
            glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(k * (sizeof(glm::vec3) + sizeof(glm::u8vec4))), nullptr,
                         GL_STATIC_DRAW);
            glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(k * sizeof(glm::vec3)), positions.data());
            glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(k * sizeof(glm::vec3)),
                            static_cast<GLsizeiptr>(k * sizeof(glm::u8vec4)), colours.data());
            pointAttributes(k);
            glBindVertexArray(0);
            pointLodCount_ = static_cast<GLsizei>(k);
        }
        pointCount_ = static_cast<GLsizei>(n);
        modelPointSize_ = p.pointSize.value_or(0.0f);
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void ModelRenderer::draw(const glm::mat4& viewProjection, const glm::mat4& placement, float pointSize,
                         bool simplified) const {
    if (!hasModel()) return;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(placement));
    if (!meshes_.empty()) {
        glUseProgram(meshProgram_);
        glUniformMatrix4fv(glGetUniformLocation(meshProgram_, "uViewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
        glUniformMatrix4fv(glGetUniformLocation(meshProgram_, "uModel"), 1, GL_FALSE, glm::value_ptr(placement));
        glUniformMatrix3fv(glGetUniformLocation(meshProgram_, "uNormalMatrix"), 1, GL_FALSE, glm::value_ptr(normalMatrix));
        glUniform1i(glGetUniformLocation(meshProgram_, "uTexture"), 0);
        const GLint base = glGetUniformLocation(meshProgram_, "uBaseColour");
        const GLint textured = glGetUniformLocation(meshProgram_, "uTextured");
        glActiveTexture(GL_TEXTURE0);
        for (const GpuMesh& m : meshes_) {
            glUniform4fv(base, 1, glm::value_ptr(m.baseColour));
            glUniform1i(textured, m.texture != 0);
            glBindTexture(GL_TEXTURE_2D, m.texture);
            const bool simple = simplified && m.lodIndexCount >= 0;
            if (simple && m.lodIndexCount == 0) continue;
            glBindVertexArray(simple ? m.lodVao : m.vao);
            glDrawElements(GL_TRIANGLES, simple ? m.lodIndexCount : m.indexCount, GL_UNSIGNED_INT, nullptr);
        }
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    if (pointCount_ > 0) {
        glEnable(GL_PROGRAM_POINT_SIZE);
        glUseProgram(pointProgram_);
        glUniformMatrix4fv(glGetUniformLocation(pointProgram_, "uViewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
        glUniformMatrix4fv(glGetUniformLocation(pointProgram_, "uModel"), 1, GL_FALSE, glm::value_ptr(placement));
        glUniform1f(glGetUniformLocation(pointProgram_, "uPointSize"), modelPointSize_ > 0.0f ? modelPointSize_ : pointSize);
        if (simplified && pointLodCount_ > 0) {
            glBindVertexArray(pointLodVao_);
            glDrawArrays(GL_POINTS, 0, pointLodCount_);
        } else {
            glBindVertexArray(pointVao_);
            glDrawArrays(GL_POINTS, 0, pointCount_);
        }
        glDisable(GL_PROGRAM_POINT_SIZE);
    }
    glBindVertexArray(0);
}

}  // namespace app

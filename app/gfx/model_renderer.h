#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glad/gl.h>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/scene_model.h"

namespace app {

// Draws a loaded SceneModel: its meshes from GPU buffers (per-vertex normals, base colour factor x
// vertex colours x base-colour texture -- sRGB, mipmapped -- lit like the test scene: sun + sky light)
// and its point cloud as GL points of an adjustable size (colours as loaded: RGB, low-opacity
// splats already left out by the loader). Needs a current GL 3.3 core context for every call.
class ModelRenderer {
public:
    bool init(std::string& error);
    void destroy();
    // Upload `model` (null: drop what is uploaded) when `revision` differs from the last upload.
    void upload(const std::shared_ptr<const SceneModel>& model, std::uint64_t revision);
    bool hasModel() const { return !meshes_.empty() || pointCount_ > 0; }
    // True when the uploaded model has a simplified version (SceneModel::lod) to draw while moving.
    bool hasSimplified() const { return simplified_; }
    // Draw with depth testing into the bound framebuffer: `placement` maps the model's file
    // coordinates to the world; `pointSize` in pixels (> 0; the model's own size wins when it has one);
    // `simplified`: the model's simplified version where it has one (full detail otherwise).
    void draw(const glm::mat4& viewProjection, const glm::mat4& placement, float pointSize,
              bool simplified = false) const;

private:
    struct GpuMesh {
        GLuint vao = 0, vbo = 0, ebo = 0;
        GLsizei indexCount = 0;
        GLuint lodVao = 0, lodEbo = 0;  // the simplified triangles over the same vertex buffer (0: none)
        GLsizei lodIndexCount = -1;     // their index count; -1: not simplified (drawn in full while moving)
        glm::vec4 baseColour{1.0f};
        GLuint texture = 0;  // 0: untextured (a shared handle from textures_)
    };
    void dropBuffers();

    GLuint meshProgram_ = 0, pointProgram_ = 0;
    std::vector<GpuMesh> meshes_;
    std::vector<GLuint> textures_;
    GLuint pointVao_ = 0, pointVbo_ = 0;
    GLsizei pointCount_ = 0;
    GLuint pointLodVao_ = 0, pointLodVbo_ = 0;  // a copy of the point subset drawn while moving (0: none)
    GLsizei pointLodCount_ = 0;
    bool simplified_ = false;
    float modelPointSize_ = 0.0f;  // 0: none in the file
    std::uint64_t revision_ = 0;
    bool uploaded_ = false;
};

}  // namespace app

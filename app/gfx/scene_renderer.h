#pragma once
#include <optional>
#include <string>

#include <glad/gl.h>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "model/demo_scene.h"
#include "model/ground_plane.h"

namespace app {

// Draws the test scene with its own shaders: lit boxes (sun + sky light, contact darkening at the
// base) and a ground square with a procedural grid, both fading into the sky colour with distance.
class SceneRenderer {
public:
    // Create GL objects for `scene`; needs a current GL 3.3 core context. False with `error` set
    // on failure.
    bool init(const DemoScene& scene, std::string& error);
    void destroy();
    // Draw into the bound framebuffer and viewport with depth testing; `eye` for the fog. `boxes`
    // false: only the ground and its grid (under a user's scene); `ground` replaces the test scene's
    // ground square (height, half side, grid spacing and fog distances; scene units).
    void draw(const glm::mat4& viewProjection, const glm::vec3& eye, bool boxes = true,
              const std::optional<GroundPlane>& ground = std::nullopt) const;
    // Fill the pixels of the bound viewport whose depth is still the cleared 1 (the far plane) with
    // kSky. Call after everything else that writes depth, instead of clearing to the sky colour.
    void drawSky() const;

    // Colour of the sky (clear colour), linear RGB.
    static constexpr float kSky[3] = {0.62f, 0.71f, 0.80f};

private:
    void drawBoxes(const glm::mat4& viewProjection, const glm::vec3& eye) const;

    GLuint boxProgram_ = 0, groundProgram_ = 0, skyProgram_ = 0;
    GLuint boxVao_ = 0, boxVbo_ = 0, groundVao_ = 0, groundVbo_ = 0;
    GLuint skyVao_ = 0;  // empty vertex array of drawSky
    GLsizei boxVertices_ = 0;
    float groundHalfSize_ = 30.0f;
};

}  // namespace app

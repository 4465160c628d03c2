#pragma once
#include <string>
#include <vector>

#include <glad/gl.h>
#include <glm/mat4x4.hpp>

#include "campath/camera_path.h"
#include <memory>

#include "gfx/model_renderer.h"
#include "gfx/scene_renderer.h"
#include "gfx/splat_layer.h"
#include "model/clip_planes.h"
#include "model/demo_scene.h"
#include "model/ground_plane.h"

struct GLFWwindow;

namespace app {

// The user's scene a render draws instead of the test scene, as the editor's viewport does: the
// model placed by `placement` over the ground grid (a null model: the grid alone, e.g. a missing file).
// A 3D Gaussian Splatting model is drawn as splats (whatever View > Splats as points says).
struct RenderScene {
    bool user = false;                         // false: the test scene (the rest is unused)
    std::shared_ptr<const SceneModel> model;   // file coordinates
    glm::mat4 placement{1.0f};                 // file -> world
    float pointSize = 2.0f;                    // pixels, > 0
    GroundPlane ground;                        // the ground square under the model (model/ground_plane.h)
    SceneBounds world;                         // what the clip planes keep in view (model/clip_planes.h viewWorld)
};

// World-to-clip matrix of the path camera at `pose` for a viewport of aspect width / height: the
// same view (eye at the position, looking along frame.forward with frame.up) and projection
// (pose.fov, `planes`) as the editor's viewport when it looks through the path camera.
glm::mat4 pathCameraViewProjection(const campath::CameraPose& pose, double aspect, const ClipPlanes& planes = {});

// Draws the test scene into a framebuffer object of a fixed size and reads the pixels back. The GL
// 3.3 core context belongs to a hidden GLFW window (GLFW_VISIBLE false, never shown), so this works
// under Xvfb and next to the editor's own window. Needs GLFW initialised, on its thread.
class OffscreenRenderer {
public:
    OffscreenRenderer() = default;
    OffscreenRenderer(const OffscreenRenderer&) = delete;
    OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;
    ~OffscreenRenderer() { close(); }

    // Create the context, the width x height colour (RGBA8) and depth (24-bit) buffers and the
    // scene's GL objects. Leaves the caller's context current. False with `error` set on failure.
    // `user`: draw that scene instead (see RenderScene).
    bool open(const DemoScene& scene, int width, int height, std::string& error, const RenderScene& user = {});
    void close();

    // Make the renderer's context current (before draw/read) or the caller's again (after).
    void makeCurrent();
    void restoreCaller();

    // Clear to the sky and draw the scene seen by the path camera at `pose`, then wait for GL
    // (unless !wait: startRead follows, which waits only where the driver has to). Needs makeCurrent().
    void draw(const campath::CameraPose& pose, bool wait = true);
    // Read the frame as tightly packed rows, bottom row first (GL order): 4 bytes per pixel for
    // GL_RGBA, 3 for GL_RGB. Needs makeCurrent().
    void read(GLenum format, std::vector<unsigned char>& pixels) const;

    // Pipelined readback through kReadBuffers pixel-pack buffers: startRead queues the copy of the
    // frame just drawn into the next free buffer and returns (on a GPU the copy runs while the
    // next frame is drawn); finishRead waits for the oldest queued frame and copies it into
    // `pixels` (the same bytes as read(format, pixels) right after its draw). startRead needs a
    // free buffer (pendingReads() < kReadBuffers); finishRead returns false when none is queued or
    // the driver lost the buffer's contents. Both need makeCurrent().
    static constexpr int kReadBuffers = 2;
    void startRead(GLenum format);
    bool finishRead(std::vector<unsigned char>& pixels);
    int pendingReads() const { return readCount_; }

    int width() const { return width_; }
    int height() const { return height_; }

private:
    GLFWwindow* window_ = nullptr;
    GLFWwindow* caller_ = nullptr;
    SceneRenderer scene_;
    ModelRenderer model_;
    SplatLayer splats_;  // a 3DGS scene: drawn as splats, sorted for each frame (deterministic)
    RenderScene user_;
    bool sceneReady_ = false;
    GLuint fbo_ = 0, colour_ = 0, depth_ = 0;
    GLuint packBuffers_[kReadBuffers] = {0, 0};  // width * height * 4 bytes each
    std::size_t readBytes_[kReadBuffers] = {0, 0};  // bytes of the frame queued in each
    int readOldest_ = 0, readCount_ = 0;          // ring of queued reads
    int width_ = 0, height_ = 0;
};

}  // namespace app

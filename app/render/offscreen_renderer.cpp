#include "render/offscreen_renderer.h"

#include <algorithm>
#include <cassert>
#include <cstring>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "model/fly_camera.h"

namespace app {

glm::mat4 pathCameraViewProjection(const campath::CameraPose& pose, double aspect, const ClipPlanes& planes) {
    // As updateViewportCamera (viewport_panel.cpp) with lookThroughPathCamera on.
    return projectionMatrix(pose.fov, aspect, planes.nearPlane, planes.farPlane) *
           viewMatrix(pose.position, pose.frame.forward, pose.frame.up);
}

bool OffscreenRenderer::open(const DemoScene& scene, int width, int height, std::string& error, const RenderScene& user) {
    close();
    caller_ = glfwGetCurrentContext();
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_FOCUSED, GLFW_FALSE);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    window_ = glfwCreateWindow(16, 16, "camera-editor render", nullptr, nullptr);
    glfwDefaultWindowHints();
    if (!window_) {
        error = "cannot create a hidden window with OpenGL 3.3 core (is there a display? try xvfb-run)";
        return false;
    }
    makeCurrent();
    // glad's function pointers are process-wide; this context may be the only one (the CLI) or
    // the editor's second. Both are Mesa's (or the same driver's) 3.3+ core, whose entry points
    // do not depend on the context, so loading again after making this one current is safe.
    if (!gladLoadGL(glfwGetProcAddress)) {
        error = "cannot load the OpenGL functions of the hidden render window";
        glfwMakeContextCurrent(nullptr);  // not close(): it calls GL
        glfwDestroyWindow(window_);
        window_ = nullptr;
        glfwMakeContextCurrent(caller_);
        caller_ = nullptr;
        return false;
    }
    GLint maxRenderbuffer = 0, maxViewport[2] = {0, 0};
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRenderbuffer);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
    const int maxW = std::min(maxRenderbuffer, maxViewport[0]), maxH = std::min(maxRenderbuffer, maxViewport[1]);
    if (width < 1 || height < 1 || width > maxW || height > maxH) {
        error = "this OpenGL renders at most " + std::to_string(maxW) + "x" + std::to_string(maxH) + " pixels, asked for " +
                std::to_string(width) + "x" + std::to_string(height);
        close();
        return false;
    }
    width_ = width;
    height_ = height;
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(1, &colour_);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
    // The pixel-pack buffers of startRead / finishRead, sized for RGBA.
    glGenBuffers(kReadBuffers, packBuffers_);
    for (GLuint buffer : packBuffers_) {
        glBindBuffer(GL_PIXEL_PACK_BUFFER, buffer);
        glBufferData(GL_PIXEL_PACK_BUFFER, static_cast<GLsizeiptr>(width) * height * 4, nullptr, GL_STREAM_READ);
    }
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    readOldest_ = readCount_ = 0;
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE || glGetError() != GL_NO_ERROR) {
        error = "cannot make a " + std::to_string(width) + "x" + std::to_string(height) +
                " framebuffer (out of memory?)";
        close();
        return false;
    }
    if (!scene_.init(scene, error) || !model_.init(error) || !splats_.init(error)) {
        error = "OpenGL setup failed: " + error;
        sceneReady_ = true;  // destroy what was made
        close();
        return false;
    }
    sceneReady_ = true;
    user_ = user;
    if (user_.user) model_.upload(user_.model, 1);
    if (user_.user && user_.model && user_.model->splats && !splats_.sync(user_.model.get(), error)) {
        error = "cannot upload the scene's splats: " + error;
        close();
        return false;
    }
    restoreCaller();
    return true;
}

void OffscreenRenderer::close() {
    if (!window_) return;
    makeCurrent();
    if (sceneReady_) {
        scene_.destroy();
        model_.destroy();
        splats_.destroy();
    }
    sceneReady_ = false;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (packBuffers_[0]) glDeleteBuffers(kReadBuffers, packBuffers_);
    for (int i = 0; i < kReadBuffers; ++i) packBuffers_[i] = 0;
    readOldest_ = readCount_ = 0;
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (colour_) glDeleteRenderbuffers(1, &colour_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
    fbo_ = colour_ = depth_ = 0;
    glfwMakeContextCurrent(nullptr);
    glfwDestroyWindow(window_);
    window_ = nullptr;
    glfwMakeContextCurrent(caller_);
    caller_ = nullptr;
    width_ = height_ = 0;
}

void OffscreenRenderer::makeCurrent() {
    if (glfwGetCurrentContext() != window_) glfwMakeContextCurrent(window_);
}

void OffscreenRenderer::restoreCaller() {
    if (caller_ && glfwGetCurrentContext() != caller_) glfwMakeContextCurrent(caller_);
}

void OffscreenRenderer::draw(const campath::CameraPose& pose, bool wait) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, width_, height_);
    glDisable(GL_SCISSOR_TEST);
    // The same pixels as ViewportRenderer::render before its path overlay: its sky pass fills with
    // kSky what this clear leaves showing.
    glClearColor(SceneRenderer::kSky[0], SceneRenderer::kSky[1], SceneRenderer::kSky[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glDisable(GL_BLEND);
    const double aspect = static_cast<double>(static_cast<float>(width_)) / static_cast<float>(height_);
    // A user's scene: clip planes from its size, as the viewport picks them; always full detail.
    const ClipPlanes planes = user_.user ? clipPlanesFor(pose.position, user_.world) : ClipPlanes{};
    const glm::mat4 viewProjection = pathCameraViewProjection(pose, aspect, planes);
    if (user_.user) {
        scene_.draw(viewProjection, glm::vec3(pose.position), false, user_.ground);
        if (splats_.empty()) {
            model_.draw(viewProjection, user_.placement, user_.pointSize, false);
        } else {
            // As the viewport: over the sky, depth-tested against the ground; sorted for this
            // very view and waited for, so that every frame (and every chunk) is the same.
            const glm::mat4 view = viewMatrix(pose.position, pose.frame.forward, pose.frame.up);
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_LEQUAL);
            splats_.draw(view * user_.placement, projectionMatrix(pose.fov, aspect, planes.nearPlane, planes.farPlane),
                         width_, height_, SplatMode::Splats, true);
        }
    } else {
        scene_.draw(viewProjection, glm::vec3(pose.position));
    }
    glDisable(GL_DEPTH_TEST);
    if (wait) glFinish();
    else glFlush();
}

void OffscreenRenderer::read(GLenum format, std::vector<unsigned char>& pixels) const {
    const std::size_t channels = format == GL_RGBA ? 4 : 3;
    pixels.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * channels);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, format, GL_UNSIGNED_BYTE, pixels.data());
}

void OffscreenRenderer::startRead(GLenum format) {
    assert(readCount_ < kReadBuffers && packBuffers_[0] != 0);
    const int slot = (readOldest_ + readCount_) % kReadBuffers;
    const std::size_t channels = format == GL_RGBA ? 4 : 3;
    readBytes_[slot] = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * channels;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, packBuffers_[slot]);
    glReadPixels(0, 0, width_, height_, format, GL_UNSIGNED_BYTE, nullptr);  // into the buffer, at offset 0
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    ++readCount_;
}

bool OffscreenRenderer::finishRead(std::vector<unsigned char>& pixels) {
    if (readCount_ == 0) return false;
    const int slot = readOldest_;
    readOldest_ = (readOldest_ + 1) % kReadBuffers;
    --readCount_;
    const std::size_t bytes = readBytes_[slot];
    glBindBuffer(GL_PIXEL_PACK_BUFFER, packBuffers_[slot]);
    const void* mapped = glMapBufferRange(GL_PIXEL_PACK_BUFFER, 0, static_cast<GLsizeiptr>(bytes), GL_MAP_READ_BIT);
    bool ok = mapped != nullptr;
    if (ok) {
        pixels.resize(bytes);
        std::memcpy(pixels.data(), mapped, bytes);
        ok = glUnmapBuffer(GL_PIXEL_PACK_BUFFER) == GL_TRUE;  // false: the contents were lost (rare)
    }
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    return ok;
}

}  // namespace app

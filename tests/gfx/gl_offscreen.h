#pragma once
// A hidden GLFW window's GL 3.3 core context and a width x height RGBA8 + depth framebuffer object,
// for drawing splats offscreen and reading them back. Test and bench code.
#include <string>
#include <vector>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace splattest {

class GlOffscreen {
public:
    // Opens the context and the framebuffer (bound); `error` and ok() false on failure.
    GlOffscreen(int width, int height, std::string& error) : width_(width), height_(height) {
        if (!glfwInit()) { error = "glfwInit failed (no display?)"; return; }
        glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        window_ = glfwCreateWindow(64, 64, "splats", nullptr, nullptr);
        if (!window_) { error = "no GL 3.3 core context"; return; }
        glfwMakeContextCurrent(window_);
        if (!gladLoadGL(glfwGetProcAddress)) { error = "gladLoadGL failed"; return; }
        glGenFramebuffers(1, &fbo_);
        glGenRenderbuffers(2, rb_);
        glBindRenderbuffer(GL_RENDERBUFFER, rb_[0]);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, rb_[1]);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb_[0]);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb_[1]);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) { error = "framebuffer incomplete"; return; }
        glViewport(0, 0, width, height);
        ok_ = true;
    }
    ~GlOffscreen() {
        if (window_) {
            if (fbo_) glDeleteFramebuffers(1, &fbo_);
            glDeleteRenderbuffers(2, rb_);
            glfwDestroyWindow(window_);
        }
        glfwTerminate();
    }
    GlOffscreen(const GlOffscreen&) = delete;
    GlOffscreen& operator=(const GlOffscreen&) = delete;

    bool ok() const { return ok_; }
    // Clear colour to `rgb` and depth to 1.
    void clear(float r, float g, float b) {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glViewport(0, 0, width_, height_);
        glClearColor(r, g, b, 1.0f);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    // The RGB pixels, bottom row first, 3 bytes each (waits for GL).
    std::vector<unsigned char> read() const {
        std::vector<unsigned char> px(static_cast<std::size_t>(width_) * height_ * 3);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, px.data());
        return px;
    }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    int width_, height_;
    GLFWwindow* window_ = nullptr;
    GLuint fbo_ = 0, rb_[2] = {0, 0};
    bool ok_ = false;
};

}  // namespace splattest

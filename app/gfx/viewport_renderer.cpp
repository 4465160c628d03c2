#include "gfx/viewport_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

namespace app {

bool ViewportRenderer::init(const DemoScene& scene, std::string& error) {
    if (!scene_.init(scene, error) || !model_.init(error) || !path_.init(error) || !splats_.init(error)) return false;
    splats_.setWriteDepth(true);      // the path hides behind solid splat surfaces
    splats_.setMovingResolution(0.5f);  // half width and height while the camera moves (docs/splats.md)
    splats_.setMovingBudget(kMovingSplats);  // and the most important splats only
    glGenFramebuffers(1, &framebuffer_);
    glGenTextures(1, &colour_);
    glGenRenderbuffers(1, &depthStencil_);
    if (!framebuffer_ || !colour_ || !depthStencil_) {
        error = "cannot create the viewport's framebuffer";
        return false;
    }
    return true;
}

void ViewportRenderer::destroy() {
    scene_.destroy();
    model_.destroy();
    path_.destroy();
    splats_.destroy();
    if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
    if (colour_) glDeleteTextures(1, &colour_);
    if (depthStencil_) glDeleteRenderbuffers(1, &depthStencil_);
    framebuffer_ = colour_ = depthStencil_ = 0;
    width_ = height_ = 0;
    complete_ = false;
}

bool ViewportRenderer::resize(int width, int height) {
    width_ = width;
    height_ = height;
    glBindTexture(GL_TEXTURE_2D, colour_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    // Shown 1:1 (the texture has the window's pixel size): nearest is exact and the cheapest
    // sampling for software GL.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, depthStencil_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depthStencil_);
    complete_ = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return complete_;
}

bool ViewportRenderer::render(const EditorState& s, float sx, float sy) {
    drewSimplified_ = false;
    path_.update(s.path, s.document, s.pathRevision);
    model_.upload(s.userScene.model, s.userScene.revision);  // on the main thread, once per load
    // A 3DGS scene as splats (View > Splats as points off): the splat layer draws it, not the
    // model renderer's points.
    const SceneModel* model = userSceneActive(s) ? s.userScene.model.get() : nullptr;
    const bool asSplats = model && model->splats && !s.config.splatsAsPoints;
    splatError_.clear();
    if (!splats_.sync(asSplats ? model : nullptr, splatError_)) splatError_ = "splats not drawn: " + splatError_;
    const ViewportFrame& v = s.viewport;
    if (!v.visible || !framebuffer_) return true;
    const int w = std::max(1, static_cast<int>(std::lround(v.size.x * sx)));
    const int h = std::max(1, static_cast<int>(std::lround(v.size.y * sy)));
    if ((w != width_ || h != height_) && !resize(w, h)) return false;
    if (!complete_) return false;
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, w, h);
    glDisable(GL_SCISSOR_TEST);
    // One plain fill per buffer (depth alone keeps stencil bits, slower in software GL); the sky
    // pass then covers what the scene leaves uncovered.
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glDisable(GL_BLEND);
    if (userSceneActive(s)) {
        scene_.draw(v.viewProjection, glm::vec3(v.eye), false, sceneGround(s));
        const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
        const bool moving = motion_.simplified(v.viewProjection, now);
        drewSimplified_ = simplifyWhileMoving_ && model_.hasSimplified() && moving;
        if (!asSplats || splats_.empty())
            model_.draw(v.viewProjection, glm::mat4(userScenePlacement(s)), s.userScene.pointSize, drewSimplified_);
    } else {
        scene_.draw(v.viewProjection, glm::vec3(v.eye));
    }
    scene_.drawSky();  // before the overlay, which draws some lines without writing depth
    // Splats after the sky (they blend over it and write no depth of their own but where solid),
    // depth-tested against the ground; the overlay after them (hidden behind solid splats).
    if (asSplats)
        splats_.draw(v.view * glm::mat4(userScenePlacement(s)), v.projection, w, h, SplatMode::Splats, exactSplatOrder_);
    const ViewToggles shown = shownOverlays(s.view);  // none while looking through, unless asked for
    std::optional<campath::CameraPose> pathCamera;
    if (shown.pathCamera && !shown.lookThroughPathCamera && s.path.keyframeCount() >= 2)
        pathCamera = s.path.evaluate(s.playback.time);
    path_.setSelectedKeys(s.selection.indices(), s.selection.revision());
    path_.draw(v.viewProjection, static_cast<float>(w), static_cast<float>(h), v.eye, shown, s.path, s.document, pathCamera);
    glDisable(GL_DEPTH_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return true;
}

}  // namespace app

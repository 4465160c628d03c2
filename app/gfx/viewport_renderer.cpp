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
    return true;
}

void ViewportRenderer::destroy() {
    scene_.destroy();
    model_.destroy();
    path_.destroy();
    splats_.destroy();
}

void ViewportRenderer::prepare(const EditorState& s) {
    drewSimplified_ = false;  // until draw() draws the simplified version this frame
    path_.update(s.path, s.document, s.pathRevision);
    model_.upload(s.userScene.model, s.userScene.revision);  // on the main thread, once per load
    // A 3DGS scene as splats (View > Splats as points off): the splat layer draws it, not the
    // model renderer's points.
    const SceneModel* model = userSceneActive(s) ? s.userScene.model.get() : nullptr;
    asSplats_ = model && model->splats && !s.config.splatsAsPoints;
    splatError_.clear();
    if (!splats_.sync(asSplats_ ? model : nullptr, splatError_)) splatError_ = "splats not drawn: " + splatError_;
}

void ViewportRenderer::draw(const EditorState& s, const PixelRect& view, const PixelRect& clip) {
    const ViewportFrame& v = s.viewport;
    if (!v.visible || view.width <= 0 || view.height <= 0 || clip.width <= 0 || clip.height <= 0) return;
    const int w = view.width, h = view.height;
    glViewport(view.x, view.y, w, h);
    // The scissor only when the window clips the image (rare: off the screen's edge); the
    // viewport already bounds every triangle.
    const bool clipped = clip.x > view.x || clip.y > view.y || clip.x + clip.width < view.x + w ||
                         clip.y + clip.height < view.y + h;
    if (clipped) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(clip.x, clip.y, clip.width, clip.height);
    } else {
        glDisable(GL_SCISSOR_TEST);
    }
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    glDepthMask(GL_TRUE);
    if (userSceneActive(s)) {
        scene_.draw(v.viewProjection, glm::vec3(v.eye), false, sceneGround(s));
        const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
        const bool moving = motion_.simplified(v.viewProjection, now);
        drewSimplified_ = simplifyWhileMoving_ && model_.hasSimplified() && moving;
        if (!asSplats_ || splats_.empty())
            model_.draw(v.viewProjection, glm::mat4(userScenePlacement(s)), s.userScene.pointSize, drewSimplified_);
    } else {
        scene_.draw(v.viewProjection, glm::vec3(v.eye));
    }
    scene_.drawSky();  // before the overlay, which draws some lines without writing depth
    // Splats after the sky (they blend over it and write no depth of their own but where solid),
    // depth-tested against the ground; the overlay after them (hidden behind solid splats).
    if (asSplats_)
        splats_.draw(v.view * glm::mat4(userScenePlacement(s)), v.projection, w, h, SplatMode::Splats, exactSplatOrder_);
    const ViewToggles shown = shownOverlays(s.view);  // none while looking through, unless asked for
    std::optional<campath::CameraPose> pathCamera;
    if (shown.pathCamera && !shown.lookThroughPathCamera && s.path.keyframeCount() >= 2)
        pathCamera = s.path.evaluate(s.playback.time);
    path_.setSelectedKeys(s.selection.indices(), s.selection.revision());
    path_.draw(v.viewProjection, static_cast<float>(w), static_cast<float>(h), v.eye, shown, s.path, s.document, pathCamera);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
}

}  // namespace app

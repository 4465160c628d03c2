#include "gfx/viewport_renderer.h"

#include <cmath>
#include <optional>

namespace app {

bool ViewportRenderer::init(const DemoScene& scene, std::string& error) {
    return scene_.init(scene, error) && model_.init(error) && path_.init(error);
}

void ViewportRenderer::destroy() {
    scene_.destroy();
    model_.destroy();
    path_.destroy();
}

void ViewportRenderer::render(const EditorState& s, float sx, float sy, int framebufferHeight) {
    path_.update(s.path, s.document, s.pathRevision);
    model_.upload(s.userScene.model, s.userScene.revision);  // on the main thread, once per load
    const ViewportFrame& v = s.viewport;
    if (!v.visible) return;
    const GLint x = static_cast<GLint>(std::lround(v.origin.x * sx));
    const GLsizei w = static_cast<GLsizei>(std::lround(v.size.x * sx));
    const GLsizei h = static_cast<GLsizei>(std::lround(v.size.y * sy));
    const GLint y = framebufferHeight - static_cast<GLint>(std::lround(v.origin.y * sy)) - h;
    glViewport(x, y, w, h);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, w, h);
    // The caller cleared the whole window (colour, depth and stencil): no second clear of the
    // viewport, the sky pass fills what the scene leaves uncovered.
    glDisable(GL_BLEND);
    if (userSceneActive(s)) {
        scene_.draw(v.viewProjection, glm::vec3(v.eye), false, static_cast<float>(groundHalfSize(s)));
        model_.draw(v.viewProjection, glm::mat4(userScenePlacement(s)), s.userScene.pointSize);
    } else {
        scene_.draw(v.viewProjection, glm::vec3(v.eye));
    }
    scene_.drawSky();  // before the overlay, which draws some lines without writing depth
    std::optional<campath::CameraPose> pathCamera;
    if (s.view.pathCamera && !s.view.lookThroughPathCamera && s.path.keyframeCount() >= 2)
        pathCamera = s.path.evaluate(s.playback.time);
    path_.draw(v.viewProjection, static_cast<float>(w), static_cast<float>(h), v.eye, s.view, s.path, s.document, pathCamera);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
}

}  // namespace app

#include "gfx/viewport_renderer.h"

#include <cmath>
#include <optional>

namespace app {

bool ViewportRenderer::init(const DemoScene& scene, std::string& error) {
    return scene_.init(scene, error) && path_.init(error);
}

void ViewportRenderer::destroy() {
    scene_.destroy();
    path_.destroy();
}

void ViewportRenderer::render(const EditorState& s, float sx, float sy, int framebufferHeight) {
    path_.update(s.path, s.document, s.pathRevision);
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
    scene_.draw(v.viewProjection, glm::vec3(v.eye));
    scene_.drawSky();  // before the overlay, which draws some lines without writing depth
    const ViewToggles shown = shownOverlays(s.view);  // none while looking through, unless asked for
    std::optional<campath::CameraPose> pathCamera;
    if (shown.pathCamera && !shown.lookThroughPathCamera && s.path.keyframeCount() >= 2)
        pathCamera = s.path.evaluate(s.playback.time);
    path_.draw(v.viewProjection, static_cast<float>(w), static_cast<float>(h), v.eye, shown, s.path, s.document, pathCamera);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
}

}  // namespace app

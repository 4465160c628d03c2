#pragma once
#include <cstddef>
#include <string>

#include <glm/mat4x4.hpp>

#include "gfx/splat_renderer.h"
#include "scene/scene_model.h"

namespace app {

// The hook the editor's viewport, `render` and `--screenshot` call to draw the user's splats: keeps
// one SplatRenderer in step with the loaded SceneModel. Call order in a frame: opaque meshes, the
// sky pass (it fills pixels whose depth is still the far plane, and splats write no depth), then
// draw() here, then the path overlay (depth-tested against the meshes, and against solid splat
// surfaces when setWriteDepth(true)).
class SplatLayer {
public:
    bool init(std::string& error) { return renderer_.init(error); }
    void destroy() { renderer_.destroy(); }

    // Upload `model`'s splats when it is not the model uploaded last (compared by address, file and
    // splat count); nullptr or a model without splats: nothing is drawn. False with `error` when
    // the upload failed (then nothing is drawn either).
    bool sync(const SceneModel* model, std::string& error);

    // Draw the splats as `mode` into the current glViewport (`width` x `height` pixels).
    // exactOrder: sort for this very view first and wait (offscreen frames, screenshots); else the
    // worker's newest order is used and a new one asked for when the view moved (interactive).
    void draw(const glm::mat4& view, const glm::mat4& projection, int width, int height, SplatMode mode, bool exactOrder);

    // Resolution (0, 1] of frames whose view, projection or size differs from the previous
    // frame's (the camera moves; SplatRenderer::draw's `resolution`); frames of an unchanged view
    // and exactOrder frames (render, screenshots) are always full resolution. Default 1.
    void setMovingResolution(float resolution) { movingResolution_ = resolution; }
    // At most this many splats in those same moving frames (the most important ones: SplatRenderer::draw's
    // `detail` = budget / count); still and exactOrder frames draw all. 0 (the default): all.
    void setMovingBudget(std::size_t splats) { movingBudget_ = splats; }

    // See SplatRenderer::setWriteDepth (the editor wants it on, so the path hides behind splats).
    void setWriteDepth(bool on) { renderer_.setWriteDepth(on); }

    bool empty() const { return renderer_.empty(); }
    const SplatStats& stats() const { return renderer_.stats(); }

private:
    SplatRenderer renderer_;
    const SceneModel* model_ = nullptr;
    std::string file_;
    std::size_t count_ = 0;
    float movingResolution_ = 1.0f;
    std::size_t movingBudget_ = 0;
    glm::mat4 lastView_{0.0f}, lastProjection_{0.0f};
    int lastWidth_ = 0, lastHeight_ = 0;
};

}  // namespace app

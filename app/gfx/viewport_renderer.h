#pragma once
#include <cstddef>
#include <string>

#include "model/editor_state.h"
#include "model/motion_detail.h"
#include "gfx/model_renderer.h"
#include "gfx/path_renderer.h"
#include "gfx/scene_renderer.h"
#include "gfx/splat_layer.h"

namespace app {

// Splats the viewport draws while the camera moves (the most important ones, at half resolution;
// all of them once it stops): llvmpipe keeps such a frame of a 200,000-splat file at 1280x720 near
// 100 ms on a loaded 2-core machine (README "Gaussian splats"). > 0.
inline constexpr std::size_t kMovingSplats = 20'000;

// The GL side of the viewport: the scene (the user's model or point cloud when the document names
// one, over the ground grid; else the test scene) and the path overlay, drawn into a framebuffer of
// its own (colour texture, depth-stencil buffer) that the GUI's viewport window copies to the screen.
class ViewportRenderer {
public:
    // Compile the programs and create the texture (its name stays the same for the renderer's
    // life: a resize re-specifies it). False with `error` set when GL refuses.
    bool init(const DemoScene& scene, std::string& error);
    void destroy();
    // GL names of the framebuffer the 3D view is drawn into and of its colour texture (0 before
    // init; the same for the renderer's life). The texture's rows are bottom-up (GL).
    unsigned framebuffer() const { return framebuffer_; }
    unsigned texture() const { return colour_; }
    // Upload changed path geometry and draw state.viewport's view into the texture, sized to the
    // viewport's size (window pixels) times `framebufferScale` (framebuffer pixels per window
    // pixel, >= 1 on HiDPI screens). Leaves the default framebuffer bound. Nothing is drawn while
    // the viewport has no area. False when the texture's framebuffer is incomplete.
    bool render(const EditorState& state, float framebufferScaleX, float framebufferScaleY);
    // Draw the scene's simplified version (SceneModel::lod) while the view moves (the editor; the
    // default) or always full detail (false: screenshots, --full-detail).
    void setSimplifyWhileMoving(bool on) { simplifyWhileMoving_ = on; }
    // The last frame drew the simplified version: draw again (full detail once the view has rested).
    bool redrawPending() const { return drewSimplified_; }
    // Size of the texture in pixels (0 x 0 before the first render).
    int width() const { return width_; }
    int height() const { return height_; }
    // true: splats are sorted for each frame's very view before it is drawn (screenshot runs:
    // deterministic frames); false (the editor): the sorter's newest order, never waiting.
    void setExactSplatOrder(bool exact) { exactSplatOrder_ = exact; }
    // What the last frames of the user's splats cost (zeros when the scene has none).
    const SplatStats& splatStats() const { return splats_.stats(); }
    // Why the last render drew no splats for a splat scene (the GPU upload failed); "" otherwise.
    const std::string& splatError() const { return splatError_; }

private:
    // Make the texture and depth-stencil buffer width x height; false when incomplete.
    bool resize(int width, int height);

    SceneRenderer scene_;
    ModelRenderer model_;
    PathRenderer path_;
    SplatLayer splats_;
    bool exactSplatOrder_ = false;
    std::string splatError_;
    GLuint framebuffer_ = 0, colour_ = 0, depthStencil_ = 0;
    int width_ = 0, height_ = 0;
    bool complete_ = false;
    MotionDetail motion_;
    bool simplifyWhileMoving_ = true;
    bool drewSimplified_ = false;  // the last frame drew the simplified version
};

}  // namespace app

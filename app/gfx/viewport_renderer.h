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
// one, over the ground grid; else the test scene) and the path overlay, drawn straight into the
// window's framebuffer at the viewport's rectangle while the GUI is drawn (no framebuffer of its
// own and no copy: on llvmpipe that copy and the extra colour clear cost ~1-1.5 ms a frame).
class ViewportRenderer {
public:
    // Compile the programs. False with `error` set when GL refuses.
    bool init(const DemoScene& scene, std::string& error);
    void destroy();
    // Upload changed path geometry, the user's model and splats for this frame (before the GUI is
    // drawn: draw() then only draws).
    void prepare(const EditorState& state);
    // Draw state.viewport's view into the bound framebuffer at `view` (GL pixels, origin bottom
    // left), touching only the pixels inside `clip`. The depth and stencil of the rectangle must
    // be the frame's clear values (1, 0); the colour need not be cleared (the sky pass fills what
    // the scene leaves). Leaves the depth test, blending and the scissor test off. Nothing is
    // drawn for an empty rectangle or while the viewport is hidden.
    void draw(const EditorState& state, const PixelRect& view, const PixelRect& clip);
    // Draw the scene's simplified version (SceneModel::lod) while the view moves (the editor; the
    // default) or always full detail (false: screenshots, --full-detail).
    void setSimplifyWhileMoving(bool on) { simplifyWhileMoving_ = on; }
    // The last frame drew the simplified version: draw again (full detail once the view has rested).
    bool redrawPending() const { return drewSimplified_; }
    // true: splats are sorted for each frame's very view before it is drawn (screenshot runs:
    // deterministic frames); false (the editor): the sorter's newest order, never waiting.
    void setExactSplatOrder(bool exact) { exactSplatOrder_ = exact; }
    // What the last frames of the user's splats cost (zeros when the scene has none).
    const SplatStats& splatStats() const { return splats_.stats(); }
    // Why the last render drew no splats for a splat scene (the GPU upload failed); "" otherwise.
    const std::string& splatError() const { return splatError_; }

private:
    SceneRenderer scene_;
    ModelRenderer model_;
    PathRenderer path_;
    SplatLayer splats_;
    bool exactSplatOrder_ = false;
    std::string splatError_;
    bool asSplats_ = false;  // this frame's user scene is drawn as splats (prepare)
    MotionDetail motion_;
    bool simplifyWhileMoving_ = true;
    bool drewSimplified_ = false;  // the last frame drew the simplified version
};

}  // namespace app

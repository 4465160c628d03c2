#pragma once
#include <string>

#include "model/editor_state.h"
#include "gfx/model_renderer.h"
#include "gfx/path_renderer.h"
#include "gfx/scene_renderer.h"

namespace app {

// The GL side of the viewport: the scene (the user's model or point cloud when the document names
// one, over the ground grid; else the test scene) and the path overlay, drawn into the viewport
// rectangle of the default framebuffer before the GUI is drawn over it.
class ViewportRenderer {
public:
    bool init(const DemoScene& scene, std::string& error);
    void destroy();
    // Upload changed path geometry and draw state.viewport's view into the default framebuffer,
    // which the caller has cleared (colour, depth = 1, stencil). `framebufferScale` converts
    // window pixels to framebuffer pixels; `framebufferHeight` is in framebuffer pixels.
    void render(const EditorState& state, float framebufferScaleX, float framebufferScaleY, int framebufferHeight);

private:
    SceneRenderer scene_;
    ModelRenderer model_;
    PathRenderer path_;
};

}  // namespace app

#pragma once
#include <string>
#include <vector>

#include <glad/gl.h>
#include <imgui.h>

namespace app {

// Draws ImGui's frame through the OpenGL3 backend, but copies back the pixels of a big window whose
// draw list is the same as in the frame before instead of drawing its triangles again. Software
// GL (llvmpipe) pays per small triangle (about 2 us for a glyph quad): the keyframe sheet and the
// velocity plot have hundreds to thousands of them, and copying their rectangle is one blit.
// The copy is exact: a list is kept only where nothing under it changed either (no earlier list
// that changed, the same lists in the same order). A list with a draw callback (the viewport's,
// which copies the 3D view in: new pixels from the same list) counts as changed in every frame:
// it is always drawn, and no list over it is kept. (A texture whose contents change must be shown
// through a callback: an ImGui::Image of it in an unchanged list would be kept with stale
// pixels.) A list that changes is drawn
// directly; once it stays the same for a frame, its rectangle is copied to a texture right after
// it is drawn, and copied back from there while it stays so. A continuous edit therefore costs
// what it did before plus comparing the lists. A list whose rectangle is much bigger than what it
// draws (wide strips far apart) is drawn, not kept: copying would cost more.
class GuiRenderer {
public:
    // Draw `data` into the default framebuffer.
    void render(ImDrawData* data);
    // Delete the GL objects; needs the context current.
    void destroy();
    // How many lists the last render() copied back instead of drawing them.
    int listsCopied() const { return listsCopied_; }

    // Lists with fewer triangles than this are always drawn (a blit is not cheaper for them).
    static constexpr int kMinKeptTriangles = 200;
    // What llvmpipe spends (one core, 2.45 GHz EPYC, measured in session 9 with per-phase timers
    // and perf) to copy one pixel of a kept rectangle, and to draw one ImGui triangle and one
    // pixel it covers (textured, blended). A list is kept only when copying its rectangle is
    // cheaper than drawing it. > 0.
    static constexpr double kCopyNsPerPixel = 2.7;
    static constexpr double kDrawNsPerTriangle = 1000.0;
    static constexpr double kDrawNsPerPixel = 6.0;

private:
    // One window's draw list as last drawn, and its pixels when kept.
    struct SeenList {
        const char* owner = nullptr;       // ImDrawList::_OwnerName (the window's name; stable pointer)
        std::vector<ImDrawVert> vertices;  // copies of the list's buffers, to see it unchanged
        std::vector<ImDrawIdx> indices;
        std::vector<ImDrawCmd> commands;
        ImVec2 displayMin{0, 0}, displayMax{0, 0};  // ImDrawData's display rectangle then
        int x = 0, y = 0, width = 0, height = 0;    // framebuffer pixels of its pixels, origin top left
        GLuint texture = 0, framebuffer = 0;        // its pixels over what was under it
        int textureWidth = 0, textureHeight = 0;
        bool complete = false;     // `framebuffer` is usable
        bool pixelsValid = false;  // `texture` holds this list's current pixels
        bool inFrame = false;      // in this frame's draw data
    };

    SeenList& entryFor(const char* owner);
    // Draw lists [first, last) of `data` with the backend.
    void drawDirect(ImDrawData* data, int first, int last);
    // Draw list `index` of `data` and copy its rectangle of the default framebuffer (what was
    // under it with the list over it) into `kept`'s texture.
    void capture(ImDrawData* data, int index, SeenList& kept, int framebufferHeight);
    // Copy `kept`'s texture to its place in the default framebuffer.
    void blit(const SeenList& kept, int framebufferHeight) const;

    std::vector<SeenList> seen_;
    int listsCopied_ = 0;
    ImDrawData part_;                          // the lists drawDirect draws (reused storage)
    std::vector<bool> unchanged_;              // this frame, per list: the same as the frame before
    std::vector<const char*> previousOwners_;  // the lists of the frame before, in drawing order
    std::vector<const char*> owners_;          // this frame's (reused storage)
};

}  // namespace app

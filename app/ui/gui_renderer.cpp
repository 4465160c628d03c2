#include "ui/gui_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <backends/imgui_impl_opengl3.h>

namespace app {
namespace {

// A rectangle in ImGui display coordinates: [min, max).
struct Box {
    ImVec2 min{1e30f, 1e30f}, max{-1e30f, -1e30f};
    bool empty() const { return max.x <= min.x || max.y <= min.y; }
    bool overlaps(const Box& o) const { return min.x < o.max.x && o.min.x < max.x && min.y < o.max.y && o.min.y < max.y; }
    void add(const Box& o) {
        min = ImVec2(std::min(min.x, o.min.x), std::min(min.y, o.min.y));
        max = ImVec2(std::max(max.x, o.max.x), std::max(max.y, o.max.y));
    }
};

Box intersect(const Box& a, const Box& b) {
    Box r;
    r.min = ImVec2(std::max(a.min.x, b.min.x), std::max(a.min.y, b.min.y));
    r.max = ImVec2(std::min(a.max.x, b.max.x), std::min(a.max.y, b.max.y));
    return r;
}

Box clipBox(const ImDrawCmd& c) {
    Box r;
    r.min = ImVec2(c.ClipRect.x, c.ClipRect.y);
    r.max = ImVec2(c.ClipRect.z, c.ClipRect.w);
    return r;
}

// Bounds of triangle `e` (index of its first index) of command `c`, widened by a pixel for the
// rasterization at its edges.
Box triangleBox(const ImDrawList& list, const ImDrawCmd& c, unsigned int e) {
    Box t;
    for (unsigned int k = 0; k < 3; ++k) {
        const ImVec2 p = list.VtxBuffer[static_cast<int>(c.VtxOffset + list.IdxBuffer[static_cast<int>(c.IdxOffset + e + k)])].pos;
        t.min = ImVec2(std::min(t.min.x, p.x - 1.0f), std::min(t.min.y, p.y - 1.0f));
        t.max = ImVec2(std::max(t.max.x, p.x + 1.0f), std::max(t.max.y, p.y + 1.0f));
    }
    return t;
}

// What `list` can change on screen: the union of its triangles as clipped, within `within`.
// A callback counts as its whole clip rectangle.
Box drawnBox(const ImDrawList& list, const Box& within) {
    Box drawn;
    for (const ImDrawCmd& c : list.CmdBuffer) {
        const Box clip = intersect(clipBox(c), within);
        if (clip.empty()) continue;
        if (c.UserCallback) {
            drawn.add(clip);
            continue;
        }
        for (unsigned int e = 0; e + 2 < c.ElemCount; e += 3) {
            const Box t = intersect(triangleBox(list, c, e), clip);
            if (!t.empty()) drawn.add(t);
        }
    }
    return drawn;
}

// Pixels `list`'s triangles cover (overlaps counted again, clipping ignored) and its triangles.
struct DrawWork {
    double pixels = 0.0;
    int triangles = 0;
};

DrawWork drawWork(const ImDrawList& list) {
    DrawWork work;
    for (const ImDrawCmd& c : list.CmdBuffer) {
        if (c.UserCallback) continue;
        for (unsigned int e = 0; e + 2 < c.ElemCount; e += 3) {
            ImVec2 p[3];
            for (unsigned int k = 0; k < 3; ++k)
                p[k] = list.VtxBuffer[static_cast<int>(c.VtxOffset + list.IdxBuffer[static_cast<int>(c.IdxOffset + e + k)])].pos;
            work.pixels += 0.5 * std::abs((p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y));
            ++work.triangles;
        }
    }
    return work;
}

// True when a triangle (or callback) of `list` may touch a pixel of `box`.
bool drawsInto(const ImDrawList& list, const Box& box) {
    for (const ImDrawCmd& c : list.CmdBuffer) {
        const Box clip = intersect(clipBox(c), box);
        if (clip.empty()) continue;
        if (c.UserCallback) return true;
        for (unsigned int e = 0; e + 2 < c.ElemCount; e += 3)
            if (triangleBox(list, c, e).overlaps(clip)) return true;
    }
    return false;
}

// True when `list` has a draw callback other than the backend's render-state reset: it draws
// something ImGui does not know, which may change while the list stays the same.
bool hasCallback(const ImDrawList& list) {
    const ImDrawCallback reset = ImGui::GetPlatformIO().DrawCallback_ResetRenderState;
    for (const ImDrawCmd& c : list.CmdBuffer)
        if (c.UserCallback && c.UserCallback != reset) return true;
    return false;
}

template <typename T>
bool sameContents(const std::vector<T>& seen, const ImVector<T>& now) {
    return seen.size() == static_cast<std::size_t>(now.Size) &&
           (seen.empty() || std::memcmp(seen.data(), now.Data, seen.size() * sizeof(T)) == 0);
}

}  // namespace

GuiRenderer::SeenList& GuiRenderer::entryFor(const char* owner) {
    for (SeenList& k : seen_)
        if (k.owner == owner) return k;  // ImGui keeps a window's name at one address
    seen_.emplace_back();
    seen_.back().owner = owner;
    return seen_.back();
}

void GuiRenderer::drawDirect(ImDrawData* data, int first, int last) {
    if (first >= last) return;
    // ImDrawData holds its lists in an ImVector (1.92): a copy would allocate, so part_ keeps its
    // storage from frame to frame. Its Textures are data's: the first part does the texture
    // updates, if any are left, and the later parts find none.
    ImDrawData& part = part_;
    part.Valid = data->Valid;
    part.DisplayPos = data->DisplayPos;
    part.DisplaySize = data->DisplaySize;
    part.FramebufferScale = data->FramebufferScale;
    part.OwnerViewport = data->OwnerViewport;
    part.Textures = data->Textures;
    part.CmdLists.resize(0);
    part.TotalVtxCount = part.TotalIdxCount = 0;
    for (int i = first; i < last; ++i) {
        part.CmdLists.push_back(data->CmdLists[i]);
        part.TotalVtxCount += data->CmdLists[i]->VtxBuffer.Size;
        part.TotalIdxCount += data->CmdLists[i]->IdxBuffer.Size;
    }
    ImGui_ImplOpenGL3_RenderDrawData(&part);
}

namespace {

// Make `texture` a width x height RGBA8 texture attached to `framebuffer` (creating both when 0).
bool makeColourTarget(GLuint& texture, GLuint& framebuffer, int width, int height) {
    if (!texture) {
        glGenTextures(1, &texture);
        glGenFramebuffers(1, &framebuffer);
    }
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
    const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return complete;
}

// Copy a rectangle (GL pixel coordinates, origin bottom left) between framebuffers.
void copyRect(GLuint from, int fromX, int fromY, GLuint to, int toX, int toY, int width, int height) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
    glBlitFramebuffer(fromX, fromY, fromX + width, fromY + height, toX, toY, toX + width, toY + height,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace

void GuiRenderer::capture(ImDrawData* data, int index, SeenList& kept, int framebufferHeight) {
    // Drawn as always, then its rectangle (what was under it with the list over it) copied.
    drawDirect(data, index, index + 1);
    kept.pixelsValid = false;
    if (kept.textureWidth != kept.width || kept.textureHeight != kept.height) {
        kept.textureWidth = kept.width;
        kept.textureHeight = kept.height;
        kept.complete = makeColourTarget(kept.texture, kept.framebuffer, kept.width, kept.height);
    }
    if (!kept.complete) return;
    glDisable(GL_SCISSOR_TEST);  // it would clip the blit
    copyRect(0, kept.x, framebufferHeight - kept.y - kept.height, kept.framebuffer, 0, 0, kept.width, kept.height);
    kept.pixelsValid = true;
}

void GuiRenderer::blit(const SeenList& kept, int framebufferHeight) const {
    glDisable(GL_SCISSOR_TEST);  // it would clip the blit
    copyRect(kept.framebuffer, 0, 0, 0, kept.x, framebufferHeight - kept.y - kept.height, kept.width, kept.height);
}

void GuiRenderer::render(ImDrawData* data) {
    const ImVec2 scale = data->FramebufferScale;
    const int framebufferWidth = static_cast<int>(data->DisplaySize.x * scale.x);
    const int framebufferHeight = static_cast<int>(data->DisplaySize.y * scale.y);
    if (framebufferWidth <= 0 || framebufferHeight <= 0) return;
    Box display;
    display.min = data->DisplayPos;
    display.max = ImVec2(data->DisplayPos.x + data->DisplaySize.x, data->DisplayPos.y + data->DisplaySize.y);
    listsCopied_ = 0;
    for (SeenList& k : seen_) k.inFrame = false;
    // Another set or order of lists (a window opened or closed): what is under a list may have
    // changed without any list showing it, so nothing kept is used this frame.
    owners_.clear();
    for (int i = 0; i < data->CmdLists.Size; ++i) owners_.push_back(data->CmdLists[i]->_OwnerName);
    const bool sameLists = owners_ == previousOwners_;
    previousOwners_.swap(owners_);

    // Which lists are the same as in the previous frame (then their pixels are too, over the same
    // pixels below them).
    unchanged_.assign(static_cast<std::size_t>(data->CmdLists.Size), false);
    for (int i = 0; i < data->CmdLists.Size; ++i) {
        const ImDrawList* list = data->CmdLists[i];
        if (!list->_OwnerName) continue;
        SeenList& seen = entryFor(list->_OwnerName);
        if (seen.inFrame) {  // a second list of the same name: never kept
            seen.pixelsValid = false;
            continue;
        }
        seen.inFrame = true;
        const bool same = sameContents(seen.vertices, list->VtxBuffer) && sameContents(seen.indices, list->IdxBuffer) &&
                          sameContents(seen.commands, list->CmdBuffer) && seen.displayMin.x == display.min.x &&
                          seen.displayMin.y == display.min.y && seen.displayMax.x == display.max.x &&
                          seen.displayMax.y == display.max.y;
        // A list with a callback may show new pixels with the same commands: changed.
        unchanged_[static_cast<std::size_t>(i)] = same && sameLists && !hasCallback(*list);
        if (!sameLists) seen.pixelsValid = false;
        if (same) continue;
        seen.vertices.assign(list->VtxBuffer.Data, list->VtxBuffer.Data + list->VtxBuffer.Size);
        seen.indices.assign(list->IdxBuffer.Data, list->IdxBuffer.Data + list->IdxBuffer.Size);
        seen.commands.assign(list->CmdBuffer.Data, list->CmdBuffer.Data + list->CmdBuffer.Size);
        seen.displayMin = display.min;
        seen.displayMax = display.max;
        seen.pixelsValid = false;
    }

    int pending = 0;  // first list not drawn yet
    for (int i = 0; i < data->CmdLists.Size; ++i) {
        ImDrawList* list = data->CmdLists[i];
        // Kept: a big list, unchanged since the last frame (one with a callback never is), and
        // over nothing that changed since then.
        if (!unchanged_[static_cast<std::size_t>(i)] || list->IdxBuffer.Size / 3 < kMinKeptTriangles) continue;
        SeenList& kept = entryFor(list->_OwnerName);
        if (!kept.pixelsValid) {
            const Box drawn = drawnBox(*list, display);
            if (drawn.empty()) continue;
            const int x0 = std::clamp(static_cast<int>(std::floor((drawn.min.x - display.min.x) * scale.x)), 0, framebufferWidth);
            const int y0 = std::clamp(static_cast<int>(std::floor((drawn.min.y - display.min.y) * scale.y)), 0, framebufferHeight);
            const int x1 = std::clamp(static_cast<int>(std::ceil((drawn.max.x - display.min.x) * scale.x)), 0, framebufferWidth);
            const int y1 = std::clamp(static_cast<int>(std::ceil((drawn.max.y - display.min.y) * scale.y)), 0, framebufferHeight);
            if (x1 <= x0 || y1 <= y0) continue;
            // Copying costs per pixel of the rectangle, drawing per triangle and per pixel
            // covered: a list of a few wide strips far apart (the dock space's title bars, 1280 x
            // 455 pixels around ~80,000 drawn ones) is cheaper drawn.
            const DrawWork work = drawWork(*list);
            const double copyNs = kCopyNsPerPixel * (x1 - x0) * (y1 - y0);
            const double drawNs = kDrawNsPerTriangle * work.triangles + kDrawNsPerPixel * work.pixels * scale.x * scale.y;
            if (copyNs >= drawNs) continue;
            kept.x = x0;
            kept.y = y0;
            kept.width = x1 - x0;
            kept.height = y1 - y0;
        }
        Box pixels;
        pixels.min = ImVec2(display.min.x + kept.x / scale.x, display.min.y + kept.y / scale.y);
        pixels.max = ImVec2(display.min.x + (kept.x + kept.width) / scale.x, display.min.y + (kept.y + kept.height) / scale.y);
        bool steady = true;
        for (int j = 0; steady && j < i; ++j)
            steady = unchanged_[static_cast<std::size_t>(j)] || !drawsInto(*data->CmdLists[j], pixels);
        if (!steady) {
            kept.pixelsValid = false;
            continue;
        }
        drawDirect(data, pending, i);
        if (kept.pixelsValid) {
            blit(kept, framebufferHeight);
            ++listsCopied_;
        } else {
            capture(data, i, kept, framebufferHeight);
        }
        pending = i + 1;
    }
    glViewport(0, 0, framebufferWidth, framebufferHeight);
    drawDirect(data, pending, data->CmdLists.Size);

    // Forget windows that are gone (closed popups, renamed children).
    for (std::size_t k = 0; k < seen_.size();) {
        if (seen_[k].inFrame) {
            ++k;
            continue;
        }
        glDeleteFramebuffers(1, &seen_[k].framebuffer);
        glDeleteTextures(1, &seen_[k].texture);
        seen_.erase(seen_.begin() + static_cast<std::ptrdiff_t>(k));
    }
}

void GuiRenderer::destroy() {
    for (SeenList& k : seen_) {
        glDeleteFramebuffers(1, &k.framebuffer);
        glDeleteTextures(1, &k.texture);
    }
    seen_.clear();
}

}  // namespace app

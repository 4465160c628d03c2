#pragma once
#include <imgui.h>

#include "model/editor_config.h"

namespace app {

// A rectangle of the window in pixels (origin top-left).
struct PanelRect {
    ImVec2 pos{0, 0};
    ImVec2 size{0, 0};
};

// The fixed regions of the editor window (the vendored ImGui can dock, issue 14, but this layout
// does not use it yet): menu bar on top, then the toolbar, the viewport with the keyframe sheet at
// its right, the velocity panel across the bottom, and the status bar.
struct PanelLayout {
    PanelRect toolbar, viewport, sheet, velocity, status;
    PanelRect sheetSplitter;     // vertical bar between viewport and sheet
    PanelRect velocitySplitter;  // horizontal bar above the velocity panel
};

// Background of the panels. Panel windows draw no background of their own: the frame is cleared
// to this colour first, which saves software GL (llvmpipe) a blended layer over most of the window.
inline constexpr float kPanelBackground[4] = {0.075f, 0.078f, 0.086f, 1.0f};
// ImGui style for that: transparent window backgrounds (popups, tooltips and modals keep theirs).
void usePanelBackgroundByClear();

// Thickness of a splitter bar (pixels).
inline constexpr float kSplitterThickness = 6.0f;

// Clamp the config's panel sizes so every region keeps a usable minimum in a `display` window.
void clampPanelSizes(EditorConfig& config, ImVec2 display);
// The regions for a window of `display` pixels, below a menu bar `menuHeight` high.
PanelLayout computeLayout(const EditorConfig& config, ImVec2 display, float menuHeight);
// Draw the two splitters as invisible drag handles and resize the panels while they are dragged.
// Returns true the frame a drag ends (time to persist the layout).
bool drawSplitters(EditorConfig& config, const PanelLayout& layout, ImVec2 display);

// Flags of a window that is a fixed region of the layout.
inline constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                                ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                                ImGuiWindowFlags_NoBringToFrontOnFocus;
// Position the next window on `rect`.
void placeNextWindow(const PanelRect& rect);

}  // namespace app

#pragma once
#include <string>

#include <imgui.h>

#include "model/editor_config.h"

namespace app {

// Names of the dockable windows (also their names in Dear ImGui's layout.ini).
inline constexpr const char* kViewportWindow = "Viewport";
inline constexpr const char* kSheetWindow = "Keyframe sheet";
inline constexpr const char* kKeyframeListWindow = "Keyframes";
inline constexpr const char* kVelocityWindow = "Velocity";
inline constexpr const char* kPathSettingsWindow = "Path settings";
inline constexpr const char* kTimelineWindow = "Timeline";

// ID of the dock space over the main window (below the menu bar, toolbar; above the status bar).
ImGuiID dockSpaceId();

// The default arrangement over a dock space of `size` pixels, as the fixed layout had it: the
// viewport at the left and top, the keyframe sheet at the right with the keyframe list as a tab
// behind it, the path settings under them, the velocity panel across the bottom, the timeline between the viewport and it. Replaces any
// arrangement the dock space had (Window > Reset layout); call before the dock space is
// submitted in the frame.
void buildDefaultLayout(ImGuiID dockSpace, ImVec2 size);

// The file Dear ImGui's layout (docking and window positions) is kept in: layout.ini in
// configFolder(); empty when there is no config folder.
std::string layoutFilePath();
// Read the layout file into ImGui's settings (call before the first frame). False when there is
// none or it cannot be read: the caller then builds the default layout.
bool loadLayout();
// Write ImGui's settings to the layout file atomically when ImGui asks for it (a window moved,
// docked or resized, at most every io.IniSavingRate seconds) or `force` is set (at exit). False
// when a write failed (the editor keeps running; `error` says why).
bool saveLayoutIfWanted(bool force, std::string& error);

}  // namespace app

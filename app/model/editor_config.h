#pragma once
#include <string>
#include <vector>

namespace app {

// Which of the dockable panels are open (Window menu; a tab's close button closes one).
struct PanelVisibility {
    bool viewport = true;   // "Viewport": the 3D view
    bool sheet = true;      // "Keyframe sheet"
    bool keyframes = true;  // "Keyframes": the list of all keys
    bool velocity = true;   // "Velocity"
    bool settings = true;   // "Path settings"
    bool timeline = true;   // "Timeline"
};

// What the editor remembers between runs: window size, open panels, recent files. (Where the
// panels are docked is Dear ImGui's layout.ini next to it, ui/dock_layout.)
struct EditorConfig {
    // Window size in screen coordinates (>= 320 x 240).
    int windowWidth = 1280;
    int windowHeight = 720;
    PanelVisibility panels;
    // View > Splats as points (true) / as splats (false): how a 3D Gaussian Splatting scene is
    // drawn in the viewport; "view.splatsAsPoints=0|1". Renders always draw splats.
    bool splatsAsPoints = false;
    // Most recent first, at most kMaxRecentFiles, absolute paths.
    std::vector<std::string> recentFiles;
};

inline constexpr std::size_t kMaxRecentFiles = 8;

// Folder of the config file: $XDG_CONFIG_HOME/camera-editor, else $HOME/.config/camera-editor;
// empty when neither variable is set.
std::string configFolder();
// The config as text ("key=value" lines) and back; unknown or malformed lines are ignored (the
// panel sizes older versions wrote, sheetWidth, velocityHeight, sliderStripWidth, among them).
// Panels are "panel.NAME=0|1" lines, NAME one of viewport, sheet, keyframes, velocity, settings.
std::string formatConfig(const EditorConfig& config);
EditorConfig parseConfig(const std::string& text);
// Read configFolder()/editor.ini; defaults when it is missing or unreadable.
EditorConfig loadConfig();
// Write it (creating the folder); returns false on failure (the editor keeps running).
bool saveConfig(const EditorConfig& config);
// Put `path` first in the recent list (removing duplicates, keeping at most kMaxRecentFiles).
void rememberRecentFile(EditorConfig& config, const std::string& path);

}  // namespace app

#pragma once
#include <string>
#include <vector>

namespace app {

// What the editor remembers between runs: panel sizes, window size, recent files.
struct EditorConfig {
    // Window size in screen coordinates (>= 320 x 240).
    int windowWidth = 1280;
    int windowHeight = 720;
    // Width of the keyframe sheet at the right (pixels) and height of the velocity panel at the
    // bottom (pixels); clamped to the window by the layout.
    float sheetWidth = 340.0f;
    float velocityHeight = 210.0f;
    // Width of the per-key slider strip at the left of the velocity panel (pixels).
    float sliderStripWidth = 380.0f;
    // Most recent first, at most kMaxRecentFiles, absolute paths.
    std::vector<std::string> recentFiles;
};

inline constexpr std::size_t kMaxRecentFiles = 8;

// Folder of the config file: $XDG_CONFIG_HOME/camera-editor, else $HOME/.config/camera-editor;
// empty when neither variable is set.
std::string configFolder();
// The config as text ("key=value" lines) and back; unknown or malformed lines are ignored.
std::string formatConfig(const EditorConfig& config);
EditorConfig parseConfig(const std::string& text);
// Read configFolder()/editor.ini; defaults when it is missing or unreadable.
EditorConfig loadConfig();
// Write it (creating the folder); returns false on failure (the editor keeps running).
bool saveConfig(const EditorConfig& config);
// Put `path` first in the recent list (removing duplicates, keeping at most kMaxRecentFiles).
void rememberRecentFile(EditorConfig& config, const std::string& path);

}  // namespace app

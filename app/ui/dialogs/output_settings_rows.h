#pragma once
#include <string>

namespace app {

struct FileBrowser;

// The rows the Export and Render dialogs share, each a label in a column `labelWidth` pixels wide
// followed by its field. `id` keeps the ImGui ids of two dialogs apart ("render", "export").

// "Frame rate": frames per second, clamped to [0.001, 1000].
void frameRateRow(const char* id, double& fps, float labelWidth);

// "Image size": width and height in pixels, each clamped to [1, maxSize]. True when either changed.
bool imageSizeRow(const char* id, int& width, int& height, int maxSize, float labelWidth);

// `label` (e.g. "Output file"), a text field for `path` and a Browse... button that opens `browser`
// to choose an output path.
void outputPathRow(const char* id, const char* label, std::string& path, FileBrowser& browser, float labelWidth);

}  // namespace app

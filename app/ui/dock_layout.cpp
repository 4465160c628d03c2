#include "ui/dock_layout.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <imgui_internal.h>

#include "campath/atomic_file.h"

namespace app {
namespace {

const char* kLayoutFile = "layout.ini";
// The default layout's proportions: the sheet column's width and the velocity panel's height
// (pixels, as the fixed layout had them), the path settings' share of the sheet column.
constexpr float kSheetWidth = 340.0f;
constexpr float kVelocityHeight = 210.0f;
constexpr float kSettingsShare = 0.42f;
constexpr float kTimelineHeight = 140.0f;  // pixels, under the viewport

}  // namespace

ImGuiID dockSpaceId() { return ImHashStr("camera-editor dock space"); }

void buildDefaultLayout(ImGuiID dock, ImVec2 size) {
    if (size.x < 1.0f || size.y < 1.0f) size = ImVec2(1280, 600);
    ImGui::DockBuilderRemoveNode(dock);
    ImGui::DockBuilderAddNode(dock, ImGuiDockNodeFlags_DockSpace);
    ImGui::DockBuilderSetNodeSize(dock, size);
    ImGuiID top = 0, bottom = 0, view = 0, column = 0, sheet = 0, settings = 0;
    bottom = ImGui::DockBuilderSplitNode(dock, ImGuiDir_Down, std::min(0.5f, kVelocityHeight / size.y), nullptr, &top);
    column = ImGui::DockBuilderSplitNode(top, ImGuiDir_Right, std::min(0.5f, kSheetWidth / size.x), nullptr, &view);
    settings = ImGui::DockBuilderSplitNode(column, ImGuiDir_Down, kSettingsShare, nullptr, &sheet);
    ImGuiID timeline = ImGui::DockBuilderSplitNode(view, ImGuiDir_Down, std::min(0.4f, kTimelineHeight / size.y), nullptr, &view);
    ImGui::DockBuilderDockWindow(kViewportWindow, view);
    ImGui::DockBuilderDockWindow(kTimelineWindow, timeline);
    ImGui::DockBuilderDockWindow(kSheetWindow, sheet);
    ImGui::DockBuilderDockWindow(kKeyframeListWindow, sheet);  // a tab behind the sheet
    ImGui::DockBuilderDockWindow(kPathSettingsWindow, settings);
    ImGui::DockBuilderDockWindow(kVelocityWindow, bottom);
    ImGui::DockBuilderFinish(dock);
}

std::string layoutFilePath() {
    const std::string folder = configFolder();
    if (folder.empty()) return {};
    return (std::filesystem::path(folder) / kLayoutFile).string();
}

bool loadLayout() {
    const std::string path = layoutFilePath();
    std::error_code ec;
    // Not a regular file (a FIFO would block the start forever): the default layout.
    if (path.empty() || !std::filesystem::is_regular_file(path, ec)) return false;
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream text;
    text << in.rdbuf();
    if (!in.good() && !in.eof()) return false;
    const std::string ini = text.str();
    if (ini.empty()) return false;
    ImGui::LoadIniSettingsFromMemory(ini.data(), ini.size());
    return true;
}

bool saveLayoutIfWanted(bool force, std::string& error) {
    ImGuiIO& io = ImGui::GetIO();
    if (!force && !io.WantSaveIniSettings) return true;
    io.WantSaveIniSettings = false;
    const std::string path = layoutFilePath();
    if (path.empty()) {
        error = "cannot save the window layout: neither XDG_CONFIG_HOME nor HOME is set";
        return false;
    }
    std::size_t size = 0;
    const char* ini = ImGui::SaveIniSettingsToMemory(&size);
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    const campath::AtomicWriteResult written = campath::writeFileAtomically(path, std::string(ini, size));
    if (!written.ok) {
        error = "cannot save the window layout: " + written.message;
        return false;
    }
    return true;
}

}  // namespace app

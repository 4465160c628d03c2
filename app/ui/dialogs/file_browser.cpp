#include "ui/dialogs/file_browser.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include <imgui.h>
#include <imgui_stdlib.h>

namespace app {
namespace fs = std::filesystem;
namespace {

// The modal's window name: titled "File", with an ID of its own per FileBrowser. Window names are
// global in Dear ImGui: browsers sharing one name (the document's, the scene's, the export's) would
// all draw into whichever of them is open.
std::string popupName(const FileBrowser& b) {
    char name[64];
    std::snprintf(name, sizeof name, "File###browser-%p", static_cast<const void*>(&b));
    return name;
}

void listFolder(FileBrowser& b) {
    b.entries.clear();
    b.listError.clear();
    std::error_code ec;
    fs::directory_iterator it(b.folder, fs::directory_options::skip_permission_denied, ec);
    if (ec) {
        b.listError = "cannot list " + b.folder + ": " + ec.message();
        return;
    }
    for (const fs::directory_entry& e : it) {
        std::error_code typeError;
        const bool isFolder = e.is_directory(typeError);
        const std::string name = e.path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        if (!isFolder && !b.showAllFiles && e.path().extension() != ".json") continue;
        b.entries.push_back({name, isFolder});
    }
    std::sort(b.entries.begin(), b.entries.end(), [](const FileBrowser::Entry& a, const FileBrowser::Entry& c) {
        if (a.folder != c.folder) return a.folder;
        return a.name < c.name;
    });
}

void enterFolder(FileBrowser& b, const fs::path& folder) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(folder, ec);
    b.folder = (ec ? folder : canonical).string();
    b.pathField = (fs::path(b.folder) / "").string();
    listFolder(b);
}

}  // namespace

void openFileBrowser(FileBrowser& b, FileBrowser::Purpose purpose, const std::string& startPath) {
    b.purpose = purpose;
    b.requestOpen = true;
    std::error_code ec;
    fs::path start = startPath.empty() ? fs::current_path(ec) : fs::absolute(startPath, ec);
    fs::path folder = start;
    if (!fs::is_directory(folder, ec)) folder = start.parent_path();
    if (folder.empty() || !fs::is_directory(folder, ec)) folder = fs::current_path(ec);
    enterFolder(b, folder);
    if (!startPath.empty() && !fs::is_directory(start, ec)) b.pathField = start.string();
    if (purpose == FileBrowser::Purpose::Output || purpose == FileBrowser::Purpose::Model ||
        purpose == FileBrowser::Purpose::Import) {
        b.showAllFiles = true;
        listFolder(b);
    }
    if (purpose == FileBrowser::Purpose::SaveAs && startPath.empty())
        b.pathField = (fs::path(b.folder) / "untitled.json").string();
}

FileBrowserResult drawFileBrowser(FileBrowser& b) {
    if (b.requestOpen) {
        ImGui::OpenPopup(popupName(b).c_str());
        b.requestOpen = false;
    }
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowSize(ImVec2(std::min(640.0f, display.x - 40), std::min(460.0f, display.y - 40)),
                             ImGuiCond_Appearing);
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    FileBrowserResult result;
    std::optional<std::string>& chosen = result.chosen;
    if (!ImGui::BeginPopupModal(popupName(b).c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings)) return result;

    const FileBrowser::Purpose purpose = b.purpose;
    ImGui::TextUnformatted(purpose == FileBrowser::Purpose::Import ? "Import camera path (nerfstudio .json, glTF .gltf/.glb, CSV)"
                           : purpose == FileBrowser::Purpose::Open     ? "Open scene"
                           : purpose == FileBrowser::Purpose::SaveAs ? "Save scene as"
                           : purpose == FileBrowser::Purpose::Model  ? "Open a model or point cloud (glTF, OBJ, PLY, STL, FBX, ...)"
                                                                     : "Output file");
    ImGui::TextDisabled("%s", b.folder.c_str());
    if (ImGui::Button("Up")) enterFolder(b, fs::path(b.folder).parent_path());
    ImGui::SameLine();
    if (ImGui::Checkbox("all files", &b.showAllFiles)) listFolder(b);

    const float footer = ImGui::GetFrameHeightWithSpacing() * 2.2f;
    ImGui::BeginChild("##entries", ImVec2(0, -footer), ImGuiChildFlags_Borders);
    if (!b.listError.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", b.listError.c_str());
    std::optional<fs::path> enter;
    for (const FileBrowser::Entry& e : b.entries) {
        const std::string label = e.folder ? "[dir] " + e.name : e.name;
        const fs::path full = fs::path(b.folder) / e.name;
        const bool selected = !e.folder && b.pathField == full.string();
        if (ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick)) {
            if (e.folder) {
                enter = full;
            } else {
                b.pathField = full.string();
                if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) chosen = b.pathField;
            }
        }
    }
    ImGui::EndChild();
    if (enter) enterFolder(b, *enter);

    ImGui::SetNextItemWidth(-1);
    const bool entered = ImGui::InputText("##path", &b.pathField, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere(-1);
    const char* okLabel = purpose == FileBrowser::Purpose::Open || purpose == FileBrowser::Purpose::Model ? "Open"
                          : purpose == FileBrowser::Purpose::SaveAs                                      ? "Save"
                          : purpose == FileBrowser::Purpose::Import                                      ? "Import"
                                                                                                         : "Choose";
    if (ImGui::Button(okLabel, ImVec2(90, 0)) || entered) {
        std::error_code ec;
        const fs::path typed = fs::absolute(b.pathField, ec);
        if (fs::is_directory(typed, ec)) {
            enterFolder(b, typed);
        } else if (!b.pathField.empty()) {
            fs::path p = typed;
            if (b.purpose == FileBrowser::Purpose::SaveAs && !p.has_extension()) p += ".json";
            chosen = p.lexically_normal().string();
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(90, 0)) || ImGui::IsKeyPressed(ImGuiKey_Escape)) {
        ImGui::CloseCurrentPopup();
        result.cancelled = true;
    }
    if (chosen) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return result;
}

}  // namespace app

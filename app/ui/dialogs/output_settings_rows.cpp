#include "ui/dialogs/output_settings_rows.h"

#include <algorithm>
#include <string>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/dialogs/file_browser.h"

namespace app {
namespace {

// The row's label, aligned with the fields, and the cursor moved to the field column.
void rowLabel(const char* label, float labelWidth) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(label);
    ImGui::SameLine(labelWidth);
}

}  // namespace

void frameRateRow(const char* id, double& fps, float labelWidth) {
    rowLabel("Frame rate", labelWidth);
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
    ImGui::PushID(id);
    ImGui::InputDouble("fps", &fps, 1.0, 10.0, "%.3f");
    ImGui::PopID();
    fps = std::clamp(fps, 0.001, 1000.0);
}

bool imageSizeRow(const char* id, int& width, int& height, int maxSize, float labelWidth) {
    rowLabel("Image size", labelWidth);
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10.0f);
    int size[2] = {width, height};
    ImGui::PushID(id);
    const bool changed = ImGui::InputInt2("pixels", size);
    ImGui::PopID();
    if (changed) {
        width = std::clamp(size[0], 1, maxSize);
        height = std::clamp(size[1], 1, maxSize);
    }
    return changed;
}

void outputPathRow(const char* id, const char* label, std::string& path, FileBrowser& browser, float labelWidth) {
    rowLabel(label, labelWidth);
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 22.0f);
    ImGui::PushID(id);
    ImGui::InputText("##output", &path);
    ImGui::PopID();
    ImGui::SameLine();
    if (ImGui::Button("Browse...")) openFileBrowser(browser, FileBrowser::Purpose::Output, path);
}

}  // namespace app

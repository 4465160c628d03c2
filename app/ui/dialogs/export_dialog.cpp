#include "ui/dialogs/export_dialog.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "model/count_text.h"
#include <imgui_stdlib.h>

#include "campath/frame_sampling.h"
#include "model/editor_state.h"
#include "campath/export/export_path.h"
#include "ui/dialogs/output_settings_rows.h"

namespace app {
namespace fs = std::filesystem;
namespace {

const char* kPopup = "Export##export";

struct FormatChoice {
    const char* label;
    campath::ExportFormat format;
    const char* suffix;  // appended to the document's stem for the default output name
};

constexpr FormatChoice kFormats[] = {
    {"glTF 2.0 (.gltf, embedded buffer)", campath::ExportFormat::Gltf, ".gltf"},
    {"glTF 2.0 binary (.glb)", campath::ExportFormat::Gltf, ".glb"},
    {"nerfstudio camera_path.json", campath::ExportFormat::Nerfstudio, ".camera_path.json"},
    {"CSV (time, position, look-at, forward, up, fov)", campath::ExportFormat::Csv, ".csv"},
    {"Nuke .chan (Blender's Nuke add-on, Nuke, Houdini)", campath::ExportFormat::Chan, ".chan"},
};
constexpr int kFormatCount = int(sizeof kFormats / sizeof kFormats[0]);

int clampFormat(int f) { return std::clamp(f, 0, kFormatCount - 1); }

// The output path for `format` next to the document (or in the working folder when untitled).
std::string defaultOutput(const EditorState& s, int format) {
    std::error_code ec;
    const fs::path doc = s.filePath.empty() ? fs::current_path(ec) / "untitled.json" : fs::path(s.filePath);
    return (doc.parent_path() / (doc.stem().string() + kFormats[clampFormat(format)].suffix)).string();
}

// Swap the format suffix of `path` (when it has one of ours) for that of `format`.
std::string withFormatSuffix(const std::string& path, int format) {
    for (const FormatChoice& f : kFormats) {
        const std::string suffix = f.suffix;
        if (path.size() > suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0)
            return path.substr(0, path.size() - suffix.size()) + kFormats[clampFormat(format)].suffix;
    }
    return path;
}

// Start the export of a copy of the baked path; false with d.error set when the input is unusable.
bool startExport(const EditorState& s, ExportDialog& d) {
    d.error.clear();
    d.note.clear();
    std::error_code ec;
    if (d.outPath.empty()) return d.error = "choose an output file", false;
    const fs::path out = fs::absolute(d.outPath, ec).lexically_normal();
    if (fs::is_directory(out, ec)) return d.error = out.string() + " is a folder: choose a file name", false;
    if (!fs::is_directory(out.parent_path(), ec))
        return d.error = "the folder " + out.parent_path().string() + " does not exist", false;
    if (!s.filePath.empty() && fs::equivalent(out, s.filePath, ec))
        return d.error = "the output would overwrite the scene file " + s.filePath, false;
    if (s.document.keyframes.empty()) return d.error = "the document has no keyframes", false;
    campath::ExportOptions options;
    options.format = kFormats[clampFormat(d.format)].format;
    options.fps = d.fps;
    options.width = d.width;
    options.height = d.height;
    // The task owns a copy: edits (there are none while the modal is up) cannot reach it.
    auto path = std::make_shared<const campath::CameraPath>(s.path);
    const std::string target = out.string();
    d.runningPath = target;
    d.job.start([path, options, target](const JobProgress& progress) {
        const campath::ExportResult r = campath::exportPath(*path, options, target, progress);
        JobOutcome o;
        o.ok = r.ok;
        o.cancelled = r.cancelled;
        o.message = r.ok ? "Exported " + std::to_string(r.frames) + " frames to " + target : r.message;
        return o;
    });
    return true;
}

void drawSettings(const EditorState& s, ExportDialog& d) {
    const float labelWidth = ImGui::GetFontSize() * 9.0f;
    ImGui::PushItemWidth(ImGui::GetFontSize() * 22.0f);

    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Format");
    ImGui::SameLine(labelWidth);
    if (ImGui::BeginCombo("##format", kFormats[clampFormat(d.format)].label)) {
        for (int i = 0; i < kFormatCount; ++i)
            if (ImGui::Selectable(kFormats[i].label, i == d.format)) {
                d.format = i;
                d.outPath = withFormatSuffix(d.outPath, i);
            }
        ImGui::EndCombo();
    }

    frameRateRow("export", d.fps, labelWidth);
    imageSizeRow("export", d.width, d.height, 65536, labelWidth);
    outputPathRow("export", "Output file", d.outPath, d.browser, labelWidth);
    ImGui::PopItemWidth();

    const std::size_t frames = campath::estimatedFrameCount(s.path, d.fps).value_or(0);
    ImGui::TextDisabled("%s, %.2f s: about %s; aspect ratio %.4f", countText(s.document.keyframes.size(), "keyframe").c_str(),
                        s.path.duration(), countText(frames, "frame").c_str(), double(d.width) / double(d.height));
}

}  // namespace

void requestExport(const EditorState& s, ExportDialog& d) {
    d.requestOpen = true;
    d.error.clear();
    d.note.clear();
    if (d.outPath.empty()) d.outPath = defaultOutput(s, d.format);
}

void drawExportDialog(EditorState& s, ExportDialog& d) {
    // Reopen it if something else replaced it while an export runs (the progress stays visible).
    if (d.requestOpen || (d.job.busy() && !ImGui::IsPopupOpen(kPopup))) {
        if (!ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId) || d.requestOpen) ImGui::OpenPopup(kPopup);
        d.requestOpen = false;
    }
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(kPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;

    const std::string name = s.filePath.empty() ? "the untitled document" : fs::path(s.filePath).filename().string();
    ImGui::Text("Export the camera path of %s", name.c_str());
    ImGui::Separator();
    // Keys belong to the browser while it is open above this dialog.
    const bool keys = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows);
    const bool running = d.job.busy();
    ImGui::BeginDisabled(running);
    drawSettings(s, d);
    ImGui::EndDisabled();
    ImGui::Spacing();

    if (running) {
        if (const auto outcome = d.job.finished() ? d.job.take() : std::nullopt) {
            if (outcome->ok) {
                s.statusMessage = outcome->message;
                ImGui::CloseCurrentPopup();
            } else if (outcome->cancelled) {
                d.note = "Export cancelled; nothing was written.";
            } else {
                d.error = "Could not export: " + outcome->message;
            }
        }
    }
    if (d.job.busy()) {
        char overlay[64];
        std::snprintf(overlay, sizeof overlay, "frame %zu of %zu", d.job.done(), d.job.total());
        ImGui::ProgressBar(float(d.job.fraction()), ImVec2(ImGui::GetFontSize() * 31.0f, 0), overlay);
        ImGui::TextDisabled("%s", d.runningPath.c_str());
        if (ImGui::Button(d.job.cancelRequested() ? "Cancelling..." : "Cancel", ImVec2(110, 0)) ||
            (keys && ImGui::IsKeyPressed(ImGuiKey_Escape, false)))
            d.job.cancel();
    } else {
        if (!d.error.empty()) {
            ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
            ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", d.error.c_str());
            ImGui::PopTextWrapPos();
        }
        if (!d.note.empty()) ImGui::TextColored(ImVec4(1, 0.78f, 0.3f, 1), "%s", d.note.c_str());
        const bool typing = ImGui::GetIO().WantTextInput;
        if (ImGui::Button("Export", ImVec2(110, 0)) || (keys && !typing && ImGui::IsKeyPressed(ImGuiKey_Enter, false)))
            startExport(s, d);
        ImGui::SameLine();
        if (ImGui::Button("Close", ImVec2(110, 0)) || (keys && ImGui::IsKeyPressed(ImGuiKey_Escape, false)))
            ImGui::CloseCurrentPopup();
    }

    // The output browser, a modal above this one.
    if (const FileBrowserResult browsed = drawFileBrowser(d.browser); browsed.chosen) d.outPath = *browsed.chosen;
    ImGui::EndPopup();
}

}  // namespace app

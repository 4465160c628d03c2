#include "ui/dialogs/render_dialog.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "model/count_text.h"
#include <imgui_stdlib.h>

#include "campath/frame_sampling.h"
#include "model/editor_state.h"
#include "render/flythrough.h"
#include "ui/dialogs/output_settings_rows.h"

namespace app {
namespace fs = std::filesystem;
namespace {

const char* kPopup = "Render##render";

// A folder for the PNG frames next to the document (or in the working folder when untitled).
std::string defaultOutput(const EditorState& s) {
    std::error_code ec;
    const fs::path doc = s.filePath.empty() ? fs::current_path(ec) / "untitled.json" : fs::path(s.filePath);
    return (doc.parent_path() / (doc.stem().string() + "_frames")).string();
}

// Check the settings; false with d.error set when they cannot work. On success the render starts
// from stepRender after this frame (the job must not draw inside an ImGui frame).
bool validate(const EditorState& s, RenderDialog& d) {
    d.error.clear();
    d.note.clear();
    std::error_code ec;
    if (s.document.keyframes.empty()) return d.error = "the document has no keyframes", false;
    if (d.outPath.empty()) return d.error = "choose an output folder (PNG frames) or a .mp4 file", false;
    const fs::path out = fs::absolute(d.outPath, ec).lexically_normal();
    if (!s.filePath.empty() && fs::equivalent(out, s.filePath, ec))
        return d.error = "the output would overwrite the scene file " + s.filePath, false;
    if (isVideoOutput(out.string())) {
        if (fs::is_directory(out, ec)) return d.error = out.string() + " is a folder: choose a file name", false;
        if (!fs::is_directory(out.parent_path(), ec))
            return d.error = "the folder " + out.parent_path().string() + " does not exist", false;
        if (d.width % 2 != 0 || d.height % 2 != 0)
            return d.error = "a video needs an even width and height: try " + std::to_string(d.width + d.width % 2) +
                             "x" + std::to_string(d.height + d.height % 2),
                   false;
    } else if (fs::exists(out, ec) && !fs::is_directory(out, ec)) {
        return d.error = out.string() + " is a file: choose a folder for PNG frames, or a .mp4 name", false;
    }
    d.runningPath = out.string();
    return true;
}

void drawSettings(const EditorState& s, RenderDialog& d) {
    const float labelWidth = ImGui::GetFontSize() * 9.0f;
    ImGui::PushItemWidth(ImGui::GetFontSize() * 22.0f);

    frameRateRow("render", d.fps, labelWidth);
    imageSizeRow("render", d.width, d.height, kMaxRenderSize, labelWidth);
    outputPathRow("render", "Output", d.outPath, d.browser, labelWidth);
    ImGui::PopItemWidth();

    const bool video = isVideoOutput(d.outPath);
    ImGui::TextDisabled("%s", video ? "a video encoded by ffmpeg (even width and height)"
                                    : "a folder of frame_000000.png, ... (or name a .mp4 file for a video)");
    const std::size_t frames = campath::estimatedFrameCount(s.path, d.fps).value_or(0);
    ImGui::TextDisabled("%s, %.2f s: about %s", countText(s.document.keyframes.size(), "keyframe").c_str(),
                        s.path.duration(), countText(frames, "frame").c_str());
}

void drawProgress(RenderDialog& d, bool keys) {
    const std::size_t done = d.job.done(), total = d.job.total();
    ImGui::Text("Rendering frame %zu of %zu, ~%.0fs left", std::min(done + 1, std::max<std::size_t>(total, 1)), total,
                std::ceil(std::max(0.0, d.job.secondsLeft())));
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "%zu / %zu", done, total);
    const float fraction = total > 0 ? float(double(done) / double(total)) : 0.0f;
    ImGui::ProgressBar(fraction, ImVec2(ImGui::GetFontSize() * 31.0f, 0), overlay);
    ImGui::TextDisabled("%s", d.runningPath.c_str());
    if (ImGui::Button(d.cancel ? "Cancelling..." : "Cancel", ImVec2(110, 0)) ||
        (keys && ImGui::IsKeyPressed(ImGuiKey_Escape, false)))
        d.cancel = true;
}

}  // namespace

void requestRender(const EditorState& s, RenderDialog& d) {
    d.requestOpen = true;
    d.error.clear();
    d.note.clear();
    if (d.outPath.empty()) d.outPath = defaultOutput(s);
}

void drawRenderDialog(const EditorState& s, RenderDialog& d) {
    if (d.requestOpen || (d.job.running() && !ImGui::IsPopupOpen(kPopup))) {
        if (!ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId) || d.requestOpen) ImGui::OpenPopup(kPopup);
        d.requestOpen = false;
    }
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(kPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;

    const std::string name = s.filePath.empty() ? "the untitled document" : fs::path(s.filePath).filename().string();
    ImGui::Text("Render the flythrough of %s", name.c_str());
    ImGui::Separator();
    if (d.closeAfter) {
        d.closeAfter = false;
        ImGui::CloseCurrentPopup();
    }
    const bool keys = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows);
    const bool busy = renderInProgress(d);
    ImGui::BeginDisabled(busy);
    drawSettings(s, d);
    ImGui::EndDisabled();
    ImGui::Spacing();

    if (d.job.running()) {
        drawProgress(d, keys);
    } else if (d.startRequested) {
        ImGui::TextDisabled("Starting...");
    } else {
        if (!d.error.empty()) {
            ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
            ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", d.error.c_str());
            ImGui::PopTextWrapPos();
        }
        if (!d.note.empty()) ImGui::TextColored(ImVec4(1, 0.78f, 0.3f, 1), "%s", d.note.c_str());
        const bool typing = ImGui::GetIO().WantTextInput;
        if (ImGui::Button("Render", ImVec2(110, 0)) || (keys && !typing && ImGui::IsKeyPressed(ImGuiKey_Enter, false)))
            d.startRequested = validate(s, d);
        ImGui::SameLine();
        if (ImGui::Button("Close", ImVec2(110, 0)) || (keys && ImGui::IsKeyPressed(ImGuiKey_Escape, false)))
            ImGui::CloseCurrentPopup();
    }

    if (!busy)
        if (const FileBrowserResult browsed = drawFileBrowser(d.browser); browsed.chosen) d.outPath = *browsed.chosen;
    ImGui::EndPopup();
}

void stepRender(EditorState& s, RenderDialog& d) {
    if (d.startRequested) {
        d.startRequested = false;
        d.cancel = false;
        RenderOptions options;
        options.fps = d.fps;
        options.width = d.width;
        options.height = d.height;
        if (userSceneActive(s))  // what the viewport shows: the user's scene over the grid
            options.scene = RenderScene{true, s.userScene.model, glm::mat4(userScenePlacement(s)), s.userScene.pointSize,
                                        sceneGround(s), viewWorld(userSceneBounds(s), sceneGround(s), s.document.keyframes)};
        // Nothing is drawn yet: the editor shows the progress modal before the first (slowest) frame.
        if (!d.job.start(s.path, options, d.runningPath)) d.error = "Could not render: " + d.job.result().message;
        return;
    }
    if (!d.job.running()) return;
    if (d.cancel) d.job.cancel();
    else if (d.job.step()) return;
    const RenderResult& r = d.job.result();
    if (r.ok) {
        s.statusMessage = "Rendered " + std::to_string(r.frames) + " frames to " + d.runningPath;
        d.closeAfter = true;
    } else if (r.cancelled) {
        d.note = isVideoOutput(d.runningPath) ? "Render cancelled; no video was written."
                                              : "Render cancelled after " + std::to_string(r.frames) +
                                                    " frames (the frames written stay).";
    } else {
        d.error = "Could not render: " + r.message;
    }
}

bool renderInProgress(const RenderDialog& d) { return d.startRequested || d.job.running(); }

}  // namespace app

#include "ui/panels/status_bar.h"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "model/count_text.h"
#include "model/diagnostic_text.h"
#include "ui/panels/scene_panel.h"

namespace app {

void drawStatusBarContent(EditorState& s) {
    char right[128];
    std::snprintf(right, sizeof right, "%s | %.2f s | %.1f fps", countText(s.document.keyframes.size(), "keyframe").c_str(),
                  s.path.duration(), ImGui::GetIO().Framerate);
    const float width = ImGui::CalcTextSize(right).x;
    // The left part is clipped before the counts on the right (long messages never overprint them).
    const ImVec2 origin = ImGui::GetWindowPos();
    const ImVec2 size = ImGui::GetWindowSize();
    ImGui::PushClipRect(origin, ImVec2(origin.x + std::max(0.0f, size.x - width - 24.0f), origin.y + size.y), true);
    // The last action's result first, then the path's worst problem.
    if (!s.statusMessage.empty()) {
        ImGui::TextUnformatted(s.statusMessage.c_str());
        if (!s.diagnostics.empty()) ImGui::SameLine(0.0f, 24.0f);
    }
    if (!s.diagnostics.empty()) {
        const campath::Diagnostic* shown = campath::firstError(s.diagnostics);
        if (!shown) shown = &s.diagnostics.front();
        const bool error = shown->severity == campath::Diagnostic::Severity::Error;
        ImGui::TextColored(error ? ImVec4(1, 0.45f, 0.4f, 1) : ImVec4(1, 0.78f, 0.3f, 1), "%s %s%s",
                           error ? "Error:" : "Warning:",
                           diagnosticDisplayText(*shown, s.document.keyframes.size()).c_str(),
                           s.diagnostics.size() > 1 ? "  (more: hover)" : "");
        if (ImGui::IsItemHovered()) {
            ImGui::BeginTooltip();
            std::size_t n = 0;
            for (const campath::Diagnostic& d : s.diagnostics) {
                if (++n > 30) {
                    ImGui::Text("... and %zu more", s.diagnostics.size() - 30);
                    break;
                }
                ImGui::Text("%s %s", d.severity == campath::Diagnostic::Severity::Error ? "error:" : "warning:",
                            diagnosticDisplayText(d, s.document.keyframes.size()).c_str());
            }
            ImGui::EndTooltip();
        }
    } else if (s.statusMessage.empty()) {
        ImGui::TextUnformatted("Ready. F1 shows the shortcuts.");
    }
    if (s.diagnosticsStale) {  // a drag on a long path: checked when it ends
        ImGui::SameLine(0.0f, 24.0f);
        ImGui::TextDisabled("(problems checked when the drag ends)");
    }
    // The user's scene: loading progress, its numbers, or why it is not shown (a warning).
    if (const std::string scene = sceneStatusText(s); !scene.empty()) {
        ImGui::SameLine(0.0f, 24.0f);
        if (sceneStatusIsWarning(s)) ImGui::TextColored(ImVec4(1, 0.78f, 0.3f, 1), "Warning: %s", scene.c_str());
        else ImGui::TextDisabled("%s", scene.c_str());
    }
    ImGui::PopClipRect();
    ImGui::SameLine(std::max(0.0f, size.x - width - 10.0f));
    ImGui::TextDisabled("%s", right);
}

}  // namespace app

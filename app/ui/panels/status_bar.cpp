#include "ui/panels/status_bar.h"

#include <imgui.h>

#include "model/diagnostic_text.h"
#include "ui/panels/scene_panel.h"

namespace app {

void drawStatusBar(EditorState& s, const PanelRect& rect) {
    placeNextWindow(rect);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 2));
    ImGui::Begin("##status", nullptr, kPanelFlags | ImGuiWindowFlags_NoDecoration);
    ImGui::PopStyleVar();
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
    } else {
        ImGui::TextUnformatted(s.statusMessage.empty() ? "Ready. F1 shows the shortcuts." : s.statusMessage.c_str());
    }
    // The user's scene: loading progress, its numbers, or why it is not shown (a warning).
    if (const std::string scene = sceneStatusText(s); !scene.empty()) {
        ImGui::SameLine(0.0f, 24.0f);
        if (sceneStatusIsWarning(s)) ImGui::TextColored(ImVec4(1, 0.78f, 0.3f, 1), "Warning: %s", scene.c_str());
        else ImGui::TextDisabled("%s", scene.c_str());
    }
    char right[128];
    std::snprintf(right, sizeof right, "%zu keyframes | %.2f s | %.1f fps", s.document.keyframes.size(),
                  s.path.duration(), ImGui::GetIO().Framerate);
    const float width = ImGui::CalcTextSize(right).x;
    ImGui::SameLine(std::max(ImGui::GetCursorPosX() + 20.0f, rect.size.x - width - 10.0f));
    ImGui::TextDisabled("%s", right);
    ImGui::End();
}

}  // namespace app

#include "ui/panels/status_bar.h"

#include <imgui.h>

#include "model/diagnostic_text.h"

namespace app {

void drawStatusBarContent(EditorState& s) {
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
    char right[128];
    std::snprintf(right, sizeof right, "%zu keyframes | %.2f s | %.1f fps", s.document.keyframes.size(),
                  s.path.duration(), ImGui::GetIO().Framerate);
    const float width = ImGui::CalcTextSize(right).x;
    ImGui::SameLine(std::max(ImGui::GetCursorPosX() + 20.0f, ImGui::GetWindowWidth() - width - 10.0f));
    ImGui::TextDisabled("%s", right);
}

}  // namespace app

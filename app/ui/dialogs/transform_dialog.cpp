#include "ui/dialogs/transform_dialog.h"

#include <cstdio>
#include <vector>

#include <imgui.h>

#include "model/document_edits.h"
#include "model/transform_edits.h"

namespace app {
namespace {
constexpr const char* kTitle = "Transform selection";
}

void requestTransformDialog(const EditorState& s, TransformDialog& d) {
    if (s.document.keyframes.empty()) return;
    d.requested = true;
    d.error.clear();
}

void drawTransformDialog(EditorState& s, TransformDialog& d) {
    if (d.requested) {
        ImGui::OpenPopup(kTitle);
        d.requested = false;
    }
    if (!ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    const std::vector<std::size_t> targets = selectionTargets(s);
    ImGui::Text("%zu key(s): the selection, or the current key when nothing is selected", targets.size());
    ImGui::InputScalarN("offset x y z", ImGuiDataType_Double, d.offset, 3, nullptr, nullptr, "%.4f");
    ImGui::InputScalarN("rotation axis", ImGuiDataType_Double, d.axis, 3, nullptr, nullptr, "%.4f");
    ImGui::InputDouble("angle (degrees)", &d.angleDegrees, 0.0, 0.0, "%.3f");
    ImGui::InputDouble("scale factor", &d.scale, 0.0, 0.0, "%.4f");
    TransformTool& tool = s.transform;
    int pivot = static_cast<int>(tool.pivot);
    ImGui::RadioButton("about the selection's centre", &pivot, static_cast<int>(TransformPivot::SelectionCentre));
    ImGui::SameLine();
    ImGui::RadioButton("about the current key", &pivot, static_cast<int>(TransformPivot::CurrentKey));
    ImGui::SameLine();
    ImGui::RadioButton("about a point", &pivot, static_cast<int>(TransformPivot::Point));
    tool.pivot = static_cast<TransformPivot>(pivot);
    if (tool.pivot == TransformPivot::Point)
        ImGui::InputScalarN("pivot point", ImGuiDataType_Double, &tool.pivotPoint.x, 3, nullptr, nullptr, "%.4f");
    ImGui::Checkbox("keep look-at points", &tool.keepLookAt);
    if (!d.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.35f, 1.0f), "%s", d.error.c_str());
    if (ImGui::Button("Apply")) {
        KeyTransform t;
        t.offset = {d.offset[0], d.offset[1], d.offset[2]};
        t.axis = {d.axis[0], d.axis[1], d.axis[2]};
        t.angleDegrees = d.angleDegrees;
        t.scale = d.scale;
        if (const auto problem = applyTransform(s, t)) {
            d.error = problem->message;
        } else {
            d.error.clear();
            char text[96];
            std::snprintf(text, sizeof text, "transformed %zu key(s)", targets.size());
            s.statusMessage = text;
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("Close") || ImGui::IsKeyPressed(ImGuiKey_Escape, false)) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

}  // namespace app

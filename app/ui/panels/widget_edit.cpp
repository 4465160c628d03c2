#include "ui/panels/widget_edit.h"

#include <imgui.h>

#include "model/document_edits.h"

namespace app {

void applyWidgetEdit(EditorState& state, bool changed, const std::function<void()>& apply) {
    if (ImGui::IsItemActivated() || (changed && !state.editBefore)) beginWidgetEdit(state);
    if (changed) apply();
    if (ImGui::IsItemDeactivated() || (state.editBefore && !ImGui::IsItemActive() && changed)) endWidgetEdit(state);
}

}  // namespace app

#include "ui/dialogs/orbit_dialog.h"

#include <imgui.h>

#include "model/document_edits.h"
#include "model/editor_state.h"
#include "model/point_pick.h"

namespace app {
namespace {

glm::dvec3 defaultPoint(const EditorState& s) {
    if (const auto hit = pointUnderViewCentre(s)) return *hit;
    if (!s.document.keyframes.empty()) return s.document.keyframes[s.document.keyframes.current()].lookAt;
    return glm::dvec3(0.0);
}

// Three doubles in one row; true when edited.
bool pointField(const char* label, glm::dvec3& p) {
    double v[3] = {p.x, p.y, p.z};
    const bool changed = ImGui::InputScalarN(label, ImGuiDataType_Double, v, 3, nullptr, nullptr, "%.3f");
    if (changed) p = glm::dvec3(v[0], v[1], v[2]);
    return changed;
}

// "Pick in scene" next to a point field: the next click in the 3D view picks `target`'s point;
// while waiting the button says so (clicking it again cancels), and the picked point lands in `p`.
void pickButton(EditorState& s, PickTarget target, glm::dvec3& p) {
    if (const auto picked = takePickedPoint(s, target)) {
        p = *picked;
        ImGui::SetWindowFocus();  // back from the 3D view: Enter applies
    }
    const bool waiting = s.pick.waiting == target;
    if (ImGui::Button(waiting ? "Click in the 3D view... (Esc)" : "Pick in scene")) {
        if (waiting) cancelPointPick(s);
        else beginPointPick(s, target);
    }
}

// Escape closes the window unless it cancels a pick in progress.
bool escapeCloses(EditorState& s, bool focused) {
    if (!ImGui::IsKeyPressed(ImGuiKey_Escape)) return false;
    if (s.pick.waiting != PickTarget::None) {
        cancelPointPick(s);
        return false;
    }
    return focused;
}

bool enterPressed() { return ImGui::IsKeyPressed(ImGuiKey_Enter) || ImGui::IsKeyPressed(ImGuiKey_KeypadEnter); }

// Begin one of these tool windows (End is the caller's): floating, not modal (the 3D view stays
// usable for Pick in scene), centred when it appears, and with an opaque background -- the
// style's window background is transparent for the docked panels (ui/editor_window), so without
// it the panels under the window show through its fields.
bool beginToolWindow(const char* name, bool& open, float width) {
    ImGui::SetNextWindowSize(ImVec2(width, 0), ImGuiCond_Appearing);
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImGui::GetStyleColorVec4(ImGuiCol_PopupBg));
    const bool shown = ImGui::Begin(name, &open, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoDocking);
    ImGui::PopStyleColor();
    return shown;
}

void drawOrbit(EditorState& s, OrbitDialog& d) {
    if (!beginToolWindow("New orbit", d.orbitOpen, 420.0f)) {
        ImGui::End();
        return;
    }
    if (ImGui::IsWindowAppearing()) ImGui::SetWindowFocus();
    OrbitSpec& o = d.spec;
    pointField("centre", o.centre);
    if (ImGui::Button("Use the point under the view centre")) {
        if (const auto hit = pointUnderViewCentre(s)) o.centre = *hit;
        else d.error = "the view centre hits nothing";
    }
    ImGui::SameLine();
    pickButton(s, PickTarget::OrbitCentre, o.centre);
    ImGui::InputDouble("radius", &o.radius, 0.5, 5.0, "%.3f");
    ImGui::InputDouble("height", &o.height, 0.5, 5.0, "%.3f");
    int keys = static_cast<int>(o.keyCount);
    if (ImGui::InputInt("keys", &keys)) o.keyCount = keys < 0 ? 0 : static_cast<std::size_t>(keys);
    ImGui::InputDouble("turns", &o.turns, 1.0, 1.0, "%.3f");
    ImGui::BeginDisabled(o.closed);
    ImGui::InputDouble("rise", &o.rise, 0.5, 5.0, "%.3f");
    ImGui::EndDisabled();
    ImGui::InputDouble("duration (s)", &o.duration, 1.0, 10.0, "%.3f");
    if (ImGui::Checkbox("closed", &o.closed) && o.closed) o.rise = 0.0;
    ImGui::TextDisabled("Replaces the keys (Ctrl+Z brings them back).");
    if (!d.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", d.error.c_str());
    const bool focused = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows);
    if (ImGui::Button("Create (Enter)") || (focused && enterPressed() && !ImGui::IsAnyItemActive())) {
        if (const auto error = applyOrbit(s, o)) d.error = error->text();
        else d.orbitOpen = false;
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || escapeCloses(s, focused)) d.orbitOpen = false;
    ImGui::End();
}

void drawLookAt(EditorState& s, OrbitDialog& d) {
    if (!beginToolWindow("Look at one point", d.lookAtOpen, 380.0f)) {
        ImGui::End();
        return;
    }
    if (ImGui::IsWindowAppearing()) ImGui::SetWindowFocus();
    pointField("point", d.point);
    if (ImGui::Button("Use the point under the view centre")) {
        if (const auto hit = pointUnderViewCentre(s)) d.point = *hit;
        else d.error = "the view centre hits nothing";
    }
    ImGui::SameLine();
    pickButton(s, PickTarget::LookAtPoint, d.point);
    const std::size_t count = selectionTargets(s).size();
    ImGui::Text("Sets the look-at of %zu key%s (the selection).", count, count == 1 ? "" : "s");
    if (!d.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", d.error.c_str());
    const bool focused = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows);
    if (ImGui::Button("Apply (Enter)") || (focused && enterPressed() && !ImGui::IsAnyItemActive())) {
        if (const auto error = lookAtOnePoint(s, d.point)) d.error = error->text();
        else d.lookAtOpen = false;
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || escapeCloses(s, focused)) d.lookAtOpen = false;
    ImGui::End();
}

}  // namespace

void openOrbitDialog(const EditorState& s, OrbitDialog& d) {
    d.spec.centre = defaultPoint(s);
    d.error.clear();
    d.lookAtOpen = false;
    d.orbitOpen = true;
}

void openLookAtDialog(const EditorState& s, OrbitDialog& d) {
    d.point = defaultPoint(s);
    d.error.clear();
    d.orbitOpen = false;
    d.lookAtOpen = true;
}

void drawOrbitDialogs(EditorState& s, OrbitDialog& d) {
    if (d.orbitOpen) drawOrbit(s, d);
    if (d.lookAtOpen) drawLookAt(s, d);
    // A pick for a window that closed (Cancel, the close button) is dropped.
    const PickTarget w = s.pick.waiting;
    if ((w == PickTarget::OrbitCentre && !d.orbitOpen) || (w == PickTarget::LookAtPoint && !d.lookAtOpen)) cancelPointPick(s);
}

}  // namespace app

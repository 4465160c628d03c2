#include "ui/panels/keyframe_list_panel.h"

#include <cfloat>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "model/document_edits.h"
#include "model/keyframe_field.h"

namespace app {
namespace {

constexpr int kColumns = 8;
constexpr int kFirstFieldColumn = 2;  // columns 2.. are the KeyFields in order
const char* const kHeaders[kColumns] = {"#", "time (s)", "position", "look at", "velocity", "tangent", "fov", "roll"};
constexpr std::size_t kNone = static_cast<std::size_t>(-1);
const ImVec4 kCurrentRowColour(0.50f, 0.42f, 0.08f, 1.0f);

bool isFieldColumn(int column) { return column >= kFirstFieldColumn && column < kFirstFieldColumn + kKeyFieldCount; }
KeyField fieldOf(int column) { return static_cast<KeyField>(column - kFirstFieldColumn); }

// The text of one cell of key `k`.
void cellText(const campath::Keyframe& k, KeyField field) {
    double v[3];
    readKeyField(k, field, v);
    if (keyFieldSize(field) == 3) ImGui::Text("%.3f, %.3f, %.3f", v[0], v[1], v[2]);
    else ImGui::Text("%.3f", v[0]);
}

// The open field of the cell being edited: applied when it is left after a change.
void editCell(EditorState& s) {
    KeyframeListView& kl = s.keyframeList;
    const KeyField field = fieldOf(kl.editColumn);
    ImGui::SetNextItemWidth(-FLT_MIN);
    if (kl.focusEdit) {
        ImGui::SetKeyboardFocusHere();
        kl.focusEdit = false;
    }
    ImGui::InputScalarN("##edit", ImGuiDataType_Double, kl.editValues, keyFieldSize(field), nullptr, nullptr, "%.4f");
    if (ImGui::IsItemDeactivatedAfterEdit()) {
        const std::string result = applyKeyField(s, kl.editKey, field, kl.editValues);
        if (!result.empty()) s.statusMessage = result;
        kl.editing = false;
    } else if (ImGui::IsItemDeactivated()) {
        kl.editing = false;
    }
}

// Row i: a selectable over the whole row (click: current; double-click: edit the cell under the
// mouse), then the cells.
void row(EditorState& s, std::size_t i, bool scrollHere) {
    const campath::KeyframeList& keys = s.document.keyframes;
    KeyframeListView& kl = s.keyframeList;
    const campath::Keyframe& k = keys[i];
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::PushID(static_cast<int>(i));
    char label[24];
    std::snprintf(label, sizeof label, "%zu", i + 1);
    const bool current = i == keys.current();
    if (current) ImGui::PushStyleColor(ImGuiCol_Header, kCurrentRowColour);  // the sheet's current-key amber
    const bool clicked = ImGui::Selectable(label, current || s.selection.contains(i),
                                           ImGuiSelectableFlags_SpanAllColumns | ImGuiSelectableFlags_AllowDoubleClick |
                                               ImGuiSelectableFlags_AllowOverlap);
    if (current) ImGui::PopStyleColor();
    if (clicked) {
        const ImGuiIO& io = ImGui::GetIO();
        clickKeyframe(s, i, io.KeyCtrl ? SelectClick::Toggle : io.KeyShift ? SelectClick::Extend : SelectClick::Replace);
        kl.shownCurrent = keys.current();  // chosen here: no scrolling
        const int column = ImGui::TableGetHoveredColumn();
        if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && isFieldColumn(column)) {
            kl.editing = true;
            kl.editKey = i;
            kl.editColumn = column;
            kl.focusEdit = true;
            readKeyField(k, fieldOf(column), kl.editValues);
        }
    }
    if (scrollHere) ImGui::SetScrollHereY(0.5f);
    ImGui::TableSetColumnIndex(1);
    if (s.path.keyframeCount() == keys.size()) ImGui::Text("%.3f", s.path.keyframeTime(i));
    else ImGui::TextDisabled("-");
    for (int column = kFirstFieldColumn; column < kColumns; ++column) {
        ImGui::TableSetColumnIndex(column);
        if (kl.editing && kl.editKey == i && kl.editColumn == column) editCell(s);
        else cellText(k, fieldOf(column));
    }
    ImGui::PopID();
}

}  // namespace

void drawKeyframeListContent(EditorState& s) {
    const campath::KeyframeList& keys = s.document.keyframes;
    KeyframeListView& kl = s.keyframeList;
    if (kl.editing && kl.editKey >= keys.size()) kl.editing = false;  // the key went (undo, delete)
    if (keys.empty()) {
        ImGui::TextDisabled("No keyframes: fly the camera and press Ctrl+N");
        kl.shownCurrent = kNone;
        return;
    }
    // The current key changed elsewhere (navigation, the curve, the viewport): bring it into view.
    const std::size_t scrollTo = keys.current() != kl.shownCurrent ? keys.current() : kNone;
    kl.shownCurrent = keys.current();
    const ImGuiTableFlags flags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_ScrollX | ImGuiTableFlags_RowBg |
                                  ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_Resizable |
                                  ImGuiTableFlags_SizingFixedFit;
    if (!ImGui::BeginTable("##keyframe list", kColumns, flags, ImGui::GetContentRegionAvail())) return;
    ImGui::TableSetupScrollFreeze(1, 1);
    const float digit = ImGui::CalcTextSize("0").x;
    const float widths[kColumns] = {7, 9, 25, 25, 9, 9, 8, 9};
    for (int c = 0; c < kColumns; ++c) ImGui::TableSetupColumn(kHeaders[c], ImGuiTableColumnFlags_WidthFixed, widths[c] * digit);
    ImGui::TableHeadersRow();
    ImGuiListClipper clipper;
    clipper.Begin(static_cast<int>(keys.size()));
    if (scrollTo != kNone) clipper.IncludeItemByIndex(static_cast<int>(scrollTo));
    if (kl.editing) clipper.IncludeItemByIndex(static_cast<int>(kl.editKey));  // keep the open field alive
    while (clipper.Step())
        for (int r = clipper.DisplayStart; r < clipper.DisplayEnd; ++r)
            row(s, static_cast<std::size_t>(r), static_cast<std::size_t>(r) == scrollTo);
    ImGui::EndTable();
}

}  // namespace app

#include "ui/panels/panel_layout.h"

#include <algorithm>

namespace app {
namespace {

constexpr float kMinViewport = 160.0f;
constexpr float kMinSheet = 220.0f;
constexpr float kMinVelocity = 90.0f;
constexpr float kToolbarHeight = 34.0f;

float statusHeight() { return ImGui::GetFrameHeight() + 2.0f; }

}  // namespace

void clampPanelSizes(EditorConfig& c, ImVec2 display) {
    c.sheetWidth = std::clamp(c.sheetWidth, kMinSheet, std::max(kMinSheet, display.x - kMinViewport));
    const float free = display.y - kToolbarHeight - statusHeight() - ImGui::GetFrameHeight() - kMinViewport;
    c.velocityHeight = std::clamp(c.velocityHeight, kMinVelocity, std::max(kMinVelocity, free));
    c.sliderStripWidth = std::clamp(c.sliderStripWidth, 80.0f, std::max(80.0f, display.x - 200.0f));
}

PanelLayout computeLayout(const EditorConfig& c, ImVec2 display, float menuHeight) {
    PanelLayout l;
    const float t = kSplitterThickness;
    const float status = statusHeight();
    l.toolbar = {{0, menuHeight}, {display.x, kToolbarHeight}};
    l.status = {{0, display.y - status}, {display.x, status}};
    const float top = menuHeight + kToolbarHeight;
    const float velocityTop = l.status.pos.y - c.velocityHeight;
    l.velocity = {{0, velocityTop}, {display.x, c.velocityHeight}};
    l.velocitySplitter = {{0, velocityTop - t}, {display.x, t}};
    const float middle = std::max(0.0f, velocityTop - t - top);
    const float sheetLeft = display.x - c.sheetWidth;
    l.sheet = {{sheetLeft, top}, {c.sheetWidth, middle}};
    l.sheetSplitter = {{sheetLeft - t, top}, {t, middle}};
    l.viewport = {{0, top}, {std::max(0.0f, sheetLeft - t), middle}};
    return l;
}

void usePanelBackgroundByClear() {
    ImGui::GetStyle().Colors[ImGuiCol_WindowBg] = ImVec4(0, 0, 0, 0);
}

void placeNextWindow(const PanelRect& r) {
    ImGui::SetNextWindowPos(r.pos);
    ImGui::SetNextWindowSize(r.size);
}

bool drawSplitters(EditorConfig& c, const PanelLayout& l, ImVec2 display) {
    bool released = false;
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground |
                                   ImGuiWindowFlags_NoScrollbar;
    struct Bar {
        const char* id;
        const PanelRect* rect;
        bool vertical;
    } bars[2] = {{"##sheet-splitter", &l.sheetSplitter, true}, {"##velocity-splitter", &l.velocitySplitter, false}};
    for (const Bar& bar : bars) {
        placeNextWindow(*bar.rect);
        ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
        ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
        ImGui::Begin(bar.id, nullptr, flags);
        ImGui::InvisibleButton("##bar", bar.rect->size);
        const bool hot = ImGui::IsItemHovered() || ImGui::IsItemActive();
        if (hot) ImGui::SetMouseCursor(bar.vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
        if (ImGui::IsItemActive()) {
            const ImVec2 d = ImGui::GetIO().MouseDelta;
            if (bar.vertical) c.sheetWidth -= d.x;
            else c.velocityHeight -= d.y;
            clampPanelSizes(c, display);
        }
        if (ImGui::IsItemDeactivated()) released = true;
        const ImU32 colour = ImGui::GetColorU32(hot ? ImGuiCol_SeparatorActive : ImGuiCol_Separator);
        const ImVec2 a = bar.rect->pos;
        const ImVec2 b(a.x + bar.rect->size.x, a.y + bar.rect->size.y);
        ImGui::GetWindowDrawList()->AddRectFilled(bar.vertical ? ImVec2(a.x + 2, a.y) : ImVec2(a.x, a.y + 2),
                                                  bar.vertical ? ImVec2(b.x - 2, b.y) : ImVec2(b.x, b.y - 2), colour);
        ImGui::End();
        ImGui::PopStyleVar(2);
    }
    return released;
}

}  // namespace app

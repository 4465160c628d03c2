#include "ui/panels/velocity_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <imgui.h>

#include "model/document_edits.h"
#include "ui/panels/widget_edit.h"

namespace app {
namespace {

constexpr float kSliderWidth = 22.0f;
constexpr float kSliderGap = 6.0f;
constexpr float kPointRadius = 4.0f;
constexpr float kPickRadius = 8.0f;

// A round number >= 1.25 * v (and >= 5) for the top of the velocity scale.
double niceTop(double v) {
    const double target = std::max(5.0, v * 1.25);
    const double p = std::pow(10.0, std::floor(std::log10(target)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * p >= target) return m * p;
    return 10.0 * p;
}

void updateScale(EditorState& s) {
    if (s.editBefore) return;  // keep the scale while a drag lasts
    double top = 0.0;
    for (const campath::Keyframe& k : s.document.keyframes.keys())
        if (std::isfinite(k.velocity)) top = std::max(top, k.velocity);
    s.velocityView.maxVelocity = niceTop(top);
}

void sliderStrip(EditorState& s, ImVec2 size) {
    ImGui::BeginChild("##sliders", size, ImGuiChildFlags_Borders, ImGuiWindowFlags_HorizontalScrollbar);
    const campath::KeyframeList& keys = s.document.keyframes;
    const float step = kSliderWidth + kSliderGap;
    const float height = std::max(30.0f, ImGui::GetContentRegionAvail().y - ImGui::GetTextLineHeightWithSpacing() -
                                             ImGui::GetStyle().ScrollbarSize);
    // Only the sliders in view are submitted: the strip stays cheap with thousands of keys.
    const float scroll = ImGui::GetScrollX();
    const float visible = ImGui::GetWindowWidth();
    const std::size_t first = static_cast<std::size_t>(std::max(0.0f, scroll / step - 1.0f));
    const std::size_t last = std::min(keys.size(), static_cast<std::size_t>((scroll + visible) / step + 2.0f));
    const double lo = 0.0, hi = s.velocityView.maxVelocity;
    const ImVec2 origin = ImGui::GetCursorPos();
    for (std::size_t i = first; i < last; ++i) {
        ImGui::SetCursorPos(ImVec2(origin.x + step * i, origin.y));
        ImGui::PushID(static_cast<int>(i));
        double v = keys[i].velocity;
        const bool current = i == keys.current();
        if (current) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.45f, 0.40f, 0.10f, 1.0f));
        const bool changed = ImGui::VSliderScalar("##v", ImVec2(kSliderWidth, height), ImGuiDataType_Double, &v, &lo,
                                                  &hi, "", ImGuiSliderFlags_AlwaysClamp);
        if (current) ImGui::PopStyleColor();
        if (ImGui::IsItemActivated()) selectKeyframe(s, i);
        applyWidgetEdit(s, changed, [&] {
            campath::Keyframe k = keys[i];
            k.velocity = v;
            setKeyframe(s, i, k);
        });
        if (ImGui::IsItemHovered() || ImGui::IsItemActive()) ImGui::SetTooltip("key %zu: v = %.3f u/s", i + 1, keys[i].velocity);
        ImGui::SetCursorPos(ImVec2(origin.x + step * i, origin.y + height + 2));
        ImGui::Text("%zu", i + 1);
        ImGui::PopID();
    }
    // Reserve the full width so the scrollbar covers every key.
    ImGui::SetCursorPos(ImVec2(origin.x + step * keys.size(), origin.y));
    ImGui::Dummy(ImVec2(1, 1));
    ImGui::EndChild();
}

// Take the plot's samples again unless those of s.velocityView are of this path and count.
const VelocityPlotSamples& plotSamples(EditorState& s, int samples) {
    VelocityPlotSamples& p = s.velocityView.samples;
    const std::size_t keys = s.document.keyframes.size();
    if (p.pathRevision == s.pathRevision && p.keyTimes.size() == keys &&
        p.speeds.size() == static_cast<std::size_t>(samples) + 1)
        return p;
    p.pathRevision = s.pathRevision;
    p.keyTimes.resize(keys);
    for (std::size_t i = 0; i < keys; ++i) p.keyTimes[i] = s.path.keyframeTime(i);
    const double duration = s.path.duration();
    p.speeds.resize(static_cast<std::size_t>(samples) + 1);
    p.distances.resize(p.speeds.size());
    double distance = 0.0;
    for (int j = 0; j <= samples; ++j) {
        const double v = s.path.speedAt(duration * j / samples);
        if (j > 0) distance += 0.5 * (v + p.speeds[j - 1]) * duration / samples;
        p.speeds[j] = v;
        p.distances[j] = distance;
    }
    return p;
}

void velocityPlot(EditorState& s, ImVec2 size) {
    ImGui::BeginChild("##plot", size, ImGuiChildFlags_Borders, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float left = 38.0f, bottom = 16.0f;
    const ImVec2 a(p0.x + left, p0.y + 2), b(p0.x + avail.x - 4, p0.y + avail.y - bottom);
    const float w = std::max(1.0f, b.x - a.x), h = std::max(1.0f, b.y - a.y);
    const double duration = s.path.duration();
    const double top = s.velocityView.maxVelocity;
    const campath::KeyframeList& keys = s.document.keyframes;
    ImGui::InvisibleButton("##plotarea", avail);
    const bool hovered = ImGui::IsItemHovered();

    dl->AddRectFilled(a, b, IM_COL32(28, 30, 36, 255));
    for (int g = 0; g <= 4; ++g) {  // horizontal grid with velocity labels
        const float y = b.y - h * g / 4.0f;
        dl->AddLine(ImVec2(a.x, y), ImVec2(b.x, y), IM_COL32(70, 74, 84, 255));
        char label[16];
        std::snprintf(label, sizeof label, "%.3g", top * g / 4.0);
        dl->AddText(ImVec2(p0.x + 2, y - 7), IM_COL32(170, 170, 180, 255), label);
    }
    if (duration <= 0.0) {
        dl->AddText(ImVec2(a.x + 8, a.y + 8), IM_COL32(220, 220, 220, 255),
                    keys.size() < 2 ? "v(t): needs at least two keyframes" : "v(t): the path has duration 0");
        ImGui::EndChild();
        return;
    }
    const auto xOf = [&](double t) { return a.x + static_cast<float>(t / duration) * w; };
    const auto yOf = [&](double v) { return b.y - static_cast<float>(std::clamp(v / top, 0.0, 1.05)) * h; };
    const auto vOf = [&](float y) { return std::clamp((b.y - y) / h * top, 0.0, top); };

    // v(t) and s(t) sampled every 3 pixels (s by the trapezoid rule over the same samples), and
    // the key times.
    const int samples = std::max(2, static_cast<int>(w / 3.0f));
    const VelocityPlotSamples& sampled = plotSamples(s, samples);

    // Keyframe times (thinned to one line per 4 pixels).
    float lastX = -1e9f;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const float x = xOf(sampled.keyTimes[i]);
        if (x - lastX < 4.0f && i != keys.current()) continue;
        lastX = x;
        dl->AddLine(ImVec2(x, a.y), ImVec2(x, b.y), IM_COL32(80, 90, 110, 255));
    }
    std::vector<ImVec2> vLine(static_cast<std::size_t>(samples) + 1), sLine(vLine.size());
    const double distance = sampled.distances.back();
    for (int j = 0; j <= samples; ++j) {
        const double t = duration * j / samples;
        vLine[j] = ImVec2(xOf(t), yOf(sampled.speeds[j]));
        sLine[j] = ImVec2(xOf(t), static_cast<float>(sampled.distances[j]));
    }
    if (s.velocityView.showDistance && distance > 0.0) {
        for (ImVec2& p : sLine) p.y = b.y - static_cast<float>(p.y / distance) * h;
        dl->AddPolyline(sLine.data(), static_cast<int>(sLine.size()), IM_COL32(110, 170, 255, 160), 1.0f);
    }
    dl->AddPolyline(vLine.data(), static_cast<int>(vLine.size()), IM_COL32(120, 225, 120, 255), 2.0f);

    // Key points; find the one under the mouse.
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    std::size_t hot = campath::KeyframeList::npos;
    float hotDistance = kPickRadius * kPickRadius;
    lastX = -1e9f;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const ImVec2 p(xOf(sampled.keyTimes[i]), yOf(keys[i].velocity));
        const float dx = p.x - mouse.x, dy = p.y - mouse.y;
        if (dx * dx + dy * dy < hotDistance) {
            hot = i;
            hotDistance = dx * dx + dy * dy;
        }
        const bool current = i == keys.current();
        if (p.x - lastX < 4.0f && !current) continue;
        lastX = p.x;
        if (current) dl->AddCircleFilled(p, kPointRadius + 1.5f, IM_COL32(255, 235, 25, 255));
        else dl->AddRectFilled(ImVec2(p.x - 3, p.y - 3), ImVec2(p.x + 3, p.y + 3), IM_COL32(230, 230, 240, 255));
    }

    // Interaction: drag a point (velocity), or press elsewhere and drag to scrub.
    VelocityView& vv = s.velocityView;
    if (ImGui::IsItemActivated()) {
        if (hot != campath::KeyframeList::npos) {
            vv.dragging = true;
            vv.dragKey = hot;
            selectKeyframe(s, hot);
            beginWidgetEdit(s);
        } else {
            vv.scrubbing = true;
        }
    }
    if (ImGui::IsItemActive() && vv.dragging && vv.dragKey < keys.size()) {
        campath::Keyframe k = keys[vv.dragKey];
        k.velocity = vOf(mouse.y);
        setKeyframe(s, vv.dragKey, k);
    }
    if (ImGui::IsItemActive() && vv.scrubbing)
        s.playback.time = std::clamp((mouse.x - a.x) / w * duration, 0.0, duration);
    if (ImGui::IsItemDeactivated()) {
        if (vv.dragging) endWidgetEdit(s);
        vv.dragging = vv.scrubbing = false;
    }

    // Playhead and hover values.
    const float px = xOf(s.playback.time);
    dl->AddLine(ImVec2(px, a.y), ImVec2(px, b.y), IM_COL32(255, 60, 200, 255), 2.0f);
    char axis[64];
    std::snprintf(axis, sizeof axis, "t = %.2f / %.2f s", s.playback.time, duration);
    dl->AddText(ImVec2(a.x, b.y + 1), IM_COL32(170, 170, 180, 255), axis);
    if (hovered || ImGui::IsItemActive()) {
        if (vv.dragging && vv.dragKey < keys.size()) {
            ImGui::SetTooltip("key %zu: v = %.3f u/s", vv.dragKey + 1, keys[vv.dragKey].velocity);
        } else if (hot != campath::KeyframeList::npos) {
            ImGui::SetTooltip("key %zu: t = %.3f s, v = %.3f u/s (drag to change)", hot + 1, s.path.keyframeTime(hot),
                              keys[hot].velocity);
        } else if (mouse.x >= a.x && mouse.x <= b.x) {
            const double t = std::clamp((mouse.x - a.x) / w * duration, 0.0, duration);
            ImGui::SetTooltip("t = %.3f s, v(t) = %.3f u/s", t, s.path.speedAt(t));
        }
    }
    ImGui::EndChild();
}

}  // namespace

void drawVelocityPanel(EditorState& s, const PanelRect& rect) {
    placeNextWindow(rect);
    ImGui::Begin("Velocity", nullptr, kPanelFlags);
    updateScale(s);
    ImGui::Text("Velocity (units/s) per keyframe");
    ImGui::SameLine();
    ImGui::Checkbox("s(t)", &s.velocityView.showDistance);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Also plot the distance travelled, scaled to the path length (blue)");
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float strip = std::clamp(s.config.sliderStripWidth, 80.0f, std::max(80.0f, avail.x * 0.6f));
    sliderStrip(s, ImVec2(strip, avail.y));
    ImGui::SameLine();
    velocityPlot(s, ImVec2(0, avail.y));
    ImGui::End();
}

}  // namespace app

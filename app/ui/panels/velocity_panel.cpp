#include "ui/panels/velocity_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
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
// Width of the per-key slider strip at the left (pixels; at most 60% of the panel).
constexpr float kSliderStripWidth = 380.0f;

// A round number >= 1.25 * v (and >= 5) for the top of the velocity scale.
double niceTop(double v) {
    const double target = std::max(5.0, v * 1.25);
    const double p = std::pow(10.0, std::floor(std::log10(target)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * p >= target) return m * p;
    return 10.0 * p;
}

// ", solved V u/s" when the path uses another velocity at key i than the user's, else "".
std::string solvedNote(const EditorState& s, std::size_t i) {
    if (i >= s.path.keyframeCount() || !s.path.velocitySolved(i)) return "";
    char note[48];
    std::snprintf(note, sizeof note, ", solved %.3f u/s", s.path.solvedVelocity(i));
    return note;
}

void updateScale(EditorState& s) {
    if (s.editBefore) return;  // keep the scale while a drag lasts
    double top = 0.0;
    for (const campath::Keyframe& k : s.document.keyframes.keys())
        if (std::isfinite(k.velocity)) top = std::max(top, k.velocity);
    for (std::size_t i = 0; i < s.path.keyframeCount(); ++i) top = std::max(top, s.path.solvedVelocity(i));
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
        if (ImGui::IsItemHovered() || ImGui::IsItemActive())
            ImGui::SetTooltip("key %zu: v = %.3f u/s%s", i + 1, keys[i].velocity, solvedNote(s, i).c_str());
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
    if (p.pathRevision == s.pathRevision.current() && p.keyTimes.size() == keys &&
        p.speeds.size() == static_cast<std::size_t>(samples) + 1)
        return p;
    p.pathRevision = s.pathRevision.current();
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

// The plot rectangle in screen coordinates and its scales: time along x, velocity up y.
struct PlotArea {
    ImVec2 a, b;           // top left and bottom right corners
    float w = 1.0f;        // b.x - a.x, at least 1 pixel
    float h = 1.0f;        // b.y - a.y, at least 1 pixel
    double duration = 0.0; // time at the right edge (seconds, > 0 when curves are drawn)
    double top = 1.0;      // velocity at the top edge (scene units per second, > 0)

    float xOf(double t) const { return a.x + static_cast<float>(t / duration) * w; }
    float yOf(double v) const { return b.y - static_cast<float>(std::clamp(v / top, 0.0, 1.05)) * h; }
    // The velocity at screen height y and the time at screen column x, clamped to the plot.
    double vOf(float y) const { return std::clamp((b.y - y) / h * top, 0.0, top); }
    double tOf(float x) const { return std::clamp((x - a.x) / w * duration, 0.0, duration); }
};

// Background and the horizontal grid, with velocity labels left of the plot (from origin.x).
void drawGrid(ImDrawList* dl, const PlotArea& p, ImVec2 origin) {
    dl->AddRectFilled(p.a, p.b, IM_COL32(28, 30, 36, 255));
    for (int g = 0; g <= 4; ++g) {
        const float y = p.b.y - p.h * g / 4.0f;
        dl->AddLine(ImVec2(p.a.x, y), ImVec2(p.b.x, y), IM_COL32(70, 74, 84, 255));
        char label[16];
        std::snprintf(label, sizeof label, "%.3g", p.top * g / 4.0);
        dl->AddText(ImVec2(origin.x + 2, y - 7), IM_COL32(170, 170, 180, 255), label);
    }
}

// Key time lines (thinned to one per 4 pixels), s(t) when shown, and v(t).
void drawCurves(ImDrawList* dl, const PlotArea& p, const VelocityPlotSamples& sampled, const EditorState& s) {
    const campath::KeyframeList& keys = s.document.keyframes;
    float lastX = -1e9f;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const float x = p.xOf(sampled.keyTimes[i]);
        if (x - lastX < 4.0f && i != keys.current()) continue;
        lastX = x;
        dl->AddLine(ImVec2(x, p.a.y), ImVec2(x, p.b.y), IM_COL32(80, 90, 110, 255));
    }
    // Holds: v(t) is 0 there (speedAt); drawn at full width even where they fall between samples.
    for (std::size_t i = 0; i < keys.size() && i < s.path.keyframeCount(); ++i)
        if (const double hold = s.path.keyframeHold(i); hold > 0.0)
            dl->AddLine(ImVec2(p.xOf(sampled.keyTimes[i]), p.b.y - 1),
                        ImVec2(p.xOf(sampled.keyTimes[i] + hold), p.b.y - 1), IM_COL32(255, 170, 60, 255), 3.0f);
    const std::size_t samples = sampled.speeds.size() - 1;
    std::vector<ImVec2> vLine(samples + 1), sLine(vLine.size());
    const double distance = sampled.distances.back();
    for (std::size_t j = 0; j <= samples; ++j) {
        const double t = p.duration * static_cast<double>(j) / static_cast<double>(samples);
        vLine[j] = ImVec2(p.xOf(t), p.yOf(sampled.speeds[j]));
        sLine[j] = ImVec2(p.xOf(t), static_cast<float>(sampled.distances[j]));
    }
    if (s.velocityView.showDistance && distance > 0.0) {
        for (ImVec2& q : sLine) q.y = p.b.y - static_cast<float>(q.y / distance) * p.h;
        dl->AddPolyline(sLine.data(), static_cast<int>(sLine.size()), IM_COL32(110, 170, 255, 160), 1.0f);
    }
    dl->AddPolyline(vLine.data(), static_cast<int>(vLine.size()), IM_COL32(120, 225, 120, 255), 2.0f);
}

// Where the path uses another velocity than the user's key (pinned durations, the total duration,
// a hold), a hollow marker at the solved value, joined to the key's point, labelled "solved" where
// there is room (after `labelEnd`, which it moves on).
void drawSolvedMarker(ImDrawList* dl, const PlotArea& p, ImVec2 user, double solved, float& labelEnd) {
    const ImVec2 q(user.x, p.yOf(solved));
    if (std::abs(q.y - user.y) < 1.0f) return;
    const ImU32 colour = IM_COL32(255, 170, 60, 255);
    dl->AddLine(user, q, colour, 1.0f);
    dl->AddCircle(q, kPointRadius, colour, 0, 1.5f);
    if (q.x + kPointRadius + 2 < labelEnd) return;
    dl->AddText(ImVec2(q.x + kPointRadius + 2, q.y - 7), colour, "solved");
    labelEnd = q.x + kPointRadius + 2 + ImGui::CalcTextSize("solved").x + 4;
}

// The key points (thinned like the time lines, the current one highlighted) and the solved
// velocities where they differ. Returns the key whose point is nearest to `mouse` within
// kPickRadius, or npos.
std::size_t drawKeyPoints(ImDrawList* dl, const PlotArea& p, const VelocityPlotSamples& sampled,
                          const campath::KeyframeList& keys, const campath::CameraPath& path, ImVec2 mouse) {
    std::size_t hot = campath::KeyframeList::npos;
    float hotDistance = kPickRadius * kPickRadius;
    float lastX = -1e9f, labelEnd = -1e9f;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const ImVec2 q(p.xOf(sampled.keyTimes[i]), p.yOf(keys[i].velocity));
        const float dx = q.x - mouse.x, dy = q.y - mouse.y;
        if (dx * dx + dy * dy < hotDistance) {
            hot = i;
            hotDistance = dx * dx + dy * dy;
        }
        const bool current = i == keys.current();
        if (q.x - lastX < 4.0f && !current) continue;
        lastX = q.x;
        if (i < path.keyframeCount() && path.velocitySolved(i))
            drawSolvedMarker(dl, p, q, path.solvedVelocity(i), labelEnd);
        if (current) dl->AddCircleFilled(q, kPointRadius + 1.5f, IM_COL32(255, 235, 25, 255));
        else dl->AddRectFilled(ImVec2(q.x - 3, q.y - 3), ImVec2(q.x + 3, q.y + 3), IM_COL32(230, 230, 240, 255));
    }
    return hot;
}

// The plot's button: press on the `hot` point and drag to change its velocity (one undo step), or
// press elsewhere and drag to scrub the playhead.
void handlePlotInput(EditorState& s, const PlotArea& p, std::size_t hot, ImVec2 mouse) {
    const campath::KeyframeList& keys = s.document.keyframes;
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
        k.velocity = p.vOf(mouse.y);
        setKeyframe(s, vv.dragKey, k);
    }
    if (ImGui::IsItemActive() && vv.scrubbing) s.playback.time = p.tOf(mouse.x);
    if (ImGui::IsItemDeactivated()) {
        if (vv.dragging) endWidgetEdit(s);
        vv.dragging = vv.scrubbing = false;
    }
}

// The playhead, the time axis label, and the tooltip of the dragged or hovered point or time.
void drawPlayhead(ImDrawList* dl, const PlotArea& p, const EditorState& s, std::size_t hot, ImVec2 mouse,
                  bool hovered) {
    const campath::KeyframeList& keys = s.document.keyframes;
    const VelocityView& vv = s.velocityView;
    const float px = p.xOf(s.playback.time);
    dl->AddLine(ImVec2(px, p.a.y), ImVec2(px, p.b.y), IM_COL32(255, 60, 200, 255), 2.0f);
    char axis[64];
    std::snprintf(axis, sizeof axis, "t = %.2f / %.2f s", s.playback.time, p.duration);
    dl->AddText(ImVec2(p.a.x, p.b.y + 1), IM_COL32(170, 170, 180, 255), axis);
    if (!hovered && !ImGui::IsItemActive()) return;
    if (vv.dragging && vv.dragKey < keys.size()) {
        ImGui::SetTooltip("key %zu: v = %.3f u/s%s", vv.dragKey + 1, keys[vv.dragKey].velocity,
                          solvedNote(s, vv.dragKey).c_str());
    } else if (hot != campath::KeyframeList::npos) {
        ImGui::SetTooltip("key %zu: t = %.3f s, v = %.3f u/s%s (drag to change)", hot + 1, s.path.keyframeTime(hot),
                          keys[hot].velocity, solvedNote(s, hot).c_str());
    } else if (mouse.x >= p.a.x && mouse.x <= p.b.x) {
        const double t = p.tOf(mouse.x);
        ImGui::SetTooltip("t = %.3f s, v(t) = %.3f u/s", t, s.path.speedAt(t));
    }
}

// v(t) (and s(t)) over the whole path with the key points, which can be dragged; a press elsewhere
// scrubs.
void velocityPlot(EditorState& s, ImVec2 size) {
    ImGui::BeginChild("##plot", size, ImGuiChildFlags_Borders, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float left = 38.0f, bottom = 16.0f;
    PlotArea area;
    area.a = ImVec2(p0.x + left, p0.y + 2);
    area.b = ImVec2(p0.x + avail.x - 4, p0.y + avail.y - bottom);
    area.w = std::max(1.0f, area.b.x - area.a.x);
    area.h = std::max(1.0f, area.b.y - area.a.y);
    area.duration = s.path.duration();
    area.top = s.velocityView.maxVelocity;
    ImGui::InvisibleButton("##plotarea", avail);
    const bool hovered = ImGui::IsItemHovered();

    drawGrid(dl, area, p0);
    if (area.duration <= 0.0) {
        dl->AddText(ImVec2(area.a.x + 8, area.a.y + 8), IM_COL32(220, 220, 220, 255),
                    s.document.keyframes.size() < 2 ? "v(t): needs at least two keyframes"
                                                    : "v(t): the path has duration 0");
        ImGui::EndChild();
        return;
    }
    // v(t) and s(t) sampled every 3 pixels (s by the trapezoid rule over the same samples), and
    // the key times.
    const VelocityPlotSamples& sampled = plotSamples(s, std::max(2, static_cast<int>(area.w / 3.0f)));
    drawCurves(dl, area, sampled, s);
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const std::size_t hot = drawKeyPoints(dl, area, sampled, s.document.keyframes, s.path, mouse);
    handlePlotInput(s, area, hot, mouse);
    drawPlayhead(dl, area, s, hot, mouse, hovered);
    ImGui::EndChild();
}

}  // namespace

void drawVelocityContent(EditorState& s) {
    updateScale(s);
    ImGui::Text("Velocity (units/s) per keyframe");
    ImGui::SameLine();
    ImGui::Checkbox("s(t)", &s.velocityView.showDistance);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Also plot the distance travelled, scaled to the path length (blue)");
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float strip = std::clamp(kSliderStripWidth, 80.0f, std::max(80.0f, avail.x * 0.6f));
    sliderStrip(s, ImVec2(strip, avail.y));
    ImGui::SameLine();
    velocityPlot(s, ImVec2(0, avail.y));
}

}  // namespace app

#include "ui/panels/velocity_curves_panel.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <imgui.h>
#include <implot.h>
#include <implot_internal.h>  // FitThisFrame, FitPoint: the fit always includes v = 0

#include "model/document_edits.h"
#include "model/key_markers.h"
#include "model/key_times.h"
#include "model/velocity_drag.h"
#include "model/velocity_samples.h"

namespace app {
namespace {

constexpr float kMarkerRadius = 4.0f;         // pixels
constexpr float kCurrentMarkerRadius = 6.0f;  // pixels
constexpr float kHoveredMarkerRadius = 5.0f;  // pixels: also the half size of its grab square
constexpr float kHoverRadius = 5.0f;          // pixels from a point's centre that count as on it
constexpr double kMinMarkerPixels = 6.0;      // least distance between drawn points
constexpr float kPixelsPerSample = 3.0f;     // v(t) and s(t): one sample per 3 pixels
constexpr int kPlayheadId = -1;               // drag tool ids; keys use their index

const ImVec4 kCurveColour(0.47f, 0.88f, 0.47f, 1.0f);
const ImVec4 kDistanceColour(0.43f, 0.67f, 1.0f, 0.75f);
const ImVec4 kKeyLineColour(0.45f, 0.50f, 0.60f, 0.6f);
const ImVec4 kMarkerColour(0.90f, 0.90f, 0.94f, 1.0f);
const ImVec4 kCurrentColour(kCurrentMarkerRgb[0] / 255.0f, kCurrentMarkerRgb[1] / 255.0f, kCurrentMarkerRgb[2] / 255.0f,
                            1.0f);
const ImVec4 kLockedColour(1.0f, 0.55f, 0.2f, 1.0f);
const ImVec4 kPlayheadColour(1.0f, 0.24f, 0.78f, 1.0f);

// A round number >= 1.25 * v (and >= 1) for the top of the velocity axis before the first fit.
double niceTop(double v) {
    const double target = std::max(1.0, v * 1.25);
    const double p = std::pow(10.0, std::floor(std::log10(target)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * p >= target) return m * p;
    return 10.0 * p;
}

double largestVelocity(const EditorState& s) {
    double top = 0.0;
    for (std::size_t i = 0; i < s.path.keyframeCount(); ++i) top = std::max(top, s.path.solvedVelocity(i));
    return top;
}

// Per drawn key: where its point is and whether it drags.
struct Marker {
    std::size_t key;
    double velocity;  // the user's (draggable) or the solved one (locked)
    bool locked;
};

// The key points. Only the current key, the hovered and the dragged one are ImPlot::DragPoint
// items (discs, which start, feed and end a velocity drag); the others are small squares, two
// triangles each (software GL pays per triangle), and locked ones hollow rings. Returns the key
// under the mouse (npos: none).
std::size_t keyPoints(EditorState& s, const std::vector<Marker>& markers, const ImPlotRect& limits) {
    VelocityView& vv = s.velocityView;
    const std::size_t current = s.document.keyframes.current();
    const KeyTimes keyTimes(s.path);
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    std::size_t hovered = campath::KeyframeList::npos;
    if (ImPlot::IsPlotHovered()) {
        float best = kHoverRadius * kHoverRadius;
        for (const Marker& m : markers) {
            const ImVec2 q = ImPlot::PlotToPixels(keyTimes[m.key], m.velocity);
            const float d = (q.x - mouse.x) * (q.x - mouse.x) + (q.y - mouse.y) * (q.y - mouse.y);
            if (d < best) hovered = m.key, best = d;
        }
    }
    bool dragHeld = false;
    ImDrawList* dl = ImPlot::GetPlotDrawList();
    const ImU32 plain = ImGui::ColorConvertFloat4ToU32(kMarkerColour);
    const ImU32 locked = ImGui::ColorConvertFloat4ToU32(kLockedColour);
    const ImU32 selected = IM_COL32(80, 170, 255, 255);  // the timeline's selection colour
    for (const Marker& m : markers) {
        const bool dragged = vv.dragging && vv.pointerDrag && vv.dragKey == m.key;
        if (m.locked || (m.key != current && m.key != hovered && !dragged)) {
            const ImVec2 q = ImPlot::PlotToPixels(keyTimes[m.key], m.velocity);
            ImPlot::PushPlotClipRect();
            if (m.locked) dl->AddCircle(q, kMarkerRadius + 1.0f, locked, 8, 2.0f);
            else dl->AddRectFilled(ImVec2(q.x - 3, q.y - 3), ImVec2(q.x + 3, q.y + 3), s.selection.contains(m.key) ? selected : plain);
            ImPlot::PopPlotClipRect();
            continue;
        }
        double x = keyTimes[m.key], y = m.velocity;
        bool held = false;
        const bool isCurrent = m.key == current;
        const float radius = isCurrent ? kCurrentMarkerRadius : m.key == hovered ? kHoveredMarkerRadius : kMarkerRadius;
        ImPlot::DragPoint(static_cast<int>(m.key), &x, &y, isCurrent ? kCurrentColour : kMarkerColour, radius,
                          ImPlotDragToolFlags_Delayed, nullptr, nullptr,
                          &held);  // Delayed: drawn where the key is, not under the mouse
        if (!held) continue;
        if (!vv.dragging && beginVelocityDrag(s, m.key)) {
            vv.pointerDrag = true;
            vv.lockedMin = limits.Y.Min;  // the axis holds still while the drag lasts
            vv.lockedMax = limits.Y.Max;
        }
        if (vv.dragging && vv.dragKey == m.key) {
            dragHeld = true;
            if (y != m.velocity) dragVelocity(s, y);
        }
    }
    if (vv.dragging && vv.pointerDrag && !dragHeld)  // released (a drag from elsewhere, e.g. a benchmark, goes on)
        endVelocityDrag(s);
    return hovered;
}

// The tooltip: the dragged key, a hovered key (or why it does not drag), else v(t) and s(t).
void readout(EditorState& s, std::size_t hovered) {
    const VelocityView& vv = s.velocityView;
    const campath::KeyframeList& keys = s.document.keyframes;
    if (vv.dragging && vv.dragKey < keys.size()) {
        ImGui::SetTooltip("key %zu: v = %.3f u/s", vv.dragKey + 1, keys[vv.dragKey].velocity);
        return;
    }
    if (!ImPlot::IsPlotHovered()) return;
    if (hovered < keys.size()) {
        const std::string lock = velocityLockReason(s, hovered);
        if (lock.empty())
            ImGui::SetTooltip("key %zu: t = %.3f s, v = %.3f u/s (drag up or down)", hovered + 1,
                              s.path.keyframeTime(hovered), keys[hovered].velocity);
        else
            ImGui::SetTooltip("key %zu: t = %.3f s, v = %.3f u/s solved (%.3f u/s set)\nnot draggable: %s", hovered + 1,
                              s.path.keyframeTime(hovered), s.path.solvedVelocity(hovered), keys[hovered].velocity,
                              lock.c_str());
        return;
    }
    const double t = std::clamp(ImPlot::GetPlotMousePos(ImAxis_X1, ImAxis_Y1).x, 0.0, s.path.duration());
    const char* hint = "drag a key's point up or down: its velocity; the pink line: scrub; double-click: fit";
    if (vv.showDistance)
        ImGui::SetTooltip("t = %.3f s\nv(t) = %.3f u/s\ns(t) = %.3f\n(%s)", t, s.path.speedAt(t),
                          distanceAt(vv.samples, s.path, t), hint);
    else
        ImGui::SetTooltip("t = %.3f s\nv(t) = %.3f u/s\n(%s)", t, s.path.speedAt(t), hint);
}

}  // namespace

void drawVelocityCurvesContent(EditorState& s) {
    VelocityView& vv = s.velocityView;
    const campath::KeyframeList& keys = s.document.keyframes;
    const double duration = s.path.duration();
    if (keys.size() < 2 || !(duration > 0.0) || s.path.keyframeCount() != keys.size()) {
        endVelocityDrag(s);
        ImGui::TextUnformatted(keys.size() < 2 ? "v(t): needs at least two keyframes" : "v(t): the path has duration 0");
        vv.fitRequested = true;
        return;
    }
    if (vv.fittedFile != s.filePath) vv.fitRequested = true, vv.fittedFile = s.filePath;
    const ImVec2 size(-1.0f, std::max(60.0f, ImGui::GetContentRegionAvail().y));
    if (vv.fitRequested) {
        ImPlot::SetNextAxesToFit();
        vv.fitRequested = false;
    }
    if (!ImPlot::BeginPlot("##velocity curves", size, ImPlotFlags_NoTitle | ImPlotFlags_NoBoxSelect | ImPlotFlags_NoMouseText)) {
        endVelocityDrag(s);
        return;
    }
    ImPlot::SetupAxis(ImAxis_X1, "t (s)");
    ImPlot::SetupAxis(ImAxis_Y1, "v (u/s)");
    if (vv.showDistance) ImPlot::SetupAxis(ImAxis_Y2, "s (units)", ImPlotAxisFlags_AuxDefault);
    // The legend, one row at the top; a click on an entry hides or shows that curve.
    ImPlot::SetupLegend(ImPlotLocation_North, ImPlotLegendFlags_Horizontal);
    ImPlot::SetupAxisLimits(ImAxis_X1, 0.0, duration, ImPlotCond_Once);
    // ImPlotCond_Once: only the plot's first frame uses it, so the O(n) maximum is taken once.
    if (!vv.initialLimitsSet) ImPlot::SetupAxisLimits(ImAxis_Y1, 0.0, niceTop(largestVelocity(s)), ImPlotCond_Once);
    vv.initialLimitsSet = true;
    if (vv.dragging && vv.pointerDrag) ImPlot::SetupAxisLimits(ImAxis_Y1, vv.lockedMin, vv.lockedMax, ImPlotCond_Always);

    const ImPlotRect limits = ImPlot::GetPlotLimits(ImAxis_X1, ImAxis_Y1);  // locks the setup
    if (ImPlot::FitThisFrame()) ImPlot::FitPoint(ImPlotPoint(0.0, 0.0));  // velocity 0 stays in view
    const ImVec2 plotSize = ImPlot::GetPlotSize();
    VelocityPlotSamples& samples = vv.samples;
    const int count = std::max(2, static_cast<int>(plotSize.x / kPixelsPerSample));
    refreshVelocitySamples(samples, s.path, s.pathRevision, limits.X.Min, limits.X.Max, count,
                           vv.showDistance);

    // The keys in view, thinned to points kMinMarkerPixels apart (the current one always drawn).
    std::vector<std::size_t> shown;
    std::vector<double> lineTimes;
    std::vector<Marker> markers;
    const double span = limits.X.Max - limits.X.Min;
    const KeyTimes keyTimes(s.path);
    thinKeyMarkers(keyTimes, limits.X.Min, limits.X.Max, span > 0.0 ? plotSize.x / span : 0.0,
                   kMinMarkerPixels, vv.dragging ? vv.dragKey : keys.current(), shown);
    lineTimes.reserve(shown.size());
    markers.reserve(shown.size());
    for (const std::size_t i : shown) {
        lineTimes.push_back(keyTimes[i]);
        const bool locked = !velocityLockReason(s, i).empty();
        markers.push_back({i, locked ? s.path.solvedVelocity(i) : keys[i].velocity, locked});
    }
    ImPlotSpec keyLines;
    keyLines.LineColor = kKeyLineColour;
    keyLines.Flags = ImPlotItemFlags_NoLegend | ImPlotItemFlags_NoFit;
    ImPlot::PlotInfLines("keys", lineTimes.data(), static_cast<int>(lineTimes.size()), keyLines);
    const int n = static_cast<int>(samples.times.size());
    if (vv.showDistance && samples.distances.size() == samples.times.size()) {
        ImPlot::SetAxes(ImAxis_X1, ImAxis_Y2);
        ImPlotSpec distance;
        distance.LineColor = kDistanceColour;
        ImPlot::PlotLine("s(t)", samples.times.data(), samples.distances.data(), n, distance);
        ImPlot::SetAxes(ImAxis_X1, ImAxis_Y1);
    }
    ImPlotSpec speed;
    speed.LineColor = kCurveColour;
    speed.LineWeight = 2.0f;
    ImPlot::PlotLine("v(t)", samples.times.data(), samples.speeds.data(), n, speed);

    double playhead = s.playback.time;
    if (ImPlot::DragLineX(kPlayheadId, &playhead, kPlayheadColour, 2.0f, ImPlotDragToolFlags_NoFit))
        s.playback.time = std::clamp(playhead, 0.0, duration);
    const std::size_t hovered = keyPoints(s, markers, limits);
    // A click on a key's point selects it as in every view (Shift extends, Ctrl toggles).
    if (hovered < keys.size() && ImPlot::IsPlotHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        const ImGuiIO& io = ImGui::GetIO();
        clickKeyframe(s, hovered, io.KeyCtrl ? SelectClick::Toggle : io.KeyShift ? SelectClick::Extend : SelectClick::Replace);
    }
    readout(s, hovered);
    ImPlot::EndPlot();
}

}  // namespace app

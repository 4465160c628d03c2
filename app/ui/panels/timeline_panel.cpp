#include "ui/panels/timeline_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <imgui.h>

#include "model/document_edits.h"
#include "model/key_times.h"
#include "model/timeline_view.h"

namespace app {
namespace {

constexpr float kRulerHeight = 22.0f;   // pixels
constexpr float kMarkerHalf = 5.0f;     // half width of a key's diamond (pixels)
constexpr float kHitRadius = 6.0f;      // pixels from a marker that count as on it
constexpr float kMinTickPixels = 70.0f; // least distance of labelled ticks
constexpr float kBoxThreshold = 3.0f;   // a box narrower than this is a click on empty space

ImU32 rgb(const unsigned char c[3], int alpha = 255) { return IM_COL32(c[0], c[1], c[2], alpha); }
const ImU32 kBackground = IM_COL32(30, 32, 38, 255);
const ImU32 kRulerBackground = IM_COL32(44, 47, 56, 255);
const ImU32 kTick = IM_COL32(150, 155, 170, 255);
const ImU32 kGrid = IM_COL32(70, 74, 86, 255);
const ImU32 kMarker = IM_COL32(225, 225, 235, 255);
const ImU32 kHold = IM_COL32(60, 190, 170, 170);
const ImU32 kPinned = IM_COL32(255, 140, 50, 255);
const ImU32 kPlayhead = IM_COL32(255, 61, 200, 255);
const ImU32 kBox = IM_COL32(80, 170, 255, 60);
const ImU32 kBoxEdge = IM_COL32(80, 170, 255, 200);

std::vector<double> keyTimes(const EditorState& s) {
    std::vector<double> t(s.path.keyframeCount());
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = s.path.keyframeTime(i);
    return t;
}

SelectClick clickKind(const ImGuiIO& io) {
    return io.KeyCtrl ? SelectClick::Toggle : io.KeyShift ? SelectClick::Extend : SelectClick::Replace;
}

// Least distance of labelled ticks for this view: kMinTickPixels, or more where labels are long
// (a digit is the widest character of a label in the editor's font).
double tickPixels(const TimelineView& v, float width, double fps) {
    return rulerLabelPixels(v.t0, v.t1, width, kMinTickPixels, fps, ImGui::CalcTextSize("0").x, 8.0);
}

void drawRuler(ImDrawList* dl, const TimelineView& v, ImVec2 p0, float width, double fps) {
    dl->AddRectFilled(p0, ImVec2(p0.x + width, p0.y + kRulerHeight), kRulerBackground);
    const double pixels = tickPixels(v, width, fps);
    const double step = rulerStep(v.t1 - v.t0, width, pixels);
    for (const RulerTick& tick : rulerTicks(v.t0, v.t1, width, pixels)) {
        const float x = p0.x + static_cast<float>(timelineX(v, width, tick.time));
        const float h = tick.major ? 9.0f : 4.0f;
        dl->AddLine(ImVec2(x, p0.y + kRulerHeight - h), ImVec2(x, p0.y + kRulerHeight), kTick);
        if (!tick.major) continue;
        // A label that would run past the ruler's right end is left out (not cut to "40s  f1").
        const std::string label = rulerLabel(tick.time, step, fps);
        if (x + 3.0f + ImGui::CalcTextSize(label.c_str()).x > p0.x + width) continue;
        dl->AddText(ImVec2(x + 3.0f, p0.y + 1.0f), kTick, label.c_str());
    }
}

// Start a drag of the markers: the selection (the clicked key is in it), from the document as it is.
void beginKeyDrag(EditorState& s, double grabTime) {
    TimelineView& v = s.timeline;
    v.drag = TimelineView::Drag::Keys;
    v.grabTime = grabTime;
    v.dragKeys = selectionTargets(s);
    v.baseKeys = s.document.keyframes.keys();
    v.baseArrival = keyTimes(s);
    v.basePeriod = s.path.duration();
    beginWidgetEdit(s);
}

void dragKeys(EditorState& s, double mouseTime, bool keepRest) {
    TimelineView& v = s.timeline;
    if (v.baseKeys.size() != s.document.keyframes.size()) return;  // the document changed under the drag
    v.keepRest = keepRest;
    const Retime r = retimeKeys(v.baseKeys, v.baseArrival, v.basePeriod, s.document.settings.closed, v.dragKeys,
                                mouseTime - v.grabTime, keepRest);
    if (!r.indices.empty()) setKeyframes(s, r.indices, r.keys);
    char text[160];
    std::snprintf(text, sizeof text, "moved %zu key%s by %+.3f s%s", v.dragKeys.size(), v.dragKeys.size() == 1 ? "" : "s",
                  r.dt, keepRest ? " (Alt: the other keys keep their times)" : "");
    s.statusMessage = text;
}

}  // namespace

void drawTimelineContent(EditorState& s, double fps) {
    TimelineView& v = s.timeline;
    const campath::KeyframeList& keys = s.document.keyframes;
    ImGuiIO& io = ImGui::GetIO();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float width = std::max(50.0f, avail.x);
    const float height = std::max(kRulerHeight + 30.0f, avail.y);
    if (v.fittedFile != s.filePath) v.fitRequested = true, v.fittedFile = s.filePath;
    if (v.fitRequested) {
        fitTimeline(v, s.path.duration());
        v.fitRequested = false;
    }
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##timeline", ImVec2(width, height),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle);
    const bool hovered = ImGui::IsItemHovered();
    const KeyTimes times(s.path);  // read from the baked path: no copy of n times per frame
    const double mouseX = io.MousePos.x - p0.x;
    const double mouseTime = timelineTime(v, width, mouseX);
    const bool inRuler = io.MousePos.y < p0.y + kRulerHeight;
    const double duration = s.path.duration();

    // --- input
    if (hovered && io.MouseWheel != 0.0f) zoomTimeline(v, mouseTime, std::pow(1.2, io.MouseWheel));
    if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) v.drag = TimelineView::Drag::Pan;
    if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && v.drag == TimelineView::Drag::None) {
        const std::size_t hit = inRuler ? campath::KeyframeList::npos : hitKey(v, width, times, mouseX, kHitRadius);
        if (inRuler) {
            v.drag = TimelineView::Drag::Playhead;
        } else if (hit < keys.size()) {
            const SelectClick kind = clickKind(io);
            // A plain click on a selected key keeps the selection (to drag all of it).
            if (kind == SelectClick::Replace && s.selection.contains(hit)) s.document.keyframes.setCurrent(hit);
            else clickKeyframe(s, hit, kind);
            if (s.selection.contains(hit)) beginKeyDrag(s, mouseTime);
        } else if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
            v.fitRequested = true;
        } else {
            v.drag = TimelineView::Drag::Box;
            v.grabTime = mouseTime;
            v.boxAdd = io.KeyShift;
        }
    }
    switch (v.drag) {
        case TimelineView::Drag::None: break;
        case TimelineView::Drag::Pan:
            if (!ImGui::IsMouseDown(ImGuiMouseButton_Middle)) v.drag = TimelineView::Drag::None;
            else panTimeline(v, -io.MouseDelta.x / width * (v.t1 - v.t0));
            break;
        case TimelineView::Drag::Playhead:
            s.playback.time = std::clamp(mouseTime, 0.0, duration);
            if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) v.drag = TimelineView::Drag::None;
            break;
        case TimelineView::Drag::Keys:
            // A click without a move (under the drag threshold) changes nothing.
            if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2.0f) &&
                (io.MouseDelta.x != 0.0f || ImGui::IsKeyPressed(ImGuiKey_LeftAlt) || ImGui::IsKeyReleased(ImGuiKey_LeftAlt)))
                dragKeys(s, mouseTime, io.KeyAlt);
            if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
                v.drag = TimelineView::Drag::None;
                endWidgetEdit(s);
                v.baseKeys.clear();
                v.baseArrival.clear();
            }
            break;
        case TimelineView::Drag::Box:
            if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
                v.drag = TimelineView::Drag::None;
                const double x0 = timelineX(v, width, v.grabTime);
                if (std::abs(mouseX - x0) >= kBoxThreshold) {
                    selectKeyframes(s, keysInTimeRange(times, v.grabTime, mouseTime), v.boxAdd);
                    s.statusMessage = std::to_string(s.selection.size()) + " keys selected";
                }
            }
            break;
    }

    // --- drawing
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p1(p0.x + width, p0.y + height);
    dl->PushClipRect(p0, p1, true);
    dl->AddRectFilled(p0, p1, kBackground);
    for (const RulerTick& tick : rulerTicks(v.t0, v.t1, width, tickPixels(v, width, fps)))
        if (tick.major) {
            const float x = p0.x + static_cast<float>(timelineX(v, width, tick.time));
            dl->AddLine(ImVec2(x, p0.y + kRulerHeight), ImVec2(x, p1.y), kGrid);
        }
    drawRuler(dl, v, p0, width, fps);
    const float laneY = p0.y + kRulerHeight + (height - kRulerHeight) * 0.45f;
    const float pinY = p1.y - 6.0f;
    auto xOf = [&](double t) { return p0.x + static_cast<float>(timelineX(v, width, t)); };
    // Visible keys only (times ascending), found by binary search.
    const std::size_t first = times.lowerBound(v.t0 - 1e-9);
    const std::size_t last = times.upperBound(v.t1);
    const std::size_t from = first > 0 ? first - 1 : 0;
    // Segments: pinned ones as a line under the lane; holds as bars after the key. Only the keys
    // with a hold or a pinned duration are visited (v.timedKeys).
    v.timedKeys.refresh(keys, s.pathRevision);
    std::vector<std::size_t>& timed = v.scratchKeys;
    v.timedKeys.keysIn(from, std::min(last + 1, s.path.segmentCount()), timed);
    for (const std::size_t i : timed) {
        const campath::SegmentInfo seg = s.path.segment(i);
        const double end = i + 1 < times.size() ? times[i + 1] : duration;
        if (seg.hold > 0.0) dl->AddRectFilled(ImVec2(xOf(times[i]), laneY - 4.0f), ImVec2(xOf(times[i] + seg.hold), laneY + 4.0f), kHold);
        if (seg.pinned) dl->AddLine(ImVec2(xOf(seg.startTime) + 2.0f, pinY), ImVec2(xOf(end) - 2.0f, pinY), kPinned, 3.0f);
    }
    const std::size_t lastKey = times.empty() ? 0 : times.size() - 1;
    if (!times.empty() && keys.size() == times.size() && times[lastKey] < duration) {  // the last key's hold
        const double h = s.path.keyframeHold(lastKey);
        if (h > 0.0) dl->AddRectFilled(ImVec2(xOf(times[lastKey]), laneY - 4.0f), ImVec2(xOf(times[lastKey] + h), laneY + 4.0f), kHold);
    }
    // Markers: plain ones thinned to one per pixel column (the next column's first key found by
    // binary search, so a frame costs the columns, not the keys in view); selected and current
    // ones always.
    float lastX = -1e9f;
    const std::size_t current = keys.current();
    auto diamond = [&](float x, ImU32 colour, float r) {
        dl->AddQuadFilled(ImVec2(x, laneY - r - 2), ImVec2(x + r, laneY), ImVec2(x, laneY + r + 2), ImVec2(x - r, laneY), colour);
    };
    if (keys.size() == times.size()) {
        for (std::size_t i = first; i < last;) {
            const float x = xOf(times[i]);
            if (s.selection.contains(i) || i == current) {
                ++i;
                continue;
            }
            if (x - lastX < 1.0f) {
                i = times.partition(i + 1, last, [&](std::size_t j) { return xOf(times[j]) - lastX < 1.0f; });
                continue;
            }
            lastX = x;
            diamond(x, kMarker, kMarkerHalf - 1.0f);
            ++i;
        }
        for (const std::size_t i : s.selection.indices())
            if (i < times.size() && i != current && times[i] >= v.t0 && times[i] <= v.t1) diamond(xOf(times[i]), rgb(kTimelineSelectedRgb), kMarkerHalf);
        if (current < times.size()) {
            const float x = xOf(times[current]);
            diamond(x, s.selection.contains(current) ? rgb(kTimelineCurrentRgb) : rgb(kTimelineCurrentRgb, 160), kMarkerHalf + 1.0f);
        }
    }
    // The playhead.
    const float px = xOf(s.playback.time);
    dl->AddLine(ImVec2(px, p0.y), ImVec2(px, p1.y), kPlayhead, 2.0f);
    dl->AddTriangleFilled(ImVec2(px - 5, p0.y), ImVec2(px + 5, p0.y), ImVec2(px, p0.y + 7), kPlayhead);
    if (v.drag == TimelineView::Drag::Box) {
        const float bx0 = xOf(v.grabTime), bx1 = static_cast<float>(io.MousePos.x);
        const ImVec2 a(std::min(bx0, bx1), p0.y + kRulerHeight), b(std::max(bx0, bx1), p1.y);
        dl->AddRectFilled(a, b, kBox);
        dl->AddRect(a, b, kBoxEdge);
    }
    dl->PopClipRect();

    // --- readout
    if (hovered && v.drag == TimelineView::Drag::None) {
        const std::size_t hit = inRuler ? campath::KeyframeList::npos : hitKey(v, width, times, mouseX, kHitRadius);
        if (hit < times.size())
            ImGui::SetTooltip("key %zu: t = %.3f s (frame %lld)%s\ndrag: move in time (Alt: only this key)", hit + 1, times[hit],
                              frameAt(times[hit], fps), s.path.keyframeHold(hit) > 0.0 ? ", holds" : "");
        else
            ImGui::SetTooltip("t = %.3f s (frame %lld)\nclick the ruler: scrub; drag: box select; wheel: zoom; middle drag: pan; double-click: fit",
                              mouseTime, frameAt(mouseTime, fps));
    } else if (v.drag == TimelineView::Drag::Keys && !v.dragKeys.empty() && v.dragKeys.front() < times.size()) {
        ImGui::SetTooltip("key %zu: t = %.3f s (frame %lld)", v.dragKeys.front() + 1, times[v.dragKeys.front()],
                          frameAt(times[v.dragKeys.front()], fps));
    }
}

}  // namespace app

#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "campath/camera_path.h"
#include "campath/diagnostic.h"
#include "campath/document.h"
#include "model/editor_config.h"
#include "model/fly_camera.h"
#include "model/key_selection.h"
#include "model/path_revision.h"
#include "model/playback.h"
#include "model/point_pick.h"
#include "model/prefix_sums.h"
#include "model/timeline_view.h"
#include "model/transform_tool.h"
#include "model/demo_scene.h"
#include "model/disk_watch.h"
#include "model/undo_history.h"
#include "model/user_scene.h"
#include "model/view_toggles.h"
#include "model/viewport_frame.h"

namespace app {

// One key press as GLFW reported it (queued so quick press+release pairs are never lost).
struct KeyPress {
    int key = 0;   // GLFW_KEY_*
    int mods = 0;  // GLFW_MOD_* bits
};

// Worst diagnostic of the segments next to a key (shown at the key in the viewport and sheet).
enum class KeyProblem : unsigned char { None, Warning, Error };

// A drag of a tangent handle in the viewport (the handle end and the key being changed).
struct HandleDrag {
    bool active = false;
    std::size_t key = 0;
    double sign = 1.0;  // +1: the outgoing handle end, -1: the incoming one
};

// Samples of the velocity curves, taken again only when the path, the visible time range or the
// plot's width changes (model/velocity_samples.h fills them).
struct VelocityPlotSamples {
    std::uint64_t lengthsRevision = 0;  // EditorState::pathRevision.current() of segmentLengths (0: none)
    PrefixSums segmentLengths;          // arc length of each segment (scene units): prefix(k) is the
                                        // distance travelled on arrival at key k
    std::uint64_t curveRevision = 0;   // revision of the curve samples below (0: none)
    double t0 = 0.0, t1 = 0.0;         // their time range (seconds)
    std::vector<double> times;         // t0 + (t1 - t0) * j / (size - 1) (seconds)
    std::vector<double> speeds;        // v(t) at those times (scene units per second)
    std::vector<double> distances;     // s(t) at those times (scene units; empty unless asked for)
};

// The velocity curves panel: the key whose marker is being dragged, the value range held while a
// drag lasts (so the axis does not move under the mouse), and the cached samples.
struct VelocityView {
    bool dragging = false;      // a key's marker is being dragged (model/velocity_drag.h)
    std::size_t dragKey = 0;
    bool pointerDrag = false;   // the drag follows a held point of the curve (the panel ends it on release)
    double lockedMin = 0.0, lockedMax = 1.0;  // the velocity axis' range when the drag began (units/s)
    bool initialLimitsSet = false;  // the plot's first v axis range (ImPlotCond_Once) was given
    bool showDistance = true;   // also sample and plot s(t) (right axis, scene units)
    bool fitRequested = true;   // fit both axes to the curves in the next frame (new document)
    std::string fittedFile;     // the document file the axes were last fitted for
    VelocityPlotSamples samples;
};

// The keyframe list panel: the cell being edited (double-click) and the key it last scrolled to.
struct KeyframeListView {
    bool editing = false;
    std::size_t editKey = 0;
    int editColumn = 0;           // a KeyField (model/keyframe_field.h)
    double editValues[3] = {0, 0, 0};
    bool focusEdit = false;       // give the field the keyboard in the next frame
    std::size_t shownCurrent = static_cast<std::size_t>(-1);  // current key when last drawn
};

// A box selection being dragged in the viewport (left drag on empty space; Shift adds), in screen
// pixels from where the drag began to the mouse.
struct ViewportBox {
    bool active = false;
    float x0 = 0.0f, y0 = 0.0f;
    bool add = false;
};

// Orbit of the free camera around a pivot (middle drag or Alt+left drag).
struct OrbitDrag {
    bool active = false;
    glm::dvec3 pivot{0.0};
};

// The editor's GUI-free state, owned by main() and passed to every panel (the state of the dialogs
// and prompts is EditorUi, ui/editor_ui.h).
struct EditorState {
    // --- the document and what is baked from it
    campath::Document document;
    campath::CameraPath path;
    // Problems of the baked path (errors and warnings), refreshed on every edit.
    campath::Diagnostics diagnostics;
    // Per key: the worst diagnostic of the segments before and after it (same size as the list).
    std::vector<KeyProblem> keyProblems;
    // True while a drag on a long path has changed the document since diagnostics and keyProblems
    // were refreshed (document_edits: kLiveDiagnosticsUpTo); the drag's end refreshes them.
    bool diagnosticsStale = false;
    // Revisions of `path` (each rebuild or key update) and the keys each changed, for the renderer's
    // buffers and caches of values taken from the path.
    PathRevision pathRevision;
    UndoHistory history;
    // Snapshot taken when a widget edit (a drag, typing) began, pushed to the history when it ends.
    std::optional<campath::Document> editBefore;
    bool editChanged = false;
    // Revision of the document when it was last saved or opened.
    std::uint64_t savedRevision = 0;
    // The selected keys (multi-key edits act on them; the current key is the active one). Changed
    // only through document_edits.h (clickKeyframe, selectKeyframes), kept valid by its edits.
    KeySelection selection;
    // File of the document; empty for an untitled document.
    std::string filePath;
    // The file's identity when opened or last saved, to notice another program's save.
    DiskWatch disk;

    // --- view
    DemoScene scene = makeDemoScene();  // the test scene, shown when the document names no scene
    UserScene userScene;                 // the document's own model or point cloud (user_scene.h)
    FlyCamera camera;
    ViewToggles view;
    Playback playback;
    ViewportFrame viewport;
    OrbitDrag orbit;
    HandleDrag handleDrag;
    TransformTool transform;  // the gizmo and glyph drags, Edit > Transform selection (transform_edits.h)
    VelocityView velocityView;
    KeyframeListView keyframeList;
    TimelineView timeline;
    ViewportBox viewportBox;
    PointPick pick;  // "Pick in scene": the next viewport click picks a point (point_pick.h)

    // --- shell
    EditorConfig config;
    std::vector<KeyPress> keyPresses;  // this frame's key presses, cleared after handling
    std::vector<std::string> droppedFiles;  // files dropped on the window, handled and cleared by the main loop
    std::string statusMessage;  // the last action's result, shown in the status bar
    bool quit = false;          // the main loop ends after this frame
    bool automated = false;     // screenshot/benchmark run: no prompts, no config writes
};

// True when the document differs from the file (or is untitled and edited).
inline bool hasUnsavedChanges(const EditorState& s) {
    return s.history.revision() != s.savedRevision || (s.editBefore && s.editChanged);
}

}  // namespace app

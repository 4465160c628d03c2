#pragma once
#include <string>

#include "render/flythrough.h"
#include "ui/dialogs/file_browser.h"

namespace app {

struct EditorState;

// File > Render: the dialog's settings and the render, a FlythroughJob the main loop steps once per
// editor frame (it needs the main thread's GL), while this dialog shows a progress bar and Cancel.
struct RenderDialog {
    bool requestOpen = false;   // open the modal this frame
    double fps = 30.0;
    int width = 1280, height = 720;
    std::string outPath;        // a folder for PNG frames, or a .mp4/.mkv/.mov file
    FileBrowser browser;        // "Browse..." for the output
    bool startRequested = false;  // Render was pressed: stepRender starts the job after this frame
    FlythroughJob job;          // the running render (of a copy of the baked path)
    bool cancel = false;        // Cancel (or Escape) pressed: stepRender stops the job
    bool closeAfter = false;    // the render succeeded: close the modal next frame
    std::string runningPath;    // output of the running render
    std::string error;          // the last failure, shown in red ("" when none)
    std::string note;           // "cancelled" and similar
};

// File > Render...: open the dialog with an output folder next to the document.
void requestRender(const EditorState& state, RenderDialog& dialog);
// Draw the render dialog (settings, or the progress bar with Cancel while rendering); once a frame.
void drawRenderDialog(const EditorState& state, RenderDialog& dialog);
// Once per editor frame, after it is drawn (outside the ImGui frame, on the main thread): start
// the render when Render was pressed, else render its next frame or stop it on Cancel. The result
// goes to the dialog (errors, cancelled) or to state.statusMessage (success).
void stepRender(EditorState& state, RenderDialog& dialog);
// Render was pressed or the render runs: the editor takes no shortcuts and its clock stands still.
bool renderInProgress(const RenderDialog& dialog);

}  // namespace app

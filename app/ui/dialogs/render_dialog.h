#pragma once
#include <cstddef>
#include <functional>
#include <string>

#include "ui/dialogs/file_browser.h"

namespace app {

struct EditorState;

// File > Render: the dialog's settings and the render run from the main loop (renderPath must
// run on the main thread). While it runs, the editor draws one frame per rendered frame from the
// progress callback, with this dialog showing a progress bar and Cancel.
struct RenderDialog {
    bool requestOpen = false;   // open the modal this frame
    double fps = 30.0;
    int width = 1280, height = 720;
    std::string outPath;        // a folder for PNG frames, or a .mp4/.mkv/.mov file
    FileBrowser browser;        // "Browse..." for the output
    bool startRequested = false;  // Render was pressed: runPendingRender starts it after this frame
    bool running = false;       // inside renderPath
    bool cancel = false;        // Cancel (or Escape) pressed while running
    bool closeAfter = false;    // the render succeeded: close the modal next frame
    std::size_t done = 0, total = 0;
    double secondsLeft = 0.0;
    std::string runningPath;    // output of the running render
    std::string error;          // the last failure, shown in red ("" when none)
    std::string note;           // "cancelled" and similar
};

// File > Render...: open the dialog with an output folder next to the document.
void requestRender(const EditorState& state, RenderDialog& dialog);
// Draw the render dialog (settings, or the progress bar with Cancel while rendering); once a frame.
void drawRenderDialog(const EditorState& state, RenderDialog& dialog);
// When Render was pressed: render a copy of the baked path with renderPath on this (the main)
// thread, calling `drawFrame` (poll events, build and draw one editor frame, swap) once per
// rendered frame. The result goes to the dialog (errors) or the status bar (success).
void runPendingRender(EditorState& state, RenderDialog& dialog, const std::function<void()>& drawFrame);

}  // namespace app

#pragma once
#include <string>

#include "model/background_job.h"
#include "ui/dialogs/file_browser.h"

namespace app {

struct EditorState;

// File > Export: the dialog's settings and the export running in the background.
struct ExportDialog {
    bool requestOpen = false;  // open the modal this frame
    int format = 0;            // index into the dialog's format list (glTF, GLB, nerfstudio, CSV)
    double fps = 30.0;
    int width = 1920, height = 1080;
    std::string outPath;       // where to write; typed or chosen with the browser
    FileBrowser browser;       // "Browse..." for the output path
    BackgroundJob job;         // the running export (on a copy of the baked path)
    std::string runningPath;   // output of the running export
    std::string error;         // the last failure, shown in the dialog ("" when none)
    std::string note;          // "cancelled" and similar, shown in the dialog
};

// File > Export...: open the dialog with an output path next to the document.
void requestExport(const EditorState& state, ExportDialog& dialog);
// Draw the export dialog (settings, then a progress bar with Cancel while it runs); once a frame.
// The result of a finished export goes to state.statusMessage.
void drawExportDialog(EditorState& state, ExportDialog& dialog);

}  // namespace app

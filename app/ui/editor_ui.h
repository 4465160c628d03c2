#pragma once
#include "model/autosave.h"
#include "model/scene_loader.h"
#include "ui/dialogs/export_dialog.h"
#include "ui/dialogs/file_actions.h"
#include "ui/dialogs/orbit_dialog.h"
#include "ui/dialogs/render_dialog.h"
#include "ui/dialogs/transform_dialog.h"

namespace app {

// The state of the editor's dialogs and prompts, owned by main() next to the EditorState and
// passed with it to the panels and dialogs (the model knows nothing of it).
struct EditorUi {
    FileUi files;               // the file browser, the unsaved-changes prompt, load / save errors
    ExportDialog exportDialog;  // File > Export
    RenderDialog renderDialog;  // File > Render
    OrbitDialog orbitDialog;    // Edit > New orbit..., Edit > Look at one point...
    TransformDialog transformDialog;  // Edit > Transform selection...
    Autosave autosave;          // recovery copies of unsaved changes, and those offered at start
    bool showShortcuts = false; // the F1 window is open
    bool resetLayout = false;   // Window > Reset layout: rebuild the default docking next frame
    FileBrowser sceneBrowser;   // File > Open scene... (a model or point cloud)
    SceneLoader sceneLoader;    // the user's scene, loaded in the background (model/user_scene.h)
};

}  // namespace app

#pragma once
#include <string>

#include "campath/camera_path.h"
#include "campath/scene_file.h"

namespace app {

// A scene file read and its path baked, ready to become the open document (openLoadedFile in
// ui/dialogs/file_actions.h installs it without baking again). Built by loadAndBake, which touches
// no editor state: main() runs it on a worker thread while the window and GL come up, and the
// result has one owner at a time (the worker until the future is ready, then the editor).
struct LoadedDocument {
    std::string file;             // the path as it was given (messages name it)
    campath::LoadResult loaded;   // the document, or why the file was refused; its warnings
    campath::CameraPath path;     // baked from *loaded.document; empty (no keys) when refused
};

// Read and parse `file` (campath::loadSceneFile), then bake the document's path when it was
// accepted. Safe on any thread: it reads only its argument and the file. A refused file (missing,
// unreadable, malformed, invalid) is no exception: `loaded.diagnostics` says why.
LoadedDocument loadAndBake(const std::string& file);

}  // namespace app

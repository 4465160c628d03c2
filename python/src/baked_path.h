#pragma once
// A checked bake: the document a CameraPath was baked from and the path, as campath.Path holds
// them (CameraPath::updateKeyframe needs the document of the last bake).
#include <cstddef>

#include "campath/camera_path.h"
#include "campath/document.h"

namespace campath_python {

struct BakedPath {
    // Validates `document` (validateDocument) and bakes it; raises campath.Error (DiagnosticError)
    // for the first bad value or a segment whose camera never arrives, like `camera-editor` does
    // before any command. Warnings (an ambiguous view turn) become Python UserWarnings.
    explicit BakedPath(campath::Document document);

    // Replaces keyframe k (< keyframe count) and re-bakes only what depends on it
    // (CameraPath::updateKeyframe). A bad value or a segment that would never arrive raises
    // campath.Error and leaves the path unchanged.
    void updateKeyframe(std::size_t k, const campath::Keyframe& key);

    campath::Document document;
    campath::CameraPath path;
};

}  // namespace campath_python

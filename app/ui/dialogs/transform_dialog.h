#pragma once
#include <string>

#include "model/editor_state.h"

namespace app {

// Edit > Transform selection...: typed offset, rotation (axis and angle, degrees) and uniform scale
// factor applied to the selection about the pivot of EditorState::transform, as one undo step
// (model/transform_edits.h applyTransform).
struct TransformDialog {
    bool requested = false;            // open the modal in the next frame
    double offset[3] = {0.0, 0.0, 0.0};  // scene units
    double axis[3] = {0.0, 1.0, 0.0};    // any non-zero length
    double angleDegrees = 0.0;
    double scale = 1.0;                // in [1e-6, 1e6]
    std::string error;                 // the last refused input's message ("" when none)
};

// Edit > Transform selection... (nothing without keys).
void requestTransformDialog(const EditorState& state, TransformDialog& dialog);
// The modal, while open: Apply applies the values (the dialog stays open for another step), Close.
void drawTransformDialog(EditorState& state, TransformDialog& dialog);

}  // namespace app

#pragma once
#include <string>

#include <glm/vec3.hpp>

#include "model/orbit_edits.h"

namespace app {

struct EditorState;

// Edit > New orbit... and Edit > Look at one point...: small windows with the orbit's fields
// (model/orbit_edits.h) or a point; the centre / point typed or taken from the scene under the
// view centre. Enter or the button applies (one undo step), Escape or Cancel closes.
struct OrbitDialog {
    bool orbitOpen = false;    // the New orbit window is shown
    bool lookAtOpen = false;   // the Look at one point window is shown
    OrbitSpec spec;            // the orbit's fields as typed
    glm::dvec3 point{0.0};     // the look-at point as typed
    std::string error;         // the last refusal, shown in the window
};

// Open the windows with the centre / point set to the point under the view centre (when the
// scene ray hits; else the current key's lookAt, else the origin).
void openOrbitDialog(const EditorState& state, OrbitDialog& dialog);
void openLookAtDialog(const EditorState& state, OrbitDialog& dialog);
// Draw whichever window is open (call once per frame).
void drawOrbitDialogs(EditorState& state, OrbitDialog& dialog);

}  // namespace app

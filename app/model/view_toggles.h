#pragma once

namespace app {

// What the 3D viewport draws; each is toggled from the View menu and a key (see shortcuts.cpp).
struct ViewToggles {
    bool keyframes = true;        // frustum glyphs with their numbers (G)
    bool lookAtLines = true;      // lines from each key to its look-at point (L)
    bool path = true;             // the path curve (P)
    bool tangentHandles = true;   // the current key's tangent handles (T)
    bool pathCamera = true;       // the moving path camera at the playback time (C)
    // The viewport shows the animation through the path camera (V) instead of the free camera.
    bool lookThroughPathCamera = false;
};

}  // namespace app

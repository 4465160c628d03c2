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
    // Looking through, the overlays above are hidden (a clean preview) unless this is on (O).
    bool overlaysInLookThrough = false;
};

// The overlays to draw this frame: `toggles` as set, or every overlay off while looking through
// the path camera without overlaysInLookThrough.
inline ViewToggles shownOverlays(const ViewToggles& toggles) {
    if (!toggles.lookThroughPathCamera || toggles.overlaysInLookThrough) return toggles;
    ViewToggles shown = toggles;
    shown.keyframes = shown.lookAtLines = shown.path = shown.tangentHandles = shown.pathCamera = false;
    return shown;
}

}  // namespace app

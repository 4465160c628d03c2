#pragma once
#include "scene/scene_model.h"

namespace app {

// The ground square with its grid, drawn under the scene (scene units).
struct GroundPlane {
    double y = 0.0;          // height of the ground (the grid's plane, y up)
    double halfSize = 30.0;  // half the side of the square around the origin, > 0
    double spacing = 1.0;    // distance between minor grid lines (> 0; major lines every 5)
    // Distance from the eye where the grid starts to fade into the sky and over which it fades
    // (the test scene's 25 and 140 at halfSize 30, scaled with the square).
    double fogStart() const { return halfSize * (25.0 / 30.0); }
    double fogRange() const { return halfSize * (140.0 / 30.0); }
};

// The ground under `world` (a scene's bounds in world coordinates): at the bottom of the bounds so it
// never hides a part of the model, reaching 1.25 x the scene's extent from the origin (and at least
// 10 x its size), with grid lines a power of ten apart, about 30 minor lines per half side. An empty
// `world`: the test scene's ground (y 0, half size 30, spacing 1).
GroundPlane groundUnder(const SceneBounds& world);

}  // namespace app

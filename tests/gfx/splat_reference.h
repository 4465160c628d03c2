#pragma once
// An independent, slow CPU rasterizer of 3D Gaussian splats, written from the equations of Kerbl et
// al., "3D Gaussian Splatting for Real-Time Radiance Field Rendering" (SIGGRAPH 2023) and of its
// reference CUDA rasterizer's constants (docs/splats.md), in double precision: per pixel, all splats
// sorted by view depth, composited front to back. It shares no code with app/gfx.
#include <vector>

#include <glm/glm.hpp>

namespace splatref {

// One splat with the file's raw parameters (before the activations), as a PLY stores them.
struct RawSplat {
    glm::dvec3 position;
    glm::dvec3 logScale;      // scale_0..2
    glm::dvec4 rotation;      // rot_0..3 = (w, x, y, z), not normalized
    double opacityLogit = 0;  // opacity
    std::vector<double> sh;   // (degree + 1)^2 * 3, coefficient-major: sh[k * 3 + c]
};

// A pinhole camera: eye, look-at, up; vertical field of view in radians; image size in pixels.
struct Camera {
    glm::dvec3 eye, target, up{0, 1, 0};
    double fovy = 1.0;
    int width = 320, height = 240;
};

// Renders `splats` (SH degree `degree`) over `background` (linear RGB); returns width * height RGB
// values in [0, 1], rows from the bottom up (GL's order), pixel (i, j) centred at (i + 0.5, j + 0.5).
std::vector<glm::dvec3> render(const std::vector<RawSplat>& splats, int degree, const Camera& camera,
                               const glm::dvec3& background);

}  // namespace splatref

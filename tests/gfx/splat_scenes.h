#pragma once
// Synthetic 3D Gaussian Splatting scenes for the splat tests and the bench, and a writer of the
// reference exporter's PLY layout. Test code.
#include <cstdint>
#include <string>
#include <vector>

#include "splat_reference.h"

namespace splattest {

// What a synthetic scene holds; every kind is placed in front of the camera of testCamera() unless
// its name says otherwise.
enum class Kind {
    Isotropic,       // round splats, opaque
    Elongated,       // one axis 10-30x the others, axis-aligned
    Rotated,         // elongated, random rotations
    Transparent,     // opacity 0.05-0.5
    Overlapping,     // a dense cluster, many layers per pixel
    BehindCamera,    // half of them behind the eye or closer than the near cull
    OffScreen,       // centres near and beyond the image border
    Mixed,           // all of the above, SH degree 3 colours
};

// `count` splats of `kind`, SH degree `degree` (0..3), from `seed`.
std::vector<splatref::RawSplat> makeScene(Kind kind, std::size_t count, int degree, std::uint32_t seed);

// The camera the scenes are made for, at width x height.
splatref::Camera testCamera(int width, int height);

// Writes `splats` as a binary little-endian 3DGS PLY (x y z nx ny nz f_dc_0..2 f_rest_* opacity
// scale_0..2 rot_0..3; f_rest channel-major as the reference exporter writes it). Throws on failure.
void writeSplatPly(const std::string& path, const std::vector<splatref::RawSplat>& splats, int degree);

}  // namespace splattest

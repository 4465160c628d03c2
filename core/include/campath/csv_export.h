#pragma once
#include <string>
#include <vector>

#include "campath/frame_sampling.h"

namespace campath {

// The CSV header of csvFrames.
inline constexpr const char* kCsvFramesHeader = "time,px,py,pz,lx,ly,lz,fx,fy,fz,ux,uy,uz,fov";

// One row per frame: time, position, look-at point, forward and up (unit vectors of the camera
// frame) and vertical fov in degrees, each with 17 significant digits (exact round trip),
// after the header line kCsvFramesHeader. Lines end with "\n".
std::string csvFrames(const std::vector<FrameSample>& frames);

}  // namespace campath

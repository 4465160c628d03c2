#pragma once
#include <string>
#include <vector>

#include "campath/frame_sampling.h"

namespace campath {

// The columns of a CSV row of a frame.
enum class CsvColumns {
    // time,px,py,pz,lx,ly,lz: time, position, look-at point (`camera-editor sample`).
    PositionLookAt,
    // kCsvFramesHeader: also forward, up (unit vectors of the camera frame) and vertical fov in
    // degrees (`camera-editor export --format csv`).
    Full,
};

// The CSV header of csvFrames (CsvColumns::Full).
inline constexpr const char* kCsvFramesHeader = "time,px,py,pz,lx,ly,lz,fx,fy,fz,ux,uy,uz,fov";
// The header line of `columns`, without the line end.
const char* csvHeader(CsvColumns columns);

// Appends one row of `frame` in `columns` to `out`: each number with 17 significant digits
// (%.17g, an exact round trip), separated by ',', ended with "\n".
void appendCsvRow(std::string& out, const FrameSample& frame, CsvColumns columns);

// The header line, then one row per frame (CsvColumns::Full). Lines end with "\n".
std::string csvFrames(const std::vector<FrameSample>& frames);

}  // namespace campath

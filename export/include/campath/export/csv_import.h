#pragma once
#include <string_view>
#include <vector>

#include "campath/diagnostic.h"
#include "campath/export/keyframe_fit.h"

namespace campath {

// The poses of a CSV in this editor's export columns, found by the header's names in any order:
// `time`, `px,py,pz` required; the view from `fx,fy,fz` (forward) or else `lx,ly,lz` (look-at
// point); `ux,uy,uz` (up; default the level up); `fov` (degrees; default 60). Lines end with \n
// or \r\n; empty lines are skipped; every row has the header's count of numbers. Errors carry
// the line and column ("a.csv:7:3: px: not a number"); at most kMaxImportSamples rows.
Diagnostics readCsvPoses(std::string_view text, std::vector<PoseSample>& out);

}  // namespace campath

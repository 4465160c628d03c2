#include "campath/export/csv_export.h"

#include <cstdio>

namespace campath {

const char* csvHeader(CsvColumns columns) {
    return columns == CsvColumns::Full ? kCsvFramesHeader : "time,px,py,pz,lx,ly,lz";
}

void appendCsvRow(std::string& out, const FrameSample& f, CsvColumns columns) {
    const CameraPose& p = f.pose;
    char line[768];
    const int len =
        columns == CsvColumns::Full
            ? std::snprintf(line, sizeof line,
                            "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                            f.time, p.position.x, p.position.y, p.position.z, p.lookAt.x, p.lookAt.y, p.lookAt.z,
                            p.frame.forward.x, p.frame.forward.y, p.frame.forward.z, p.frame.up.x, p.frame.up.y,
                            p.frame.up.z, p.fov)
            : std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", f.time, p.position.x,
                            p.position.y, p.position.z, p.lookAt.x, p.lookAt.y, p.lookAt.z);
    if (len > 0) out.append(line, static_cast<std::size_t>(len));
}

std::string csvFrames(const std::vector<FrameSample>& frames) {
    std::string out = kCsvFramesHeader;
    out += '\n';
    out.reserve(out.size() + frames.size() * 320);
    for (const FrameSample& f : frames) appendCsvRow(out, f, CsvColumns::Full);
    return out;
}

}  // namespace campath

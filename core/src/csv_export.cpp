#include "campath/csv_export.h"

#include <cstdio>

namespace campath {

std::string csvFrames(const std::vector<FrameSample>& frames) {
    std::string out = kCsvFramesHeader;
    out += '\n';
    out.reserve(out.size() + frames.size() * 320);
    char line[768];
    for (const FrameSample& f : frames) {
        const CameraPose& p = f.pose;
        const int len = std::snprintf(
            line, sizeof line,
            "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", f.time,
            p.position.x, p.position.y, p.position.z, p.lookAt.x, p.lookAt.y, p.lookAt.z, p.frame.forward.x,
            p.frame.forward.y, p.frame.forward.z, p.frame.up.x, p.frame.up.y, p.frame.up.z, p.fov);
        if (len > 0) out.append(line, static_cast<std::size_t>(len));
    }
    return out;
}

}  // namespace campath

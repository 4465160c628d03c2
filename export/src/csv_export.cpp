#include "campath/export/csv_export.h"

#include <charconv>
#include <initializer_list>

namespace campath {

const char* csvHeader(CsvColumns columns) {
    return columns == CsvColumns::Full ? kCsvFramesHeader : "time,px,py,pz,lx,ly,lz";
}

namespace {

// Appends `values` as %.17g numbers separated by ',' and a final "\n". std::to_chars with
// general format and precision 17 writes exactly what printf("%.17g") writes (the standard
// defines it so) without the locale and format-string work: about 4x faster.
void appendNumbers(std::string& out, std::initializer_list<double> values) {
    char line[32 * 16];
    char* at = line;
    for (const double v : values) {
        if (at != line) *at++ = ',';
        at = std::to_chars(at, line + sizeof line, v, std::chars_format::general, 17).ptr;
    }
    *at++ = '\n';
    out.append(line, static_cast<std::size_t>(at - line));
}

}  // namespace

void appendCsvRow(std::string& out, const FrameSample& f, CsvColumns columns) {
    const CameraPose& p = f.pose;
    if (columns == CsvColumns::Full)
        appendNumbers(out, {f.time, p.position.x, p.position.y, p.position.z, p.lookAt.x, p.lookAt.y, p.lookAt.z,
                            p.frame.forward.x, p.frame.forward.y, p.frame.forward.z, p.frame.up.x, p.frame.up.y,
                            p.frame.up.z, p.fov});
    else
        appendNumbers(out, {f.time, p.position.x, p.position.y, p.position.z, p.lookAt.x, p.lookAt.y, p.lookAt.z});
}

std::string csvFrames(const std::vector<FrameSample>& frames) {
    std::string out = kCsvFramesHeader;
    out += '\n';
    out.reserve(out.size() + frames.size() * 320);
    for (const FrameSample& f : frames) appendCsvRow(out, f, CsvColumns::Full);
    return out;
}

}  // namespace campath

#include "campath/export/csv_import.h"

#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>

#include <glm/geometric.hpp>

#include "campath/detail/frame_track.h"

namespace campath {
namespace {

using Code = Diagnostic::Code;

// The columns the reader knows, in the order of kNames.
enum Column { T, PX, PY, PZ, LX, LY, LZ, FX, FY, FZ, UX, UY, UZ, FOV, kColumns };
constexpr std::array<const char*, kColumns> kNames = {"time", "px", "py", "pz", "lx", "ly", "lz",
                                                      "fx",   "fy", "fz", "ux", "uy", "uz", "fov"};
// Most columns a header may have (unknown ones are skipped).
constexpr std::size_t kMaxCsvColumns = 256;

Diagnostic at(Code code, std::size_t line, std::size_t column, std::string field, std::string message) {
    Diagnostic d = Diagnostic::atField(Diagnostic::Severity::Error, code, std::move(field), std::move(message));
    d.line = line;
    d.column = column;
    return d;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

}  // namespace

Diagnostics readCsvPoses(std::string_view text, std::vector<PoseSample>& out) {
    Diagnostics d;
    out.clear();
    std::array<std::optional<std::size_t>, kColumns> where{};  // field index of each known column
    std::size_t fields = 0;
    std::size_t line = 0, pos = 0;
    bool header = true;
    std::vector<double> values;
    while (pos < text.size()) {
        const std::size_t end = std::min(text.find('\n', pos), text.size());
        const std::string_view row = trim(text.substr(pos, end - pos));
        pos = end + 1;
        ++line;
        if (row.empty()) continue;
        // Split on ',' without allocating per field.
        std::size_t count = 0, start = 0;
        values.clear();
        for (;;) {
            const std::size_t comma = std::min(row.find(',', start), row.size());
            const std::string_view cell = trim(row.substr(start, comma - start));
            ++count;
            if (header) {
                if (count > kMaxCsvColumns) {
                    d.push_back(at(Code::TooMany, line, count, "", "more than 256 columns"));
                    return d;
                }
                for (std::size_t c = 0; c < kColumns; ++c)
                    if (cell == kNames[c]) {
                        if (where[c]) {
                            d.push_back(at(Code::DuplicateKey, line, count, std::string(cell), "column given twice"));
                            return d;
                        }
                        where[c] = count - 1;
                    }
            } else {
                if (count > fields) {
                    d.push_back(at(Code::Invalid, line, count, "",
                                   "has more than the header's " + std::to_string(fields) + " columns"));
                    return d;
                }
                double v = 0.0;
                const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
                if (ec != std::errc() || ptr != cell.data() + cell.size() || cell.empty()) {
                    std::string name = "column " + std::to_string(count);
                    for (std::size_t c = 0; c < kColumns; ++c)
                        if (where[c] == count - 1) name = kNames[c];
                    d.push_back(at(cell.empty() ? Code::Missing : Code::WrongType, line, count, name,
                                   ec == std::errc::result_out_of_range ? "number out of range" : "not a number"));
                    return d;
                }
                values.push_back(v);
            }
            if (comma >= row.size()) break;
            start = comma + 1;
        }
        if (header) {
            header = false;
            fields = count;
            for (const Column c : {T, PX, PY, PZ})
                if (!where[c]) {
                    d.push_back(at(Code::Missing, line, 1, kNames[c], "the header has no column '" + std::string(kNames[c]) + "'"));
                    return d;
                }
            const bool forward = where[FX] && where[FY] && where[FZ];
            const bool lookAt = where[LX] && where[LY] && where[LZ];
            if (!forward && !lookAt) {
                d.push_back(at(Code::Missing, line, 1, "", "the header needs fx,fy,fz (forward) or lx,ly,lz (look-at)"));
                return d;
            }
            continue;
        }
        if (count < fields) {
            d.push_back(at(Code::Missing, line, count, "", "has " + std::to_string(count) + " of the header's " +
                                                                std::to_string(fields) + " columns"));
            return d;
        }
        if (out.size() >= kMaxImportSamples) {
            d.push_back(at(Code::TooMany, line, 1, "", "more than " + std::to_string(kMaxImportSamples) + " rows"));
            return d;
        }
        const auto get = [&](Column c, double fallback) { return where[c] ? values[*where[c]] : fallback; };
        PoseSample p;
        p.time = get(T, 0.0);
        p.position = {get(PX, 0.0), get(PY, 0.0), get(PZ, 0.0)};
        glm::dvec3 f;
        if (where[FX] && where[FY] && where[FZ]) {
            f = {get(FX, 0.0), get(FY, 0.0), get(FZ, -1.0)};
            if (where[LX] && where[LY] && where[LZ])
                p.lookDistance = glm::length(glm::dvec3(get(LX, 0.0), get(LY, 0.0), get(LZ, 0.0)) - p.position);
        } else {
            f = glm::dvec3(get(LX, 0.0), get(LY, 0.0), get(LZ, 0.0)) - p.position;
            p.lookDistance = glm::length(f);
        }
        const double fl = glm::length(f);
        if (!(fl > 0.0) || !std::isfinite(fl)) {
            d.push_back(at(Code::Invalid, line, 1, "", "no view direction (forward is zero, or look-at equals position)"));
            return d;
        }
        p.forward = f / fl;
        glm::dvec3 u = where[UX] && where[UY] && where[UZ] ? glm::dvec3(get(UX, 0.0), get(UY, 1.0), get(UZ, 0.0))
                                                          : glm::cross(levelRight(p.forward), p.forward);
        // Written with 17 digits the up vector is perpendicular to ~1e-16; remove what is left.
        u -= glm::dot(u, p.forward) * p.forward;
        const double ul = glm::length(u);
        if (!(ul > 1e-6) || !std::isfinite(ul)) {
            d.push_back(at(Code::Invalid, line, 1, "up", "up is zero or parallel to the view direction"));
            return d;
        }
        p.up = u / ul;
        p.fov = get(FOV, 60.0);
        out.push_back(p);
    }
    if (header) d.push_back(Diagnostic::atField(Diagnostic::Severity::Error, Code::Missing, "", "empty: no header line"));
    return d;
}

}  // namespace campath

#include "campath/bake_budget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace campath {
namespace {

bool usesSampledTable(const PathSettings& settings) {
    return settings.arcLength == ArcLengthMethod::Table || settings.arcLength == ArcLengthMethod::TableLerp;
}

}  // namespace

double estimatedTableBytes(const PathSettings& settings, std::size_t segmentCount) {
    if (!usesSampledTable(settings)) return 0.0;
    const int samples = std::clamp(settings.arcLengthSamples, 1, kMaxArcLengthSamples);
    return static_cast<double>(segmentCount) * (samples + 1.0) * kArcLengthEntryBytes;
}

int affordableArcLengthSamples(const PathSettings& settings, std::size_t segmentCount) {
    const int samples = std::clamp(settings.arcLengthSamples, 1, kMaxArcLengthSamples);
    if (estimatedTableBytes(settings, segmentCount) <= kMaxBakeBytes) return samples;
    const double perSegment = kMaxBakeBytes / (static_cast<double>(segmentCount) * kArcLengthEntryBytes);
    return std::clamp(static_cast<int>(std::floor(perSegment)) - 1, 1, samples);
}

std::optional<Diagnostic> checkBakeBudget(const PathSettings& settings, std::size_t segmentCount) {
    const double bytes = estimatedTableBytes(settings, segmentCount);
    if (bytes <= kMaxBakeBytes) return std::nullopt;
    char size[32];
    if (bytes >= 1e9) std::snprintf(size, sizeof size, "%.1f GB", bytes / 1e9);
    else std::snprintf(size, sizeof size, "%.0f MB", bytes / 1e6);
    const int affordable = affordableArcLengthSamples(settings, segmentCount);
    const std::string segments = std::to_string(segmentCount);
    return Diagnostic::atField(Diagnostic::Severity::Error, Diagnostic::Code::OverBudget, "settings.arcLengthSamples",
                               std::to_string(settings.arcLengthSamples) + " samples x " + segments + " segments needs ~" +
                                   size + ", over the 1 GiB budget (at most " + std::to_string(affordable) +
                                   " samples for " + segments + " segments, or arcLength \"accurate\")");
}

}  // namespace campath

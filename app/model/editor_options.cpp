#include "model/editor_options.h"

#include <cmath>
#include <cstdlib>

namespace app {
namespace {

bool parseCount(const std::string& s, int& out) {
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || v < 1 || v > 1000000) return false;
    out = static_cast<int>(v);
    return true;
}

}  // namespace

std::optional<EditorOptions> parseEditorOptions(const std::vector<std::string>& args, std::string& error) {
    EditorOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        const bool hasValue = i + 1 < args.size();
        if (a == "--screenshot") {
            if (!hasValue) return error = "--screenshot needs an output file", std::nullopt;
            o.screenshotPath = args[++i];
        } else if (a == "--frames") {
            if (!hasValue || !parseCount(args[++i], o.frames)) return error = "--frames needs a count >= 1", std::nullopt;
        } else if (a == "--bench-frames") {
            if (!hasValue || !parseCount(args[++i], o.benchFrames))
                return error = "--bench-frames needs a count >= 1", std::nullopt;
        } else if (a == "--bench-edit") {
            const std::optional<BenchEdit> edit = hasValue ? parseBenchEdit(args[++i]) : std::nullopt;
            if (!edit) return error = "--bench-edit needs what to edit: velocity or gizmo", std::nullopt;
            o.benchEdit = *edit;
        } else if (a == "--scene") {
            if (!hasValue || args[i + 1].empty()) return error = "--scene needs a model file", std::nullopt;
            o.scenePath = args[++i];
        } else if (a == "--full-detail") {
            o.fullDetail = true;
        } else if (a == "--overview") {
            o.overview = true;
        } else if (a == "--splats-as-points") {
            o.splatsAsPoints = true;
        } else if (a == "--look-through") {
            o.lookThrough = true;
        } else if (a == "--time") {
            char* end = nullptr;
            if (hasValue) o.time = std::strtod(args[++i].c_str(), &end);
            if (!hasValue || end == args[i].c_str() || *end != '\0' || !std::isfinite(o.time) || o.time < 0.0)
                return error = "--time needs seconds >= 0", std::nullopt;
        } else if (a == "--autosave-seconds") {
            char* end = nullptr;
            if (hasValue) o.autosaveSeconds = std::strtod(args[++i].c_str(), &end);
            if (!hasValue || end == args[i].c_str() || *end != '\0' || !(o.autosaveSeconds > 0.0 && o.autosaveSeconds <= 86400.0))
                return error = "--autosave-seconds needs seconds in (0, 86400]", std::nullopt;
        } else if (!a.empty() && a[0] == '-') {
            return error = "unknown option " + a, std::nullopt;
        } else if (o.file.empty()) {
            o.file = a;
        } else {
            return error = "only one FILE can be opened", std::nullopt;
        }
    }
    if (o.benchEdit != BenchEdit::None && o.benchFrames == 0)
        return error = "--bench-edit needs --bench-frames N", std::nullopt;
    return o;
}

}  // namespace app

#include "cli/command_line.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "campath/document_check.h"
#include "campath/scene_file.h"

namespace app {

std::optional<campath::CameraPath> loadPathForCommand(const std::string& file) {
    const campath::LoadResult loaded = campath::loadSceneFile(file);
    for (const campath::Diagnostic& d : loaded.diagnostics)
        if (d.severity == campath::Diagnostic::Severity::Warning) std::cerr << "warning: " << d.text() << "\n";
    if (const campath::Diagnostic* e = campath::firstError(loaded.diagnostics)) {
        std::cerr << "error: " << e->text() << "\n";
        return std::nullopt;
    }
    campath::CameraPath path(*loaded.document);
    // The editor judges its document by the same check (status bar, Save).
    const campath::Diagnostics baked = campath::checkDocument(*loaded.document, path);
    for (const campath::Diagnostic& d : baked)
        if (d.severity == campath::Diagnostic::Severity::Warning) std::cerr << "warning: " << file << ": " << d.text() << "\n";
    if (const campath::Diagnostic* e = campath::firstError(baked)) {
        std::cerr << "error: " << file << ": " << e->text() << "\n";
        return std::nullopt;
    }
    return path;
}

std::optional<double> parsePositiveNumber(const std::string& text) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (errno != 0 || end == text.c_str() || *end != '\0' || !std::isfinite(v) || v <= 0.0) return std::nullopt;
    return v;
}

std::optional<int> parseImageSide(const std::string& text, int max) {
    if (text.empty() || text.size() > 6) return std::nullopt;
    for (const char ch : text)
        if (ch < '0' || ch > '9') return std::nullopt;
    const int v = std::atoi(text.c_str());
    if (v < 1 || v > max) return std::nullopt;
    return v;
}

std::optional<long long> parseWholeNumber(const std::string& text, long long min, long long max) {
    if (text.empty() || text.size() > 18) return std::nullopt;
    long long v = 0;
    for (const char ch : text) {
        if (ch < '0' || ch > '9') return std::nullopt;
        v = v * 10 + (ch - '0');
    }
    if (v < min || v > max) return std::nullopt;
    return v;
}

std::optional<ImageSize> parseImageSize(const std::string& text, int max) {
    const std::size_t x = text.find_first_of("xX");
    if (x == std::string::npos) return std::nullopt;
    const auto w = parseImageSide(text.substr(0, x), max);
    const auto h = parseImageSide(text.substr(x + 1), max);
    if (!w || !h) return std::nullopt;
    return ImageSize{*w, *h};
}

bool wantsHelp(const std::vector<std::string>& args) {
    for (const std::string& a : args)
        if (a == "--help" || a == "-h") return true;
    return false;
}

int usageError(const std::string& message, const char* help) {
    std::cerr << "camera-editor: " << message << "\n" << help;
    return 2;
}

}  // namespace app

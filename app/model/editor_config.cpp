#include "model/editor_config.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "campath/atomic_file.h"

namespace app {
namespace {

const char* kFileName = "editor.ini";

bool parseBool(const std::string& s, bool& out) {
    if (s != "0" && s != "1") return false;
    out = s == "1";
    return true;
}

// The "panel.NAME" keys and the flags they set.
struct PanelKey {
    const char* key;
    bool PanelVisibility::*flag;
};
constexpr PanelKey kPanelKeys[] = {
    {"panel.viewport", &PanelVisibility::viewport}, {"panel.sheet", &PanelVisibility::sheet},
    {"panel.keyframes", &PanelVisibility::keyframes}, {"panel.velocity", &PanelVisibility::velocity},
    {"panel.timeline", &PanelVisibility::timeline},
    {"panel.settings", &PanelVisibility::settings},
};

bool parseInt(const std::string& s, int& out) {
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (end == s.c_str() || *end != '\0' || v < 0 || v > 100000) return false;
    out = static_cast<int>(v);
    return true;
}

}  // namespace

std::string configFolder() {
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
        return (std::filesystem::path(xdg) / "camera-editor").string();
    if (const char* home = std::getenv("HOME"); home && *home)
        return (std::filesystem::path(home) / ".config" / "camera-editor").string();
    return {};
}

std::string formatConfig(const EditorConfig& c) {
    std::ostringstream out;
    out << "# camera-editor settings, rewritten on exit\n";
    out << "windowWidth=" << c.windowWidth << "\n";
    out << "windowHeight=" << c.windowHeight << "\n";
    for (const PanelKey& p : kPanelKeys) out << p.key << "=" << (c.panels.*p.flag ? 1 : 0) << "\n";
    out << "view.splatsAsPoints=" << (c.splatsAsPoints ? 1 : 0) << "\n";
    for (const std::string& r : c.recentFiles) out << "recent=" << r << "\n";
    return out.str();
}

EditorConfig parseConfig(const std::string& text) {
    EditorConfig c;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        const auto eq = line.find('=');
        if (eq == std::string::npos) continue;
        const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
        int i = 0;
        bool b = false;
        if (key == "windowWidth" && parseInt(value, i)) c.windowWidth = std::max(i, 320);
        else if (key == "windowHeight" && parseInt(value, i)) c.windowHeight = std::max(i, 240);
        else if (key.rfind("panel.", 0) == 0 && parseBool(value, b)) {
            for (const PanelKey& p : kPanelKeys)
                if (key == p.key) c.panels.*p.flag = b;
        } else if (key == "view.splatsAsPoints" && parseBool(value, b)) {
            c.splatsAsPoints = b;
        } else if (key == "recent" && !value.empty() && c.recentFiles.size() < kMaxRecentFiles)
            c.recentFiles.push_back(value);
    }
    return c;
}

EditorConfig loadConfig() {
    const std::string folder = configFolder();
    if (folder.empty()) return {};
    // Not a regular file (a FIFO would block the start forever): the defaults.
    std::error_code ec;
    if (!std::filesystem::is_regular_file(std::filesystem::path(folder) / kFileName, ec)) return {};
    std::ifstream in(std::filesystem::path(folder) / kFileName);
    if (!in) return {};
    std::ostringstream text;
    text << in.rdbuf();
    return parseConfig(text.str());
}

bool saveConfig(const EditorConfig& config) {
    const std::string folder = configFolder();
    if (folder.empty()) return false;
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    const std::filesystem::path file = std::filesystem::path(folder) / kFileName;
    return campath::writeFileAtomically(file.string(), formatConfig(config)).ok;
}

void rememberRecentFile(EditorConfig& config, const std::string& path) {
    auto& r = config.recentFiles;
    r.erase(std::remove(r.begin(), r.end(), path), r.end());
    r.insert(r.begin(), path);
    if (r.size() > kMaxRecentFiles) r.resize(kMaxRecentFiles);
}

}  // namespace app

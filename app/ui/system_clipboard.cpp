#include "ui/system_clipboard.h"

#include <imgui.h>

namespace app {

std::string SystemClipboard::text() {
    const char* t = ImGui::GetClipboardText();
    return t ? std::string(t) : std::string();
}

void SystemClipboard::setText(const std::string& text) { ImGui::SetClipboardText(text.c_str()); }

Clipboard& systemClipboard() {
    static SystemClipboard clipboard;
    return clipboard;
}

}  // namespace app

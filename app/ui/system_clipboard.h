#pragma once
#include "model/selection_edits.h"

namespace app {

// The system clipboard through Dear ImGui (its GLFW backend uses glfwSetClipboardString and
// glfwGetClipboardString), for the Edit menu's copy, cut and paste. Needs an ImGui context.
class SystemClipboard : public Clipboard {
public:
    std::string text() override;
    void setText(const std::string& text) override;
};

// The one instance the menus and shortcuts use.
Clipboard& systemClipboard();

}  // namespace app

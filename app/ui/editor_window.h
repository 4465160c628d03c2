#pragma once
#include <string>
#include <vector>

#include "ui/gui_renderer.h"

struct GLFWwindow;

namespace app {

struct EditorState;

// Background of the panels. Docked panel windows draw no background of their own: the frame is
// cleared to this colour first, which saves software GL (llvmpipe) a blended layer over most of
// the window.
inline constexpr float kPanelBackground[4] = {0.075f, 0.078f, 0.086f, 1.0f};

// The GLFW window with its OpenGL 3.3 core context and the Dear ImGui context over it (docking
// on, multi-viewports off; fonts and style sizes scaled by the window's content scale). Key
// presses are queued into state.keyPresses; closing the window asks the editor to quit.
class EditorWindow {
public:
    // Create a width x height window (screen coordinates) titled "camera-editor"; `vsync` syncs
    // swaps to the display. False with `error` set when there is no display or no GL 3.3.
    bool open(EditorState& state, int width, int height, bool vsync, std::string& error);
    void close();

    // Wait for input (up to a quarter second) when the editor is idle, else just poll.
    void pollEvents(bool idle);
    // Start an ImGui frame.
    void beginFrame();
    // Draw ImGui's frame over the back buffer (lists with draw callbacks, the viewport's, are
    // always drawn: see GuiRenderer).
    void renderGui();
    void swapBuffers();
    // Wall time of the last input event (glfwGetTime seconds).
    double lastInputTime() const { return lastInput_; }

    void setTitle(const std::string& title);
    // Sizes of the window (screen coordinates) and of its framebuffer (pixels).
    void windowSize(int& width, int& height) const;
    void framebufferSize(int& width, int& height) const;
    // Content scale of the window (1 on a standard-DPI screen): fonts and style sizes use it.
    float contentScale() const { return contentScale_; }
    // True once the user asked to close the window (then cleared).
    bool takeCloseRequest();

    GLFWwindow* handle() const { return window_; }

private:
    static void keyCallback(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void inputCallback(GLFWwindow* window);

    GLFWwindow* window_ = nullptr;
    EditorState* state_ = nullptr;
    std::string title_;
    double lastInput_ = 0.0;
    bool imgui_ = false;
    float contentScale_ = 1.0f;
    GuiRenderer guiRenderer_;  // ImGui's draw data to GL, keeping the pixels of unchanged panels
};

}  // namespace app

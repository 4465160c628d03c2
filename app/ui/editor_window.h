#pragma once
#include <string>
#include <vector>

#include "ui/gui_renderer.h"

struct GLFWwindow;

namespace app {

struct EditorState;

// The GLFW window with its OpenGL 3.3 core context and the Dear ImGui context over it. Key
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
    // Draw ImGui's frame over the back buffer. [sceneMin, sceneMax): where the 3D view is (ImGui
    // display coordinates; empty: nowhere), whose pixels change every frame.
    void renderGui(ImVec2 sceneMin, ImVec2 sceneMax);
    void swapBuffers();
    // Wall time of the last input event (glfwGetTime seconds).
    double lastInputTime() const { return lastInput_; }

    void setTitle(const std::string& title);
    // Sizes of the window (screen coordinates) and of its framebuffer (pixels).
    void windowSize(int& width, int& height) const;
    void framebufferSize(int& width, int& height) const;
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
    GuiRenderer guiRenderer_;  // ImGui's draw data to GL, keeping the pixels of unchanged panels
};

}  // namespace app

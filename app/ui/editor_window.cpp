#include "ui/editor_window.h"

#include <filesystem>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <ImGuizmo.h>
#include <implot.h>

#include "model/editor_state.h"

namespace app {
namespace {

const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr float kFontSize = 15.0f;

// The style, its sizes scaled by `scale` (the window's content scale).
void setStyle(float scale) {
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0.0f;
    // Square corners and no anti-aliased fills: far fewer triangles for software GL (llvmpipe).
    style.FrameRounding = 0.0f;
    style.GrabRounding = 0.0f;
    style.ChildRounding = 0.0f;
    style.PopupRounding = 0.0f;
    style.ScrollbarRounding = 0.0f;
    style.TabRounding = 0.0f;
    style.AntiAliasedFill = false;
    style.WindowBorderSize = 1.0f;
    style.ItemSpacing = ImVec2(6, 5);
    // Transparent window backgrounds (popups, tooltips and modals keep theirs): the frame is
    // cleared to kPanelBackground (floating panels push an opaque one, ui/editor_frame).
    style.Colors[ImGuiCol_WindowBg] = ImVec4(0, 0, 0, 0);
    style.ScaleAllSizes(scale);
    style.FontScaleDpi = scale;
}

}  // namespace

void EditorWindow::keyCallback(GLFWwindow* window, int key, int, int action, int mods) {
    auto* self = static_cast<EditorWindow*>(glfwGetWindowUserPointer(window));
    if (!self) return;
    self->lastInput_ = glfwGetTime();
    const bool repeatable = key == GLFW_KEY_PAGE_UP || key == GLFW_KEY_PAGE_DOWN || key == GLFW_KEY_Z || key == GLFW_KEY_Y;
    if (action == GLFW_PRESS || (action == GLFW_REPEAT && repeatable)) self->state_->keyPresses.push_back({key, mods});
}

void EditorWindow::inputCallback(GLFWwindow* window) {
    if (auto* self = static_cast<EditorWindow*>(glfwGetWindowUserPointer(window))) self->lastInput_ = glfwGetTime();
}

bool EditorWindow::open(EditorState& state, int width, int height, bool vsync, std::string& error) {
    state_ = &state;
    if (!glfwInit()) {
        error = "cannot start GLFW (is there a display? try xvfb-run)";
        return false;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    // The 3D view is drawn straight into the window: the depth-stencil format of the splats'
    // reduced-resolution pass (gfx/splat_renderer copies depth both ways).
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 8);
    window_ = glfwCreateWindow(width, height, "camera-editor", nullptr, nullptr);
    if (!window_) {
        error = "cannot create a window with OpenGL 3.3 core";
        glfwTerminate();
        return false;
    }
    glfwMakeContextCurrent(window_);
    // glad's function pointers are process-wide: loaded after each context is made current (here,
    // and in OffscreenRenderer::open for the hidden render window's context).
    if (!gladLoadGL(glfwGetProcAddress)) {
        error = "cannot load the OpenGL functions";
        glfwDestroyWindow(window_);
        window_ = nullptr;
        glfwTerminate();
        return false;
    }
    glfwSwapInterval(vsync ? 1 : 0);
    glfwSetWindowUserPointer(window_, this);
    // Installed before ImGui's backend, which chains to them.
    glfwSetKeyCallback(window_, keyCallback);
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int, int, int) { inputCallback(w); });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double, double) { inputCallback(w); });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double) { inputCallback(w); });
    glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
        auto* self = static_cast<EditorWindow*>(glfwGetWindowUserPointer(w));
        if (!self) return;
        inputCallback(w);
        for (int i = 0; i < count; ++i) self->state_->droppedFiles.emplace_back(paths[i]);
    });

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImPlot::CreateContext();
    // A little room around fitted curves, so the highest key's point is not cut by the frame.
    ImPlot::GetStyle().FitPadding = ImVec2(0.02f, 0.1f);
    ImGuiIO& io = ImGui::GetIO();
    // The docking layout is read and written by ui/dock_layout (layout.ini in the config folder,
    // written atomically; never in automated runs), not by ImGui in the working directory.
    io.IniFilename = nullptr;
    io.ConfigFlags |= ImGuiConfigFlags_DockingEnable;  // multi-viewports (OS windows) stay off
    // Dragging in a window's content is the panel's (the 3D view's look and orbit, the curves):
    // windows move by their title bar or tab only.
    io.ConfigWindowsMoveFromTitleBarOnly = true;
    std::error_code ec;
    if (std::filesystem::exists(kFont, ec)) io.Fonts->AddFontFromFileTTF(kFont, kFontSize);
    // glfwGetWindowContentScale (the backend's helper returns 1 on macOS, where the framebuffer
    // scale already does it).
    contentScale_ = ImGui_ImplGlfw_GetContentScaleForWindow(window_);
    if (!(contentScale_ > 0.0f)) contentScale_ = 1.0f;
    setStyle(contentScale_);
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    imgui_ = true;
    lastInput_ = glfwGetTime();
    return true;
}

void EditorWindow::close() {
    if (imgui_) {
        guiRenderer_.destroy();
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImPlot::DestroyContext();
        ImGui::DestroyContext();
        imgui_ = false;
    }
    if (window_) {
        glfwDestroyWindow(window_);
        window_ = nullptr;
        glfwTerminate();
    }
}

void EditorWindow::pollEvents(bool idle) {
    // A key pressed and released within one poll is still down for one frame: ImGui's input queue
    // spreads such events over frames (io.ConfigInputTrickleEventQueue, on by default).
    if (idle) glfwWaitEventsTimeout(0.25);
    else glfwPollEvents();
}

void EditorWindow::beginFrame() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ImGuizmo::BeginFrame();
}

void EditorWindow::renderGui() {
    ImDrawData* data = ImGui::GetDrawData();
    // ImGui 1.92 builds the font atlas as glyphs are needed and asks the renderer to create,
    // update or replace its texture (ImGuiBackendFlags_RendererHasTextures). Done here, before
    // drawing, so that each new atlas texture gets nearest filtering before it is first used: text
    // is drawn pixel-aligned, so it looks the same, and software GL (llvmpipe) samples it several
    // times faster for every GUI pixel. The backend then finds nothing left to update.
    if (data->Textures)
        for (ImTextureData* texture : *data->Textures) {
            if (texture->Status == ImTextureStatus_OK) continue;
            ImGui_ImplOpenGL3_UpdateTexture(texture);
            if (texture->Status != ImTextureStatus_OK || texture->TexID == ImTextureID_Invalid) continue;
            glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture->TexID));
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glBindTexture(GL_TEXTURE_2D, 0);
        }
    guiRenderer_.render(data);
}

void EditorWindow::swapBuffers() { glfwSwapBuffers(window_); }

void EditorWindow::setTitle(const std::string& title) {
    if (title == title_) return;
    title_ = title;
    glfwSetWindowTitle(window_, title.c_str());
}

void EditorWindow::windowSize(int& width, int& height) const { glfwGetWindowSize(window_, &width, &height); }
void EditorWindow::framebufferSize(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

bool EditorWindow::takeCloseRequest() {
    if (!glfwWindowShouldClose(window_)) return false;
    glfwSetWindowShouldClose(window_, GLFW_FALSE);
    return true;
}

}  // namespace app

// app::GuiRenderer against ImGui's OpenGL3 backend drawing the same frames: the pixels must be the
// same in every frame while windows stay, change, move, open, and while the "3D view" one of them
// shows changes under an unchanged draw list (copied in by a draw callback, as the editor's
// viewport window does). Runs under Xvfb (tests/support/with_xvfb.sh, see CMakeLists.txt).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "ui/gui_renderer.h"

namespace {

// Size of the test window (pixels).
constexpr int kWidth = 640;
constexpr int kHeight = 360;
// Background the frame is cleared to (RGBA).
constexpr float kBackground[4] = {0.075f, 0.078f, 0.086f, 1.0f};
// Size of the stand-in for the 3D view's texture (pixels).
constexpr int kSceneWidth = 300;
constexpr int kSceneHeight = 290;

// The stand-in for the 3D view: a texture with a framebuffer, cleared to another colour in every
// frame (the editor draws the scene into its texture the same way, after the GUI is built).
struct LiveTexture {
    GLuint texture = 0, framebuffer = 0;
    LiveTexture() {
        glGenTextures(1, &texture);
        glBindTexture(GL_TEXTURE_2D, texture);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kSceneWidth, kSceneHeight, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
        glGenFramebuffers(1, &framebuffer);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
        REQUIRE(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    ~LiveTexture() {
        glDeleteFramebuffers(1, &framebuffer);
        glDeleteTextures(1, &texture);
    }
    ImTextureID id() const { return static_cast<ImTextureID>(texture); }
    // Draw callback: copy it to its place in the default framebuffer (the scene window's content).
    static void blit(const ImDrawList*, const ImDrawCmd* cmd) {
        const LiveTexture& self = *static_cast<const LiveTexture*>(cmd->UserCallbackData);
        const int x = 330, y = kHeight - 10 - kSceneHeight;
        // The backend sets no scissor for a callback: clip to the command's rectangle ourselves.
        const ImVec4 clip = cmd->ClipRect;
        glEnable(GL_SCISSOR_TEST);
        glScissor(static_cast<GLint>(clip.x), kHeight - static_cast<GLint>(clip.w), static_cast<GLsizei>(clip.z - clip.x),
                  static_cast<GLsizei>(clip.w - clip.y));
        glBindFramebuffer(GL_READ_FRAMEBUFFER, self.framebuffer);
        glBlitFramebuffer(0, 0, kSceneWidth, kSceneHeight, x, y, x + kSceneWidth, y + kSceneHeight,
                          GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    }
    // Fill it with this frame's colour.
    void update(int frame) const {
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        glViewport(0, 0, kSceneWidth, kSceneHeight);
        glClearColor(0.2f + 0.05f * static_cast<float>(frame % 10), 0.5f, 0.7f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
};

// A GL 3.3 window with an ImGui context using the OpenGL3 backend (no platform backend: the
// display size is set by hand).
struct GuiContext {
    GLFWwindow* window = nullptr;
    GuiContext() {
        REQUIRE(glfwInit());
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        window = glfwCreateWindow(kWidth, kHeight, "gui_renderer_tests", nullptr, nullptr);
        REQUIRE(window);
        glfwMakeContextCurrent(window);
        REQUIRE(gladLoadGL(glfwGetProcAddress));
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;
        ImGui::GetIO().DisplaySize = ImVec2(kWidth, kHeight);
        ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
        REQUIRE(ImGui_ImplOpenGL3_Init("#version 330 core"));
    }
    ~GuiContext() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui::DestroyContext();
        glfwDestroyWindow(window);
        glfwTerminate();
    }
};

// Enough text for a list of several hundred triangles.
void manyLines(const char* word, int count) {
    for (int i = 0; i < count; ++i) ImGui::Text("%s %d: the quick brown fox", word, i);
}

// How the scene window shows the live texture.
enum class Show { Callback, Image };

// The frame's windows; `frame` decides what changes. `scene`: the live texture.
void buildFrame(int frame, const LiveTexture& scene, Show show) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings;
    // Moves by 5 pixels from frame 15 on; its text changes in frames 4 and 5.
    ImGui::SetNextWindowPos(ImVec2(frame >= 15 ? 15.0f : 10.0f, 10));
    ImGui::SetNextWindowSize(ImVec2(300, 330));
    ImGui::Begin("Panel", nullptr, fixed);
    // Drawn by the parent under its child; its colour changes from frame 8 on.
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(p.x, p.y + 150), ImVec2(p.x + 280, p.y + 300),
                                              frame >= 8 ? IM_COL32(90, 40, 40, 255) : IM_COL32(40, 40, 90, 255));
    manyLines(frame == 4 || frame == 5 ? "changed" : "line", 8);
    ImGui::SetCursorScreenPos(ImVec2(p.x + 10, p.y + 160));
    ImGui::BeginChild("child", ImVec2(260, 130), true);
    manyLines("child", 12);
    ImGui::EndChild();
    ImGui::End();

    // The viewport: the live texture, and an overlay of text over it in the same list (the same
    // every frame, while the texture is not).
    ImGui::SetNextWindowPos(ImVec2(330, 10));
    ImGui::SetNextWindowSize(ImVec2(kSceneWidth, kSceneHeight));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::Begin("Scene", nullptr, fixed | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoDecoration);
    ImGui::PopStyleVar();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    if (show == Show::Callback) ImGui::GetWindowDrawList()->AddCallback(LiveTexture::blit, const_cast<LiveTexture*>(&scene));
    else ImGui::Image(ImTextureRef(scene.id()), ImVec2(kSceneWidth, kSceneHeight), ImVec2(0, 1), ImVec2(1, 0));
    ImGui::SetCursorScreenPos(origin);
    manyLines("over the scene", 14);
    ImGui::End();
    // A tooltip over the panel in frames 10 to 13 (ImGui shows it from its second frame on).
    if (frame >= 10 && frame <= 13) {
        ImGui::SetNextWindowPos(ImVec2(100, 100));
        ImGui::BeginTooltip();
        ImGui::TextUnformatted("a tooltip over the panel");
        ImGui::EndTooltip();
    }
    ImGui::Render();
}

// Clear the frame.
void clearFrame() {
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, kWidth, kHeight);
    glClearColor(kBackground[0], kBackground[1], kBackground[2], kBackground[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

std::vector<unsigned char> readFrame() {
    std::vector<unsigned char> pixels(static_cast<std::size_t>(kWidth) * kHeight * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    return pixels;
}


// What 20 frames drawn through a GuiRenderer did, the scene shown as `show` says, compared with
// the backend drawing the same frames.
struct Run {
    std::vector<int> copied;               // per frame: lists copied back instead of drawn
    std::vector<std::size_t> differing;    // per frame: bytes that differ from the backend's frame
};

Run runFrames(const GuiContext& context, const LiveTexture& scene, Show show) {
    app::GuiRenderer renderer;
    Run run;
    for (int frame = 0; frame < 20; ++frame) {
        buildFrame(frame, scene, show);
        scene.update(frame);
        clearFrame();
        renderer.render(ImGui::GetDrawData());
        const std::vector<unsigned char> kept = readFrame();
        run.copied.push_back(renderer.listsCopied());
        clearFrame();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        const std::vector<unsigned char> direct = readFrame();
        REQUIRE(kept.size() == direct.size());
        std::size_t differing = 0;
        for (std::size_t i = 0; i < kept.size(); ++i) differing += kept[i] != direct[i] ? 1 : 0;
        run.differing.push_back(differing);
        glfwSwapBuffers(context.window);
    }
    renderer.destroy();
    return run;
}

}  // namespace

TEST_CASE("the same pixels as the backend in every frame; unchanged big windows are copied") {
    GuiContext context;
    LiveTexture scene;
    const Run run = runFrames(context, scene, Show::Callback);
    CHECK(run.differing == std::vector<std::size_t>(20, 0));
    // Per frame: ImGui lays windows out in frames 0 and 1, so a list is first unchanged in frame 2:
    // drawn once more and its pixels taken, then copied (3). The scene window (a callback: its
    // pixels change under the same list) is never copied, so at most the panel and its child are. 4: the panel's
    // text changes (its child is then over a changed list); 5: taken again; 6: the text changes
    // back; 7: taken; 8: the panel draws another colour under the child; 9: taken; 10: copied (the
    // tooltip is not drawn in its first frame); 11: the tooltip shows (another set of lists:
    // nothing copied); 12: taken; 13: copied under the tooltip; 14: the tooltip closes; 15: the
    // panel moves; 16: taken.
    CHECK(run.copied == std::vector<int>{0, 0, 0, 2, 0, 0, 0, 0, 0, 0, 2, 0, 0, 2, 0, 0, 0, 2, 2, 2});
}

TEST_CASE("a changing texture shown by ImGui::Image, not a callback, is kept with stale pixels") {
    // The comparison above can fail: shown as an image, the scene window's list is the same every
    // frame and is copied back with an old colour of its texture (why the viewport uses a callback).
    GuiContext context;
    LiveTexture scene;
    const Run run = runFrames(context, scene, Show::Image);
    std::size_t framesWrong = 0;
    for (std::size_t d : run.differing) framesWrong += d > 0 ? 1 : 0;
    CHECK(framesWrong > 0);
    CHECK(run.copied[3] == 3);  // the panel, its child and the scene window
}

namespace {

// One window (no background, no decoration) of 150 squares of `side` pixels: in two rows along
// its top and bottom edges, far apart (`spread`), or packed in a block.
void buildSquares(float side, bool spread) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(10, 10));
    ImGui::SetNextWindowSize(ImVec2(620, 340));
    ImGui::Begin("Squares", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoDecoration);
    ImDrawList* list = ImGui::GetWindowDrawList();
    for (int i = 0; i < 150; ++i) {
        const float x = spread ? 12.0f + static_cast<float>(i % 75) * 8.0f : 20.0f + static_cast<float>(i % 15) * side;
        const float y = spread ? (i < 75 ? 14.0f : 340.0f) : 20.0f + static_cast<float>(i / 15) * side;
        list->AddRectFilled(ImVec2(x, y), ImVec2(x + side, y + side), IM_COL32(200, 120 + i % 100, 60, 255));
    }
    ImGui::End();
    ImGui::Render();
}

// Lists copied per frame over 8 frames of buildSquares(side, spread); every frame must have the
// backend's pixels.
std::vector<int> squaresCopied(float side, bool spread) {
    app::GuiRenderer renderer;
    std::vector<int> copied;
    for (int frame = 0; frame < 8; ++frame) {
        buildSquares(side, spread);
        clearFrame();
        renderer.render(ImGui::GetDrawData());
        const std::vector<unsigned char> kept = readFrame();
        copied.push_back(renderer.listsCopied());
        clearFrame();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        CHECK(kept == readFrame());
    }
    renderer.destroy();
    return copied;
}

}  // namespace

TEST_CASE("an unchanged list is copied only when copying its rectangle is cheaper than drawing it") {
    GuiContext context;
    // 300 triangles either way (over kMinKeptTriangles). Packed 20-pixel squares: a 300 x 200
    // rectangle, 60,000 pixels drawn: drawn in the first frames, taken once unchanged, then copied
    // (from frame 2 on: the window's place and size are fixed).
    const std::vector<int> packed = squaresCopied(20.0f, false);
    CHECK(packed == std::vector<int>{0, 0, 1, 1, 1, 1, 1, 1});
    // 4-pixel squares in two rows 326 pixels apart: a ~600 x 330 rectangle for 2,400 drawn
    // pixels: drawing is cheaper, never copied.
    const std::vector<int> spread = squaresCopied(4.0f, true);
    CHECK(spread == std::vector<int>(8, 0));
    // The cost model's terms, so that the cases above stay on their sides of it.
    static_assert(app::GuiRenderer::kCopyNsPerPixel > 0.0 && app::GuiRenderer::kDrawNsPerPixel > app::GuiRenderer::kCopyNsPerPixel);
}

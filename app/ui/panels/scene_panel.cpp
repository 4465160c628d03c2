#include "ui/panels/scene_panel.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <imgui.h>

#include "model/document_edits.h"
#include "model/user_scene.h"
#include "model/view_framing.h"
#include "ui/dialogs/file_actions.h"

namespace app {
namespace {

// The document's reference, or a new one for the shown --scene file.
std::optional<campath::SceneReference> currentReference(const EditorState& s) {
    if (s.document.scene) return s.document.scene;
    if (s.userScene.overridePath.empty()) return std::nullopt;
    campath::SceneReference r;
    r.file = campath::storedScenePath(s.filePath, s.userScene.overridePath);
    return r;
}

}  // namespace

void drawOpenSceneItem(EditorState& s, EditorUi& ui) {
    if (ImGui::MenuItem("Open scene...")) {
        std::string start = s.userScene.loadedPath.empty() ? s.filePath : s.userScene.loadedPath;
        openFileBrowser(ui.sceneBrowser, FileBrowser::Purpose::Model, start);
        ui.sceneBrowser.requestOpen = true;
    }
}

void drawSceneMenu(EditorState& s, EditorUi& ui) {
    if (!ImGui::BeginMenu("Scene")) return;
    drawOpenSceneItem(s, ui);
    const bool active = userSceneActive(s);
    if (ImGui::MenuItem("Use test scene", nullptr, !active, active)) {
        ui.sceneLoader.cancel();
        s.userScene.pendingOpen.reset();
        s.userScene.pendingPath.clear();
        setSceneReference(s, std::nullopt);
    }
    ImGui::Separator();
    std::optional<campath::SceneReference> ref = currentReference(s);
    if (ImGui::BeginMenu("Up axis", ref.has_value())) {
        using Up = campath::SceneReference::UpAxis;
        for (Up axis : {Up::Y, Up::Z}) {
            const bool selected = ref && ref->upAxis == axis;
            if (ImGui::MenuItem(axis == Up::Y ? "+Y up (glTF, OBJ)" : "+Z up (Blender, CAD, most scans)", nullptr, selected) && !selected) {
                ref->upAxis = axis;
                setSceneReference(s, ref);
            }
        }
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Scale", ref.has_value())) {
        for (double f : {0.001, 0.01, 0.1, 1.0, 10.0, 100.0}) {
            char label[32];
            std::snprintf(label, sizeof label, "x %g", f);
            const bool selected = ref && ref->scale == f;
            if (ImGui::MenuItem(label, nullptr, selected) && !selected) {
                ref->scale = f;
                setSceneReference(s, ref);
            }
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Double") && ref) {
            ref->scale = std::min(ref->scale * 2.0, campath::kMaxSceneScale);
            setSceneReference(s, ref);
        }
        if (ImGui::MenuItem("Halve") && ref) {
            ref->scale = std::max(ref->scale * 0.5, 1e-9);
            setSceneReference(s, ref);
        }
        ImGui::EndMenu();
    }
    // A view setting, not a document edit: how big the points of a point cloud are drawn.
    ImGui::SetNextItemWidth(120.0f);
    ImGui::SliderFloat("Point size", &s.userScene.pointSize, 1.0f, 16.0f, "%.0f px");
    ImGui::Separator();
    if (ImGui::MenuItem("Frame scene and path", "F")) frameWholePath(s);
    ImGui::EndMenu();
}

void drawSceneDialogs(EditorState& s, EditorUi& ui) {
    if (const FileBrowserResult browsed = drawFileBrowser(ui.sceneBrowser); browsed.chosen)
        openUserScene(s, ui.sceneLoader, *browsed.chosen);
}

void openDroppedFile(EditorState& s, EditorUi& ui, const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".json") requestOpenFile(s, ui.files, path);
    else openUserScene(s, ui.sceneLoader, path);
}

std::string sceneStatusText(const EditorState& s) {
    const UserScene& u = s.userScene;
    char text[512];
    if (!u.loadingFile.empty()) {
        std::snprintf(text, sizeof text, "Loading %s ... %.0f%%", std::filesystem::path(u.loadingFile).filename().c_str(),
                      100.0 * u.loadingFraction);
        return text;
    }
    if (!userSceneActive(s)) return "";
    if (!u.model) return u.problem.empty() ? std::string() : "Scene not shown: " + u.problem;
    const SceneModel& m = *u.model;
    const SceneBounds b = userSceneBounds(s);
    std::snprintf(text, sizeof text, "%s: %zu triangles, %zu points, bounds [%.3g %.3g %.3g] - [%.3g %.3g %.3g], loaded in %.2f s%s%s%s",
                  std::filesystem::path(u.loadedPath).filename().c_str(), m.triangleCount(), m.pointCount(), b.min.x,
                  b.min.y, b.min.z, b.max.x, b.max.y, b.max.z, u.loadSeconds, m.lod.active() ? (" | " + movingDetailText(m)).c_str() : "",
                  u.problem.empty() ? "" : " | warning: ", u.problem.c_str());
    return text;
}

bool sceneStatusIsWarning(const EditorState& s) {
    return s.userScene.loadingFile.empty() && userSceneActive(s) && !s.userScene.problem.empty();
}

}  // namespace app

#include "model/user_scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include "model/document_edits.h"
#include "model/editor_state.h"
#include "model/scene_loader.h"
#include "scene/scene_placement.h"
#include "scene/scene_raycast.h"

namespace app {
namespace {

SceneLoadOptions placementOptions(const campath::SceneReference& r) {
    SceneLoadOptions o;
    o.upAxis = r.upAxis == campath::SceneReference::UpAxis::Z ? SceneUpAxis::Z : SceneUpAxis::Y;
    o.scale = r.scale;
    o.translate = r.translate;
    return o;
}

std::string absolute(const std::string& path) {
    std::error_code ec;
    const std::filesystem::path p = std::filesystem::absolute(path, ec);
    return ec ? path : p.lexically_normal().string();
}

// Fly speed from the scene's size: a quarter of its radius per second, as Frame all sets it.
void flySpeedFromScene(EditorState& s) {
    const SceneBounds b = userSceneBounds(s);
    if (b.empty()) return;
    const double radius = 0.5 * glm::length(b.max - b.min);
    s.camera.speed = std::clamp(radius * 0.25, kMinFlySpeed, kMaxFlySpeed);
}

}  // namespace

std::string wantedScenePath(const EditorState& s) {
    if (!s.userScene.overridePath.empty()) return absolute(s.userScene.overridePath);
    if (!s.document.scene) return "";
    return absolute(campath::resolveScenePath(s.filePath, s.document.scene->file));
}

bool userSceneActive(const EditorState& s) { return !s.userScene.overridePath.empty() || s.document.scene.has_value(); }

glm::dmat4 userScenePlacement(const EditorState& s) {
    if (!s.document.scene) return glm::dmat4(1.0);
    return placementMatrix(placementOptions(*s.document.scene));
}

SceneBounds userSceneBounds(const EditorState& s) {
    if (!userSceneActive(s) || !s.userScene.model) return {};
    return placeBounds(s.userScene.model->bounds, userScenePlacement(s));
}

bool syncUserScene(EditorState& s, SceneLoader& loader) {
    UserScene& u = s.userScene;
    bool changed = false;
    const std::string wanted = wantedScenePath(s);
    if (auto finished = loader.take()) {
        SceneLoadResult& r = finished->result;
        const bool forPending = !u.pendingPath.empty() && finished->path == u.pendingPath;
        if (r.ok()) {
            u.model = std::make_shared<const SceneModel>(std::move(*r.model));
            u.loadedPath = finished->path;
            u.loadSeconds = finished->seconds;
            u.problem.clear();
            for (const campath::Diagnostic& d : r.diagnostics) u.problem = d.text();  // warnings (a missing texture)
            ++u.revision;
            changed = true;
            if (forPending) {
                const campath::SceneReference ref = *u.pendingOpen;
                u.pendingOpen.reset();
                u.pendingPath.clear();
                setSceneReference(s, ref);
                s.statusMessage = "Scene " + u.loadedPath + " loaded";
            }
            flySpeedFromScene(s);
        } else if (!r.cancelled) {
            const std::string why = r.errorText().empty() ? "cannot be loaded" : r.errorText();
            if (forPending) {  // Open scene failed: the document and the shown scene stay
                u.pendingOpen.reset();
                u.pendingPath.clear();
                s.statusMessage = "Could not open the scene: " + why;
            } else {
                u.model.reset();
                u.loadedPath = finished->path;
                u.problem = why;
                ++u.revision;
                changed = true;
            }
        }
    }
    // What should be loading now: a pending Open scene first, else what the document names.
    const std::string now = !u.pendingPath.empty() ? u.pendingPath : wantedScenePath(s);
    if (now.empty()) {
        if (loader.busy()) loader.cancel();
        if (u.model || !u.loadedPath.empty() || !u.problem.empty()) {
            u.model.reset();
            u.loadedPath.clear();
            u.problem.clear();
            ++u.revision;
            changed = true;
        }
    } else if (now != u.loadedPath || !u.pendingPath.empty()) {
        if (loader.file() != now) loader.start(now);
        if (u.pendingPath.empty() && u.model && u.loadedPath != now) {  // the document moved on: drop the old model
            u.model.reset();
            u.loadedPath.clear();
            ++u.revision;
            changed = true;
        }
    } else if (loader.busy()) {
        loader.cancel();  // the shown model is the wanted one again (an undo during a load)
    }
    u.loadingFile = loader.file();
    u.loadingFraction = loader.fraction();
    return changed;
}

void waitForUserScene(EditorState& s, SceneLoader& loader) {
    syncUserScene(s, loader);
    while (loader.busy()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        syncUserScene(s, loader);
    }
}

void openUserScene(EditorState& s, SceneLoader& loader, const std::string& modelPath) {
    campath::SceneReference ref;
    if (s.document.scene) ref = *s.document.scene;  // keep the placement the user set
    ref.file = campath::storedScenePath(s.filePath, modelPath);
    s.userScene.pendingOpen = ref;
    s.userScene.pendingPath = absolute(modelPath);
    s.statusMessage = "Loading " + modelPath + " ...";
    syncUserScene(s, loader);
}

std::optional<double> castSceneRay(const EditorState& s, const glm::dvec3& origin, const glm::dvec3& direction) {
    if (!userSceneActive(s)) return castRay(s.scene, origin, direction);
    std::optional<double> best;
    if (s.userScene.model) best = castRay(*s.userScene.model, userScenePlacement(s), origin, direction);
    const GroundPlane g = sceneGround(s);
    if (std::abs(direction.y) > 1e-15) {  // the ground square under the grid
        const double t = (g.y - origin.y) / direction.y;
        const glm::dvec3 p = origin + t * direction;
        const double h = g.halfSize;
        if (t >= 0.0 && std::abs(p.x) <= h && std::abs(p.z) <= h && (!best || t < *best)) best = t;
    }
    return best;
}

GroundPlane sceneGround(const EditorState& s) {
    if (!userSceneActive(s)) return GroundPlane{0.0, s.scene.groundHalfSize, 1.0};
    return groundUnder(userSceneBounds(s));
}

double groundHalfSize(const EditorState& s) { return sceneGround(s).halfSize; }

ClipPlanes viewClipPlanes(const EditorState& s, const glm::dvec3& eye) {
    if (!userSceneActive(s)) return {};
    const SceneBounds world = viewWorld(userSceneBounds(s), sceneGround(s), s.document.keyframes);
    return clipPlanesFor(eye, world);
}

}  // namespace app

#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "campath/scene_reference.h"
#include "model/clip_planes.h"
#include "model/ground_plane.h"
#include "scene/scene_model.h"

namespace app {

struct EditorState;
class SceneLoader;

// The user's model or point cloud as the editor holds it: loaded once in the file's own axes and
// units, placed in the world by the document's "scene" reference (a change of up axis, scale or
// translate is a new matrix, not a new load). GUI-free; the renderer uploads `model` when
// `revision` changes.
struct UserScene {
    // The loaded model (file coordinates); null while none is loaded (the test scene, a load in
    // progress or a file that failed).
    std::shared_ptr<const SceneModel> model;
    // The resolved model file `model` or `problem` belongs to ("" when none).
    std::string loadedPath;
    // Bumped whenever `model` changes (the renderer's upload key).
    std::uint64_t revision = 0;
    double loadSeconds = 0.0;  // wall time of the load of `model`
    // Why the named scene is not shown ("FILE: no such file"): a warning, never a refusal.
    std::string problem;
    // --scene FILE of the command line: replaces the document's file until a Scene menu edit.
    std::string overridePath;
    // File > Open scene: the reference that becomes the document's (one undo step) once its load
    // succeeds; a failed load leaves the document and the shown scene as they were.
    std::optional<campath::SceneReference> pendingOpen;
    std::string pendingPath;  // the resolved file of pendingOpen
    // The load in progress as the status bar shows it ("" when idle) and its fraction in [0, 1].
    std::string loadingFile;
    double loadingFraction = 0.0;
    // Pixel size of drawn points (Scene > Point size), in [1, 16].
    float pointSize = 2.0f;
};

// The model file the document (or --scene) asks for, resolved against the document's folder; ""
// for the test scene.
std::string wantedScenePath(const EditorState& state);
// True when the viewport shows the user's scene (the document names one) instead of the test scene.
bool userSceneActive(const EditorState& state);
// File -> world matrix of the document's reference (identity for --scene without a reference).
glm::dmat4 userScenePlacement(const EditorState& state);
// World bounds of the shown user scene; empty when none is loaded or active.
SceneBounds userSceneBounds(const EditorState& state);

// Once per frame: starts the load the document now asks for (a document opened, an undo, --scene),
// cancelling one that is no longer wanted; takes a finished load, installs its model (or records
// the problem as a warning in the status bar), completes a pending File > Open scene as an undoable
// edit, and sets the fly speed from the scene's size. Returns true when the shown model changed.
bool syncUserScene(EditorState& state, SceneLoader& loader);
// Screenshot, benchmark and render runs: syncUserScene until no load is running (blocking).
void waitForUserScene(EditorState& state, SceneLoader& loader);

// File > Open scene... / a dropped model file: load `modelPath` in the background; when it loads,
// the document's scene becomes it (relative to the document's folder when below it), else the
// status bar says why and nothing changes.
void openUserScene(EditorState& state, SceneLoader& loader, const std::string& modelPath);

// Distance t along origin + t * direction to the first surface of what the viewport shows: the user
// scene's triangles and points (CPU ray cast) and the ground, or the test scene's boxes and ground.
std::optional<double> castSceneRay(const EditorState& state, const glm::dvec3& origin, const glm::dvec3& direction);

// The ground square (grid) drawn under the scene: the test scene's (y 0, half side 30, spacing 1),
// or groundUnder() the shown user scene's world bounds.
GroundPlane sceneGround(const EditorState& state);
// Half the side of that ground square (sceneGround().halfSize).
double groundHalfSize(const EditorState& state);
// Near and far planes of the viewport seen from `eye`: the test scene's fixed 0.05 .. 2000, or
// clipPlanesFor() the user scene, its ground square and the path's keys and look-at points.
ClipPlanes viewClipPlanes(const EditorState& state, const glm::dvec3& eye);

}  // namespace app

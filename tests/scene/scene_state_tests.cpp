// The user's scene in the editor's model: the CPU ray cast (focus distance, orbit pivot), placed
// bounds, the background loader (a second load cancels the first) and the undoable scene edits.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>
#include <thread>

#include "model/document_edits.h"
#include "model/editor_state.h"
#include "model/scene_loader.h"
#include "model/user_scene.h"
#include "model/view_framing.h"
#include "model_files.h"
#include "scene/scene_placement.h"
#include "scene/scene_raycast.h"

namespace {

namespace fs = std::filesystem;

std::string workDir() {
    const fs::path d = fs::temp_directory_path() / ("scene_state_tests-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d.string();
}

// A unit square in the plane z = 0 ([0,1] x [0,1]), two triangles.
app::SceneModel square() {
    app::SceneModel m;
    app::SceneMesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    mesh.normals.assign(4, glm::vec3(0, 0, 1));
    mesh.indices = {0, 1, 2, 0, 2, 3};
    m.meshes.push_back(mesh);
    m.bounds = app::computeBounds(m);
    return m;
}

void waitIdle(app::EditorState& s, app::SceneLoader& loader) { app::waitForUserScene(s, loader); }

}  // namespace

TEST_CASE("castRay hits the square's triangles where expected, through the placement") {
    const app::SceneModel m = square();
    struct Row {
        const char* what;
        glm::dvec3 origin, direction;
        app::SceneLoadOptions placement;
        std::optional<double> t;
    };
    app::SceneLoadOptions scaled;
    scaled.scale = 2.0;
    scaled.translate = {0, 0, -3};
    app::SceneLoadOptions zUp;
    zUp.upAxis = app::SceneUpAxis::Z;  // the square's plane z = 0 becomes y = 0... its y becomes -z
    const Row rows[] = {
        {"straight on", {0.5, 0.5, 5}, {0, 0, -1}, {}, 5.0},
        {"unnormalised direction", {0.5, 0.5, 5}, {0, 0, -2}, {}, 2.5},
        {"from behind", {0.25, 0.75, -2}, {0, 0, 1}, {}, 2.0},
        {"beside it", {1.5, 0.5, 5}, {0, 0, -1}, {}, std::nullopt},
        {"pointing away", {0.5, 0.5, 5}, {0, 0, 1}, {}, std::nullopt},
        {"parallel to it", {-1, 0.5, 0}, {1, 0, 0}, {}, std::nullopt},
        {"scaled x2, moved to z = -3", {1.5, 1.5, 5}, {0, 0, -1}, scaled, 8.0},
        {"scaled: outside the unscaled square too", {2.5, 0.5, 5}, {0, 0, -1}, scaled, std::nullopt},
        {"z up: lies in y = 0, z in [-1, 0]", {0.5, 4, -0.5}, {0, -1, 0}, zUp, 4.0},
        {"zero direction", {0.5, 0.5, 5}, {0, 0, 0}, {}, std::nullopt},
        {"NaN origin", {NAN, 0.5, 5}, {0, 0, -1}, {}, std::nullopt},
    };
    for (const Row& r : rows) {
        CAPTURE(r.what);
        const auto t = app::castRay(m, app::placementMatrix(r.placement), r.origin, r.direction);
        REQUIRE(t.has_value() == r.t.has_value());
        if (t) CHECK(*t == doctest::Approx(*r.t).epsilon(1e-9));
    }
}

TEST_CASE("castRay on random rays agrees with the plane intersection of the square") {
    const app::SceneModel m = square();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 2.0);
    int hits = 0;
    for (int i = 0; i < 2000; ++i) {
        const glm::dvec3 origin(u(rng), u(rng), 3.0 + u(rng));
        const glm::dvec3 target(u(rng), u(rng), 0.0);
        const glm::dvec3 dir = target - origin;
        const auto t = app::castRay(m, glm::dmat4(1.0), origin, dir);
        const bool inside = target.x >= 0 && target.x <= 1 && target.y >= 0 && target.y <= 1;
        const bool edge = std::abs(target.x) < 1e-9 || std::abs(target.x - 1) < 1e-9 || std::abs(target.y) < 1e-9 ||
                          std::abs(target.y - 1) < 1e-9;
        if (edge) continue;
        REQUIRE(t.has_value() == inside);
        if (t) {
            ++hits;
            CHECK(*t == doctest::Approx(1.0).epsilon(1e-9));  // the target is on the plane: t = 1
        }
    }
    CHECK(hits > 100);
}

TEST_CASE("castRay finds points within the cone around the ray, the nearest first") {
    app::SceneModel m;
    m.points.positions = {{0, 0, -10}, {0.01, 0, -5}, {1, 0, -2}};
    m.points.colours.assign(3, glm::u8vec4(255));
    m.bounds = app::computeBounds(m);
    const glm::dmat4 id(1.0);
    const auto t = app::castRay(m, id, {0, 0, 0}, {0, 0, -1});
    REQUIRE(t);
    CHECK(*t == doctest::Approx(5.0));  // 0.01 off at distance 5: 0.002 rad, inside 0.004
    CHECK_FALSE(app::castRay(m, id, {0, 0, 0}, {0, 0, -1}, 0.001).value_or(0) == doctest::Approx(5.0));
    CHECK_FALSE(app::castRay(m, id, {0, 0, 0}, {0, 1, 0}));
}

TEST_CASE("placeBounds: the box of the placed corners") {
    app::SceneBounds b;
    b.add(glm::dvec3(-1, 0, -1));
    b.add(glm::dvec3(1, 2, 1));
    app::SceneLoadOptions o;
    o.upAxis = app::SceneUpAxis::Z;
    o.scale = 3.0;
    o.translate = {10, 0, 0};
    const app::SceneBounds p = app::placeBounds(b, app::placementMatrix(o));
    // (x, y, z) -> (x, z, -y), x3, +10 in x.
    CHECK(p.min.x == doctest::Approx(7));
    CHECK(p.max.x == doctest::Approx(13));
    CHECK(p.min.y == doctest::Approx(-3));
    CHECK(p.max.y == doctest::Approx(3));
    CHECK(p.min.z == doctest::Approx(-6));
    CHECK(p.max.z == doctest::Approx(0));
    CHECK(app::placeBounds(app::SceneBounds{}, glm::dmat4(1.0)).empty());
}

TEST_CASE("Open scene, undo, redo, Up axis and Use test scene through document_edits") {
    const std::string dir = workDir();
    scenetest::writeGlb(dir + "/a.glb", scenetest::gridSpec(4, 2));
    scenetest::writeText(dir + "/bad.glb", "not a glb at all");
    app::EditorState s;
    app::SceneLoader loader;
    app::replaceDocument(s, campath::Document{}, dir + "/doc.json");

    app::openUserScene(s, loader, dir + "/bad.glb");
    waitIdle(s, loader);
    CHECK_FALSE(s.document.scene);  // a file that does not load changes nothing
    CHECK_FALSE(s.history.canUndo());
    CHECK(s.statusMessage.find("bad.glb") != std::string::npos);

    app::openUserScene(s, loader, dir + "/a.glb");
    waitIdle(s, loader);
    REQUIRE(s.document.scene);
    CHECK(s.document.scene->file == "a.glb");  // relative to the document's folder
    REQUIRE(s.userScene.model);
    CHECK(s.userScene.model->triangleCount() == 16);
    CHECK(app::userSceneActive(s));
    CHECK(hasUnsavedChanges(s));
    const app::SceneBounds yUp = app::userSceneBounds(s);

    campath::SceneReference ref = *s.document.scene;
    ref.upAxis = campath::SceneReference::UpAxis::Z;
    const std::uint64_t loadedRevision = s.userScene.revision;
    app::setSceneReference(s, ref);
    waitIdle(s, loader);
    CHECK(s.userScene.revision == loadedRevision);  // a placement change is a matrix, not a reload
    const app::SceneBounds zUp = app::userSceneBounds(s);
    CHECK(zUp.max.y == doctest::Approx(yUp.max.z));   // file z became world y
    CHECK(zUp.min.z == doctest::Approx(-yUp.max.y));  // file y became world -z

    app::setSceneReference(s, std::nullopt);  // Scene > Use test scene
    waitIdle(s, loader);
    CHECK_FALSE(app::userSceneActive(s));
    CHECK_FALSE(s.userScene.model);

    REQUIRE(app::undoEdit(s));  // back to the z-up scene: loaded again
    waitIdle(s, loader);
    REQUIRE(s.document.scene);
    CHECK(s.document.scene->upAxis == campath::SceneReference::UpAxis::Z);
    REQUIRE(s.userScene.model);
    REQUIRE(app::undoEdit(s));
    REQUIRE(app::undoEdit(s));  // before Open scene
    waitIdle(s, loader);
    CHECK_FALSE(s.document.scene);
    CHECK_FALSE(s.userScene.model);
    REQUIRE(app::redoEdit(s));
    waitIdle(s, loader);
    CHECK(s.userScene.model);
    fs::remove_all(dir);
}

TEST_CASE("a missing scene is a warning; Frame all and the focus distance use the loaded scene") {
    const std::string dir = workDir();
    app::EditorState s;
    app::SceneLoader loader;
    campath::Document doc;
    doc.scene = campath::SceneReference{};
    doc.scene->file = "nothing.glb";
    app::replaceDocument(s, doc, dir + "/doc.json");
    waitIdle(s, loader);
    CHECK(app::userSceneActive(s));
    CHECK_FALSE(s.userScene.model);
    CHECK(s.userScene.problem.find("nothing.glb") != std::string::npos);

    // A 200 x 100 grid far from the origin: Frame all looks at it, the fly speed follows its size.
    scenetest::GltfSpec big = scenetest::gridSpec(4, 2);
    big.scale = glm::vec3(50.0f);
    big.translation = glm::vec3(500, 0, 0);
    scenetest::writeGlb(dir + "/nothing.glb", big);
    doc.scene->file = "nothing.glb";
    app::replaceDocument(s, campath::Document{}, dir + "/doc.json");
    waitIdle(s, loader);
    app::replaceDocument(s, doc, dir + "/doc.json");  // the same document again, now the file is there
    waitIdle(s, loader);
    REQUIRE(s.userScene.model);
    CHECK(s.userScene.problem.empty());
    app::frameWholePath(s);
    const glm::dvec3 forward = app::cameraForward(s.camera);
    const auto focus = app::focusDistance(s);
    REQUIRE(focus);
    const glm::dvec3 hit = s.camera.position + forward * *focus;
    CHECK(hit.x > 490.0);  // on the grid, not on the ground square around the origin
    CHECK(hit.x < 710.0);
    CHECK(s.camera.speed > 10.0);
    fs::remove_all(dir);
}

TEST_CASE("SceneLoader: a second load cancels the first, whose result is never reported") {
    const std::string dir = workDir();
    scenetest::writeSplatPlyStream(dir + "/big.ply", 400000, [](std::size_t i) {
        return scenetest::Splat{glm::vec3(float(i % 100), float(i / 100 % 100), float(i / 10000)), glm::vec3(0.1f), 2.0f};
    });
    scenetest::writeGlb(dir + "/small.glb", scenetest::gridSpec(2, 1));
    app::SceneLoader loader;
    loader.start(dir + "/big.ply");
    loader.start(dir + "/small.glb");
    CHECK(loader.file() == dir + "/small.glb");
    std::optional<app::SceneLoader::Finished> f;
    for (int i = 0; i < 2000 && !f; ++i) {
        f = loader.take();
        if (!f) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    REQUIRE(f);
    CHECK(f->path == dir + "/small.glb");
    REQUIRE(f->result.ok());
    CHECK(f->result.model->triangleCount() == 4);
    CHECK_FALSE(loader.busy());
    CHECK_FALSE(loader.take());  // the cancelled big load never reports
    fs::remove_all(dir);
}

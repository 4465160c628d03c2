#include "scene/scene_model.h"

namespace app {

void SceneBounds::add(const glm::dvec3& p) {
    if (empty()) {
        min = max = p;
        return;
    }
    min = glm::min(min, p);
    max = glm::max(max, p);
}

void SceneBounds::add(const SceneBounds& other) {
    if (other.empty()) return;
    add(other.min);
    add(other.max);
}

std::size_t SceneModel::triangleCount() const {
    std::size_t n = 0;
    for (const SceneMesh& m : meshes) n += m.triangleCount();
    return n;
}

std::size_t SceneModel::vertexCount() const {
    std::size_t n = 0;
    for (const SceneMesh& m : meshes) n += m.positions.size();
    return n;
}

SceneBounds computeBounds(const SceneModel& model) {
    SceneBounds b;
    for (const SceneMesh& m : model.meshes)
        for (const glm::vec3& p : m.positions) b.add(glm::dvec3(p));
    for (const glm::vec3& p : model.points.positions) b.add(glm::dvec3(p));
    return b;
}

}  // namespace app

// libFuzzer target over the whole core pipeline: parse -> validate -> bake -> sample -> edit ->
// save text -> parse again. Traps on any invariant the core promises for accepted input:
// finite poses, unit view directions, exact JSON round trip, incremental bake == full bake.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <glm/geometric.hpp>

#include "campath/bake_budget.h"
#include "campath/camera_path.h"
#include "campath/scene_file.h"

namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void check(bool ok) {
    if (!ok) __builtin_trap();
}

void checkPose(const campath::CameraPose& p) {
    check(finite(p.position) && finite(p.lookAt) && finite(p.frame.forward) && finite(p.frame.up) &&
          finite(p.frame.right) && std::isfinite(p.fov) && std::isfinite(p.roll) && std::isfinite(p.speed));
    check(std::abs(glm::length(p.frame.forward) - 1.0) < 1e-6);
    check(std::abs(glm::length(p.frame.up) - 1.0) < 1e-6);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const campath::LoadResult loaded = campath::parseScene(text, "fuzz.json");
    check(loaded.document.has_value() != campath::hasErrors(loaded.diagnostics));
    if (!loaded.document) return 0;
    campath::Document doc = *loaded.document;
    // Every accepted document fits the bake budget: a small input never demands gigabytes.
    const std::size_t segments = doc.keyframes.size() > 1 ? doc.keyframes.size() - 1 : 0;
    const double tableBytes = campath::estimatedTableBytes(doc.settings, segments);
    check(tableBytes <= campath::kMaxBakeBytes);
    // A cost budget keeps each execution fast (this target bakes three times): at most 4 MiB of
    // arc-length table entries (a quarter million samples x segments) and 4,096 keyframes. Larger
    // documents are still parsed and validated above, only not baked here.
    if (tableBytes > 4.0 * 1024 * 1024 || doc.keyframes.size() > 4096) return 0;

    campath::CameraPath path(doc);
    const double duration = path.duration();
    check(std::isfinite(duration) && duration >= 0.0);
    for (int k = -1; k <= 33; ++k) checkPose(path.evaluate(duration * k / 32.0));
    (void)path.diagnostics();

    // Exact round trip through the saved form.
    const campath::LoadResult again = campath::parseScene(campath::serializeScene(doc), "again.json");
    check(again.document.has_value() && *again.document == doc);

    // A single-key edit re-baked locally equals a full bake.
    if (!doc.keyframes.empty()) {
        const std::size_t k = size % doc.keyframes.size();
        campath::Keyframe changed = doc.keyframes[k];
        changed.position += glm::dvec3(1.0, -0.5, 0.25);
        changed.velocity = changed.velocity * 0.5 + 0.1;
        doc.keyframes.set(k, changed);
        path.updateKeyframe(doc, k);
        const campath::CameraPath full(doc);
        check(std::abs(full.duration() - path.duration()) <= 1e-9 * (1.0 + full.duration()));
        for (int s = 0; s <= 8; ++s) {
            const double t = full.duration() * s / 8.0;
            const glm::dvec3 a = full.evaluate(t).position, b = path.evaluate(t).position;
            check(glm::length(a - b) <= 1e-6 * (1.0 + glm::length(a)));
        }
    }
    return 0;
}

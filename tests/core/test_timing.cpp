// Timing you can set (issue 16): tension, pinned segment durations, total duration, holds,
// closed loops. Table-driven where the cases differ only in their numbers.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "campath/camera_path.h"
#include "campath/document_validation.h"
#include "campath/scene_file.h"
#include "campath/tangents.h"
#include "test_support.h"

using campath::CameraPath;
using campath::Document;
using campath::Keyframe;
using campath::PathSettings;
using testing::key;

namespace {
// Four keys on a gentle S curve, velocities 1..4.
std::vector<Keyframe> sCurve() {
    return {key({0, 0, 0}, {5, 0, 1}, 1, 4), key({5, 1, 0}, {10, 1, -1}, 2, 4), key({10, 0, 2}, {15, 0, 2}, 3, 4),
            key({15, 2, 1}, {20, 2, 1}, 4, 4)};
}
}  // namespace

TEST_CASE("tension scales the catmullRom tangent by (1 - tension); 0 is bit for bit today's") {
    const std::vector<Keyframe> keys = sCurve();
    const struct {
        double tension;
        double scale;
    } cases[] = {{0.0, 1.0}, {0.5, 0.5}, {1.0, 0.0}, {-1.0, 2.0}, {-0.25, 1.25}, {7.0, 0.0}, {NAN, 1.0}};
    for (const auto& c : cases) {
        CAPTURE(c.tension);
        for (std::size_t i = 0; i < keys.size(); ++i) {
            const glm::dvec3 plain = keys[i].tangentLength * campath::catmullRomDirection(keys, i);
            const glm::dvec3 t = campath::tangent(keys, i, campath::TangentMode::CatmullRom, c.tension);
            CHECK(glm::length(t - c.scale * plain) <= 1e-15 * glm::length(plain));
        }
        // View mode ignores tension.
        CHECK(campath::tangent(keys, 1, campath::TangentMode::View, c.tension) ==
              campath::tangent(keys, 1, campath::TangentMode::View));
    }
    CHECK(campath::tangent(keys, 1, campath::TangentMode::CatmullRom, 0.0) ==
          keys[1].tangentLength * campath::catmullRomDirection(keys, 1));
    // Kochanek-Bartels: with lambda = |P2 - P0| / 2 the tangent is (1 - tension) / 2 (P2 - P0).
    std::vector<Keyframe> kb = keys;
    kb[1].tangentLength = 0.5 * glm::length(keys[2].position - keys[0].position);
    const glm::dvec3 expected = (1.0 - 0.3) / 2.0 * (keys[2].position - keys[0].position);
    CHECK(glm::length(campath::tangent(kb, 1, campath::TangentMode::CatmullRom, 0.3) - expected) < 1e-14);
}

TEST_CASE("tension: the baked path uses it, validation and file round trip") {
    PathSettings s;
    s.tangentMode = campath::TangentMode::CatmullRom;
    s.tension = 0.5;
    const Document doc = testing::documentOf(sCurve(), s);
    const CameraPath path(doc);
    for (std::size_t i = 0; i < 4; ++i)
        CHECK(path.keyTangent(i) == campath::tangent(doc.keyframes.keys(), i, s.tangentMode, 0.5));
    CHECK(campath::validateDocument(doc).empty());
    const campath::LoadResult back = campath::parseScene(campath::serializeScene(doc), "t.json");
    REQUIRE(back.document);
    CHECK(back.document->settings.tension == 0.5);
    // The default is not written: files that do not use tension are saved as before.
    CHECK(campath::serializeScene(testing::documentOf(sCurve())).find("tension") == std::string::npos);
    Document bad = doc;
    bad.settings.tension = -1.5;
    const campath::Diagnostics d = campath::validateDocument(bad);
    REQUIRE(d.size() == 1);
    CHECK(d[0].text() == "settings.tension: must be in [-1, 1]");
}

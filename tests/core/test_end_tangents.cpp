// settings.endTangents (path_settings.h, tangents.h): the tangent at the two ends of an open
// catmullRom path, "chord" (the default, as before) or "reflected".
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "campath/camera_path.h"
#include "campath/frame_sampling.h"
#include "campath/scene_file.h"
#include "campath/tangents.h"
#include "test_support.h"

using campath::CameraPath;
using campath::EndTangents;
using campath::TangentMode;
using testing::key;

namespace {

// An arc of `n` keys at equal angles `theta` on the circle of radius r about `centre` in the plane
// spanned by the unit vectors e1, e2, with the Hermite circle tangent length 4 r tan(theta / 4)
// and a speed of 1.5 r theta per second (each segment ~20 frames at 30 fps, whatever the size).
struct Arc {
    glm::dvec3 centre, e1, e2;
    double radius = 1.0, theta = 0.5;
    std::size_t n = 4;

    glm::dvec3 at(double a) const { return centre + radius * (std::cos(a) * e1 + std::sin(a) * e2); }
    // Unit tangent of the circle at angle a, in the direction of increasing angle.
    glm::dvec3 tangentAt(double a) const { return -std::sin(a) * e1 + std::cos(a) * e2; }
    std::vector<campath::Keyframe> keys() const {
        std::vector<campath::Keyframe> out;
        for (std::size_t k = 0; k < n; ++k)
            out.push_back(key(at(theta * static_cast<double>(k)), centre, 1.5 * radius * theta,
                              4.0 * radius * std::tan(theta / 4.0)));
        return out;
    }
};

// Largest distance from the circle (in its plane and out of it) over 30 fps frames, by segment:
// {end segments, inner segments}.
std::pair<double, double> circleError(const Arc& arc, EndTangents ends) {
    campath::PathSettings s;
    s.tangentMode = TangentMode::CatmullRom;
    s.endTangents = ends;
    const CameraPath path(testing::documentOf(arc.keys(), s));
    const glm::dvec3 normal = glm::normalize(glm::cross(arc.e1, arc.e2));
    double end = 0.0, inner = 0.0;
    for (double t : campath::frameTimes(path, 30.0)) {
        const campath::CameraPose pose = path.evaluate(t);
        const glm::dvec3 d = pose.position - arc.centre;
        const double h = glm::dot(d, normal);
        const double off = std::hypot(std::abs(glm::length(d - h * normal) - arc.radius), h);
        const bool isEnd = pose.segment == 0 || pose.segment + 1 == path.segmentCount();
        (isEnd ? end : inner) = std::max(isEnd ? end : inner, off);
    }
    return {end, inner};
}

Arc randomArc(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), r(0.5, 200.0);
    Arc arc;
    arc.centre = {50.0 * u(rng), 50.0 * u(rng), 50.0 * u(rng)};
    glm::dvec3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)};
    if (glm::length(glm::cross(a, b)) < 1e-3) b = glm::dvec3(a.y, -a.x + 1.0, a.z + 0.5);
    arc.e1 = glm::normalize(a);
    arc.e2 = glm::normalize(b - glm::dot(b, arc.e1) * arc.e1);
    arc.radius = r(rng);
    return arc;
}

}  // namespace

TEST_CASE("end tangents: names round trip, unknown names are refused") {
    for (EndTangents e : {EndTangents::Chord, EndTangents::Reflected}) CHECK(campath::parseEndTangents(campath::settingName(e)) == e);
    CHECK(campath::settingName(EndTangents::Chord) == "chord");
    CHECK(campath::settingName(EndTangents::Reflected) == "reflected");
    CHECK_FALSE(campath::parseEndTangents("Reflected"));
    CHECK_FALSE(campath::parseEndTangents("bessel"));
    CHECK(campath::endTangentsNames() == "\"chord\", \"reflected\"");
    CHECK(campath::PathSettings{}.endTangents == EndTangents::Chord);
}

TEST_CASE("end tangents: reflected is the circle's own tangent at both ends of equally spaced keys") {
    std::mt19937_64 rng(18);
    std::uniform_real_distribution<double> angle(0.05, 1.2);
    for (int trial = 0; trial < 200; ++trial) {
        Arc arc = randomArc(rng);
        arc.theta = angle(rng);
        arc.n = 3 + rng() % 8;
        const std::vector<campath::Keyframe> keys = arc.keys();
        const double last = arc.theta * static_cast<double>(arc.n - 1);
        CAPTURE(trial);
        CHECK(glm::length(campath::reflectedEndDirection(keys, 0) - arc.tangentAt(0.0)) < 1e-12);
        CHECK(glm::length(campath::reflectedEndDirection(keys, arc.n - 1) - arc.tangentAt(last)) < 1e-12);
        // The chord is half a key angle off the circle's tangent.
        const double chordOff = std::acos(std::clamp(glm::dot(campath::catmullRomDirection(keys, 0), arc.tangentAt(0.0)), -1.0, 1.0));
        CHECK(chordOff == doctest::Approx(arc.theta / 2.0).epsilon(1e-9));
        // tangent(): lambda * (1 - tension) times that direction at the ends, inner keys unchanged.
        const glm::dvec3 t0 = campath::tangent(keys, 0, TangentMode::CatmullRom, 0.25, false, EndTangents::Reflected);
        CHECK(glm::length(t0 - 0.75 * keys[0].tangentLength * campath::reflectedEndDirection(keys, 0)) < 1e-12 * keys[0].tangentLength);
        for (std::size_t i = 1; i + 1 < arc.n; ++i)
            CHECK(campath::tangent(keys, i, TangentMode::CatmullRom, 0.25, false, EndTangents::Reflected) ==
                  campath::tangent(keys, i, TangentMode::CatmullRom, 0.25, false, EndTangents::Chord));
    }
}

TEST_CASE("end tangents: a circle sampled through open keys stays on the circle with reflected ends") {
    std::mt19937_64 rng(7);
    const struct {
        std::size_t keys;
        double degreesBetweenKeys;
    } cases[] = {{3, 30.0}, {4, 30.0}, {4, 45.0}, {5, 60.0}, {8, 45.0}, {13, 30.0}, {65, 5.625}};
    for (const auto& c : cases) {
        for (int trial = 0; trial < 4; ++trial) {
            Arc arc = randomArc(rng);
            arc.n = c.keys;
            arc.theta = c.degreesBetweenKeys * std::numbers::pi / 180.0;
            const auto [reflectedEnd, reflectedInner] = circleError(arc, EndTangents::Reflected);
            const auto [chordEnd, chordInner] = circleError(arc, EndTangents::Chord);
            CAPTURE(c.keys);
            CAPTURE(c.degreesBetweenKeys);
            CAPTURE(arc.radius);
            // The ends as good as the inner segments (the cubic's own circle error, ~4e-6 r at
            // 45 degrees), far under 1e-3 r; chord ends are off by much more.
            CHECK(reflectedEnd < 1e-3 * arc.radius);
            if (c.keys >= 4) CHECK(reflectedEnd <= 2.0 * reflectedInner + 1e-12 * arc.radius);
            CHECK(chordEnd > 10.0 * reflectedEnd);
            CHECK(chordEnd > 1e-4 * arc.radius);
            if (trial == 0)
                MESSAGE(c.keys << " keys, " << c.degreesBetweenKeys << " deg apart: end segments off the circle by "
                               << chordEnd / arc.radius << " r (chord), " << reflectedEnd / arc.radius
                               << " r (reflected); inner " << reflectedInner / arc.radius << " r");
        }
    }
}

TEST_CASE("end tangents: degenerate ends fall back to the chord and stay finite") {
    const struct {
        const char* name;
        std::vector<campath::Keyframe> keys;
    } cases[] = {
        {"two keys", {key({0, 0, 0}, {0, 0, 1}, 1, 2), key({4, 0, 0}, {4, 0, 1}, 1, 2)}},
        {"P0 == P2 (the neighbour's direction is undefined)",
         {key({0, 0, 0}, {0, 0, 1}, 1, 2), key({4, 0, 0}, {4, 0, 1}, 1, 2), key({0, 0, 0}, {0, 0, 1}, 1, 2)}},
        {"P0 == P1 (zero chord)",
         {key({1, 2, 3}, {0, 0, 1}, 1, 2), key({1, 2, 3}, {4, 0, 1}, 1, 2), key({5, 2, 3}, {0, 0, 1}, 1, 2)}},
        {"all in one point", {key({1, 1, 1}, {1, 1, 1}, 1, 2), key({1, 1, 1}, {1, 1, 1}, 1, 2), key({1, 1, 1}, {1, 1, 1}, 1, 2)}},
    };
    for (const auto& c : cases) {
        CAPTURE(c.name);
        const std::size_t last = c.keys.size() - 1;
        for (std::size_t i : {std::size_t{0}, last}) {
            const glm::dvec3 reflected = campath::reflectedEndDirection(c.keys, i);
            CHECK(testing::finite(reflected));
            CHECK(reflected == campath::catmullRomDirection(c.keys, i));
        }
        campath::PathSettings s;
        s.tangentMode = TangentMode::CatmullRom;
        s.endTangents = EndTangents::Reflected;
        const CameraPath path(testing::documentOf(c.keys, s));
        for (int k = 0; k <= 20; ++k) CHECK(testing::finite(path.evaluate(path.duration() * k / 20).position));
    }
}

TEST_CASE("end tangents: chord (the default) and settings it does not apply to bake bit for bit as before") {
    std::mt19937_64 rng(42);
    for (int trial = 0; trial < 20; ++trial) {
        campath::PathSettings s;
        s.tangentMode = trial % 2 ? TangentMode::CatmullRom : TangentMode::View;
        s.closed = trial % 4 >= 2;
        s.tension = trial % 3 == 0 ? 0.0 : 0.3;
        const campath::Document doc = testing::randomDocument(rng, 3 + trial, s);
        const CameraPath path(doc);
        // The tangent of every key as the catmullRom / view formula gives it without end tangents.
        for (std::size_t i = 0; i < doc.keyframes.size(); ++i) {
            const auto& keys = doc.keyframes.keys();
            const double scale = s.tangentMode == TangentMode::CatmullRom ? 1.0 - s.tension : 1.0;
            const glm::dvec3 dir = s.tangentMode == TangentMode::CatmullRom ? campath::catmullRomDirection(keys, i, s.closed)
                                                                           : campath::viewDirection(keys, i, s.closed);
            if (keys[i].position != keys[i].lookAt) CHECK(path.keyTangent(i) == (keys[i].tangentLength * scale) * dir);
        }
        // Reflected changes nothing for view tangents and closed paths: the same bits everywhere.
        campath::Document reflected = doc;
        reflected.settings.endTangents = EndTangents::Reflected;
        const CameraPath other(reflected);
        const bool applies = s.tangentMode == TangentMode::CatmullRom && !s.closed;
        bool same = other.duration() == path.duration();
        for (int k = 0; k <= 200 && same; ++k) {
            const double t = path.duration() * k / 200;
            same = other.evaluate(t).position == path.evaluate(t).position;
        }
        CAPTURE(trial);
        CHECK(same == !applies);
    }
}

TEST_CASE("end tangents: a file without endTangents reads chord and is written without it; reflected round trips") {
    std::mt19937_64 rng(3);
    campath::PathSettings s;
    s.tangentMode = TangentMode::CatmullRom;
    campath::Document doc = testing::randomDocument(rng, 6, s);
    const std::string text = campath::serializeScene(doc);
    CHECK(text.find("endTangents") == std::string::npos);
    const campath::LoadResult plain = campath::parseScene(text, "plain.json");
    REQUIRE(plain.document);
    CHECK(plain.document->settings.endTangents == EndTangents::Chord);
    CHECK(campath::serializeScene(*plain.document) == text);
    doc.settings.endTangents = EndTangents::Reflected;
    const std::string reflectedText = campath::serializeScene(doc);
    CHECK(reflectedText.find("\"endTangents\": \"reflected\"") != std::string::npos);
    const campath::LoadResult back = campath::parseScene(reflectedText, "reflected.json");
    REQUIRE(back.document);
    CHECK(back.diagnostics.empty());
    CHECK(*back.document == doc);
}

TEST_CASE("end tangents: single-key edits near the ends re-bake what a full bake gives") {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> shift(-3.0, 3.0);
    for (std::size_t n : {3u, 4u, 6u, 12u}) {
        campath::PathSettings s;
        s.tangentMode = TangentMode::CatmullRom;
        s.endTangents = EndTangents::Reflected;
        s.viewInterpolation = n % 2 ? campath::ViewInterpolation::Smooth : campath::ViewInterpolation::LookAt;
        campath::Document doc = testing::randomDocument(rng, n, s);
        CameraPath incremental(doc);
        for (int edit = 0; edit < 40; ++edit) {
            const std::size_t k = rng() % n;
            campath::Keyframe changed = doc.keyframes[k];
            changed.position += glm::dvec3(shift(rng), shift(rng), shift(rng));
            doc.keyframes.set(k, changed);
            incremental.updateKeyframe(doc, k);
        }
        const CameraPath full(doc);
        CAPTURE(n);
        for (std::size_t i = 0; i < n; ++i) CHECK(incremental.keyTangent(i) == full.keyTangent(i));
        REQUIRE(full.duration() == doctest::Approx(incremental.duration()).epsilon(1e-14));
        for (int k = 0; k <= 200; ++k) {
            const double t = full.duration() * k / 200;
            CHECK(glm::length(full.evaluate(t).position - incremental.evaluate(t).position) < 1e-9);
        }
    }
}

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "campath/scene_file.h"
#include "test_support.h"

using campath::Diagnostic;
using campath::LoadResult;
using campath::parseScene;

namespace {
const char* kGoodScene = R"({
  "version": 1,
  "settings": {"easeFraction": 0.2, "speedProfile": "sine", "tangentMode": "catmullRom",
               "viewInterpolation": "smooth", "arcLength": "table", "arcLengthSamples": 20},
  "keyframes": [
    {"position": [0, 1.7, 8], "lookAt": [0, 1, 0], "velocity": 2.0, "tangentLength": 4.0, "fov": 50, "roll": 5},
    {"position": [4, 2, 0], "lookAt": [0, 1, 0], "velocity": 1.0, "tangentLength": 3.0}
  ]
})";

std::string errorText(const LoadResult& r) {
    const Diagnostic* e = campath::firstError(r.diagnostics);
    return e ? e->text() : std::string("(no error)");
}
}  // namespace

TEST_CASE("scene file: reads every field, defaults the optional ones") {
    const LoadResult r = parseScene(kGoodScene, "good.json");
    REQUIRE(r.document);
    CHECK(r.diagnostics.empty());
    const campath::Document& d = *r.document;
    CHECK(d.settings.easeFraction == 0.2);
    CHECK(d.settings.speedProfile == campath::SpeedProfile::Sine);
    CHECK(d.settings.tangentMode == campath::TangentMode::CatmullRom);
    CHECK(d.settings.viewInterpolation == campath::ViewInterpolation::Smooth);
    CHECK(d.settings.arcLength == campath::ArcLengthMethod::Table);
    CHECK(d.settings.arcLengthSamples == 20);
    REQUIRE(d.keyframes.size() == 2);
    CHECK(d.keyframes[0].position == glm::dvec3(0, 1.7, 8));
    CHECK(d.keyframes[0].fov == 50);
    CHECK(d.keyframes[0].roll == 5);
    CHECK(d.keyframes[1].fov == 60);  // default
    CHECK(d.keyframes[1].roll == 0);
    CHECK(d.keyframes.current() == 0);

    const LoadResult minimal = parseScene(R"({"version": 1, "keyframes": []})", "m.json");
    REQUIRE(minimal.document);
    CHECK(minimal.document->settings == campath::PathSettings{});
    CHECK(minimal.document->keyframes.empty());
}

TEST_CASE("scene file: JSON round trip is exact") {
    std::mt19937_64 rng(8);
    campath::PathSettings s;
    s.easeFraction = 0.123456789;
    s.viewInterpolation = campath::ViewInterpolation::Smooth;
    const campath::Document doc = testing::randomDocument(rng, 17, s);
    const LoadResult back = parseScene(campath::serializeScene(doc), "rt.json");
    REQUIRE(back.document);
    CHECK(back.diagnostics.empty());
    CHECK(*back.document == doc);
    const auto j = nlohmann::json::parse(campath::serializeScene(doc));
    CHECK(j["version"].get<int>() == 1);
    CHECK(j["settings"]["viewInterpolation"].get<std::string>() == "smooth");
    // Files without the timing keys are written without them (saved exactly as before).
    CHECK_FALSE(j["settings"].contains("duration"));
    CHECK_FALSE(j["settings"].contains("closed"));
    CHECK_FALSE(j["keyframes"][0].contains("duration"));
    CHECK_FALSE(j["keyframes"][0].contains("hold"));
}

TEST_CASE("scene file: timing keys (duration, hold, settings.duration, closed) round trip exactly") {
    std::mt19937_64 rng(9);
    campath::PathSettings s;
    s.duration = 12.5;
    s.closed = true;
    s.tension = -0.25;
    campath::Document doc = testing::randomDocument(rng, 5, s);
    std::vector<campath::Keyframe> keys = doc.keyframes.keys();
    keys[1].duration = 0.1 + 1.0 / 3.0;
    keys[2].hold = 2.0 / 7.0;
    doc.keyframes = campath::KeyframeList(keys);
    const LoadResult back = parseScene(campath::serializeScene(doc), "rt.json");
    REQUIRE(back.document);
    CHECK(back.diagnostics.empty());
    CHECK(*back.document == doc);
    CHECK(back.document->keyframes[1].duration == 0.1 + 1.0 / 3.0);
    CHECK_FALSE(back.document->keyframes[0].duration.has_value());
    CHECK(back.document->keyframes[2].hold == 2.0 / 7.0);
}

TEST_CASE("scene file: unknown keys warn but load") {
    const LoadResult r = parseScene(
        R"({"version": 1, "colour": "red", "settings": {"wobble": 1},
            "keyframes": [{"position": [0,0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1, "note": "x"}]})",
        "u.json");
    REQUIRE(r.document);
    REQUIRE(r.diagnostics.size() == 3);
    for (const Diagnostic& d : r.diagnostics) CHECK(d.severity == Diagnostic::Severity::Warning);
    CHECK(r.diagnostics[0].text() == "colour: unknown key, ignored");
    CHECK(r.diagnostics[1].text() == "settings.wobble: unknown key, ignored");
    CHECK(r.diagnostics[2].text() == "keyframes[0].note: unknown key, ignored");
}

TEST_CASE("scene file: diagnostics carry structured fields (file, keyframe, field, code, line)") {
    using Code = Diagnostic::Code;
    const std::string k = R"({"position": [0,0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1})";
    struct Case {
        std::string text;
        Code code;
        std::optional<std::size_t> keyframe;
        std::string field;
        std::optional<std::size_t> line;
    };
    const Case cases[] = {
        {"{\n  ]", Code::MalformedJson, std::nullopt, "", 2},
        {R"({"version": 1, "keyframes": [)" + k + R"(, {"position": [0,"a",0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1}]})",
         Code::WrongType, 1, "position[1]", std::nullopt},
        {R"({"version": 1, "keyframes": [)" + k + "," + k + R"(, {"position": [0,0,0], "lookAt": [0,0,1], "velocity": -2, "tangentLength": 1}]})",
         Code::OutOfRange, 2, "velocity", std::nullopt},
        {R"({"version": 1, "keyframes": [{"lookAt": [0,0,1], "velocity": 1, "tangentLength": 1}]})", Code::Missing, 0, "position", std::nullopt},
        {R"({"version": 1, "settings": {"easeFraction": 0.7}, "keyframes": []})", Code::OutOfRange, std::nullopt, "settings.easeFraction", std::nullopt},
        {R"({"version": 1, "settings": {"arcLength": "exact"}, "keyframes": []})", Code::UnknownValue, std::nullopt, "settings.arcLength", std::nullopt},
        {R"({"version": 3, "keyframes": []})", Code::UnsupportedVersion, std::nullopt, "version", std::nullopt},
        {R"({"version": 1, "keyframes": [{"position": [0,0,0], "lookAt": [0,0,1e999], "velocity": 1, "tangentLength": 1}]})", Code::MalformedJson, std::nullopt, "", 1},
    };
    for (const Case& c : cases) {
        CAPTURE(c.text);
        const LoadResult r = parseScene(c.text, "in.json");
        const Diagnostic* e = campath::firstError(r.diagnostics);
        REQUIRE(e);
        CHECK(e->code == c.code);
        CHECK(e->keyframe == c.keyframe);
        CHECK(e->field == c.field);
        CHECK(e->line == c.line);
        CHECK_FALSE(e->segment.has_value());
    }
    // Unknown keys are warnings with their own code and the key as the field.
    const LoadResult unknown = parseScene(R"({"version": 1, "keyframes": [], "extra": 1})", "in.json");
    REQUIRE(unknown.diagnostics.size() == 1);
    CHECK(unknown.diagnostics[0].severity == Diagnostic::Severity::Warning);
    CHECK(unknown.diagnostics[0].code == Code::UnknownKey);
    CHECK(unknown.diagnostics[0].field == "extra");
}

TEST_CASE("scene file: every class of bad input is refused with a message that names the place") {
    const std::string k = R"("position": [0,0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1)";
    const auto scene = [&](const std::string& keyframes) {
        return R"({"version": 1, "keyframes": [{)" + k + "}, " + keyframes + "]}";
    };
    struct Case {
        std::string text;
        std::string expected;  // the first error, exactly
    };
    const Case cases[] = {
        {"{\"version\": 1,\n  \"keyframes\": [}", "bad.json:2:17: malformed JSON: syntax error while parsing value - unexpected '}'; expected '[', '{', or a literal"},
        {"", "bad.json:1:1: malformed JSON: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal"},
        {"[1, 2]", "the scene must be a JSON object, not an array"},
        {R"({"version": 2, "keyframes": []})", "version: unsupported version 2 (this build reads version 1)"},
        {R"({"version": 1})", "keyframes: missing (required; may be an empty array)"},
        {R"({"version": 1, "keyframes": {}})", "keyframes: must be an array, not an object"},
        {scene(R"(7)"), "keyframes[1]: must be an object, not a number"},
        {scene(R"({"position": [0,0,0], "lookAt": [0,0,1], "tangentLength": 1})"), "keyframes[1].velocity: missing (required)"},
        {scene(R"({"position": [0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1})"), "keyframes[1].position: must have exactly 3 numbers, has 2"},
        {scene(R"({"position": [0,"a",0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1})"), "keyframes[1].position[1]: must be a number, not a string"},
        {scene(R"({"position": [0,0,0], "lookAt": [0,0,1], "velocity": -1, "tangentLength": 1})"), "keyframes[1].velocity: must be >= 0"},
        {scene(R"({"position": [0,0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": -0.5})"), "keyframes[1].tangentLength: must be >= 0"},
        {scene(R"({"position": [0,0,0], "lookAt": [0,0,1], "velocity": "fast", "tangentLength": 1})"), "keyframes[1].velocity: must be a number, not a string"},
        {scene(R"({"position": [0,0,0], "lookAt": [0,0,1e999], "velocity": 1, "tangentLength": 1})"), "bad.json:1:144: number out of range: 1e999 (not a finite double)"},
        {scene(R"({"position": [0,0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1, "fov": 180})"), "keyframes[1].fov: must be in (0, 180) degrees"},
        {scene(R"({"position": [0,0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1, "roll": null})"), "keyframes[1].roll: must be a number, not null"},
        {R"({"version": 1, "settings": {"easeFraction": 0.7}, "keyframes": []})", "settings.easeFraction: must be in [0, 0.5]"},
        {R"({"version": 1, "settings": {"speedProfile": "cubic"}, "keyframes": []})", "settings.speedProfile: unknown value \"cubic\" (expected one of \"linear\", \"sine\")"},
        {R"({"version": 1, "settings": {"tangentMode": 3}, "keyframes": []})", "settings.tangentMode: must be a string (one of \"view\", \"catmullRom\"), not a number"},
        {R"({"version": 1, "settings": {"arcLength": "exact"}, "keyframes": []})", "settings.arcLength: unknown value \"exact\" (expected one of \"accurate\", \"table\", \"tableLerp\", \"midpoint\", \"variance\")"},
        {R"({"version": 1, "settings": {"arcLengthSamples": 2.5}, "keyframes": []})", "settings.arcLengthSamples: must be an integer in [1, 100000]"},
        {R"({"version": 1, "settings": [], "keyframes": []})", "settings: must be an object, not an array"},
        {R"({"version": 1, "settings": {"midpointTolerance": 0}, "keyframes": []})", "settings.midpointTolerance: must be in (0, 1e9]"},
        {R"({"version": 1, "settings": {"varianceTolerance": -1}, "keyframes": []})", "settings.varianceTolerance: must be in (0, 1e18]"},
        {R"({"version": 1, "settings": {"tension": 1.5}, "keyframes": []})", "settings.tension: must be in [-1, 1]"},
        {R"({"version": 1, "settings": {"tension": "high"}, "keyframes": []})", "settings.tension: must be a number, not a string"},
        {R"({"version": 1, "settings": {"duration": 0}, "keyframes": []})", "settings.duration: must be > 0"},
        {R"({"version": 1, "settings": {"duration": 1e13}, "keyframes": []})", "settings.duration: must be <= 1e12"},
        {R"({"version": 1, "settings": {"closed": 1}, "keyframes": []})", "settings.closed: must be a boolean, not a number"},
        {R"({"version": 1, "settings": {"endTangents": "bessel"}, "keyframes": []})", "settings.endTangents: unknown value \"bessel\" (expected one of \"chord\", \"reflected\")"},
        {R"({"version": 1, "settings": {"endTangents": true}, "keyframes": []})", "settings.endTangents: must be a string (one of \"chord\", \"reflected\"), not a boolean"},
        {scene(R"({"position": [0,0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1, "duration": 0})"), "keyframes[1].duration: must be > 0"},
        {scene(R"({"position": [0,0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1, "duration": -2})"), "keyframes[1].duration: must be > 0"},
        {scene(R"({"position": [0,0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1, "duration": "2s"})"), "keyframes[1].duration: must be a number, not a string"},
        {scene(R"({"position": [0,0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1, "hold": -1})"), "keyframes[1].hold: must be >= 0"},
        {scene(R"({"position": [0,0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1, "hold": 2e12})"), "keyframes[1].hold: must be <= 1e12"},
        {std::string(40, '[') + std::string(40, ']'), "bad.json: JSON is nested deeper than 32 levels; refused"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.text);
        const LoadResult r = parseScene(c.text, "bad.json");
        CHECK_FALSE(r.document);  // nothing is half-applied
        CHECK(errorText(r) == c.expected);
    }
}

TEST_CASE("scene file: save is atomic, keeps a .bak, and loads back, load errors name the file") {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("campath-test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string file = (dir / "scene.json").string();
    std::mt19937_64 rng(4);
    const campath::Document first = testing::randomDocument(rng, 3), second = testing::randomDocument(rng, 4);
    REQUIRE(campath::saveSceneFile(file, first).ok);
    REQUIRE(campath::saveSceneFile(file, second).ok);
    const LoadResult now = campath::loadSceneFile(file), before = campath::loadSceneFile(file + ".bak");
    REQUIRE(now.document);
    REQUIRE(before.document);
    CHECK(*now.document == second);
    CHECK(*before.document == first);
    // No temporary files are left behind.
    int entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
    CHECK(entries == 2);

    const LoadResult missing = campath::loadSceneFile((dir / "nope.json").string());
    CHECK_FALSE(missing.document);
    CHECK(errorText(missing).find("nope.json: cannot open") != std::string::npos);
    {
        std::ofstream bad(dir / "bad.json");
        bad << R"({"version": 1, "keyframes": [{"position": [0,0,0]}]})";
    }
    const LoadResult bad = campath::loadSceneFile((dir / "bad.json").string());
    CHECK(errorText(bad) == (dir / "bad.json").string() + ": keyframes[0].lookAt: missing (required)");
    const campath::SaveResult denied = campath::saveSceneFile((dir / "no-such-folder" / "x.json").string(), first);
    CHECK_FALSE(denied.ok);
    CHECK(denied.message.find("x.json") != std::string::npos);
    fs::remove_all(dir);
}

namespace {
// One random keyframe object as JSON text: mostly valid, sometimes with a value out of range, a
// wrong type, a missing or repeated field, a 2- or 4-element array, integers, or a nested value.
std::string randomKeyframeText(std::mt19937& rng) {
    std::uniform_real_distribution<double> coordinate(-100.0, 100.0), chance(0.0, 1.0);
    const auto number = [&](double lo, double hi) {
        const double v = std::uniform_real_distribution<double>(lo, hi)(rng);
        if (chance(rng) < 0.1) return std::to_string(static_cast<long long>(v));  // an integer
        nlohmann::json j = v;
        return j.dump();
    };
    const auto vec3 = [&] {
        const double c = chance(rng);
        if (c < 0.03) return std::string("[1, 2]");
        if (c < 0.06) return std::string("[1, 2, 3, 4]");
        if (c < 0.08) return std::string("[1, \"2\", 3]");
        if (c < 0.10) return std::string("[1, [2], 3]");
        if (c < 0.11) return std::string("{\"x\": 1}");
        if (c < 0.12) return std::string("7");
        std::string v(1, '[');  // appended, not "[" + ...: GCC 12 warns (-Wrestrict) falsely on that
        for (int c3 = 0; c3 < 3; ++c3) v.append(c3 ? ", " : "").append(number(-100, 100));
        return v.append("]");
    };
    std::vector<std::string> fields;
    const auto maybe = [&](const char* name, const std::string& value, double present) {
        if (chance(rng) < present) fields.push_back(std::string("\"") + name + "\": " + value);
    };
    maybe("position", vec3(), 0.97);
    maybe("lookAt", vec3(), 0.97);
    maybe("velocity", chance(rng) < 0.05 ? std::string("null") : number(-0.5, 10), 0.97);
    maybe("tangentLength", number(-0.5, 10), 0.97);
    maybe("fov", number(-5, 190), 0.5);
    maybe("roll", chance(rng) < 0.03 ? std::string("true") : number(-360, 360), 0.5);
    maybe("duration", number(-1, 5), 0.2);
    maybe("hold", number(-0.5, 3), 0.2);
    if (chance(rng) < 0.05 && !fields.empty()) fields.push_back(fields[0]);  // a key given twice
    std::shuffle(fields.begin(), fields.end(), rng);
    std::string text = "{";
    for (std::size_t i = 0; i < fields.size(); ++i) text += (i ? ", " : "") + fields[i];
    return text + "}";
}

// The same element with a leading unknown key: never on the keyframe fast path (scene_file.cpp's
// FastKeyframe), so it is read from its JSON tree.
std::string treeOnly(const std::string& keyframe) {
    return keyframe == "{}" ? std::string("{\"zz\": 0}") : std::string("{\"zz\": 0, ") + keyframe.substr(1);
}

std::string sceneText(const std::vector<std::string>& keyframes) {
    std::string text = "{\"version\": 1, \"keyframes\": [";
    for (std::size_t i = 0; i < keyframes.size(); ++i) text += (i ? ",\n" : "\n") + keyframes[i];
    return text + "]}";
}

// The diagnostics as text, without the unknown-key warnings treeOnly adds.
std::vector<std::string> diagnosticTexts(const LoadResult& r) {
    std::vector<std::string> out;
    for (const Diagnostic& d : r.diagnostics)
        if (!(d.code == Diagnostic::Code::UnknownKey && d.field == "zz")) out.push_back(d.text());
    return out;
}
}  // namespace

TEST_CASE("scene file: keyframes read from SAX events equal those read from a JSON tree (random files)") {
    std::mt19937 rng(19);
    int valid = 0, invalid = 0;
    for (int file = 0; file < 300; ++file) {
        const int count = 1 + static_cast<int>(rng() % 6);
        std::vector<std::string> fast, tree;
        for (int i = 0; i < count; ++i) {
            fast.push_back(randomKeyframeText(rng));
            tree.push_back(treeOnly(fast.back()));
        }
        const LoadResult a = parseScene(sceneText(fast), "a.json");
        const LoadResult b = parseScene(sceneText(tree), "a.json");
        CAPTURE(sceneText(fast));
        CHECK(diagnosticTexts(a) == diagnosticTexts(b));
        REQUIRE(a.document.has_value() == b.document.has_value());
        if (a.document) {
            CHECK(a.document->keyframes.keys() == b.document->keyframes.keys());
            ++valid;
        } else {
            ++invalid;
        }
    }
    // Both kinds of file were drawn (the generator is not degenerate).
    CHECK(valid > 20);
    CHECK(invalid > 20);
}

TEST_CASE("scene file: large files load the same keys whatever the reserve estimate") {
    // Compact keys (the estimate of 64 bytes per key is below their size) and padded ones.
    for (const std::string& pad : {std::string(""), std::string(300, ' ')}) {
        std::vector<std::string> keys;
        for (int i = 0; i < 2000; ++i)
            keys.push_back(std::string("{\"position\":[") + std::to_string(i) + ",0,0],\"lookAt\":[0,0,-1],\"velocity\":1,\"tangentLength\":" +
                           std::to_string(i % 7) + pad + "}");
        const LoadResult r = parseScene(sceneText(keys), "big.json");
        REQUIRE(r.document);
        REQUIRE(r.document->keyframes.size() == 2000);
        for (std::size_t i = 0; i < 2000; i += 397) {
            CHECK(r.document->keyframes[i].position.x == static_cast<double>(i));
            CHECK(r.document->keyframes[i].tangentLength == static_cast<double>(i % 7));
        }
    }
}

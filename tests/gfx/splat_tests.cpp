// The splat renderer (app/gfx/splat_renderer, splat_sort) and the 3DGS fields of the PLY reader:
// the GL output against an independent CPU rasterizer (splat_reference.cpp) on synthetic scenes.
// The GL cases need a display: run under tests/support/with_xvfb.sh.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>
#include <unistd.h>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <stb/stb_image_write.h>

#include "gl_offscreen.h"
#include "gfx/splat_layer.h"
#include "gfx/splat_renderer.h"
#include "gfx/splat_sort.h"
#include "scene/scene_load.h"
#include "splat_reference.h"
#include "splat_scenes.h"

namespace fs = std::filesystem;
using splattest::Kind;

namespace {

fs::path workDir() {
    const fs::path d = fs::temp_directory_path() / ("splat_tests_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

double psnr(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
    REQUIRE(a.size() == b.size());
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double d = double(a[i]) - double(b[i]);
        sum += d * d;
    }
    const double mse = sum / double(a.size());
    return mse == 0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

std::vector<unsigned char> toBytes(const std::vector<glm::dvec3>& image) {
    std::vector<unsigned char> out;
    out.reserve(image.size() * 3);
    for (const glm::dvec3& p : image)
        for (int c = 0; c < 3; ++c) out.push_back(static_cast<unsigned char>(std::lround(std::clamp(p[c], 0.0, 1.0) * 255.0)));
    return out;
}

// PNG (top row first) of bottom-up RGB rows, when SPLAT_TEST_PNG_DIR is set (for looking at them).
void maybeWritePng(const std::string& name, const std::vector<unsigned char>& rgb, int w, int h) {
    const char* dir = std::getenv("SPLAT_TEST_PNG_DIR");
    if (!dir) return;
    stbi_flip_vertically_on_write(1);
    stbi_write_png((fs::path(dir) / (name + ".png")).c_str(), w, h, 3, rgb.data(), w * 3);
}

app::SceneModel loadSplats(const fs::path& file) {
    app::SceneLoadOptions o;
    o.splatMinOpacity = 0.0;
    app::SceneLoadResult r = app::loadScene(file.string(), o);
    REQUIRE_MESSAGE(r.model, (r.diagnostics.empty() ? std::string("?") : r.diagnostics[0].message));
    return std::move(*r.model);
}

std::vector<float> depthsOf(const std::vector<glm::vec3>& p, const app::SortView& v) {
    std::vector<float> d;
    for (const glm::vec3& x : p) d.push_back(glm::dot(x - v.eye, v.forward));
    return d;
}

// The set-up the GL cases share: a W x H offscreen GL context, an initialised splat renderer, a
// scratch folder, the background colour and the reference's test camera with its view and
// projection (near 0.05, far 2000). start() fails the test case when GL or the renderer cannot
// start; the destructor releases the renderer and the folder.
struct GlSplatFixture {
    const int W, H;
    std::string error;
    splattest::GlOffscreen gl;
    app::SplatRenderer renderer;
    const fs::path dir = workDir();
    const glm::dvec3 bg{0.62, 0.71, 0.80};
    const splatref::Camera cam;
    const glm::mat4 view, proj;
    bool started = false;

    GlSplatFixture(int w, int h)
        : W(w), H(h), gl(w, h, error), cam(splattest::testCamera(w, h)),
          view(glm::lookAt(glm::vec3(cam.eye), glm::vec3(cam.target), glm::vec3(cam.up))),
          proj(glm::perspective(float(cam.fovy), float(w) / float(h), 0.05f, 2000.0f)) {}
    ~GlSplatFixture() {
        if (started) renderer.destroy();
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    void start() {
        REQUIRE_MESSAGE(gl.ok(), error);
        REQUIRE_MESSAGE(renderer.init(error), error);
        started = true;
    }
    // `raw` written as the PLY `name` (SH degree `degree`), read back by the editor's loader,
    // uploaded and sorted for `view`.
    void show(const std::vector<splatref::RawSplat>& raw, int degree, const std::string& name) {
        const fs::path file = dir / name;
        splattest::writeSplatPly(file.string(), raw, degree);
        const app::SceneModel m = loadSplats(file);
        REQUIRE(renderer.upload(m.points, m.gaussians, error));
        renderer.sortNow(view);
    }
    // One frame drawn over the background (resolution and detail as SplatRenderer::draw takes them).
    std::vector<unsigned char> frame(float resolution = 1.0f, float detail = 1.0f) {
        return frameFrom(view, resolution, detail);
    }
    // The same from another model-view `v`.
    std::vector<unsigned char> frameFrom(const glm::mat4& v, float resolution = 1.0f, float detail = 1.0f) {
        gl.clear(float(bg.r), float(bg.g), float(bg.b));
        renderer.draw(v, proj, W, H, app::SplatMode::Splats, resolution, detail);
        return gl.read();
    }
    // The background alone, as bytes.
    std::vector<unsigned char> plain() const { return toBytes(std::vector<glm::dvec3>(std::size_t(W) * H, bg)); }
};

}  // namespace

TEST_CASE("sortBackToFront: the splats in front, farthest first, ties in index order (random inputs)") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-50.0f, 50.0f);
    for (int trial = 0; trial < 60; ++trial) {
        const std::size_t n = trial == 0 ? 0 : std::size_t(1) << (trial % 16);
        std::vector<glm::vec3> p(n);
        for (glm::vec3& x : p) x = {u(rng), u(rng), u(rng)};
        if (n > 4) p[n - 1] = p[0];  // an exact tie
        app::SortView v;
        v.eye = {u(rng) * 0.1f, u(rng) * 0.1f, u(rng) * 0.1f};
        v.forward = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(1e-3f));
        const float minDepth = trial % 3 == 0 ? -1e30f : u(rng) * 0.5f;
        std::vector<std::uint32_t> order;
        app::sortBackToFront(p, v, minDepth, order);
        // The reference: a stable comparison sort of the same depths.
        const std::vector<float> d = depthsOf(p, v);
        std::vector<std::uint32_t> want;
        for (std::uint32_t i = 0; i < n; ++i)
            if (d[i] > minDepth) want.push_back(i);
        std::stable_sort(want.begin(), want.end(), [&](std::uint32_t a, std::uint32_t b) { return d[a] > d[b]; });
        CAPTURE(trial);
        CHECK(order == want);
    }
}

TEST_CASE("SplatSorter: request() returns at once, take() gives the newest view's order") {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-10.0f, 10.0f);
    std::vector<glm::vec3> p(200000);
    for (glm::vec3& x : p) x = {u(rng), u(rng), u(rng)};
    app::SplatSorter sorter(p, -1e30f);
    std::vector<std::uint32_t> order;
    app::SortView got;
    double ms = 0;
    CHECK_FALSE(sorter.take(order, got, ms));  // nothing asked yet
    app::SortView last;
    for (int i = 0; i < 5; ++i) {  // requests pile up: only the newest needs sorting
        last.forward = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
        sorter.request(last);
    }
    while (sorter.busy()) std::this_thread::yield();
    REQUIRE(sorter.take(order, got, ms));
    if (got.forward != last.forward) {  // the worker may have finished an older one first
        while (sorter.busy()) std::this_thread::yield();
        REQUIRE(sorter.take(order, got, ms));
    }
    CHECK(got.forward == last.forward);
    std::vector<std::uint32_t> want;
    app::sortBackToFront(p, last, -1e30f, want);
    CHECK(order == want);
    CHECK(ms > 0.0);
    CHECK_FALSE(sorter.take(order, got, ms));
}

TEST_CASE("3DGS PLY: scale (exp), rotation (normalized, w first), opacity (sigmoid) and SH in the exporter's order") {
    const fs::path dir = workDir();
    struct Case {
        int degree;
        splattest::Kind kind;
    };
    for (const Case c : {Case{0, Kind::Isotropic}, Case{1, Kind::Rotated}, Case{2, Kind::Elongated}, Case{3, Kind::Mixed}}) {
        CAPTURE(c.degree);
        const auto raw = splattest::makeScene(c.kind, 20, c.degree, 11 + c.degree);
        const fs::path file = dir / ("deg" + std::to_string(c.degree) + ".ply");
        splattest::writeSplatPly(file.string(), raw, c.degree);
        const app::SceneModel m = loadSplats(file);
        const app::SceneSplats& g = m.gaussians;
        REQUIRE(m.splats);
        REQUIRE(g.count() == raw.size());
        REQUIRE(g.consistent());
        CHECK(g.shDegree == c.degree);
        for (std::size_t i = 0; i < raw.size(); ++i) {
            CAPTURE(i);
            for (int a = 0; a < 3; ++a) CHECK(g.scales[i][a] == doctest::Approx(std::exp(raw[i].logScale[a])).epsilon(1e-5));
            const glm::dvec4 q = raw[i].rotation / glm::length(raw[i].rotation);
            CHECK(g.rotations[i].w == doctest::Approx(q.x).epsilon(1e-5));
            CHECK(g.rotations[i].x == doctest::Approx(q.y).epsilon(1e-5));
            CHECK(g.rotations[i].y == doctest::Approx(q.z).epsilon(1e-5));
            CHECK(g.rotations[i].z == doctest::Approx(q.w).epsilon(1e-5));
            CHECK(g.opacities[i] == doctest::Approx(1.0 / (1.0 + std::exp(-raw[i].opacityLogit))).epsilon(1e-5));
            for (std::size_t k = 0; k < raw[i].sh.size(); ++k)
                CHECK(g.sh[i * raw[i].sh.size() + k] == doctest::Approx(raw[i].sh[k]).epsilon(1e-5));
        }
    }
    SUBCASE("an f_rest count between degrees keeps the largest whole degree (10 values: degree 1)") {
        auto raw = splattest::makeScene(Kind::Isotropic, 3, 1, 5);
        const fs::path file = dir / "rest10.ply";
        {
            std::ofstream out(file, std::ios::binary);
            out << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                   "property float f_dc_0\nproperty float f_dc_1\nproperty float f_dc_2\n";
            for (int i = 0; i < 10; ++i) out << "property float f_rest_" << i << "\n";
            out << "property float opacity\nend_header\n1 2 3 0.1 0.2 0.3";
            for (int i = 0; i < 10; ++i) out << " " << i + 1;
            out << " 0\n";
        }
        const app::SceneModel m = loadSplats(file);
        REQUIRE(m.gaussians.count() == 1);
        CHECK(m.gaussians.shDegree == 1);
        // Coefficient k of channel c is f_rest_{c * 3 + k - 1}: red 1 2 3, green 4 5 6, blue 7 8 9.
        const std::vector<float> want = {0.1f, 0.2f, 0.3f, 1, 4, 7, 2, 5, 8, 3, 6, 9};
        for (std::size_t k = 0; k < want.size(); ++k) CHECK(m.gaussians.sh[k] == doctest::Approx(want[k]));
        // No scale_* / rot_*: the fallback isotropic, unrotated splat.
        CHECK(m.gaussians.scales[0].x == doctest::Approx(std::exp(-4.0)));
        CHECK(m.gaussians.rotations[0].w == 1.0f);
        CHECK(m.gaussians.opacities[0] == doctest::Approx(0.5));
    }
    SUBCASE("keepSplatGaussians false (scene-info): positions and colours only") {
        const auto raw = splattest::makeScene(Kind::Rotated, 7, 3, 4);
        const fs::path file = dir / "nogauss.ply";
        splattest::writeSplatPly(file.string(), raw, 3);
        app::SceneLoadOptions o;
        o.splatMinOpacity = 0.0;
        o.keepSplatGaussians = false;
        const app::SceneLoadResult r = app::loadScene(file.string(), o);
        REQUIRE(r.model);
        CHECK(r.model->splats);
        CHECK(r.model->pointCount() == raw.size());
        CHECK(r.model->gaussians.count() == 0);
        CHECK(r.model->gaussians.bytes() == 0);
    }
    SUBCASE("placement: Z up and scale 2 double the scales, turn the rotations, keep SH in file axes") {
        const auto raw = splattest::makeScene(Kind::Rotated, 5, 1, 9);
        const fs::path file = dir / "placed.ply";
        splattest::writeSplatPly(file.string(), raw, 1);
        app::SceneLoadOptions o;
        o.splatMinOpacity = 0.0;
        o.upAxis = app::SceneUpAxis::Z;
        o.scale = 2.0;
        const app::SceneLoadResult r = app::loadScene(file.string(), o);
        REQUIRE(r.model);
        const app::SceneSplats& g = r.model->gaussians;
        const glm::mat3 turn(glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));  // file -> world
        for (std::size_t i = 0; i < raw.size(); ++i) {
            CHECK(g.scales[i].x == doctest::Approx(2.0 * std::exp(raw[i].logScale.x)).epsilon(1e-5));
            // The splat's first axis in the world is the file's first axis turned.
            const glm::dvec4 q = raw[i].rotation / glm::length(raw[i].rotation);
            const glm::mat3 fileR = glm::mat3_cast(glm::quat(float(q.x), float(q.y), float(q.z), float(q.w)));
            const glm::vec3 want = turn * fileR[0];
            const glm::vec3 got = glm::mat3_cast(g.rotations[i])[0];
            CHECK(glm::length(want - got) < 1e-5f);
        }
        // World +y (up) is the file's +z.
        const glm::vec3 up = g.shFrame * glm::vec3(0, 1, 0);
        CHECK(glm::length(up - glm::vec3(0, 0, 1)) < 1e-6f);
    }
}

TEST_CASE("GL splats match the CPU reference rasterizer: PSNR >= 40 dB at 320x240") {
    GlSplatFixture f(320, 240);
    f.start();
    struct Case {
        const char* name;
        Kind kind;
        std::size_t count;
        int degree;
    };
    const Case cases[] = {
        {"isotropic", Kind::Isotropic, 300, 0},
        {"elongated", Kind::Elongated, 300, 0},
        {"rotated", Kind::Rotated, 300, 1},
        {"semi-transparent", Kind::Transparent, 300, 0},
        {"overlapping", Kind::Overlapping, 300, 2},
        {"behind the camera", Kind::BehindCamera, 300, 0},
        {"partly off screen", Kind::OffScreen, 300, 1},
        {"mixed, SH degree 3", Kind::Mixed, 400, 3},
    };
    for (const Case& c : cases) {
        const std::string name = c.name;
        CAPTURE(name);
        const auto raw = splattest::makeScene(c.kind, c.count, c.degree, 1234);
        f.show(raw, c.degree, std::string("scene_") + std::to_string(int(c.kind)) + ".ply");
        const std::vector<unsigned char> got = f.frame();
        const std::vector<unsigned char> want = toBytes(splatref::render(raw, c.degree, f.cam, f.bg));
        const double db = psnr(got, want);
        MESSAGE(name << ": " << db << " dB, " << f.renderer.stats().drawn << " of " << raw.size() << " splats sorted in");
        CHECK(db >= 40.0);
        // Not a blank image: the splats changed many pixels from the background.
        CHECK(psnr(got, f.plain()) < 30.0);
        CHECK_FALSE(f.renderer.stats().orderStale);
        maybeWritePng(std::string("gl_") + std::to_string(int(c.kind)), got, f.W, f.H);
        maybeWritePng(std::string("ref_") + std::to_string(int(c.kind)), want, f.W, f.H);
    }
}

TEST_CASE("GL splats placed by a scaled, turned model matrix (Z up, scale 2.5, translate) match the reference") {
    // The editor draws a file's splats with view * placement. A similarity placement P changes no
    // pixel when the camera moves with it: the GL frame of the file's splats seen from the world
    // camera P * (file camera), drawn with lookAt(world camera) * P, must match the reference of
    // the file's splats seen from the file camera. SH degree 3: the view direction of the colours
    // must come out in file axes too.
    constexpr int W = 320, H = 240;
    std::string error;
    splattest::GlOffscreen gl(W, H, error);
    REQUIRE_MESSAGE(gl.ok(), error);
    app::SplatRenderer renderer;
    REQUIRE_MESSAGE(renderer.init(error), error);
    const fs::path dir = workDir();
    const glm::dvec3 bg(0.62, 0.71, 0.80);
    const splatref::Camera cam = splattest::testCamera(W, H);
    const glm::mat4 proj = glm::perspective(float(cam.fovy), float(W) / H, 0.05f, 2000.0f);
    struct Placement {
        const char* name;
        float scale;
        glm::mat3 turn;  // file -> world axes
        glm::vec3 translate;
    };
    const glm::mat3 zUp(glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));  // file +z -> world +y
    const Placement placements[] = {
        {"identity", 1.0f, glm::mat3(1.0f), glm::vec3(0.0f)},
        {"Z up, scale 2.5, translated", 2.5f, zUp, glm::vec3(1.0f, -2.0f, 3.0f)},
        {"Z up, scale 0.4, translated", 0.4f, zUp, glm::vec3(-4.0f, 0.5f, 2.0f)},
    };
    const glm::mat4 fileView = glm::lookAt(glm::vec3(cam.eye), glm::vec3(cam.target), glm::vec3(cam.up));
    // The near cull is at view depth 0.2 in camera units, i.e. 0.2 / scale in file units: the
    // frames equal the reference only without splats between the cut-offs (0.08 .. 0.5 here).
    std::vector<splatref::RawSplat> raw;
    for (const splatref::RawSplat& r : splattest::makeScene(Kind::Mixed, 400, 3, 4321)) {
        const float d = -(fileView * glm::vec4(glm::vec3(r.position), 1.0f)).z;
        if (!(d > app::kSplatNearCull / 2.5f && d <= app::kSplatNearCull / 0.4f)) raw.push_back(r);
    }
    REQUIRE(raw.size() > 350);
    const fs::path file = dir / "placed.ply";
    splattest::writeSplatPly(file.string(), raw, 3);
    const app::SceneModel m = loadSplats(file);
    REQUIRE(renderer.upload(m.points, m.gaussians, error));
    const std::vector<unsigned char> want = toBytes(splatref::render(raw, 3, cam, bg));
    for (const Placement& pl : placements) {
        const std::string name = pl.name;
        CAPTURE(name);
        glm::mat4 placement = glm::mat4(pl.turn * pl.scale);
        placement[3] = glm::vec4(pl.translate, 1.0f);
        const auto toWorld = [&](const glm::dvec3& p) { return glm::vec3(placement * glm::vec4(glm::vec3(p), 1.0f)); };
        const glm::mat4 worldView = glm::lookAt(toWorld(cam.eye), toWorld(cam.target), pl.turn * glm::vec3(cam.up));
        const glm::mat4 modelView = worldView * placement;
        renderer.sortNow(modelView);
        gl.clear(float(bg.r), float(bg.g), float(bg.b));
        renderer.draw(modelView, proj, W, H, app::SplatMode::Splats);
        const std::vector<unsigned char> got = gl.read();
        const double db = psnr(got, want);
        MESSAGE(name << ": " << db << " dB");
        CHECK(db >= 40.0);
        CHECK_FALSE(renderer.stats().orderStale);
        const std::vector<unsigned char> plain = toBytes(std::vector<glm::dvec3>(std::size_t(W) * H, bg));
        CHECK(psnr(got, plain) < 30.0);
        maybeWritePng(std::string("placed_") + std::to_string(int(pl.scale * 10)), got, W, H);
    }
    renderer.destroy();
    fs::remove_all(dir);
}

TEST_CASE("reduced resolution (while flying): half-size splats blended over the frame stay close to the reference") {
    // Drawn at 160 x 120 and blended, linearly filtered, over a 320 x 240 background: not the
    // reference's pixels, but close (edges blur), and the background outside the splats untouched.
    GlSplatFixture f(320, 240);
    f.start();
    const auto raw = splattest::makeScene(Kind::Mixed, 400, 3, 777);
    f.show(raw, 3, "reduced.ply");
    const std::vector<unsigned char> want = toBytes(splatref::render(raw, 3, f.cam, f.bg));
    const std::vector<unsigned char> full = f.frame(1.0f);
    const std::vector<unsigned char> half = f.frame(0.5f);
    const double dbFull = psnr(full, want), dbHalf = psnr(half, want);
    MESSAGE("full " << dbFull << " dB, half resolution " << dbHalf << " dB");
    CHECK(dbFull >= 40.0);
    CHECK(dbHalf >= 24.0);
    CHECK(dbHalf < dbFull);  // the reduced path was taken
    const std::vector<unsigned char> plain = f.plain();
    CHECK(psnr(half, plain) < 30.0);
    // Pixels the splats leave alone keep the background exactly (the low-resolution frame is
    // cleared to transparent); those within ~2 px of a splat's edge take some of its blur, which
    // in this busy scene is about a quarter of them (1719 of 2260 kept when written).
    std::size_t same = 0, total = 0;
    for (std::size_t i = 0; i < want.size(); i += 3) {
        if (want[i] != plain[i] || want[i + 1] != plain[i + 1] || want[i + 2] != plain[i + 2]) continue;
        ++total;
        same += half[i] == plain[i] && half[i + 1] == plain[i + 1] && half[i + 2] == plain[i + 2];
    }
    CHECK(total > 0);
    MESSAGE(same << " of " << total << " background pixels kept exactly");
    CHECK(double(same) >= 0.7 * double(total));
    maybeWritePng("reduced_half", half, f.W, f.H);
}

TEST_CASE("detail while flying: draw(..., detail) draws exactly the most important splats, in order") {
    // detail 0.25 of the mixed scene must be the reference's picture of the 100 splats with the
    // largest opacity x area (two largest axes): the subset is right and still sorted.
    GlSplatFixture f(320, 240);
    f.start();
    const auto raw = splattest::makeScene(Kind::Mixed, 400, 3, 4242);
    f.show(raw, 3, "detail.ply");
    const auto importance = [](const splatref::RawSplat& s) {
        glm::dvec3 e = glm::exp(s.logScale);
        std::sort(&e[0], &e[0] + 3);
        return e[1] * e[2] / (1.0 + std::exp(-s.opacityLogit));
    };
    std::vector<splatref::RawSplat> byImportance = raw;
    std::stable_sort(byImportance.begin(), byImportance.end(),
                     [&](const splatref::RawSplat& a, const splatref::RawSplat& b) { return importance(a) > importance(b); });
    const std::vector<unsigned char> all = f.frame();
    const std::size_t inFront = f.renderer.stats().drawn;
    CHECK(f.frame(1.0f, 1.0f) == all);  // detail 1 is the full frame
    const std::vector<unsigned char> want = toBytes(splatref::render(raw, 3, f.cam, f.bg));
    double previous = 99.0;
    for (const float detail : {0.5f, 0.25f}) {
        CAPTURE(detail);
        const std::size_t keep = app::splatDetailKeep(raw.size(), detail);
        const std::vector<splatref::RawSplat> top(byImportance.begin(), byImportance.begin() + std::ptrdiff_t(keep));
        const std::vector<unsigned char> got = f.frame(1.0f, detail);
        CHECK(f.renderer.stats().drawn <= keep);
        CHECK(f.renderer.stats().drawn < inFront);
        const double dbSubset = psnr(got, toBytes(splatref::render(top, 3, f.cam, f.bg)));
        const double dbAll = psnr(got, want);
        MESSAGE("detail " << detail << ": " << f.renderer.stats().drawn << " of " << inFront << " splats, " << dbSubset
                          << " dB against the reference of those, " << dbAll << " dB against all");
        CHECK(dbSubset >= 40.0);
        CHECK(dbAll < previous);  // fewer splats, further from the full picture
        previous = dbAll;
        // The first detail frame thinned the full order; once the subset's own worker has sorted
        // it for this view, the same picture from that order.
        const std::size_t sorts = f.renderer.stats().sorts;
        f.renderer.waitForSort();
        CHECK(f.renderer.stats().sorts == sorts + 1);
        CHECK(f.frame(1.0f, detail) == got);
        maybeWritePng("detail_" + std::to_string(int(detail * 100)), got, f.W, f.H);
    }
    // Back to all: the whole order again.
    CHECK(f.frame() == all);
    CHECK(f.renderer.stats().drawn == inFront);
    // Fly 40 degrees around the target with detail frames (only the subset is sorted meanwhile),
    // then stop: the full frame there is the exact one (it waits for a full order), not one drawn
    // in the order from before the flight.
    glm::mat4 moved = f.view;
    for (int step = 1; step <= 8; ++step) {
        const glm::vec3 target(f.cam.target);
        moved = glm::lookAt(target + glm::angleAxis(glm::radians(5.0f * step), glm::vec3(f.cam.up)) * (glm::vec3(f.cam.eye) - target),
                            target, glm::vec3(f.cam.up));
        f.frameFrom(moved, 1.0f, 0.25f);
        f.renderer.waitForSort();
    }
    const std::vector<unsigned char> stopped = f.frameFrom(moved);
    f.renderer.sortNow(moved);
    CHECK(stopped == f.frameFrom(moved));
    CHECK(stopped != all);  // the view did move
}

TEST_CASE("SplatLayer::setMovingBudget: moving frames draw at most the budget, a still frame all of them") {
    constexpr int W = 320, H = 240;
    std::string error;
    splattest::GlOffscreen gl(W, H, error);
    REQUIRE_MESSAGE(gl.ok(), error);
    app::SplatLayer layer;
    REQUIRE_MESSAGE(layer.init(error), error);
    const fs::path dir = workDir();
    const splatref::Camera cam = splattest::testCamera(W, H);
    const glm::mat4 view = glm::lookAt(glm::vec3(cam.eye), glm::vec3(cam.target), glm::vec3(cam.up));
    const glm::mat4 turned = glm::rotate(view, glm::radians(0.1f), glm::vec3(0, 1, 0));
    const glm::mat4 proj = glm::perspective(float(cam.fovy), float(W) / H, 0.05f, 2000.0f);
    const auto raw = splattest::makeScene(Kind::Isotropic, 400, 0, 5);
    const fs::path file = dir / "budget.ply";
    splattest::writeSplatPly(file.string(), raw, 0);
    const app::SceneModel m = loadSplats(file);
    REQUIRE(layer.sync(&m, error));
    layer.setMovingBudget(50);
    glViewport(0, 0, W, H);
    // Flying from the start (no exact frame, so no full order ever): the subset's own worker
    // delivers, and the moving frames draw it.
    std::size_t flying = 0;
    for (int frame = 0; frame < 400 && flying == 0; ++frame) {
        layer.draw(glm::rotate(view, glm::radians(0.5f * frame), glm::vec3(0, 1, 0)), proj, W, H, app::SplatMode::Splats, false);
        flying = layer.stats().drawn;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    CHECK(flying > 0);
    CHECK(flying <= 50);
    layer.draw(view, proj, W, H, app::SplatMode::Splats, true);  // exact: all
    const std::size_t all = layer.stats().drawn;
    CHECK(all > 50);
    layer.draw(turned, proj, W, H, app::SplatMode::Splats, false);  // the view moved
    CHECK(layer.stats().drawn <= 50);
    CHECK(layer.stats().drawn > 0);
    layer.draw(turned, proj, W, H, app::SplatMode::Splats, false);  // still: all again
    CHECK(layer.stats().drawn == all);
    layer.setMovingBudget(0);  // 0: no budget
    layer.draw(view, proj, W, H, app::SplatMode::Splats, false);
    CHECK(layer.stats().drawn == all);
    layer.destroy();
    fs::remove_all(dir);
}

TEST_CASE("SplatLayer (the editor's hook) in a viewport that does not start at the window's corner") {
    constexpr int W = 320, H = 240;
    std::string error;
    splattest::GlOffscreen gl(W, H, error);
    REQUIRE_MESSAGE(gl.ok(), error);
    const fs::path dir = workDir();
    const glm::dvec3 bg(0.62, 0.71, 0.80);
    const splatref::Camera cam = splattest::testCamera(W, H);
    const glm::mat4 view = glm::lookAt(glm::vec3(cam.eye), glm::vec3(cam.target), glm::vec3(cam.up));
    {
        // The mixed scene at 160 x 120 in the upper right quarter; the rest stays background.
        constexpr int w = W / 2, h = H / 2;
        app::SplatLayer layer;
        REQUIRE_MESSAGE(layer.init(error), error);
        const auto raw = splattest::makeScene(Kind::Mixed, 400, 3, 99);
        const fs::path file = dir / "layer.ply";
        splattest::writeSplatPly(file.string(), raw, 3);
        const app::SceneModel m = loadSplats(file);
        splatref::Camera small = cam;
        small.width = w;
        small.height = h;
        const glm::mat4 p = glm::perspective(float(cam.fovy), float(w) / h, 0.05f, 2000.0f);
        // No model: nothing drawn.
        REQUIRE(layer.sync(nullptr, error));
        gl.clear(float(bg.r), float(bg.g), float(bg.b));
        glViewport(W - w, H - h, w, h);
        layer.draw(view, p, w, h, app::SplatMode::Splats, true);
        const std::vector<unsigned char> plainFull = toBytes(std::vector<glm::dvec3>(std::size_t(W) * H, bg));
        CHECK(gl.read() == plainFull);
        REQUIRE(layer.sync(&m, error));
        REQUIRE(layer.sync(&m, error));  // the same model: no second upload
        CHECK(layer.stats().splats == raw.size());
        layer.draw(view, p, w, h, app::SplatMode::Splats, true);
        const std::vector<unsigned char> got = gl.read();
        std::vector<unsigned char> quarter, outside;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x)
                for (int c = 0; c < 3; ++c) {
                    const unsigned char v = got[(std::size_t(y) * W + x) * 3 + c];
                    (x >= W - w && y >= H - h ? quarter : outside).push_back(v);
                }
        const std::vector<unsigned char> want = toBytes(splatref::render(raw, 3, small, bg));
        const double db = psnr(quarter, want);
        MESSAGE("viewport at (160, 120): " << db << " dB");
        CHECK(db >= 40.0);
        CHECK(psnr(outside, std::vector<unsigned char>(plainFull.begin(), plainFull.begin() + outside.size())) == 99.0);
        layer.destroy();
    }
    fs::remove_all(dir);
}

TEST_CASE("setWriteDepth: a solid splat writes its centre's depth where alpha >= 0.5, nothing elsewhere") {
    constexpr int W = 320, H = 240;
    std::string error;
    splattest::GlOffscreen gl(W, H, error);
    REQUIRE_MESSAGE(gl.ok(), error);
    app::SplatRenderer renderer;
    REQUIRE_MESSAGE(renderer.init(error), error);
    const splatref::Camera cam = splattest::testCamera(W, H);
    const glm::mat4 view = glm::lookAt(glm::vec3(cam.eye), glm::vec3(cam.target), glm::vec3(cam.up));
    const glm::mat4 proj = glm::perspective(float(cam.fovy), float(W) / H, 0.05f, 2000.0f);
    app::ScenePoints points;
    app::SceneSplats g;
    points.positions = {glm::vec3(0.0f)};
    points.colours = {glm::u8vec4(255)};
    g.scales = {glm::vec3(0.3f)};
    g.rotations = {glm::quat(1, 0, 0, 0)};
    g.opacities = {0.95f};
    g.sh = {1.0f, 1.0f, 1.0f};
    REQUIRE(renderer.upload(points, g, error));
    const glm::vec4 clip = proj * view * glm::vec4(0, 0, 0, 1);
    const float want = 0.5f * clip.z / clip.w + 0.5f;
    const glm::vec2 centre = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * glm::vec2(W, H);
    const auto depthAt = [&](int x, int y) {
        float d = -1.0f;
        glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
        return d;
    };
    for (const bool on : {false, true}) {
        CAPTURE(on);
        renderer.setWriteDepth(on);
        renderer.sortNow(view);
        gl.clear(0, 0, 0);
        renderer.draw(view, proj, W, H, app::SplatMode::Splats);
        const int cx = int(centre.x), cy = int(centre.y);
        if (on)
            CHECK(depthAt(cx, cy) == doctest::Approx(want).epsilon(1e-4));
        else
            CHECK(depthAt(cx, cy) == 1.0f);
        CHECK(depthAt(2, 2) == 1.0f);  // far from the splat: untouched
        CHECK_FALSE(glIsEnabled(GL_DEPTH_TEST));  // the caller's state is given back
    }
    renderer.destroy();
}

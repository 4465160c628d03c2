// splat_bench: measures the splat renderer (app/gfx/splat_renderer) offscreen.
//   splat_bench [--splats N] [--size WxH] [--frames F] [--degree D] [--file PLY] [--shots DIR]
//               [--write PLY] [--points] [--resolution R] [--detail D]
// Without --file it draws N synthetic splats (default 200,000, SH degree D = 3) spread over a
// 20 x 3 x 20 unit block, seen by a camera that orbits it by 0.5 degree a frame (flying: the order
// goes stale and the worker re-sorts while frames go on). Prints per-frame times (median, p95, max;
// each frame ends with glFinish), the worker's sort times, how many frames drew with an older order,
// load time and memory per splat. --write PLY writes the synthetic scene as a 3DGS PLY first and
// then loads it back through the editor's loader (the 1,000,000-splat file check). --shots DIR
// writes DIR/points.png and DIR/splats.png of the first frame.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <stb/stb_image_write.h>

#include "gl_offscreen.h"
#include "gfx/splat_renderer.h"
#include "scene/scene_load.h"
#include "splat_scenes.h"

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

double cpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5))];
}

long peakRssKb() {
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
    return -1;
}

std::vector<splatref::RawSplat> benchScene(std::size_t n, int degree) {
    std::mt19937 rng(42);
    const auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    const std::size_t K = static_cast<std::size_t>((degree + 1) * (degree + 1));
    std::vector<splatref::RawSplat> out(n);
    for (splatref::RawSplat& s : out) {
        s.position = {uni(-10, 10), uni(0, 3), uni(-10, 10)};
        s.logScale = {uni(std::log(0.005), std::log(0.06)), uni(std::log(0.005), std::log(0.06)),
                      uni(std::log(0.005), std::log(0.06))};
        s.rotation = {uni(-1, 1), uni(-1, 1), uni(-1, 1), uni(-1, 1)};
        s.opacityLogit = uni(-1.0, 4.0);
        s.sh.resize(K * 3);
        for (int c = 0; c < 3; ++c) s.sh[c] = uni(-1.5, 1.5);
        for (std::size_t j = 3; j < s.sh.size(); ++j) s.sh[j] = uni(-0.2, 0.2);
    }
    return out;
}

// The synthetic scene straight into the renderer's input (activations as the loader applies them).
void toScene(const std::vector<splatref::RawSplat>& raw, int degree, app::ScenePoints& points, app::SceneSplats& g) {
    g.shDegree = degree;
    for (const splatref::RawSplat& s : raw) {
        points.positions.push_back(glm::vec3(s.position));
        points.colours.push_back(glm::u8vec4(200));
        g.scales.push_back(glm::exp(glm::vec3(s.logScale)));
        g.rotations.push_back(glm::normalize(glm::quat(float(s.rotation.x), float(s.rotation.y), float(s.rotation.z), float(s.rotation.w))));
        g.opacities.push_back(float(1 / (1 + std::exp(-s.opacityLogit))));
        for (double v : s.sh) g.sh.push_back(float(v));
    }
}

void writePng(const std::string& path, const std::vector<unsigned char>& rgb, int w, int h) {
    stbi_flip_vertically_on_write(1);
    if (!stbi_write_png(path.c_str(), w, h, 3, rgb.data(), w * 3)) std::fprintf(stderr, "cannot write %s\n", path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    std::size_t n = 200000;
    int width = 1280, height = 720, frames = 120, degree = 3;
    std::string file, shots, write;
    bool pointsMode = false;
    float resolution = 1.0f;  // --resolution R: SplatRenderer::draw's reduced resolution while flying
    float detail = 1.0f;      // --detail D: SplatRenderer::draw's fraction of the splats while flying
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
        if (a == "--splats") n = std::stoul(next());
        else if (a == "--size") std::sscanf(next().c_str(), "%dx%d", &width, &height);
        else if (a == "--frames") frames = std::stoi(next());
        else if (a == "--degree") degree = std::stoi(next());
        else if (a == "--file") file = next();
        else if (a == "--shots") shots = next();
        else if (a == "--write") write = next();
        else if (a == "--points") pointsMode = true;
        else if (a == "--resolution") resolution = std::stof(next());
        else if (a == "--detail") detail = std::stof(next());
        else {
            std::fprintf(stderr, "usage: splat_bench [--splats N] [--size WxH] [--frames F] [--degree D] [--file PLY] [--shots DIR] [--write PLY] [--points] [--resolution R] [--detail D]\n");
            return 2;
        }
    }
    app::ScenePoints points;
    app::SceneSplats gaussians;
    if (!write.empty()) {
        const auto t = Clock::now();
        splattest::writeSplatPly(write, benchScene(n, degree), degree);
        std::printf("wrote %s: %zu splats, degree %d, %.0f ms\n", write.c_str(), n, degree, msSince(t));
        file = write;
    }
    if (!file.empty()) {
        const auto t = Clock::now();
        app::SceneLoadResult r = app::loadScene(file);
        if (!r.model) {
            std::fprintf(stderr, "error: %s\n", r.diagnostics.empty() ? file.c_str() : r.diagnostics[0].message.c_str());
            return 1;
        }
        std::printf("loaded %s: %zu splats (%zu dropped), degree %d, %.0f ms, peak RSS %ld MB\n", file.c_str(),
                    r.model->pointCount(), r.model->droppedSplats, r.model->gaussians.shDegree, msSince(t), peakRssKb() / 1024);
        points = std::move(r.model->points);
        gaussians = std::move(r.model->gaussians);
    } else {
        toScene(benchScene(n, degree), degree, points, gaussians);
    }
    n = points.positions.size();
    const double cpuBytes = double(gaussians.bytes() + points.positions.capacity() * sizeof(glm::vec3) +
                                   points.colours.capacity() * sizeof(glm::u8vec4)) / double(std::max<std::size_t>(n, 1));

    std::string error;
    splattest::GlOffscreen gl(width, height, error);
    if (!gl.ok()) {
        std::fprintf(stderr, "error: %s\n", error.c_str());
        return 1;
    }
    std::printf("GL: %s, %s\n", glGetString(GL_RENDERER), glGetString(GL_VERSION));
    app::SplatRenderer renderer;
    if (!renderer.init(error)) {
        std::fprintf(stderr, "error: %s\n", error.c_str());
        return 1;
    }
    auto t = Clock::now();
    if (!renderer.upload(points, gaussians, error)) {
        std::fprintf(stderr, "error: %s\n", error.c_str());
        return 1;
    }
    glFinish();
    std::printf("upload: %.0f ms; memory per splat: %.0f bytes in the SceneModel, %.0f bytes of GPU buffers; peak RSS %ld MB\n",
                msSince(t), cpuBytes, renderer.gpuBytesPerSplat(), peakRssKb() / 1024);

    const glm::mat4 proj = glm::perspective(glm::radians(60.0f), float(width) / height, 0.05f, 2000.0f);
    const auto viewAt = [&](int frame) {
        const float a = glm::radians(0.5f * frame);
        const glm::vec3 eye(12.0f * std::cos(a), 4.0f, 12.0f * std::sin(a));
        return glm::lookAt(eye, glm::vec3(0, 1, 0), glm::vec3(0, 1, 0));
    };
    if (!shots.empty()) {
        renderer.sortNow(viewAt(0));
        for (const auto& [mode, name] : {std::pair{app::SplatMode::Points, "points"}, std::pair{app::SplatMode::Splats, "splats"}}) {
            gl.clear(0.62f, 0.71f, 0.80f);
            renderer.draw(viewAt(0), proj, width, height, mode);
            writePng(shots + "/" + name + ".png", gl.read(), width, height);
        }
        std::printf("wrote %s/points.png and %s/splats.png\n", shots.c_str(), shots.c_str());
    }
    t = Clock::now();
    renderer.sortNow(viewAt(0));
    std::printf("first sort (blocking): %.1f ms\n", msSince(t));

    std::vector<double> frameMs, sortMs, cpuFrameMs;
    const app::SplatMode mode = pointsMode ? app::SplatMode::Points : app::SplatMode::Splats;
    std::size_t stale = 0, lastSorts = renderer.stats().sorts;
    for (int f = 0; f < frames; ++f) {
        t = Clock::now();
        const double cpu0 = cpuMs();
        gl.clear(0.62f, 0.71f, 0.80f);
        renderer.draw(viewAt(f), proj, width, height, mode, resolution, detail);
        glFinish();
        frameMs.push_back(msSince(t));
        cpuFrameMs.push_back(cpuMs() - cpu0);
        if (renderer.stats().orderStale) ++stale;
        if (renderer.stats().sorts != lastSorts) {
            sortMs.push_back(renderer.stats().lastSortMs);
            lastSorts = renderer.stats().sorts;
        }
    }
    std::printf("%zu splats at %dx%d, %d frames flying (%s): frame median %.1f ms, p95 %.1f ms, max %.1f ms "
                "(CPU time of all threads, sorter included: median %.1f ms); "
                "%zu re-sorts on the worker, sort median %.1f ms, max %.1f ms; %zu frames drew an older order; last frame drew %zu\n",
                n, width, height, frames, pointsMode ? "points" : "splats", percentile(frameMs, 0.5), percentile(frameMs, 0.95),
                percentile(frameMs, 1.0), percentile(cpuFrameMs, 0.5), sortMs.size(), percentile(sortMs, 0.5),
                percentile(sortMs, 1.0), stale, renderer.stats().drawn);
    if (mode == app::SplatMode::Splats && (resolution < 1.0f || detail < 1.0f)) {
        // The flying frame's fidelity: the same view (exact order) drawn with the moving settings
        // against all splats at full resolution.
        renderer.sortNow(viewAt(0));
        gl.clear(0.62f, 0.71f, 0.80f);
        renderer.draw(viewAt(0), proj, width, height, mode);
        const std::vector<unsigned char> full = gl.read();
        gl.clear(0.62f, 0.71f, 0.80f);
        renderer.draw(viewAt(0), proj, width, height, mode, resolution, detail);
        const std::vector<unsigned char> moving = gl.read();
        double se = 0.0;
        for (std::size_t i = 0; i < full.size(); ++i) se += std::pow(double(full[i]) - double(moving[i]), 2.0);
        const double mse = se / double(std::max<std::size_t>(full.size(), 1));
        std::printf("flying frame (resolution %.2f, detail %.2f, %zu splats drawn) against the full frame: PSNR %.1f dB\n",
                    resolution, detail, renderer.stats().drawn, mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : 99.0);
        if (!shots.empty()) writePng(shots + "/flying.png", moving, width, height);
    }
    renderer.destroy();
    return 0;
}

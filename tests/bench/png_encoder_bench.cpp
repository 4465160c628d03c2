// The PNG encoder of rendered frames alone (issue 19, target 3): one 1280x720 frame -- frame 20 of
// `render assets/demo.json --fps 1` (demo_frame_1280x720.png), held bottom-up as RGBA like glReadPixels gives it -- encoded by app::PngEncoder at
// each level and filter, and by stb_image_write (the encoder before). Reports the time per frame
// and the file size (counter "bytes"). One thread: the render runs one encoder per core.
//   png_encoder_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "render/png_encoder.h"

namespace {

struct Frame {
    int width = 0, height = 0;
    std::vector<unsigned char> rgbaBottomUp;
    std::vector<unsigned char> rgbTopDown;
};

const Frame& frame() {
    static const Frame f = [] {
        Frame fr;
        int n = 0;
        std::unique_ptr<unsigned char, void (*)(void*)> image(stbi_load(PNG_BENCH_FRAME, &fr.width, &fr.height, &n, 4),
                                                              stbi_image_free);
        if (!image) {
            std::fprintf(stderr, "png_encoder_bench: cannot read %s\n", PNG_BENCH_FRAME);
            std::exit(1);
        }
        const std::size_t row = static_cast<std::size_t>(fr.width) * 4;
        fr.rgbaBottomUp.resize(row * fr.height);
        for (int y = 0; y < fr.height; ++y)
            std::copy_n(image.get() + static_cast<std::size_t>(fr.height - 1 - y) * row, row,
                        fr.rgbaBottomUp.data() + static_cast<std::size_t>(y) * row);
        for (std::size_t i = 0; i < row * fr.height; i += 4)
            fr.rgbTopDown.insert(fr.rgbTopDown.end(), image.get() + i, image.get() + i + 3);
        return fr;
    }();
    return f;
}

void BM_PngEncoder(benchmark::State& state) {
    const Frame& f = frame();
    const int level = static_cast<int>(state.range(0));
    const auto filter = static_cast<app::PngFilter>(state.range(1));
    app::PngEncoder encoder(level, filter);
    const app::PngImage image{f.rgbaBottomUp.data(), f.width, f.height, 4, static_cast<std::size_t>(f.width) * 4, true};
    std::string png, error;
    for (auto _ : state) {
        if (!encoder.encode(image, png, error)) state.SkipWithError(error.c_str());
        benchmark::DoNotOptimize(png.data());
    }
    state.counters["bytes"] = static_cast<double>(png.size());
    static const char* names[] = {"None", "Sub", "Up", "?", "Paeth"};
    state.SetLabel(std::string("level ") + std::to_string(level) + ", " + names[state.range(1)]);
}
BENCHMARK(BM_PngEncoder)
    ->ArgsProduct({{0, 1, 2, 4, 6, 9, 12}, {0, 1, 2, 4}})
    ->Unit(benchmark::kMillisecond);

// The encoder before: stb_image_write (zlib level 8 of its own, all five filters tried per row).
void BM_StbImageWrite(benchmark::State& state) {
    const Frame& f = frame();
    std::string png;
    const auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
    };
    for (auto _ : state) {
        png.clear();
        if (!stbi_write_png_to_func(append, &png, f.width, f.height, 3, f.rgbTopDown.data(), f.width * 3))
            state.SkipWithError("stb_image_write failed");
        benchmark::DoNotOptimize(png.data());
    }
    state.counters["bytes"] = static_cast<double>(png.size());
}
BENCHMARK(BM_StbImageWrite)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

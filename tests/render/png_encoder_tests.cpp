// app::PngEncoder (libdeflate): every level and filter is lossless. Each encoded image is decoded by
// stb_image (an independent decoder) and compared byte for byte with the input and with what the
// previous encoder (stb_image_write) gives for the same pixels. No GL.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "render/png_encoder.h"

namespace {

using Pixels = std::vector<unsigned char>;

// The image as stb_image decodes `png` (RGB, top row first); empty when it does not decode.
Pixels decode(const std::string& png, int& width, int& height) {
    int n = 0;
    std::unique_ptr<unsigned char, void (*)(void*)> data(
        stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()), static_cast<int>(png.size()), &width,
                              &height, &n, 3),
        stbi_image_free);
    if (!data) return {};
    return Pixels(data.get(), data.get() + static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
}

// The RGB, top-row-first image that `source` (channels per pixel, rows bottom-up when bottomUp) shows.
Pixels expectedRgb(const Pixels& source, int w, int h, int channels, bool bottomUp) {
    Pixels rgb;
    for (int y = 0; y < h; ++y) {
        const int sy = bottomUp ? h - 1 - y : y;
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c)
                rgb.push_back(source[(static_cast<std::size_t>(sy) * w + x) * channels + c]);
    }
    return rgb;
}

// Kinds of content: noise (incompressible, every filter branch), smooth gradients (what the filters
// are for), flat areas with edges (a rendered frame's sky and walls).
Pixels makeImage(int kind, int w, int h, int channels, std::mt19937& rng) {
    Pixels p(static_cast<std::size_t>(w) * h * channels);
    std::uniform_int_distribution<int> byte(0, 255);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c) {
                unsigned char& v = p[(static_cast<std::size_t>(y) * w + x) * channels + c];
                if (kind == 0) v = static_cast<unsigned char>(byte(rng));
                else if (kind == 1) v = static_cast<unsigned char>((x * (c + 1) + y * 3) & 255);
                else v = static_cast<unsigned char>(((x / 7 + y / 5) % 3) * 100 + c * 20 + (byte(rng) < 8 ? 1 : 0));
            }
    return p;
}

const char* filterName(app::PngFilter f) {
    switch (f) {
    case app::PngFilter::None: return "None";
    case app::PngFilter::Sub: return "Sub";
    case app::PngFilter::Up: return "Up";
    case app::PngFilter::Paeth: return "Paeth";
    }
    return "?";
}

}  // namespace

TEST_CASE("every level and filter decodes to the input pixels, RGB and RGBA, top-down and bottom-up") {
    struct Size { int w, h; };
    const Size sizes[] = {{1, 1}, {1, 7}, {2, 3}, {7, 5}, {64, 36}, {333, 17}};
    const app::PngFilter filters[] = {app::PngFilter::None, app::PngFilter::Sub, app::PngFilter::Up,
                                      app::PngFilter::Paeth};
    std::mt19937 rng(20261216);
    std::string png, error;
    int cases = 0;
    for (const Size s : sizes)
        for (int channels : {3, 4})
            for (bool bottomUp : {false, true})
                for (int kind = 0; kind < 3; ++kind) {
                    const Pixels source = makeImage(kind, s.w, s.h, channels, rng);
                    const Pixels want = expectedRgb(source, s.w, s.h, channels, bottomUp);
                    for (int level = app::kMinPngLevel; level <= app::kMaxPngLevel; ++level)
                        for (app::PngFilter filter : filters) {
                            CAPTURE(s.w);
                            CAPTURE(s.h);
                            CAPTURE(channels);
                            CAPTURE(bottomUp);
                            CAPTURE(kind);
                            CAPTURE(level);
                            const std::string filterText = filterName(filter);
                            CAPTURE(filterText);
                            app::PngEncoder encoder(level, filter);
                            const app::PngImage image{source.data(), s.w, s.h, channels,
                                                      static_cast<std::size_t>(s.w) * channels, bottomUp};
                            REQUIRE(encoder.encode(image, png, error));
                            int w = 0, h = 0;
                            const Pixels got = decode(png, w, h);
                            REQUIRE(w == s.w);
                            REQUIRE(h == s.h);
                            REQUIRE(got == want);
                            ++cases;
                        }
                }
    CHECK(cases == 6 * 2 * 2 * 3 * 13 * 4);
}

TEST_CASE("same pixels as the previous encoder (stb_image_write) for the same frame; reuse across sizes") {
    // A real frame: the editor's screenshot (1280x720 RGB), as glReadPixels would give it with RGBA.
    int w = 0, h = 0, n = 0;
    std::unique_ptr<unsigned char, void (*)(void*)> shot(stbi_load(CAMERA_EDITOR_SCREENSHOT, &w, &h, &n, 4),
                                                         stbi_image_free);
    REQUIRE(shot);
    const std::size_t row = static_cast<std::size_t>(w) * 4;
    // Bottom-up copy, as the framebuffer holds it.
    Pixels framebuffer(row * h);
    for (int y = 0; y < h; ++y)
        std::copy_n(shot.get() + static_cast<std::size_t>(h - 1 - y) * row, row, framebuffer.data() + y * row);

    // The previous encoder: stb_image_write of the RGB image, top row first.
    Pixels rgb;
    for (std::size_t i = 0; i < row * h; i += 4) rgb.insert(rgb.end(), shot.get() + i, shot.get() + i + 3);
    std::string old;
    const auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
    };
    REQUIRE(stbi_write_png_to_func(append, &old, w, h, 3, rgb.data(), w * 3));
    int ow = 0, oh = 0;
    const Pixels oldPixels = decode(old, ow, oh);
    REQUIRE(oldPixels == rgb);

    std::string png, error;
    for (int level : {0, 1, 6, 12}) {
        CAPTURE(level);
        app::PngEncoder encoder(level);
        // One encoder, frames of different sizes in turn: its buffers are reused and resized.
        for (int crop : {0, 1, 0}) {
            const int cw = w - crop * 17, ch = h - crop * 9;
            const app::PngImage image{framebuffer.data() + static_cast<std::size_t>(crop) * 9 * row, cw, ch, 4, row, true};
            REQUIRE(encoder.encode(image, png, error));
            int dw = 0, dh = 0;
            const Pixels got = decode(png, dw, dh);
            REQUIRE(dw == cw);
            REQUIRE(dh == ch);
            if (crop == 0) {
                CHECK(got == oldPixels);
            } else {
                // Row y of the cropped image is row y of the full image, its first cw pixels.
                bool same = true;
                for (int y = 0; y < ch && same; ++y)
                    same = std::equal(got.begin() + static_cast<long>(y) * cw * 3, got.begin() + static_cast<long>(y + 1) * cw * 3,
                                      oldPixels.begin() + static_cast<long>(y) * w * 3);
                CHECK(same);
            }
        }
        // Level 0 stores (a little over the 3 bytes per pixel); level 1 compresses the frame.
        if (level == 0) CHECK(png.size() > rgb.size());
        if (level == 1) CHECK(png.size() < rgb.size() / 4);
    }
}

TEST_CASE("bad images are refused with a message, not encoded") {
    const Pixels p(64 * 4, 7);
    std::string png = "old", error;
    app::PngEncoder encoder;
    struct Case { app::PngImage image; const char* message; };
    const Case cases[] = {
        {{nullptr, 4, 4, 4, 16, false}, "the image is empty"},
        {{p.data(), 0, 4, 4, 16, false}, "the image is empty"},
        {{p.data(), 4, -1, 4, 16, false}, "the image is empty"},
        {{p.data(), 4, 4, 2, 8, false}, "the image has 2 channels (3 or 4 can be encoded)"},
        {{p.data(), 4, 4, 4, 15, false}, "the image's row stride 15 is shorter than a row (16 bytes)"},
        {{p.data(), 1 << 30, 1 << 30, 3, std::size_t{3} << 30, false}, "the image is too large for one PNG chunk (1073741824x1073741824)"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.message);
        error.clear();
        CHECK_FALSE(encoder.encode(c.image, png, error));
        CHECK(error == c.message);
        CHECK(png.empty());
    }
    // Out-of-range levels are clamped to the nearest one.
    CHECK(app::PngEncoder(-3).level() == 0);
    CHECK(app::PngEncoder(99).level() == 12);
    CHECK(app::defaultPngFilter(0) == app::PngFilter::None);
    CHECK(app::defaultPngFilter(1) == app::PngFilter::None);
    CHECK(app::PngEncoder(6, app::PngFilter::Paeth).filter() == app::PngFilter::Paeth);
}

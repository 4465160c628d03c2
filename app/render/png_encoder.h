#pragma once
#include <cstddef>
#include <string>
#include <vector>

struct libdeflate_compressor;

namespace app {

// Compression levels of `render --png-level` (libdeflate's): 0 stores the pixels uncompressed,
// 1 is the fastest (the default), 12 the smallest files. Every level is lossless.
inline constexpr int kMinPngLevel = 0;
inline constexpr int kMaxPngLevel = 12;
inline constexpr int kDefaultPngLevel = 1;

// The PNG row filter applied before compression (PNG spec, section 9.2). Up is one subtraction per
// byte and vectorizes; Paeth predicts better and costs ~3x more.
enum class PngFilter { None = 0, Sub = 1, Up = 2, Paeth = 4 };  // the PNG filter type bytes (3 is Average)

// The filter used at a compression level when none is asked for: None at every level. Measured
// (png_encoder_bench, a 1280x720 demo frame): the rendered scene's flat colours repeat as they
// are, which DEFLATE's matches find, so None gives both the fastest and the smallest files --
// level 1: None 5.9 ms and 102 KB, Up 11.6 ms and 142 KB, Paeth 15.4 ms and 111 KB; level 9:
// 87 KB, 126 KB, 95 KB. Up and Paeth stay for content where they win (photographs, gradients).
PngFilter defaultPngFilter(int level);

// A pixel image to encode: `rows` rows of `width` pixels, `channels` bytes each (3 = RGB, 4 = RGBA;
// the alpha byte is dropped), rows `stride` bytes apart (>= width * channels). `bottomUp`: the
// first row in memory is the image's bottom row (glReadPixels' order).
struct PngImage {
    const unsigned char* pixels = nullptr;
    int width = 0;
    int height = 0;
    int channels = 3;
    std::size_t stride = 0;
    bool bottomUp = false;
};

// Encodes 8-bit RGB PNGs (one IDAT chunk, zlib stream by libdeflate). One encoder per thread: it
// keeps its compressor and row buffers between frames. Not copyable.
class PngEncoder {
public:
    // level in [kMinPngLevel, kMaxPngLevel] (clamped), filter as defaultPngFilter(level) unless given.
    explicit PngEncoder(int level = kDefaultPngLevel);
    PngEncoder(int level, PngFilter filter);
    ~PngEncoder();
    PngEncoder(const PngEncoder&) = delete;
    PngEncoder& operator=(const PngEncoder&) = delete;

    // Encode `image` into `png` (replacing its content). False, with `error` set, when the image is
    // empty, its size over the PNG limit (2^31 - 1 per side), channels not 3 or 4, the stride too
    // short, or memory runs out.
    bool encode(const PngImage& image, std::string& png, std::string& error);

    int level() const { return level_; }
    PngFilter filter() const { return filter_; }

private:
    int level_;
    PngFilter filter_;
    libdeflate_compressor* compressor_ = nullptr;
    std::vector<unsigned char> filtered_;  // filter byte + row, for every row
};

}  // namespace app

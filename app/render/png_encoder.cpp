#include "render/png_encoder.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>

#include <libdeflate.h>

namespace app {
namespace {

void putU32(unsigned char* p, std::uint32_t v) {
    p[0] = static_cast<unsigned char>(v >> 24);
    p[1] = static_cast<unsigned char>(v >> 16);
    p[2] = static_cast<unsigned char>(v >> 8);
    p[3] = static_cast<unsigned char>(v);
}

// The CRC of a chunk whose type starts at `type` and whose data (`length` bytes) follows it.
std::uint32_t chunkCrc(const unsigned char* type, std::size_t length) {
    return libdeflate_crc32(0, type, 4 + length);
}

// One filtered row: out[0] the filter type, out[1..] the filtered bytes of `cur` (n bytes, RGB)
// against `prev` (the row above, or nullptr for the first row, which is then treated as zeros).
void filterRow(PngFilter filter, const unsigned char* cur, const unsigned char* prev, std::size_t n,
               unsigned char* out) {
    constexpr std::size_t bpp = 3;
    // The first row has no row above: Up of it is None, Paeth of it is Sub (spec 9.4, b = c = 0).
    if (!prev && filter == PngFilter::Up) filter = PngFilter::None;
    if (!prev && filter == PngFilter::Paeth) filter = PngFilter::Sub;
    out[0] = static_cast<unsigned char>(filter);
    unsigned char* o = out + 1;
    switch (filter) {
    case PngFilter::None:
        std::memcpy(o, cur, n);
        break;
    case PngFilter::Sub:
        for (std::size_t i = 0; i < bpp && i < n; ++i) o[i] = cur[i];
        for (std::size_t i = bpp; i < n; ++i) o[i] = static_cast<unsigned char>(cur[i] - cur[i - bpp]);
        break;
    case PngFilter::Up:
        for (std::size_t i = 0; i < n; ++i) o[i] = static_cast<unsigned char>(cur[i] - prev[i]);
        break;
    case PngFilter::Paeth:
        for (std::size_t i = 0; i < bpp && i < n; ++i) o[i] = static_cast<unsigned char>(cur[i] - prev[i]);
        for (std::size_t i = bpp; i < n; ++i) {
            const int a = cur[i - bpp], b = prev[i], c = prev[i - bpp];
            const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
            const int predicted = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
            o[i] = static_cast<unsigned char>(cur[i] - predicted);
        }
        break;
    }
}

}  // namespace

PngFilter defaultPngFilter(int) { return PngFilter::None; }

PngEncoder::PngEncoder(int level) : PngEncoder(level, defaultPngFilter(std::clamp(level, kMinPngLevel, kMaxPngLevel))) {}

PngEncoder::PngEncoder(int level, PngFilter filter)
    : level_(std::clamp(level, kMinPngLevel, kMaxPngLevel)), filter_(filter) {}

PngEncoder::~PngEncoder() {
    if (compressor_) libdeflate_free_compressor(compressor_);
}

bool PngEncoder::encode(const PngImage& image, std::string& png, std::string& error) {
    png.clear();
    if (!image.pixels || image.width < 1 || image.height < 1) {
        error = "the image is empty";
        return false;
    }
    if (image.channels != 3 && image.channels != 4) {
        error = "the image has " + std::to_string(image.channels) + " channels (3 or 4 can be encoded)";
        return false;
    }
    const std::size_t width = static_cast<std::size_t>(image.width), height = static_cast<std::size_t>(image.height);
    const std::size_t packedRow = width * 3, sourceRow = width * static_cast<std::size_t>(image.channels);
    if (image.stride < sourceRow) {
        error = "the image's row stride " + std::to_string(image.stride) + " is shorter than a row (" +
                std::to_string(sourceRow) + " bytes)";
        return false;
    }
    const std::size_t filteredRow = packedRow + 1;
    // One IDAT chunk holds at most 2^31 - 1 bytes; the zlib bound adds a little to the raw size.
    if (width > 0x7fffffffu || height > 0x7fffffffu ||
        filteredRow > (std::size_t{0x7fff0000u}) / height) {
        error = "the image is too large for one PNG chunk (" + std::to_string(width) + "x" + std::to_string(height) + ")";
        return false;
    }
    if (!compressor_) {
        compressor_ = libdeflate_alloc_compressor(level_);
        if (!compressor_) {
            error = "out of memory for the PNG compressor";
            return false;
        }
    }
    const std::size_t raw = filteredRow * height;
    try {
        filtered_.resize(raw + (image.channels == 4 ? 2 * packedRow : 0));
    } catch (const std::bad_alloc&) {
        error = "out of memory for a " + std::to_string(width) + "x" + std::to_string(height) + " PNG";
        return false;
    }
    // RGBA rows are packed to RGB in two row buffers after the filtered rows (this one, the one above).
    unsigned char* packed[2] = {filtered_.data() + raw, filtered_.data() + raw + packedRow};
    const unsigned char* prev = nullptr;
    for (std::size_t y = 0; y < height; ++y) {
        const std::size_t sourceY = image.bottomUp ? height - 1 - y : y;
        const unsigned char* src = image.pixels + sourceY * image.stride;
        const unsigned char* cur = src;
        if (image.channels == 4) {
            unsigned char* dst = packed[y & 1];
            for (std::size_t x = 0; x < width; ++x) {
                dst[3 * x] = src[4 * x];
                dst[3 * x + 1] = src[4 * x + 1];
                dst[3 * x + 2] = src[4 * x + 2];
            }
            cur = dst;
        }
        filterRow(filter_, cur, prev, packedRow, filtered_.data() + y * filteredRow);
        prev = cur;
    }

    const std::size_t bound = libdeflate_zlib_compress_bound(compressor_, raw);
    constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    constexpr std::size_t kIhdr = 8 + 13 + 4, kIdatHead = 8, kCrc = 4, kIend = 12;
    try {
        png.resize(sizeof kSignature + kIhdr + kIdatHead + bound + kCrc + kIend);
    } catch (const std::bad_alloc&) {
        error = "out of memory for a " + std::to_string(width) + "x" + std::to_string(height) + " PNG";
        return false;
    }
    auto* out = reinterpret_cast<unsigned char*>(png.data());
    std::memcpy(out, kSignature, sizeof kSignature);
    unsigned char* ihdr = out + sizeof kSignature;
    putU32(ihdr, 13);
    std::memcpy(ihdr + 4, "IHDR", 4);
    putU32(ihdr + 8, static_cast<std::uint32_t>(width));
    putU32(ihdr + 12, static_cast<std::uint32_t>(height));
    ihdr[16] = 8;  // bit depth
    ihdr[17] = 2;  // colour type: RGB
    ihdr[18] = 0;  // deflate
    ihdr[19] = 0;  // adaptive filtering, one filter type byte per row
    ihdr[20] = 0;  // not interlaced
    putU32(ihdr + 21, chunkCrc(ihdr + 4, 13));
    unsigned char* idat = ihdr + kIhdr;
    const std::size_t compressed =
        libdeflate_zlib_compress(compressor_, filtered_.data(), raw, idat + kIdatHead, bound);
    if (compressed == 0) {  // cannot happen with the bound: an internal error
        error = "the PNG compressor failed";
        png.clear();
        return false;
    }
    putU32(idat, static_cast<std::uint32_t>(compressed));
    std::memcpy(idat + 4, "IDAT", 4);
    putU32(idat + kIdatHead + compressed, chunkCrc(idat + 4, compressed));
    unsigned char* iend = idat + kIdatHead + compressed + kCrc;
    putU32(iend, 0);
    std::memcpy(iend + 4, "IEND", 4);
    putU32(iend + 8, chunkCrc(iend + 4, 0));
    png.resize(static_cast<std::size_t>(iend + kIend - out));
    return true;
}

}  // namespace app

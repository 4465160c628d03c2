#include "scene/texture_image.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include <stb/stb_image.h>

namespace app {

std::optional<SceneTexture> decodeTexture(const unsigned char* bytes, std::size_t size, std::size_t maxBytes,
                                          std::string* error) {
    const auto fail = [&](std::string message) -> std::optional<SceneTexture> {
        if (error) *error = std::move(message);
        return std::nullopt;
    };
    if (size == 0) return fail("empty image");
    if (size > static_cast<std::size_t>(INT32_MAX)) return fail("image over 2 GiB");
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(bytes, static_cast<int>(size), &w, &h, &channels))
        return fail(std::string("not a readable image (") + stbi_failure_reason() + ")");
    if (w <= 0 || h <= 0 || w > kMaxTextureSide || h > kMaxTextureSide)
        return fail("image is " + std::to_string(w) + "x" + std::to_string(h) + ", over the limit of 16384x16384");
    const std::size_t decoded = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4;
    if (decoded > maxBytes) return fail("image of " + std::to_string(decoded) + " bytes is over the texture budget");
    unsigned char* pixels = stbi_load_from_memory(bytes, static_cast<int>(size), &w, &h, &channels, 4);
    if (!pixels) return fail(std::string("corrupt image (") + stbi_failure_reason() + ")");
    SceneTexture t;
    t.width = w;
    t.height = h;
    t.rgba.assign(pixels, pixels + decoded);
    stbi_image_free(pixels);
    return t;
}

std::optional<SceneTexture> loadTextureFile(const std::string& path, std::size_t maxBytes, std::string* error) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        if (error) *error = std::filesystem::exists(path, ec) ? "not a regular file" : "not found";
        return std::nullopt;
    }
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec || size > (std::uintmax_t{256} << 20)) {
        if (error) *error = ec ? ec.message() : "image file over 256 MiB";
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    if (!in || !in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()))) {
        if (error) *error = std::string("cannot read: ") + std::strerror(errno);
        return std::nullopt;
    }
    auto t = decodeTexture(bytes.data(), bytes.size(), maxBytes, error);
    if (t) t->source = path;
    return t;
}

}  // namespace app

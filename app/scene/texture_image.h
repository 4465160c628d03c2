#pragma once
#include <cstddef>
#include <optional>
#include <string>

#include "scene/scene_model.h"

namespace app {

// The largest texture side accepted, in pixels.
inline constexpr int kMaxTextureSide = 16384;

// Decodes a PNG, JPEG, BMP, TGA, ... image held in `bytes` (size `size`) to RGBA8 with stb_image.
// Checks the dimensions in the image header first: nullopt and `error` when it is not an image,
// is corrupt, has a side over kMaxTextureSide, or would decode to more than `maxBytes` bytes.
std::optional<SceneTexture> decodeTexture(const unsigned char* bytes, std::size_t size, std::size_t maxBytes,
                                          std::string* error);

// Reads and decodes the image file at `path` (at most 256 MiB of file); as decodeTexture.
std::optional<SceneTexture> loadTextureFile(const std::string& path, std::size_t maxBytes, std::string* error);

}  // namespace app

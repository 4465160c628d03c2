#pragma once
#include <string>

namespace app {

// Read the whole back buffer (width x height pixels, RGB) and write it to `path` as PNG, rows
// flipped so the file's top is the window's top. Returns false with `error` set on failure.
bool writeScreenshot(const std::string& path, int width, int height, std::string& error);

}  // namespace app

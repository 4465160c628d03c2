#pragma once
#include <optional>
#include <string>
#include <vector>

#include "campath/camera_path.h"

namespace app {

// Shared pieces of the headless commands (info, sample, export, render).

// Loads and bakes scene FILE: warnings and the first error go to stderr, each naming the file;
// nullopt when the file does not load or the path has an error (e.g. a segment never arrives).
std::optional<campath::CameraPath> loadPathForCommand(const std::string& file);

// `text` as a finite number > 0 written in full (no trailing characters); nullopt otherwise.
std::optional<double> parsePositiveNumber(const std::string& text);

// `text` as an image side in pixels: decimal digits only, in [1, max]; nullopt otherwise.
std::optional<int> parseImageSide(const std::string& text, int max);

// `text` as a whole number in [min, max]: decimal digits only (no sign, at most 18); nullopt otherwise.
std::optional<long long> parseWholeNumber(const std::string& text, long long min, long long max);

// An image size in pixels (each side in [1, the caller's maximum]).
struct ImageSize {
    int width = 0;
    int height = 0;
};
// `text` as "WxH" (or "WXH") with both sides parseImageSide(..., max); nullopt otherwise.
std::optional<ImageSize> parseImageSize(const std::string& text, int max);

// True when any argument is --help or -h.
bool wantsHelp(const std::vector<std::string>& args);
// Prints "camera-editor: MESSAGE" and the command's help to stderr; returns 2 (bad usage).
int usageError(const std::string& message, const char* help);

}  // namespace app

// render_image_check: checks of `camera-editor render` output, with stb_image.
//   render_image_check nonblank [--size WxH] [--min-colours N] [--median-colours M] FILE.png...
//       every file decodes, has the given size and at least N distinct colours (default 2: more
//       than the clear colour), and the median file has at least M (default 0)
//   render_image_check compare SCREENSHOT.png FRAME.png --at X,Y [--skip-top N] [--max-diff D]
//                      [--max-bad-fraction F]
//       FRAME against the same-sized rectangle of SCREENSHOT whose top-left pixel is (X, Y),
//       leaving out the rectangle's top N rows (the viewport's HUD text). A pixel is bad when a
//       channel differs by more than D (default 0); pass when bad pixels <= F of those compared
//       (default 0). --diff OUT.png writes the differences (x8, white = 32 or more) for a look.
// Exit 0 when the check passes, 1 when it fails (with the reason), 2 on bad usage.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace {

struct Image {
    int width = 0, height = 0;
    std::unique_ptr<unsigned char, void (*)(void*)> pixels{nullptr, stbi_image_free};
    const unsigned char* at(int x, int y) const { return pixels.get() + 3 * (static_cast<long>(y) * width + x); }
};

bool load(const char* file, Image& image) {
    int n = 0;
    image.pixels.reset(stbi_load(file, &image.width, &image.height, &n, 3));
    if (!image.pixels) std::fprintf(stderr, "render_image_check: cannot read %s: %s\n", file, stbi_failure_reason());
    return image.pixels != nullptr;
}

int usage() {
    std::fprintf(stderr, "usage: render_image_check nonblank [--size WxH] [--min-colours N] [--median-colours M] FILE.png...\n"
                         "       render_image_check compare SCREENSHOT.png FRAME.png --at X,Y [--skip-top N]\n"
                         "                          [--max-diff D] [--max-bad-fraction F]\n");
    return 2;
}

int nonblank(int argc, char** argv) {
    int width = 0, height = 0, minColours = 2;
    std::size_t medianColours = 0;
    std::vector<const char*> files;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--size" && i + 1 < argc) {
            if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2) return usage();
        } else if (a == "--min-colours" && i + 1 < argc) {
            minColours = std::atoi(argv[++i]);
        } else if (a == "--median-colours" && i + 1 < argc) {
            medianColours = static_cast<std::size_t>(std::atol(argv[++i]));
        } else {
            files.push_back(argv[i]);
        }
    }
    if (files.empty()) return usage();
    std::vector<std::size_t> counts;
    for (const char* file : files) {
        Image image;
        if (!load(file, image)) return 1;
        if (width > 0 && (image.width != width || image.height != height)) {
            std::fprintf(stderr, "render_image_check: %s is %dx%d, want %dx%d\n", file, image.width, image.height, width, height);
            return 1;
        }
        std::set<int> colours;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const unsigned char* p = image.at(x, y);
                colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
            }
        counts.push_back(colours.size());
        if (static_cast<int>(colours.size()) < minColours) {
            std::fprintf(stderr, "render_image_check: %s looks blank: %zu colours (want >= %d)\n", file, colours.size(), minColours);
            return 1;
        }
    }
    std::sort(counts.begin(), counts.end());
    const std::size_t median = counts[counts.size() / 2];
    std::printf("render_image_check: %zu files not blank: distinct colours fewest %zu, median %zu, most %zu\n",
                files.size(), counts.front(), median, counts.back());
    if (median < medianColours) {
        std::fprintf(stderr, "render_image_check: the median file has %zu colours (want >= %zu)\n", median, medianColours);
        return 1;
    }
    return 0;
}

int compare(int argc, char** argv) {
    if (argc < 4) return usage();
    int x0 = -1, y0 = -1, skipTop = 0, maxDiff = 0;
    double maxBadFraction = 0.0;
    const char* diffFile = nullptr;
    for (int i = 4; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--at" && std::sscanf(argv[i + 1], "%d,%d", &x0, &y0) == 2) continue;
        if (a == "--skip-top") skipTop = std::atoi(argv[i + 1]);
        else if (a == "--max-diff") maxDiff = std::atoi(argv[i + 1]);
        else if (a == "--max-bad-fraction") maxBadFraction = std::atof(argv[i + 1]);
        else if (a == "--diff") diffFile = argv[i + 1];
        else return usage();
    }
    if (x0 < 0 || y0 < 0) return usage();
    Image shot, frame;
    if (!load(argv[2], shot) || !load(argv[3], frame)) return 1;
    if (x0 + frame.width > shot.width || y0 + frame.height > shot.height) {
        std::fprintf(stderr, "render_image_check: a %dx%d frame at %d,%d does not fit in the %dx%d screenshot\n",
                     frame.width, frame.height, x0, y0, shot.width, shot.height);
        return 1;
    }
    long compared = 0, bad = 0, equal = 0;
    int worst = 0;
    double sum = 0.0;
    std::vector<unsigned char> diff(static_cast<std::size_t>(frame.width) * frame.height, 0);
    for (int y = skipTop; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const unsigned char* a = shot.at(x0 + x, y0 + y);
            const unsigned char* b = frame.at(x, y);
            int d = 0;
            for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a[c] - b[c]));
            ++compared;
            diff[static_cast<std::size_t>(y) * frame.width + x] = static_cast<unsigned char>(std::min(255, 8 * d));
            worst = std::max(worst, d);
            sum += d;
            if (d == 0) ++equal;
            if (d > maxDiff) ++bad;
        }
    if (diffFile && !stbi_write_png(diffFile, frame.width, frame.height, 1, diff.data(), frame.width))
        std::fprintf(stderr, "render_image_check: cannot write %s\n", diffFile);
    const double fraction = compared > 0 ? static_cast<double>(bad) / compared : 1.0;
    std::printf("render_image_check: %ld pixels compared, %ld identical, %ld differ by more than %d (%.4f%%), "
                "largest difference %d, mean %.4f\n",
                compared, equal, bad, maxDiff, 100.0 * fraction, worst, compared > 0 ? sum / compared : 0.0);
    if (compared == 0 || fraction > maxBadFraction) {
        std::fprintf(stderr, "render_image_check: %s differs from %s at %d,%d (allowed %.4f%% bad pixels)\n", argv[3],
                     argv[2], x0, y0, 100.0 * maxBadFraction);
        return 1;
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) return usage();
    const std::string mode = argv[1];
    if (mode == "nonblank") return nonblank(argc, argv);
    if (mode == "compare") return compare(argc, argv);
    return usage();
}

// png_check: tells whether a screenshot shows something. Reads a PNG with stb_image (libstb) and
// checks it is not blank (many distinct colours) and that a given colour appears on enough pixels.
//   png_check FILE.png --colour R,G,B [--tolerance T] [--min-pixels N] [--min-colours N]
//             [--region X0,Y0,X1,Y1]   (fractions of the image, default the whole image)
// Exit 0 when every check passes, 1 otherwise (with the reason), 2 on bad usage.
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

#include <stb/stb_image.h>

namespace {

bool parseTriple(const char* s, int v[3]) { return std::sscanf(s, "%d,%d,%d", &v[0], &v[1], &v[2]) == 3; }

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: png_check FILE.png --colour R,G,B [--tolerance T] [--min-pixels N] "
                             "[--min-colours N] [--region X0,Y0,X1,Y1]\n");
        return 2;
    }
    int colour[3] = {-1, -1, -1};
    int tolerance = 12, minPixels = 200, minColours = 64;
    double region[4] = {0, 0, 1, 1};
    for (int i = 2; i + 1 < argc; i += 2) {
        const std::string flag = argv[i];
        if (flag == "--colour" && parseTriple(argv[i + 1], colour)) continue;
        if (flag == "--tolerance") tolerance = std::atoi(argv[i + 1]);
        else if (flag == "--min-pixels") minPixels = std::atoi(argv[i + 1]);
        else if (flag == "--min-colours") minColours = std::atoi(argv[i + 1]);
        else if (flag == "--region" && std::sscanf(argv[i + 1], "%lf,%lf,%lf,%lf", &region[0], &region[1], &region[2], &region[3]) == 4) continue;
        else {
            std::fprintf(stderr, "png_check: bad argument %s\n", flag.c_str());
            return 2;
        }
    }
    int w = 0, h = 0, n = 0;
    unsigned char* pixels = stbi_load(argv[1], &w, &h, &n, 3);
    if (!pixels) {
        std::fprintf(stderr, "png_check: cannot read %s: %s\n", argv[1], stbi_failure_reason());
        return 1;
    }
    std::set<int> colours;
    long matches = 0;
    const int x0 = static_cast<int>(region[0] * w), y0 = static_cast<int>(region[1] * h);
    const int x1 = static_cast<int>(region[2] * w), y1 = static_cast<int>(region[3] * h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const unsigned char* p = pixels + 3 * (static_cast<long>(y) * w + x);
            colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
            if (colour[0] < 0 || x < x0 || x >= x1 || y < y0 || y >= y1) continue;
            if (std::abs(p[0] - colour[0]) <= tolerance && std::abs(p[1] - colour[1]) <= tolerance &&
                std::abs(p[2] - colour[2]) <= tolerance)
                ++matches;
        }
    }
    stbi_image_free(pixels);
    std::printf("png_check: %s is %dx%d, %zu distinct colours, %ld pixels of colour %d,%d,%d\n", argv[1], w, h,
                colours.size(), matches, colour[0], colour[1], colour[2]);
    if (static_cast<int>(colours.size()) < minColours) {
        std::fprintf(stderr, "png_check: looks blank: only %zu colours (want >= %d)\n", colours.size(), minColours);
        return 1;
    }
    if (colour[0] >= 0 && matches < minPixels) {
        std::fprintf(stderr, "png_check: colour %d,%d,%d on %ld pixels (want >= %d)\n", colour[0], colour[1], colour[2],
                     matches, minPixels);
        return 1;
    }
    return 0;
}

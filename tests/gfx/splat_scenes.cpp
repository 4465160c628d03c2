#include "splat_scenes.h"

#include <cmath>
#include <fstream>
#include <random>
#include <stdexcept>

namespace splattest {

splatref::Camera testCamera(int width, int height) {
    splatref::Camera c;
    c.eye = {0.3, 0.4, 6.0};
    c.target = {0.0, 0.0, 0.0};
    c.fovy = 50.0 * M_PI / 180.0;
    c.width = width;
    c.height = height;
    return c;
}

std::vector<splatref::RawSplat> makeScene(Kind kind, std::size_t count, int degree, std::uint32_t seed) {
    std::mt19937 rng(seed);
    const auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    const auto logit = [](double p) { return std::log(p / (1 - p)); };
    const std::size_t K = static_cast<std::size_t>((degree + 1) * (degree + 1));
    std::vector<splatref::RawSplat> out;
    for (std::size_t i = 0; i < count; ++i) {
        Kind k = kind;
        if (kind == Kind::Mixed) k = static_cast<Kind>(i % 7);
        splatref::RawSplat s;
        s.position = {uni(-2.0, 2.0), uni(-1.5, 1.5), uni(-2.0, 2.0)};
        s.logScale = glm::dvec3(std::log(uni(0.03, 0.15)));
        s.rotation = {1, 0, 0, 0};
        s.opacityLogit = logit(uni(0.6, 0.98));
        switch (k) {
            case Kind::Isotropic: break;
            case Kind::Elongated: {
                const int axis = static_cast<int>(i % 3);
                s.logScale = glm::dvec3(std::log(uni(0.01, 0.03)));
                s.logScale[axis] = std::log(uni(0.2, 0.5));
                break;
            }
            case Kind::Rotated:
                s.logScale = {std::log(uni(0.2, 0.5)), std::log(uni(0.01, 0.04)), std::log(uni(0.05, 0.1))};
                s.rotation = {uni(-1, 1), uni(-1, 1), uni(-1, 1), uni(-1, 1)};  // not normalized: the reader must
                break;
            case Kind::Transparent: s.opacityLogit = logit(uni(0.05, 0.5)); break;
            case Kind::Overlapping:
                s.position = {uni(-0.4, 0.4), uni(-0.4, 0.4), uni(-0.4, 0.4)};
                s.logScale = glm::dvec3(std::log(uni(0.08, 0.25)));
                s.opacityLogit = logit(uni(0.2, 0.9));
                break;
            case Kind::BehindCamera:
                // Around the eye (z = 6): behind it, at it, just in front of the near cull.
                s.position = {uni(-1.5, 1.5), uni(-1.0, 1.0), uni(5.0, 8.0)};
                s.logScale = glm::dvec3(std::log(uni(0.02, 0.1)));
                break;
            case Kind::OffScreen: {
                // Centres on a ring around the image border (at depth ~6: the border is at x ~ +-3.7).
                const double a = uni(0, 2 * M_PI);
                s.position = {3.8 * std::cos(a), 2.8 * std::sin(a), uni(-1.0, 1.0)};
                s.logScale = glm::dvec3(std::log(uni(0.1, 0.4)));
                break;
            }
            case Kind::Mixed: break;
        }
        s.sh.resize(K * 3);
        for (int c = 0; c < 3; ++c) s.sh[static_cast<std::size_t>(c)] = uni(-1.6, 1.6);
        for (std::size_t j = 3; j < s.sh.size(); ++j) s.sh[j] = uni(-0.25, 0.25);
        out.push_back(s);
    }
    return out;
}

void writeSplatPly(const std::string& path, const std::vector<splatref::RawSplat>& splats, int degree) {
    const int rest = 3 * ((degree + 1) * (degree + 1) - 1);
    std::ofstream out(path, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex " << splats.size() << "\n";
    for (const char* n : {"x", "y", "z", "nx", "ny", "nz", "f_dc_0", "f_dc_1", "f_dc_2"}) out << "property float " << n << "\n";
    for (int i = 0; i < rest; ++i) out << "property float f_rest_" << i << "\n";
    out << "property float opacity\n";
    for (int i = 0; i < 3; ++i) out << "property float scale_" << i << "\n";
    for (int i = 0; i < 4; ++i) out << "property float rot_" << i << "\n";
    out << "end_header\n";
    std::vector<float> row;
    const int perChannel = rest / 3;
    for (const splatref::RawSplat& s : splats) {
        row = {float(s.position.x), float(s.position.y), float(s.position.z), 0, 0, 0,
               float(s.sh[0]), float(s.sh[1]), float(s.sh[2])};
        // f_rest_{c * (K - 1) + k - 1} = coefficient k of channel c.
        for (int c = 0; c < 3; ++c)
            for (int k = 1; k <= perChannel; ++k) row.push_back(float(s.sh[static_cast<std::size_t>(k * 3 + c)]));
        row.push_back(float(s.opacityLogit));
        for (int a = 0; a < 3; ++a) row.push_back(float(s.logScale[a]));
        for (int a = 0; a < 4; ++a) row.push_back(float(s.rotation[a]));
        out.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row.size() * sizeof(float)));
    }
    if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace splattest

#include "splat_reference.h"

#include <algorithm>
#include <cmath>

namespace splatref {
namespace {

// The real spherical-harmonic basis up to degree 3 at the unit direction d, in the order and with
// the signs of the reference implementation's sh_utils (SH_C0 .. SH_C3).
std::vector<double> basis(const glm::dvec3& d, int degree) {
    const double x = d.x, y = d.y, z = d.z;
    std::vector<double> b = {0.28209479177387814};
    if (degree >= 1) {
        const double c1 = 0.4886025119029199;
        b.insert(b.end(), {-c1 * y, c1 * z, -c1 * x});
    }
    if (degree >= 2) {
        b.insert(b.end(), {1.0925484305920792 * x * y, -1.0925484305920792 * y * z,
                           0.31539156525252005 * (2 * z * z - x * x - y * y), -1.0925484305920792 * x * z,
                           0.5462742152960396 * (x * x - y * y)});
    }
    if (degree >= 3) {
        b.insert(b.end(), {-0.5900435899266435 * y * (3 * x * x - y * y), 2.890611442640554 * x * y * z,
                           -0.4570457994644658 * y * (4 * z * z - x * x - y * y),
                           0.3731763325901154 * z * (2 * z * z - 3 * x * x - 3 * y * y),
                           -0.4570457994644658 * x * (4 * z * z - x * x - y * y), 1.445305721320277 * z * (x * x - y * y),
                           -0.5900435899266435 * x * (x * x - 3 * y * y)});
    }
    return b;
}

// The rotation matrix of the unit quaternion (w, x, y, z), written out (paper, section 4).
glm::dmat3 rotationOf(glm::dvec4 q) {
    q /= std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    const double r = q.x, x = q.y, y = q.z, z = q.w;
    // Rows of R; glm is column-major, so build the transpose and transpose it.
    const glm::dmat3 rowsAsColumns(1 - 2 * (y * y + z * z), 2 * (x * y - r * z), 2 * (x * z + r * y),
                                   2 * (x * y + r * z), 1 - 2 * (x * x + z * z), 2 * (y * z - r * x),
                                   2 * (x * z - r * y), 2 * (y * z + r * x), 1 - 2 * (x * x + y * y));
    return glm::transpose(rowsAsColumns);
}

struct Projected {
    double depth;
    glm::dvec2 centre;  // window pixels
    double conicA, conicB, conicC;
    double radius;
    double opacity;
    glm::dvec3 colour;
};

}  // namespace

std::vector<glm::dvec3> render(const std::vector<RawSplat>& splats, int degree, const Camera& cam,
                               const glm::dvec3& background) {
    // Camera frame: W rotates world into camera axes (x right, y up, looking down -z).
    const glm::dvec3 f = glm::normalize(cam.target - cam.eye);
    const glm::dvec3 s = glm::normalize(glm::cross(f, cam.up));
    const glm::dvec3 u = glm::cross(s, f);
    const double tanY = std::tan(cam.fovy / 2);
    const double tanX = tanY * cam.width / cam.height;
    const double fx = cam.width / (2 * tanX), fy = cam.height / (2 * tanY);

    std::vector<Projected> list;
    for (const RawSplat& g : splats) {
        const glm::dvec3 rel = g.position - cam.eye;
        const glm::dvec3 t(glm::dot(rel, s), glm::dot(rel, u), -glm::dot(rel, f));  // camera coordinates
        const double depth = -t.z;
        if (depth <= 0.2) continue;  // the reference's near cull
        // Sigma = R S S^T R^T (equation 6).
        const glm::dmat3 R = rotationOf(g.rotation);
        const glm::dvec3 sc(std::exp(g.logScale.x), std::exp(g.logScale.y), std::exp(g.logScale.z));
        glm::dmat3 sigma(0.0);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 3; ++k) sigma[j][i] += R[k][i] * sc[k] * sc[k] * R[k][j];
        // Sigma' = J W Sigma W^T J^T (equation 5); J at the mean, its direction clamped to 1.3 tan.
        const double limX = 1.3 * tanX, limY = 1.3 * tanY;
        const double tx = std::clamp(t.x / depth, -limX, limX), ty = std::clamp(t.y / depth, -limY, limY);
        const double J[2][3] = {{fx / depth, 0, fx * tx / depth}, {0, fy / depth, fy * ty / depth}};
        const double W[3][3] = {{s.x, s.y, s.z}, {u.x, u.y, u.z}, {-f.x, -f.y, -f.z}};  // rows
        double T[2][3] = {};
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 3; ++k) T[i][j] += J[i][k] * W[k][j];
        double cov[2][2] = {};
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j)
                for (int k = 0; k < 3; ++k)
                    for (int l = 0; l < 3; ++l) cov[i][j] += T[i][k] * sigma[l][k] * T[j][l];
        const double a = cov[0][0] + 0.3, b = cov[0][1], c = cov[1][1] + 0.3;  // + the 0.3 px^2 low-pass
        const double det = a * c - b * b;
        if (det <= 0) continue;
        const double mid = 0.5 * (a + c);
        const double lambda = mid + std::sqrt(std::max(0.1, mid * mid - det));
        Projected p;
        p.depth = depth;
        p.centre = glm::dvec2(cam.width / 2.0 + fx * t.x / depth, cam.height / 2.0 + fy * t.y / depth);
        p.conicA = c / det, p.conicB = -b / det, p.conicC = a / det;
        p.radius = std::ceil(3 * std::sqrt(lambda));
        p.opacity = 1 / (1 + std::exp(-g.opacityLogit));
        const std::vector<double> B = basis(glm::normalize(rel), degree);
        for (int ch = 0; ch < 3; ++ch) {
            double v = 0.5;
            for (std::size_t k = 0; k < B.size(); ++k) v += B[k] * g.sh[k * 3 + ch];
            p.colour[ch] = std::clamp(v, 0.0, 1.0);
        }
        list.push_back(p);
    }
    std::stable_sort(list.begin(), list.end(), [](const Projected& x, const Projected& y) { return x.depth < y.depth; });

    std::vector<glm::dvec3> image(static_cast<std::size_t>(cam.width) * cam.height);
    for (int j = 0; j < cam.height; ++j)
        for (int i = 0; i < cam.width; ++i) {
            const glm::dvec2 px(i + 0.5, j + 0.5);
            double T = 1.0;
            glm::dvec3 C(0.0);
            for (const Projected& p : list) {
                const glm::dvec2 d = px - p.centre;
                if (std::abs(d.x) > p.radius || std::abs(d.y) > p.radius) continue;  // outside its quad
                const double power = -0.5 * (p.conicA * d.x * d.x + p.conicC * d.y * d.y) - p.conicB * d.x * d.y;
                if (power > 0) continue;
                const double alpha = std::min(0.99, p.opacity * std::exp(power));
                if (alpha < 1.0 / 255.0) continue;
                const double next = T * (1 - alpha);
                if (next < 0.0001) break;  // the reference's early stop
                C += p.colour * alpha * T;
                T = next;
            }
            image[static_cast<std::size_t>(j) * cam.width + i] = C + T * background;
        }
    return image;
}

}  // namespace splatref

// The normal map: hammered metal. The height field is a smooth Voronoi "dimple" field defined on
// 3-D points of the unit sphere, so it is periodic in u and its dimples are round on the sphere.
// For texel (i, j): u = (i + 0.5) / W, v = (j + 0.5) / H, p = (sin(pi v) cos(2pi(1-u)), cos(pi v),
// sin(pi v) sin(2pi(1-u))), which inverts u = 1 - atan(z, x) / 2pi, v = acos(y) / pi.
// The tangent-space normal is n = normalize(-k dh/dT, -k dh/dB, 1), where T and B are the unit
// directions of increasing u and increasing v (down the file) on the sphere. The slope fades to
// zero near the poles, so the first and last rows are exactly (128, 128, 255).
#include <cmath>
#include <cstdint>

#include "generators.hpp"
#include "noise.hpp"

namespace envmap::textures {
namespace {

// Smooth minimum of squared distances to jittered feature points (one per cell of a 3-D grid).
double dimples(dvec3 p) {
    const double scale = 4.2;  // cells per unit
    const dvec3 q = p * scale;
    const int cx = ifloor(q.x), cy = ifloor(q.y), cz = ifloor(q.z);
    const double kappa = 14.0;
    double sum = 0.0;
    for (int k = -1; k <= 1; ++k)
        for (int j = -1; j <= 1; ++j)
            for (int i = -1; i <= 1; ++i) {
                const int x = cx + i, y = cy + j, z = cz + k;
                const std::uint32_t h = hash3(x, y, z, 1234u);
                const dvec3 f = {x + 0.15 + 0.7 * unit(h), y + 0.15 + 0.7 * unit(mix32(h + 1u)),
                                z + 0.15 + 0.7 * unit(mix32(h + 2u))};
                const dvec3 dd = q - f;
                const double d2 = glm::dot(dd, dd);
                // each dimple a little different in depth
                const double depth = 0.8 + 0.4 * unit(mix32(h + 3u));
                sum += std::exp(-kappa * d2 / depth);
            }
    return -std::log(sum + 1e-12) / kappa;  // ~ min d^2, smoothed at the ridges
}

double height(dvec3 p) {
    // dimples plus a faint low-frequency waviness
    return dimples(p) + 0.05 * noise3(p * 3.0, 4321u);
}

}  // namespace

Image hammered_metal_normals() {
    constexpr int W = 512, H = 256;
    const double strength = 0.04;
    const double eps = 1e-3;
    Image image = opaque_image(W, H);
    for (int j = 0; j < H; ++j) {
        const double v = (j + 0.5) / H;
        const double theta = kPi * v;
        // slope window: exactly zero within ~7 degrees of a pole, full from ~30 degrees
        const double window = smootherstep(0.04, 0.17, v) * smootherstep(0.04, 0.17, 1.0 - v);
        for (int i = 0; i < W; ++i) {
            const double u = (i + 0.5) / W;
            const double phi = 2.0 * kPi * (1.0 - u);
            const double st = std::sin(theta), ct = std::cos(theta);
            const double sp = std::sin(phi), cp = std::cos(phi);
            double nx = 0.0, ny = 0.0;
            if (window > 0.0) {
                const dvec3 p = {st * cp, ct, st * sp};
                const dvec3 T = {sp, 0.0, -cp};           // d p / d u, normalised
                const dvec3 B = {ct * cp, -st, ct * sp};  // d p / d v, normalised
                const double dT = (height(p + T * eps) - height(p - T * eps)) / (2.0 * eps);
                const double dB = (height(p + B * eps) - height(p - B * eps)) / (2.0 * eps);
                nx = -strength * window * dT;
                ny = -strength * window * dB;
            }
            const double inv = 1.0 / std::sqrt(nx * nx + ny * ny + 1.0);
            set_pixel(image, i, j, dvec3{nx * inv, ny * inv, inv} * 0.5 + 0.5);
        }
    }
    return image;
}

}  // namespace envmap::textures

// Hash, gradient noise and fbm (noise.hpp).
#include "noise.hpp"

#include <array>
#include <cmath>

namespace envmap::textures {
namespace {

// A pseudo-random unit-ish gradient for a lattice point (the corners of a cube, and the edges'
// midpoints: 12 + 8 = 20 directions; no trigonometry, so the results are exact everywhere).
dvec3 lattice_gradient(int x, int y, int z, std::uint32_t seed) {
    static const std::array<dvec3, 20> g = {{
        {1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1}, {-1, 0, 1}, {1, 0, -1},
        {-1, 0, -1}, {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}, {0.8165, 0.8165, 0.8165},
        {-0.8165, 0.8165, 0.8165}, {0.8165, -0.8165, 0.8165}, {-0.8165, -0.8165, 0.8165},
        {0.8165, 0.8165, -0.8165}, {-0.8165, 0.8165, -0.8165}, {0.8165, -0.8165, -0.8165},
        {-0.8165, -0.8165, -0.8165},
    }};
    return g[hash3(x, y, z, seed) % 20u];
}

// Weight of an octave of frequency f when one sample covers `footprint` noise units.
double octave_weight(double f, double footprint) { return 1.0 - glm::smoothstep(0.25, 0.6, f * footprint); }

}  // namespace

std::uint32_t mix32(std::uint32_t h) {
    h ^= h >> 16;
    h *= 0x85EBCA77u;
    h ^= h >> 13;
    h *= 0xC2B2AE3Du;
    h ^= h >> 16;
    return h;
}

std::uint32_t hash3(int x, int y, int z, std::uint32_t seed) {
    std::uint32_t h = mix32(seed * 0x9E3779B1u + 0x632BE5ABu);
    h = mix32(h ^ static_cast<std::uint32_t>(x) * 0x27D4EB2Fu);
    h = mix32(h ^ static_cast<std::uint32_t>(y) * 0x165667B1u);
    h = mix32(h ^ static_cast<std::uint32_t>(z) * 0xD3A2646Cu);
    return h;
}

double unit(std::uint32_t h) { return static_cast<double>(h >> 8) * (1.0 / 16777216.0); }

int ifloor(double x) {
    const int i = static_cast<int>(x);
    return (x < static_cast<double>(i)) ? i - 1 : i;
}

double noise3(dvec3 p, std::uint32_t seed) {
    const int ix = ifloor(p.x), iy = ifloor(p.y), iz = ifloor(p.z);
    const double fx = p.x - ix, fy = p.y - iy, fz = p.z - iz;
    double c[2][2][2];
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) {
                const dvec3 g = lattice_gradient(ix + i, iy + j, iz + k, seed);
                c[k][j][i] = g.x * (fx - i) + g.y * (fy - j) + g.z * (fz - k);
            }
    const double u = quintic(fx), v = quintic(fy), w = quintic(fz);
    const double x00 = lerp(c[0][0][0], c[0][0][1], u), x10 = lerp(c[0][1][0], c[0][1][1], u);
    const double x01 = lerp(c[1][0][0], c[1][0][1], u), x11 = lerp(c[1][1][0], c[1][1][1], u);
    return 1.2 * lerp(lerp(x00, x10, v), lerp(x01, x11, v), w);
}

double noise2(double x, double y, std::uint32_t seed) {
    const int ix = ifloor(x), iy = ifloor(y);
    const double fx = x - ix, fy = y - iy;
    static const std::array<double, 16> gx = {1, 0.9239, 0.7071, 0.3827, 0, -0.3827, -0.7071, -0.9239,
                                              -1, -0.9239, -0.7071, -0.3827, 0, 0.3827, 0.7071, 0.9239};
    double c[2][2];
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            const std::uint32_t h = hash3(ix + i, iy + j, 0, seed) % 16u;
            const double ggx = gx[h], ggy = gx[(h + 12u) % 16u];  // (cos, sin) of h * 22.5 degrees
            c[j][i] = ggx * (fx - i) + ggy * (fy - j);
        }
    const double u = quintic(fx), v = quintic(fy);
    return 1.4 * lerp(lerp(c[0][0], c[0][1], u), lerp(c[1][0], c[1][1], u), v);
}

double fbm2(double x, double y, int octaves, double footprint, std::uint32_t seed, double gain) {
    double sum = 0.0, amp = 0.5, f = 1.0;
    for (int i = 0; i < octaves; ++i) {
        const double w = octave_weight(f, footprint);
        if (w <= 0.0) break;
        sum += amp * w * noise2(x, y, seed + 17u * static_cast<std::uint32_t>(i));
        // rotate by ~37 degrees and double the frequency
        const double nx = 1.6 * x - 1.2 * y, ny = 1.2 * x + 1.6 * y;
        x = nx + 3.1;
        y = ny - 1.7;
        f *= 2.0;
        amp *= gain;
    }
    return sum;
}

double fbm3(dvec3 p, int octaves, double footprint, std::uint32_t seed, double gain) {
    double sum = 0.0, amp = 0.5, f = 1.0;
    for (int i = 0; i < octaves; ++i) {
        const double w = octave_weight(f, footprint);
        if (w <= 0.0) break;
        sum += amp * w * noise3(p, seed + 31u * static_cast<std::uint32_t>(i));
        p = dvec3{1.6 * p.x - 1.2 * p.z + 0.7, 2.0 * p.y - 1.3, 1.2 * p.x + 1.6 * p.z + 2.9};
        f *= 2.0;
        amp *= gain;
    }
    return sum;
}

double ridged2(double x, double y, int octaves, double footprint, std::uint32_t seed) {
    double sum = 0.0, amp = 0.5, f = 1.0, prev = 1.0;
    for (int i = 0; i < octaves; ++i) {
        const double w = octave_weight(f, footprint);
        if (w <= 0.0) break;
        double n = 1.0 - std::fabs(noise2(x, y, seed + 23u * static_cast<std::uint32_t>(i)));
        n = n * n;
        sum += amp * w * n * prev;
        prev = clamp01(n * 1.6);
        const double nx = 1.6 * x - 1.2 * y, ny = 1.2 * x + 1.6 * y;
        x = nx - 2.3;
        y = ny + 4.1;
        f *= 2.0;
        amp *= 0.5;
    }
    return sum;
}

}  // namespace envmap::textures

// envmap-make-textures: writes the project's default textures, procedurally and reproducibly.
//
//   envmap-make-textures OUTDIR
//
// writes
//   OUTDIR/sky/{posx,negx,posy,negy,posz,negz}.jpg    512x512 JPEG: a sunny lake-and-mountains panorama
//   OUTDIR/debug/{posx,negx,posy,negy,posz,negz}.png  256x256 PNG: coloured, gridded, labelled faces
//   OUTDIR/normalmap.png                               512x256 PNG: tangent-space normals, hammered metal
//
// Every texel of a cube face is computed from its 3-D direction (GL spec, "Selection of cube map
// images"; faces stored top row first), so the faces meet without seams. Nothing is random: all
// noise is value/gradient noise from an integer hash, and the output is the same on every run.
// The test `textures_reproducible` (tools/CMakeLists.txt) regenerates everything and compares it
// with the committed files in textures/.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wtype-limits"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#endif
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// Small vector maths

struct V3 {
    double x = 0, y = 0, z = 0;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(V3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
V3 operator*(V3 a, V3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double length(V3 a) { return std::sqrt(dot(a, a)); }
V3 normalize(V3 a) { return a * (1.0 / length(a)); }
V3 mix(V3 a, V3 b, double t) { return a + (b - a) * t; }

double clamp01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }
double mixd(double a, double b, double t) { return a + (b - a) * t; }
double smoothstep(double e0, double e1, double x) {
    const double t = clamp01((x - e0) / (e1 - e0));
    return t * t * (3.0 - 2.0 * t);
}
double smootherstep(double e0, double e1, double x) {
    const double t = clamp01((x - e0) / (e1 - e0));
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

// ---------------------------------------------------------------------------------------------
// Deterministic noise: an integer hash, gradient noise in 2-D and 3-D, and fbm with a footprint
// (the size of one output sample in noise units) so that octaves finer than a texel fade out
// instead of aliasing.

uint32_t mix32(uint32_t h) {
    h ^= h >> 16;
    h *= 0x85EBCA77u;
    h ^= h >> 13;
    h *= 0xC2B2AE3Du;
    h ^= h >> 16;
    return h;
}

uint32_t hash3(int x, int y, int z, uint32_t seed) {
    uint32_t h = mix32(seed * 0x9E3779B1u + 0x632BE5ABu);
    h = mix32(h ^ static_cast<uint32_t>(x) * 0x27D4EB2Fu);
    h = mix32(h ^ static_cast<uint32_t>(y) * 0x165667B1u);
    h = mix32(h ^ static_cast<uint32_t>(z) * 0xD3A2646Cu);
    return h;
}

// Uniform in [0, 1).
double unit(uint32_t h) { return static_cast<double>(h >> 8) * (1.0 / 16777216.0); }

double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

int ifloor(double x) {
    const int i = static_cast<int>(x);
    return (x < static_cast<double>(i)) ? i - 1 : i;
}

// A pseudo-random unit-ish gradient for a lattice point (the corners of a cube, and the edges'
// midpoints: 12 + 8 = 20 directions; no trigonometry, so the results are exact everywhere).
V3 lattice_gradient(int x, int y, int z, uint32_t seed) {
    static const std::array<V3, 20> g = {{
        {1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1}, {-1, 0, 1}, {1, 0, -1},
        {-1, 0, -1}, {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}, {0.8165, 0.8165, 0.8165},
        {-0.8165, 0.8165, 0.8165}, {0.8165, -0.8165, 0.8165}, {-0.8165, -0.8165, 0.8165},
        {0.8165, 0.8165, -0.8165}, {-0.8165, 0.8165, -0.8165}, {0.8165, -0.8165, -0.8165},
        {-0.8165, -0.8165, -0.8165},
    }};
    return g[hash3(x, y, z, seed) % 20u];
}

// Gradient noise, roughly in [-1, 1].
double noise3(V3 p, uint32_t seed) {
    const int ix = ifloor(p.x), iy = ifloor(p.y), iz = ifloor(p.z);
    const double fx = p.x - ix, fy = p.y - iy, fz = p.z - iz;
    double c[2][2][2];
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) {
                const V3 g = lattice_gradient(ix + i, iy + j, iz + k, seed);
                c[k][j][i] = g.x * (fx - i) + g.y * (fy - j) + g.z * (fz - k);
            }
    const double u = fade(fx), v = fade(fy), w = fade(fz);
    const double x00 = mixd(c[0][0][0], c[0][0][1], u), x10 = mixd(c[0][1][0], c[0][1][1], u);
    const double x01 = mixd(c[1][0][0], c[1][0][1], u), x11 = mixd(c[1][1][0], c[1][1][1], u);
    return 1.2 * mixd(mixd(x00, x10, v), mixd(x01, x11, v), w);
}

double noise2(double x, double y, uint32_t seed) {
    const int ix = ifloor(x), iy = ifloor(y);
    const double fx = x - ix, fy = y - iy;
    static const std::array<double, 16> gx = {1, 0.9239, 0.7071, 0.3827, 0, -0.3827, -0.7071, -0.9239,
                                              -1, -0.9239, -0.7071, -0.3827, 0, 0.3827, 0.7071, 0.9239};
    double c[2][2];
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            const uint32_t h = hash3(ix + i, iy + j, 0, seed) % 16u;
            const double ggx = gx[h], ggy = gx[(h + 12u) % 16u];  // (cos, sin) of h * 22.5 degrees
            c[j][i] = ggx * (fx - i) + ggy * (fy - j);
        }
    const double u = fade(fx), v = fade(fy);
    return 1.4 * mixd(mixd(c[0][0], c[0][1], u), mixd(c[1][0], c[1][1], u), v);
}

// Weight of an octave of frequency f when one sample covers `footprint` noise units.
double octave_weight(double f, double footprint) { return 1.0 - smoothstep(0.25, 0.6, f * footprint); }

double fbm2(double x, double y, int octaves, double footprint, uint32_t seed, double gain = 0.5) {
    double sum = 0.0, amp = 0.5, f = 1.0;
    for (int i = 0; i < octaves; ++i) {
        const double w = octave_weight(f, footprint);
        if (w <= 0.0) break;
        sum += amp * w * noise2(x, y, seed + 17u * static_cast<uint32_t>(i));
        // rotate by ~37 degrees and double the frequency
        const double nx = 1.6 * x - 1.2 * y, ny = 1.2 * x + 1.6 * y;
        x = nx + 3.1;
        y = ny - 1.7;
        f *= 2.0;
        amp *= gain;
    }
    return sum;
}

double fbm3(V3 p, int octaves, double footprint, uint32_t seed, double gain = 0.5) {
    double sum = 0.0, amp = 0.5, f = 1.0;
    for (int i = 0; i < octaves; ++i) {
        const double w = octave_weight(f, footprint);
        if (w <= 0.0) break;
        sum += amp * w * noise3(p, seed + 31u * static_cast<uint32_t>(i));
        p = V3{1.6 * p.x - 1.2 * p.z + 0.7, 2.0 * p.y - 1.3, 1.2 * p.x + 1.6 * p.z + 2.9};
        f *= 2.0;
        amp *= gain;
    }
    return sum;
}

// Ridged fbm in [0, ~1]: sharp crests, for mountain silhouettes.
double ridged2(double x, double y, int octaves, double footprint, uint32_t seed) {
    double sum = 0.0, amp = 0.5, f = 1.0, prev = 1.0;
    for (int i = 0; i < octaves; ++i) {
        const double w = octave_weight(f, footprint);
        if (w <= 0.0) break;
        double n = 1.0 - std::fabs(noise2(x, y, seed + 23u * static_cast<uint32_t>(i)));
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

// ---------------------------------------------------------------------------------------------
// Cube map faces (GL convention). Index order: posx, negx, posy, negy, posz, negz.

const std::array<const char*, 6> kFaceNames = {"posx", "negx", "posy", "negy", "posz", "negz"};
const std::array<const char*, 6> kFaceLabels = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

V3 face_direction(int face, double sc, double tc) {
    switch (face) {
        case 0: return {1.0, -tc, -sc};
        case 1: return {-1.0, -tc, sc};
        case 2: return {sc, 1.0, tc};
        case 3: return {sc, -1.0, -tc};
        case 4: return {sc, -tc, 1.0};
        default: return {-sc, -tc, -1.0};
    }
}

// The face a direction falls on (largest component; ties do not matter here).
int face_of(V3 d) {
    const double ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
    if (ax >= ay && ax >= az) return d.x > 0 ? 0 : 1;
    if (ay >= az) return d.y > 0 ? 2 : 3;
    return d.z > 0 ? 4 : 5;
}

// ---------------------------------------------------------------------------------------------
// Output helpers

bool ensure_dir(const fs::path& p) {
    std::error_code ec;
    fs::create_directories(p, ec);
    if (ec) {
        std::fprintf(stderr, "envmap-make-textures: cannot create %s: %s\n", p.string().c_str(),
                     ec.message().c_str());
        return false;
    }
    return true;
}

bool report(const fs::path& p, int w, int h, bool ok) {
    if (!ok) {
        std::fprintf(stderr, "envmap-make-textures: failed to write %s\n", p.string().c_str());
        return false;
    }
    std::error_code ec;
    const auto size = fs::file_size(p, ec);
    std::printf("wrote %s (%dx%d, %llu bytes)\n", p.string().c_str(), w, h,
                static_cast<unsigned long long>(ec ? 0 : size));
    return true;
}

uint8_t to_byte(double x) { return static_cast<uint8_t>(std::lround(clamp01(x) * 255.0)); }

// ---------------------------------------------------------------------------------------------
// 1. The sky: a sunny afternoon above a lake in a meadow, hills and snowy mountains all round.
//
// Colours are computed in linear light, given a soft shoulder (so the sun saturates gently to
// white) and encoded with the sRGB curve. The viewer stands 1 unit above a flat ground plane.

namespace sky {

const V3 kSun = normalize(V3{0.62, 0.34, -0.70});  // ~20 degrees up, towards +X/-Z
const V3 kSunColour = {1.0, 0.86, 0.66};
const double kSunCos = std::cos(0.030);          // angular radius of the disk
const double kSunSoftCos = std::cos(0.024);

constexpr double kNearHills = 45.0;   // distance of the wooded hills
constexpr double kCloudLift = 0.10;   // keeps the cloud plane projection finite at the horizon

V3 horizontal(V3 d) {
    const double l = std::sqrt(d.x * d.x + d.z * d.z);
    if (l < 1e-9) return {1.0, 0.0, 0.0};
    return {d.x / l, 0.0, d.z / l};
}

const V3 kSunH = horizontal(kSun);

// Towards-the-sun factor of the horizon, 0 (away) .. 1 (under the sun).
double sun_side(V3 d) { return 0.5 + 0.5 * dot(horizontal(d), kSunH); }

// Clear sky without clouds; defined for every direction (below the horizon it is the horizon).
V3 clear_sky(V3 d) {
    const double y = std::max(d.y, 0.0);
    const double side = sun_side(d);
    const V3 zenith = {0.075, 0.19, 0.52};
    const V3 horizonCool = {0.50, 0.64, 0.84};
    const V3 horizonWarm = {0.80, 0.76, 0.70};
    const V3 horizon = mix(horizonCool, horizonWarm, std::pow(side, 3.0) * 0.8);
    const double t = std::pow(1.0 - y, 4.0);
    V3 c = mix(zenith, horizon, t);
    // a touch of extra blue halfway up, away from the sun
    c = c + V3{-0.02, 0.0, 0.05} * (std::sin(kPi * y) * (1.0 - side));
    // glow round the sun (Mie-like forward scattering), broad and narrow
    const double mu = std::max(dot(d, kSun), 0.0);
    c = c + kSunColour * (0.22 * std::pow(mu, 6.0) + 0.45 * std::pow(mu, 60.0) + 1.4 * std::pow(mu, 900.0));
    return c;
}

double sun_disk(V3 d) { return smoothstep(kSunCos, kSunSoftCos, dot(d, kSun)); }

// Colour of the haze at the horizon in the direction d.
V3 haze(V3 d) {
    V3 h = horizontal(d);
    h.y = 0.02;
    return clear_sky(normalize(h));
}

// Clouds: fbm on a plane above the viewer; returns colour and coverage.
struct Cloud {
    V3 colour;
    double alpha = 0;
};

Cloud clouds(V3 d, double footprint) {
    Cloud out;
    if (d.y <= 0.0) return out;
    const double q = 1.0 / (d.y + kCloudLift);
    const double scale = 0.9;
    const double px = d.x * q * scale + 4.0, pz = d.z * q * scale - 7.0;
    // footprint on the plane grows like q^2 towards the horizon
    const double fp = footprint * scale * q * q;
    const double n = fbm2(px, pz, 7, fp, 101u, 0.52);
    // coverage varies over the sky: a clear band round the sun, cumulus fields elsewhere
    const double patch = fbm2(px * 0.23 + 10.0, pz * 0.23, 3, fp * 0.23, 202u);
    const double cover = 0.06 + 0.28 * patch;
    const double density = smoothstep(cover, cover + 0.32, n);
    if (density <= 0.0) return out;
    // light from the sun: density a little towards the sun (self-shadowing)
    const double sx = kSunH.x * 0.35, sz = kSunH.z * 0.35;
    const double n2 = fbm2(px + sx, pz + sz, 5, fp, 101u, 0.52);
    const double shade = clamp01(0.5 + 2.2 * (n - n2));
    const double mu = std::max(dot(d, kSun), 0.0);
    const V3 lit = V3{1.00, 0.96, 0.90} * 1.05;
    const V3 dark = V3{0.45, 0.50, 0.62};
    V3 c = mix(dark, lit, 0.35 + 0.65 * shade);
    c = c + kSunColour * (0.9 * std::pow(mu, 24.0) * (1.0 - density * 0.6));  // silver lining
    // far clouds melt into the haze
    const double far = smoothstep(0.30, 0.02, d.y);
    c = mix(c, haze(d), far * 0.65);
    out.colour = c;
    out.alpha = density * smoothstep(0.0, 0.10, d.y) * 0.95;
    return out;
}

// Mountain and hill silhouettes as elevation angles (radians) above the horizontal. They are
// functions of the horizontal unit vector, so they are periodic in azimuth and seamless.
struct Range {
    double freq;       // ridge frequency (on the unit circle of horizontal directions)
    uint32_t seed;
    double base;       // lowest crest elevation
    double amp;        // crest amplitude everywhere ...
    double bigAmp;     // ... and where the range is high
    double snowLine;   // elevation of the snow (radians); large: no snow
    V3 rock;           // albedo of the slopes
    double haze;       // aerial perspective at the foot of the range
};

const Range kBackRange = {2.6, 304u, 0.012, 0.05, 0.22, 0.092, {0.24, 0.22, 0.21}, 0.46};
const Range kFrontRange = {4.1, 314u, 0.008, 0.02, 0.085, 0.070, {0.12, 0.15, 0.10}, 0.34};

double range_elevation(const Range& r, V3 h, double footprint) {
    const double big = smoothstep(-0.45, 0.45, noise2(h.x * 1.3 + 20.0, h.z * 1.3, r.seed + 7u));
    const double ridge = ridged2(h.x * r.freq + 5.0, h.z * r.freq - 3.0, 8, footprint * r.freq, r.seed);
    return r.base + (r.amp + r.bigAmp * big) * ridge;
}

double near_hills_elevation(V3 h, double footprint) {
    const double r = 4.5;
    const double n = fbm2(h.x * r - 8.0, h.z * r + 2.0, 7, footprint * r, 404u);
    const double m = clamp01(0.5 + 1.3 * n);
    return 0.005 + 0.06 * m * m;
}

// The light that models the ranges: the sun's colour, but always from a little to the side
// (so that the faces read as 3-D in every direction), and weaker where the ranges are back lit.
V3 range_light(V3 d, V3 n) {
    const V3 h = horizontal(d);
    const V3 tangent = {-h.z, 0.0, h.x};
    const V3 key = normalize(tangent * 0.75 + V3{0.0, 0.55, 0.0} - h * 0.4);
    const double backlit = std::pow(sun_side(d), 3.0);
    const double diffuse = std::max(dot(n, key), 0.0) * (1.0 - 0.6 * backlit);
    return V3{0.26, 0.33, 0.50} + kSunColour * (1.15 * diffuse);
}

// The face of a range below its crest. The sideways tilt of the face is the crest's azimuthal
// slope, smoothed more and more further down, so that ridges run down from the peaks.
V3 shade_range(const Range& r, V3 d, double top, double footprint) {
    const double e = std::asin(std::clamp(d.y, -1.0, 1.0));
    const V3 h = horizontal(d);
    const V3 tangent = {-h.z, 0.0, h.x};  // direction of increasing azimuth
    const double below = std::max(top - e, 0.0);
    const double blur = footprint + 0.5 * below;
    const double da = 0.004 + 0.45 * below;
    auto crest = [&](double ang) { return range_elevation(r, normalize(h + tangent * ang), blur); };
    const double slope = (crest(da) - crest(-da)) / (2.0 * da);
    const double f = 40.0;
    const double rockN = fbm3(V3{h.x * f, e * 2.5 * f, h.z * f}, 4, footprint * f * 2.5, r.seed + 1u);
    const V3 n = normalize(h * -1.0 - tangent * (2.5 * slope + 0.35 * rockN) + V3{0.0, 0.5, 0.0});
    V3 albedo = r.rock * (0.8 + 0.5 * clamp01(0.5 + rockN));
    // forests at the foot
    albedo = mix(albedo, V3{0.06, 0.10, 0.05}, smoothstep(0.012, 0.0, e - 0.01 * rockN));
    // snow above the snow line, lower on gentle slopes, and thinning down the gullies
    const double streaks = fbm3(V3{h.x * 120.0, e * 30.0, h.z * 120.0}, 3, footprint * 120.0, r.seed + 2u);
    const double snowLine = r.snowLine + 0.03 * rockN + 0.012 * streaks + 0.03 * std::fabs(slope) + 0.3 * below * below;
    const double snow = smoothstep(snowLine - 0.003, snowLine + 0.003, e);
    albedo = mix(albedo, V3{0.68, 0.70, 0.75}, snow);
    V3 c = albedo * range_light(d, n);
    // darker deep in the valleys
    c = c * (1.0 - 0.3 * smoothstep(0.0, 0.08, below));
    // aerial perspective, a little less higher up
    const double hz = r.haze * (1.0 - 0.4 * smoothstep(0.0, 0.15, e));
    return mix(c, haze(d), hz);
}

V3 shade_near_hills(V3 d, double top, double footprint) {
    const V3 h = horizontal(d);
    const V3 tangent = {-h.z, 0.0, h.x};
    const double e = std::asin(std::clamp(d.y, -1.0, 1.0));
    const double below = std::max(top - e, 0.0);
    const double da = 0.006 + 0.5 * below;
    auto crest = [&](double ang) {
        return near_hills_elevation(normalize(h + tangent * ang), footprint + 0.5 * below);
    };
    const double slope = (crest(da) - crest(-da)) / (2.0 * da);
    // tree tops
    const double f = 260.0;
    const double trees = fbm3(d * f, 3, footprint * f, 505u);
    const V3 n = normalize(h * -1.0 - tangent * (2.0 * slope + 0.5 * trees) + V3{0.0, 0.6, 0.0});
    const V3 albedo = mix(V3{0.035, 0.07, 0.03}, V3{0.07, 0.12, 0.04}, clamp01(0.5 + 1.2 * trees));
    const V3 c = albedo * range_light(d, n);
    return mix(c, haze(d), 0.20 + 0.12 * sun_side(d));
}

// Everything at or above the ground horizon: sky, clouds, sun, mountains, hills.
V3 above(V3 d, double footprint, bool withSun) {
    const V3 h = horizontal(d);
    const double e = std::asin(std::clamp(d.y, -1.0, 1.0));
    if (e < 0.25) {
        const double hill = near_hills_elevation(h, footprint);
        if (e < hill) return shade_near_hills(d, hill, footprint);
        const double front = range_elevation(kFrontRange, h, footprint);
        if (e < front) return shade_range(kFrontRange, d, front, footprint);
        const double back = range_elevation(kBackRange, h, footprint);
        if (e < back) return shade_range(kBackRange, d, back, footprint);
    }
    V3 c = clear_sky(d);
    if (withSun) c = c + kSunColour * (24.0 * sun_disk(d));
    const Cloud cl = clouds(d, footprint);
    c = mix(c, cl.colour, cl.alpha);
    return c;
}

// The ground (y = -1 plane) seen in direction d (d.y < 0).
V3 ground(V3 d, double footprint) {
    const double t = -1.0 / d.y;  // ray length to the plane
    const double gx = d.x * t, gz = d.z * t;
    const double dist = std::sqrt(gx * gx + gz * gz);
    // footprint on the ground: radial blur grows like t^2 at grazing angles
    const double fp = footprint * t * t;

    // the lake: an elongated shape in the sun's direction, with a wobbly shore
    const double ax = gx * kSunH.x + gz * kSunH.z;   // along the sun direction
    const double ay = -gx * kSunH.z + gz * kSunH.x;  // across
    const double lx = (ax - 12.0) / 11.0, ly = (ay + 3.0) / 12.0;
    const double shore = fbm2(gx * 0.12, gz * 0.12, 6, fp * 0.12, 707u);
    const double lakeField = 1.0 - std::sqrt(lx * lx + ly * ly) + 0.45 * shore - 0.5 * smoothstep(2.6, 1.2, dist);
    const double edge = std::max(fp * 0.03, 0.004);
    const double water = smoothstep(-edge, edge, lakeField);

    // meadow
    const double m1 = fbm2(gx * 0.35, gz * 0.35, 9, fp * 0.35, 808u);
    const double m2 = fbm2(gx * 2.0 + 9.0, gz * 2.0, 7, fp * 2.0, 809u);
    const double blades = fbm2(gx * 25.0, gz * 25.0, 3, fp * 25.0, 810u);
    V3 grass = mix(V3{0.05, 0.13, 0.025}, V3{0.13, 0.24, 0.045}, clamp01(0.5 + 1.3 * m1));
    grass = mix(grass, V3{0.23, 0.23, 0.08}, smoothstep(0.05, 0.45, m2) * 0.55);   // dry patches
    grass = grass * (0.78 + 0.44 * clamp01(0.5 + 1.2 * blades));
    // lusher, darker patches of tall grass
    const double lush = fbm2(gx * 0.9 - 3.0, gz * 0.9 + 5.0, 6, fp * 0.9, 811u);
    grass = mix(grass, V3{0.04, 0.10, 0.025}, smoothstep(0.05, 0.35, lush) * 0.6);
    // wild flowers near the viewer: at most one small disc per cell of a ground grid
    if (fp < 0.02) {
        const double cell = 0.045;
        const double cx = gx / cell, cz = gz / cell;
        const int ix = ifloor(cx), iz = ifloor(cz);
        const uint32_t hf = hash3(ix, iz, 7, 913u);
        const double patchiness = fbm2(gx * 1.5 + 11.0, gz * 1.5 - 4.0, 3, fp * 1.5, 914u);
        if (unit(hf) < 0.45 * smoothstep(-0.05, 0.3, patchiness)) {
            const double rad = 0.09 + 0.09 * unit(mix32(hf + 1u));  // in cells
            const double px = ix + rad + (1.0 - 2.0 * rad) * unit(mix32(hf + 2u));
            const double pz = iz + rad + (1.0 - 2.0 * rad) * unit(mix32(hf + 3u));
            const double dd = std::sqrt((cx - px) * (cx - px) + (cz - pz) * (cz - pz));
            const double aa = std::max(fp / cell, 0.02);
            const double cov = smoothstep(rad + aa, rad - aa, dd) * smoothstep(0.02, 0.008, fp);
            static const std::array<V3, 4> petals = {{{0.85, 0.85, 0.80}, {0.90, 0.75, 0.12}, {0.55, 0.40, 0.75}, {0.85, 0.45, 0.35}}};
            const V3 pc = petals[(mix32(hf + 4u) % 3u == 0u ? mix32(hf + 5u) : static_cast<uint32_t>(patchiness * 40.0 + 8.0)) % 4u];
            grass = mix(grass, pc * 0.8, cov * 0.9);
        }
    }
    // sand/mud along the shore
    const double beach = smoothstep(-0.09, -0.01, lakeField) * (1.0 - water);
    V3 land = mix(grass, V3{0.30, 0.26, 0.17}, beach);
    // gentle undulations: light from the sun on a bumpy meadow
    const double b1 = fbm2(gx * 0.5 + 30.0, gz * 0.5, 4, fp * 0.5, 812u);
    const double b2 = fbm2(gx * 0.5 + 30.0 + 0.2 * kSunH.x, gz * 0.5 + 0.2 * kSunH.z, 4, fp * 0.5, 812u);
    land = land * (0.95 + 0.8 * (b2 - b1));

    V3 c = land;
    if (water > 0.0) {
        // calm water with slight ripples: reflect the world above, fresnel weighted
        const double rf = 3.0;
        const double e = 0.05;
        const double r0 = fbm2(gx * rf, gz * rf * 2.5, 5, fp * rf * 2.5, 909u);
        const double rx = fbm2(gx * rf + e, gz * rf * 2.5, 5, fp * rf * 2.5, 909u);
        const double rz = fbm2(gx * rf, gz * rf * 2.5 + e, 5, fp * rf * 2.5, 909u);
        const double k = 0.012;
        V3 n = normalize(V3{-(rx - r0) / e * k, 1.0, -(rz - r0) / e * k});
        V3 r = d - n * (2.0 * dot(d, n));
        if (r.y < 0.001) r.y = 0.001;
        r = normalize(r);
        const double cosi = std::clamp(-dot(d, n), 0.0, 1.0);
        const double fres = 0.02 + 0.98 * std::pow(1.0 - cosi, 5.0);
        const V3 refl = above(r, footprint, false) + kSunColour * (18.0 * sun_disk(r));
        const V3 body = {0.015, 0.045, 0.05};
        const V3 wc = mix(body, refl, 0.25 + 0.75 * fres);
        c = mix(land, wc, water);
    }
    // aerial perspective
    const double hz = 1.0 - std::exp(-dist / 70.0);
    return mix(c, haze(d), hz * 0.9);
}

V3 environment(V3 d, double footprint) {
    d = normalize(d);
    const double groundHorizon = -std::atan(1.0 / kNearHills);
    const double e = std::asin(std::clamp(d.y, -1.0, 1.0));
    if (e < groundHorizon) return ground(d, footprint);
    return above(d, footprint, true);
}

double shoulder(double x) {
    const double k = 0.78;
    if (x <= k) return x;
    return k + (1.0 - k) * (1.0 - std::exp(-(x - k) / (1.0 - k)));
}

double srgb(double x) {
    x = clamp01(x);
    return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

// One face, 2x2 samples per texel.
void render_face(int face, int N, std::vector<uint8_t>& img) {
    constexpr int SS = 2;
    const double footprint = 2.0 / N * 0.7;  // about the angular size of a sample at a face centre
    img.assign(static_cast<size_t>(N) * N * 3, 0);
    for (int j = 0; j < N; ++j) {
        for (int i = 0; i < N; ++i) {
            V3 acc;
            for (int sj = 0; sj < SS; ++sj)
                for (int si = 0; si < SS; ++si) {
                    const double s = (i + (si + 0.5) / SS) / N, t = (j + (sj + 0.5) / SS) / N;
                    const V3 d = face_direction(face, 2.0 * s - 1.0, 2.0 * t - 1.0);
                    // samples towards the face corners subtend less angle
                    acc = acc + environment(d, footprint / dot(d, d));
                }
            acc = acc * (1.0 / (SS * SS));
            uint8_t* px = &img[(static_cast<size_t>(j) * N + i) * 3];
            px[0] = to_byte(srgb(shoulder(acc.x)));
            px[1] = to_byte(srgb(shoulder(acc.y)));
            px[2] = to_byte(srgb(shoulder(acc.z)));
        }
    }
}

bool write_faces(const fs::path& dir) {
    constexpr int N = 512;
    // the faces are independent: render them in parallel (the result does not depend on it)
    std::array<std::vector<uint8_t>, 6> faces;
    std::vector<std::thread> workers;
    for (int face = 0; face < 6; ++face) workers.emplace_back(render_face, face, N, std::ref(faces[face]));
    for (std::thread& w : workers) w.join();
    for (int face = 0; face < 6; ++face) {
        const fs::path p = dir / (std::string(kFaceNames[face]) + ".jpg");
        if (!report(p, N, N, stbi_write_jpg(p.string().c_str(), N, N, 3, faces[face].data(), 90) != 0)) return false;
    }
    return true;
}

}  // namespace sky

// ---------------------------------------------------------------------------------------------
// 2. The debug cube map: a colour per face, an 8x8 grid, a big upright label, a marker in the
// top-left corner and, along each edge, the label of the face beyond that edge.

namespace debug {

struct Seg {
    double x0, y0, x1, y1;
};

// Stroke glyphs in a box 0.62 wide and 1 high, y down.
std::vector<Seg> glyph(char c) {
    const double W = 0.62, M = W / 2;
    switch (c) {
        case 'X': return {{0, 0, W, 1}, {W, 0, 0, 1}};
        case 'Y': return {{0, 0, M, 0.5}, {W, 0, M, 0.5}, {M, 0.5, M, 1}};
        case 'Z': return {{0, 0, W, 0}, {W, 0, 0, 1}, {0, 1, W, 1}};
        case 'T': return {{0, 0, W, 0}, {M, 0, M, 1}};
        case 'L': return {{0, 0, 0, 1}, {0, 1, W, 1}};
        case '+': return {{0, 0.5, W, 0.5}, {M, 0.5 - M, M, 0.5 + M}};
        case '-': return {{0.04, 0.5, W - 0.04, 0.5}};
        default: return {};
    }
}

double seg_distance(double px, double py, const Seg& s) {
    const double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
    const double l2 = dx * dx + dy * dy;
    double t = l2 > 0 ? ((px - s.x0) * dx + (py - s.y0) * dy) / l2 : 0.0;
    t = clamp01(t);
    const double ex = px - (s.x0 + t * dx), ey = py - (s.y0 + t * dy);
    return std::sqrt(ex * ex + ey * ey);
}

// A line of text laid out in pixels: glyph height `size`, top-left corner at (x, y).
struct Text {
    std::vector<Seg> segs;  // in pixels
    double halfWidth = 1;   // stroke half width in pixels
};

double text_width(const std::string& s, double size) {
    const double advance = 0.62 + 0.34;
    return size * (advance * static_cast<double>(s.size()) - 0.34);
}

Text layout(const std::string& s, double x, double y, double size, double stroke) {
    Text t;
    t.halfWidth = 0.5 * stroke;
    // keep the strokes inside the nominal box
    const double inset = 0.5 * stroke;
    const double sx = (size * 0.62 - 2 * inset) / 0.62, sy = (size - 2 * inset);
    double pen = x;
    for (char c : s) {
        for (const Seg& g : glyph(c))
            t.segs.push_back({pen + inset + g.x0 * sx, y + inset + g.y0 * sy, pen + inset + g.x1 * sx,
                              y + inset + g.y1 * sy});
        pen += size * (0.62 + 0.34);
    }
    return t;
}

// Signed distance (pixels) from a point to the stroked text.
double text_sd(const Text& t, double px, double py) {
    double d = 1e9;
    for (const Seg& s : t.segs) d = std::min(d, seg_distance(px, py, s));
    return d - t.halfWidth;
}

// Coverage of a shape with signed distance sd at a pixel (1-pixel wide antialiasing).
double coverage(double sd) { return clamp01(0.5 - sd); }

struct RGB {
    double r, g, b;
};
RGB mixc(RGB a, RGB b, double t) { return {mixd(a.r, b.r, t), mixd(a.g, b.g, t), mixd(a.b, b.b, t)}; }

bool write_faces(const fs::path& dir) {
    constexpr int N = 256;
    const std::array<RGB, 6> base = {{
        {0.86, 0.26, 0.24},  // +X red
        {0.22, 0.78, 0.82},  // -X cyan
        {0.30, 0.72, 0.28},  // +Y green
        {0.78, 0.30, 0.78},  // -Y magenta
        {0.26, 0.42, 0.90},  // +Z blue
        {0.92, 0.82, 0.22},  // -Z yellow
    }};
    const RGB white = {1, 1, 1}, black = {0.05, 0.05, 0.05};
    std::vector<uint8_t> img(static_cast<size_t>(N) * N * 3);
    for (int face = 0; face < 6; ++face) {
        const RGB bg = base[face];
        const RGB gridCol = {bg.r * 0.55, bg.g * 0.55, bg.b * 0.55};
        const RGB lightBg = mixc(bg, white, 0.55);

        // big label, centred
        const std::string label = kFaceLabels[face];
        const double bigSize = 104.0;
        const double bw = text_width(label, bigSize);
        const Text big = layout(label, 0.5 * (N - bw), 0.5 * (N - bigSize), bigSize, 15.0);

        // corner marker text
        const Text tl = layout("TL", 5.0, 5.0, 15.0, 2.6);

        // neighbour labels: for the midpoint of each edge, step past it and see which face it is
        std::vector<Text> edges;
        const double small = 16.0, margin = 9.0;
        const double mids[4][2] = {{0.0, -1.02}, {1.02, 0.0}, {0.0, 1.02}, {-1.02, 0.0}};  // top right bottom left
        for (int e = 0; e < 4; ++e) {
            const int nb = face_of(face_direction(face, mids[e][0], mids[e][1]));
            const std::string s = kFaceLabels[nb];
            const double w = text_width(s, small);
            double x = 0, y = 0;
            switch (e) {
                case 0: x = 0.5 * (N - w); y = margin; break;
                case 1: x = N - margin - w; y = 0.5 * (N - small); break;
                case 2: x = 0.5 * (N - w); y = N - margin - small; break;
                default: x = margin; y = 0.5 * (N - small); break;
            }
            edges.push_back(layout(s, x, y, small, 2.8));
        }

        for (int j = 0; j < N; ++j) {
            for (int i = 0; i < N; ++i) {
                const double px = i + 0.5, py = j + 0.5;
                RGB c = bg;
                // grid: 8x8 cells; lines 2 px, the centre lines 4 px
                auto line_sd = [](double p, double cell, double half) {
                    const double m = std::fmod(p, cell);
                    return std::min(m, cell - m) - half;
                };
                double g = std::min(line_sd(px, 32.0, 1.0), line_sd(py, 32.0, 1.0));
                g = std::min(g, std::min(std::fabs(px - 128.0), std::fabs(py - 128.0)) - 2.0);
                c = mixc(c, gridCol, coverage(g));
                // edge neighbour labels on a light plate
                for (const Text& t : edges) {
                    const double sd = text_sd(t, px, py);
                    c = mixc(c, lightBg, coverage(sd - 3.0));
                    c = mixc(c, black, coverage(sd));
                }
                // top-left marker: a black right triangle with "TL" in white
                const double tri = (px + py - 60.0) / std::sqrt(2.0);
                c = mixc(c, black, coverage(tri));
                c = mixc(c, white, coverage(text_sd(tl, px, py)));
                // big label: white with a black outline
                const double sd = text_sd(big, px, py);
                c = mixc(c, black, coverage(sd - 4.0));
                c = mixc(c, white, coverage(sd));

                uint8_t* p = &img[(static_cast<size_t>(j) * N + i) * 3];
                p[0] = to_byte(c.r);
                p[1] = to_byte(c.g);
                p[2] = to_byte(c.b);
            }
        }
        const fs::path p = dir / (std::string(kFaceNames[face]) + ".png");
        if (!report(p, N, N, stbi_write_png(p.string().c_str(), N, N, 3, img.data(), N * 3) != 0)) return false;
    }
    return true;
}

}  // namespace debug

// ---------------------------------------------------------------------------------------------
// 3. The normal map: hammered metal. The height field is a smooth Voronoi "dimple" field defined on
// 3-D points of the unit sphere, so it is periodic in u and its dimples are round on the sphere.
// For texel (i, j): u = (i + 0.5) / W, v = (j + 0.5) / H, p = (sin(pi v) cos(2pi(1-u)), cos(pi v),
// sin(pi v) sin(2pi(1-u))), which inverts u = 1 - atan(z, x) / 2pi, v = acos(y) / pi.
// The tangent-space normal is n = normalize(-k dh/dT, -k dh/dB, 1), where T and B are the unit
// directions of increasing u and increasing v (down the file) on the sphere. The slope fades to
// zero near the poles, so the first and last rows are exactly (128, 128, 255).

namespace normals {

// Smooth minimum of squared distances to jittered feature points (one per cell of a 3-D grid).
double dimples(V3 p) {
    const double scale = 4.2;  // cells per unit
    const V3 q = p * scale;
    const int cx = ifloor(q.x), cy = ifloor(q.y), cz = ifloor(q.z);
    const double kappa = 14.0;
    double sum = 0.0;
    for (int k = -1; k <= 1; ++k)
        for (int j = -1; j <= 1; ++j)
            for (int i = -1; i <= 1; ++i) {
                const int x = cx + i, y = cy + j, z = cz + k;
                const uint32_t h = hash3(x, y, z, 1234u);
                const V3 f = {x + 0.15 + 0.7 * unit(h), y + 0.15 + 0.7 * unit(mix32(h + 1u)),
                              z + 0.15 + 0.7 * unit(mix32(h + 2u))};
                const V3 dd = q - f;
                const double d2 = dot(dd, dd);
                // each dimple a little different in depth
                const double depth = 0.8 + 0.4 * unit(mix32(h + 3u));
                sum += std::exp(-kappa * d2 / depth);
            }
    return -std::log(sum + 1e-12) / kappa;  // ~ min d^2, smoothed at the ridges
}

double height(V3 p) {
    // dimples plus a faint low-frequency waviness
    return dimples(p) + 0.05 * noise3(p * 3.0, 4321u);
}

bool write(const fs::path& file) {
    constexpr int W = 512, H = 256;
    const double strength = 0.04;
    const double eps = 1e-3;
    std::vector<uint8_t> img(static_cast<size_t>(W) * H * 3);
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
                const V3 p = {st * cp, ct, st * sp};
                const V3 T = {sp, 0.0, -cp};             // d p / d u, normalised
                const V3 B = {ct * cp, -st, ct * sp};    // d p / d v, normalised
                const double dT = (height(p + T * eps) - height(p - T * eps)) / (2.0 * eps);
                const double dB = (height(p + B * eps) - height(p - B * eps)) / (2.0 * eps);
                nx = -strength * window * dT;
                ny = -strength * window * dB;
            }
            const double inv = 1.0 / std::sqrt(nx * nx + ny * ny + 1.0);
            const double n[3] = {nx * inv, ny * inv, inv};
            uint8_t* px = &img[(static_cast<size_t>(j) * W + i) * 3];
            for (int c = 0; c < 3; ++c) px[c] = to_byte(n[c] * 0.5 + 0.5);
        }
    }
    return report(file, W, H, stbi_write_png(file.string().c_str(), W, H, 3, img.data(), W * 3) != 0);
}

}  // namespace normals

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr,
                     "usage: envmap-make-textures OUTDIR\n"
                     "  writes OUTDIR/sky/*.jpg, OUTDIR/debug/*.png and OUTDIR/normalmap.png\n");
        return 2;
    }
    const fs::path out = argv[1];
    if (!ensure_dir(out / "sky") || !ensure_dir(out / "debug")) return 1;
    if (!debug::write_faces(out / "debug")) return 1;
    if (!normals::write(out / "normalmap.png")) return 1;
    if (!sky::write_faces(out / "sky")) return 1;
    return 0;
}

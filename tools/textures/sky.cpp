// The sky cube map: a sunny afternoon above a lake in a meadow, hills and snowy mountains all round.
//
// Colours are computed in linear light, given a soft shoulder (so the sun saturates gently to
// white) and encoded with the sRGB curve. The viewer stands 1 unit above a flat ground plane.
#include <algorithm>
#include <array>
#include <cmath>

#include "cube_face.hpp"
#include "generators.hpp"
#include "noise.hpp"

namespace envmap::textures {
namespace {

const dvec3 kSun = glm::normalize(dvec3{0.62, 0.34, -0.70});  // ~20 degrees up, towards +X/-Z
const dvec3 kSunColour = {1.0, 0.86, 0.66};
const double kSunCos = std::cos(0.030);          // angular radius of the disk
const double kSunSoftCos = std::cos(0.024);

constexpr double kNearHills = 45.0;   // distance of the wooded hills
constexpr double kCloudLift = 0.10;   // keeps the cloud plane projection finite at the horizon

dvec3 horizontal(dvec3 d) {
    const double l = std::sqrt(d.x * d.x + d.z * d.z);
    if (l < 1e-9) return {1.0, 0.0, 0.0};
    return {d.x / l, 0.0, d.z / l};
}

const dvec3 kSunH = horizontal(kSun);

// Angle above the horizontal plane, radians.
double elevation(dvec3 d) { return std::asin(glm::clamp(d.y, -1.0, 1.0)); }

// Towards-the-sun factor of the horizon, 0 (away) .. 1 (under the sun).
double sun_side(dvec3 d) { return 0.5 + 0.5 * glm::dot(horizontal(d), kSunH); }

// Clear sky without clouds; defined for every direction (below the horizon it is the horizon).
dvec3 clear_sky(dvec3 d) {
    const double y = std::max(d.y, 0.0);
    const double side = sun_side(d);
    const dvec3 zenith = {0.075, 0.19, 0.52};
    const dvec3 horizonCool = {0.50, 0.64, 0.84};
    const dvec3 horizonWarm = {0.80, 0.76, 0.70};
    const dvec3 horizon = lerp(horizonCool, horizonWarm, std::pow(side, 3.0) * 0.8);
    const double t = std::pow(1.0 - y, 4.0);
    dvec3 c = lerp(zenith, horizon, t);
    // a touch of extra blue halfway up, away from the sun
    c = c + dvec3{-0.02, 0.0, 0.05} * (std::sin(kPi * y) * (1.0 - side));
    // glow round the sun (Mie-like forward scattering), broad and narrow
    const double mu = std::max(glm::dot(d, kSun), 0.0);
    c = c + kSunColour * (0.22 * std::pow(mu, 6.0) + 0.45 * std::pow(mu, 60.0) + 1.4 * std::pow(mu, 900.0));
    return c;
}

double sun_disk(dvec3 d) { return glm::smoothstep(kSunCos, kSunSoftCos, glm::dot(d, kSun)); }

// Colour of the haze at the horizon in the direction d.
dvec3 haze(dvec3 d) {
    dvec3 h = horizontal(d);
    h.y = 0.02;
    return clear_sky(glm::normalize(h));
}

// Clouds: fbm on a plane above the viewer; returns colour and coverage.
struct Cloud {
    dvec3 colour{0.0};
    double alpha = 0;
};

Cloud clouds(dvec3 d, double footprint) {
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
    const double density = glm::smoothstep(cover, cover + 0.32, n);
    if (density <= 0.0) return out;
    // light from the sun: density a little towards the sun (self-shadowing)
    const double sx = kSunH.x * 0.35, sz = kSunH.z * 0.35;
    const double n2 = fbm2(px + sx, pz + sz, 5, fp, 101u, 0.52);
    const double shade = clamp01(0.5 + 2.2 * (n - n2));
    const double mu = std::max(glm::dot(d, kSun), 0.0);
    const dvec3 lit = dvec3{1.00, 0.96, 0.90} * 1.05;
    const dvec3 dark = dvec3{0.45, 0.50, 0.62};
    dvec3 c = lerp(dark, lit, 0.35 + 0.65 * shade);
    c = c + kSunColour * (0.9 * std::pow(mu, 24.0) * (1.0 - density * 0.6));  // silver lining
    // far clouds melt into the haze
    const double far = glm::smoothstep(0.30, 0.02, d.y);
    c = lerp(c, haze(d), far * 0.65);
    out.colour = c;
    out.alpha = density * glm::smoothstep(0.0, 0.10, d.y) * 0.95;
    return out;
}

// Mountain and hill silhouettes as elevation angles (radians) above the horizontal. They are
// functions of the horizontal unit vector, so they are periodic in azimuth and seamless.
struct Range {
    double freq;       // ridge frequency (on the unit circle of horizontal directions)
    std::uint32_t seed;
    double base;       // lowest crest elevation
    double amp;        // crest amplitude everywhere ...
    double bigAmp;     // ... and where the range is high
    double snowLine;   // elevation of the snow (radians); large: no snow
    dvec3 rock;        // albedo of the slopes
    double haze;       // aerial perspective at the foot of the range
};

const Range kBackRange = {2.6, 304u, 0.012, 0.05, 0.22, 0.092, {0.24, 0.22, 0.21}, 0.46};
const Range kFrontRange = {4.1, 314u, 0.008, 0.02, 0.085, 0.070, {0.12, 0.15, 0.10}, 0.34};

double range_elevation(const Range& r, dvec3 h, double footprint) {
    const double big = glm::smoothstep(-0.45, 0.45, noise2(h.x * 1.3 + 20.0, h.z * 1.3, r.seed + 7u));
    const double ridge = ridged2(h.x * r.freq + 5.0, h.z * r.freq - 3.0, 8, footprint * r.freq, r.seed);
    return r.base + (r.amp + r.bigAmp * big) * ridge;
}

double near_hills_elevation(dvec3 h, double footprint) {
    const double r = 4.5;
    const double n = fbm2(h.x * r - 8.0, h.z * r + 2.0, 7, footprint * r, 404u);
    const double m = clamp01(0.5 + 1.3 * n);
    return 0.005 + 0.06 * m * m;
}

// The light that models the ranges: the sun's colour, but always from a little to the side
// (so that the faces read as 3-D in every direction), and weaker where the ranges are back lit.
dvec3 range_light(dvec3 d, dvec3 n) {
    const dvec3 h = horizontal(d);
    const dvec3 tangent = {-h.z, 0.0, h.x};
    const dvec3 key = glm::normalize(tangent * 0.75 + dvec3{0.0, 0.55, 0.0} - h * 0.4);
    const double backlit = std::pow(sun_side(d), 3.0);
    const double diffuse = std::max(glm::dot(n, key), 0.0) * (1.0 - 0.6 * backlit);
    return dvec3{0.26, 0.33, 0.50} + kSunColour * (1.15 * diffuse);
}

// The face of a range below its crest. The sideways tilt of the face is the crest's azimuthal
// slope, smoothed more and more further down, so that ridges run down from the peaks.
dvec3 shade_range(const Range& r, dvec3 d, double top, double footprint) {
    const double e = elevation(d);
    const dvec3 h = horizontal(d);
    const dvec3 tangent = {-h.z, 0.0, h.x};  // direction of increasing azimuth
    const double below = std::max(top - e, 0.0);
    const double blur = footprint + 0.5 * below;
    const double da = 0.004 + 0.45 * below;
    auto crest = [&](double ang) { return range_elevation(r, glm::normalize(h + tangent * ang), blur); };
    const double slope = (crest(da) - crest(-da)) / (2.0 * da);
    const double f = 40.0;
    const double rockN = fbm3(dvec3{h.x * f, e * 2.5 * f, h.z * f}, 4, footprint * f * 2.5, r.seed + 1u);
    const dvec3 n = glm::normalize(-h - tangent * (2.5 * slope + 0.35 * rockN) + dvec3{0.0, 0.5, 0.0});
    dvec3 albedo = r.rock * (0.8 + 0.5 * clamp01(0.5 + rockN));
    // forests at the foot
    albedo = lerp(albedo, dvec3{0.06, 0.10, 0.05}, glm::smoothstep(0.012, 0.0, e - 0.01 * rockN));
    // snow above the snow line, lower on gentle slopes, and thinning down the gullies
    const double streaks = fbm3(dvec3{h.x * 120.0, e * 30.0, h.z * 120.0}, 3, footprint * 120.0, r.seed + 2u);
    const double snowLine = r.snowLine + 0.03 * rockN + 0.012 * streaks + 0.03 * std::fabs(slope) + 0.3 * below * below;
    const double snow = glm::smoothstep(snowLine - 0.003, snowLine + 0.003, e);
    albedo = lerp(albedo, dvec3{0.68, 0.70, 0.75}, snow);
    dvec3 c = albedo * range_light(d, n);
    // darker deep in the valleys
    c = c * (1.0 - 0.3 * glm::smoothstep(0.0, 0.08, below));
    // aerial perspective, a little less higher up
    const double hz = r.haze * (1.0 - 0.4 * glm::smoothstep(0.0, 0.15, e));
    return lerp(c, haze(d), hz);
}

dvec3 shade_near_hills(dvec3 d, double top, double footprint) {
    const dvec3 h = horizontal(d);
    const dvec3 tangent = {-h.z, 0.0, h.x};
    const double e = elevation(d);
    const double below = std::max(top - e, 0.0);
    const double da = 0.006 + 0.5 * below;
    auto crest = [&](double ang) {
        return near_hills_elevation(glm::normalize(h + tangent * ang), footprint + 0.5 * below);
    };
    const double slope = (crest(da) - crest(-da)) / (2.0 * da);
    // tree tops
    const double f = 260.0;
    const double trees = fbm3(d * f, 3, footprint * f, 505u);
    const dvec3 n = glm::normalize(-h - tangent * (2.0 * slope + 0.5 * trees) + dvec3{0.0, 0.6, 0.0});
    const dvec3 albedo = lerp(dvec3{0.035, 0.07, 0.03}, dvec3{0.07, 0.12, 0.04}, clamp01(0.5 + 1.2 * trees));
    const dvec3 c = albedo * range_light(d, n);
    return lerp(c, haze(d), 0.20 + 0.12 * sun_side(d));
}

// Everything at or above the ground horizon: sky, clouds, sun, mountains, hills.
dvec3 above(dvec3 d, double footprint, bool withSun) {
    const dvec3 h = horizontal(d);
    const double e = elevation(d);
    if (e < 0.25) {
        const double hill = near_hills_elevation(h, footprint);
        if (e < hill) return shade_near_hills(d, hill, footprint);
        const double front = range_elevation(kFrontRange, h, footprint);
        if (e < front) return shade_range(kFrontRange, d, front, footprint);
        const double back = range_elevation(kBackRange, h, footprint);
        if (e < back) return shade_range(kBackRange, d, back, footprint);
    }
    dvec3 c = clear_sky(d);
    if (withSun) c = c + kSunColour * (24.0 * sun_disk(d));
    const Cloud cl = clouds(d, footprint);
    c = lerp(c, cl.colour, cl.alpha);
    return c;
}

// The ground (y = -1 plane) seen in direction d (d.y < 0).
dvec3 ground(dvec3 d, double footprint) {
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
    const double lakeField = 1.0 - std::sqrt(lx * lx + ly * ly) + 0.45 * shore - 0.5 * glm::smoothstep(2.6, 1.2, dist);
    const double edge = std::max(fp * 0.03, 0.004);
    const double water = glm::smoothstep(-edge, edge, lakeField);

    // meadow
    const double m1 = fbm2(gx * 0.35, gz * 0.35, 9, fp * 0.35, 808u);
    const double m2 = fbm2(gx * 2.0 + 9.0, gz * 2.0, 7, fp * 2.0, 809u);
    const double blades = fbm2(gx * 25.0, gz * 25.0, 3, fp * 25.0, 810u);
    dvec3 grass = lerp(dvec3{0.05, 0.13, 0.025}, dvec3{0.13, 0.24, 0.045}, clamp01(0.5 + 1.3 * m1));
    grass = lerp(grass, dvec3{0.23, 0.23, 0.08}, glm::smoothstep(0.05, 0.45, m2) * 0.55);   // dry patches
    grass = grass * (0.78 + 0.44 * clamp01(0.5 + 1.2 * blades));
    // lusher, darker patches of tall grass
    const double lush = fbm2(gx * 0.9 - 3.0, gz * 0.9 + 5.0, 6, fp * 0.9, 811u);
    grass = lerp(grass, dvec3{0.04, 0.10, 0.025}, glm::smoothstep(0.05, 0.35, lush) * 0.6);
    // wild flowers near the viewer: at most one small disc per cell of a ground grid
    if (fp < 0.02) {
        const double cell = 0.045;
        const double cx = gx / cell, cz = gz / cell;
        const int ix = ifloor(cx), iz = ifloor(cz);
        const std::uint32_t hf = hash3(ix, iz, 7, 913u);
        const double patchiness = fbm2(gx * 1.5 + 11.0, gz * 1.5 - 4.0, 3, fp * 1.5, 914u);
        if (unit(hf) < 0.45 * glm::smoothstep(-0.05, 0.3, patchiness)) {
            const double rad = 0.09 + 0.09 * unit(mix32(hf + 1u));  // in cells
            const double px = ix + rad + (1.0 - 2.0 * rad) * unit(mix32(hf + 2u));
            const double pz = iz + rad + (1.0 - 2.0 * rad) * unit(mix32(hf + 3u));
            const double dd = std::sqrt((cx - px) * (cx - px) + (cz - pz) * (cz - pz));
            const double aa = std::max(fp / cell, 0.02);
            const double cov = glm::smoothstep(rad + aa, rad - aa, dd) * glm::smoothstep(0.02, 0.008, fp);
            static const std::array<dvec3, 4> petals = {{{0.85, 0.85, 0.80}, {0.90, 0.75, 0.12}, {0.55, 0.40, 0.75}, {0.85, 0.45, 0.35}}};
            const dvec3 pc = petals[(mix32(hf + 4u) % 3u == 0u ? mix32(hf + 5u) : static_cast<std::uint32_t>(patchiness * 40.0 + 8.0)) % 4u];
            grass = lerp(grass, pc * 0.8, cov * 0.9);
        }
    }
    // sand/mud along the shore
    const double beach = glm::smoothstep(-0.09, -0.01, lakeField) * (1.0 - water);
    dvec3 land = lerp(grass, dvec3{0.30, 0.26, 0.17}, beach);
    // gentle undulations: light from the sun on a bumpy meadow
    const double b1 = fbm2(gx * 0.5 + 30.0, gz * 0.5, 4, fp * 0.5, 812u);
    const double b2 = fbm2(gx * 0.5 + 30.0 + 0.2 * kSunH.x, gz * 0.5 + 0.2 * kSunH.z, 4, fp * 0.5, 812u);
    land = land * (0.95 + 0.8 * (b2 - b1));

    dvec3 c = land;
    if (water > 0.0) {
        // calm water with slight ripples: reflect the world above, fresnel weighted
        const double rf = 3.0;
        const double e = 0.05;
        const double r0 = fbm2(gx * rf, gz * rf * 2.5, 5, fp * rf * 2.5, 909u);
        const double rx = fbm2(gx * rf + e, gz * rf * 2.5, 5, fp * rf * 2.5, 909u);
        const double rz = fbm2(gx * rf, gz * rf * 2.5 + e, 5, fp * rf * 2.5, 909u);
        const double k = 0.012;
        dvec3 n = glm::normalize(dvec3{-(rx - r0) / e * k, 1.0, -(rz - r0) / e * k});
        dvec3 r = glm::reflect(d, n);
        if (r.y < 0.001) r.y = 0.001;
        r = glm::normalize(r);
        const double cosi = glm::clamp(-glm::dot(d, n), 0.0, 1.0);
        const double fres = 0.02 + 0.98 * std::pow(1.0 - cosi, 5.0);
        const dvec3 refl = above(r, footprint, false) + kSunColour * (18.0 * sun_disk(r));
        const dvec3 body = {0.015, 0.045, 0.05};
        const dvec3 wc = lerp(body, refl, 0.25 + 0.75 * fres);
        c = lerp(land, wc, water);
    }
    // aerial perspective
    const double hz = 1.0 - std::exp(-dist / 70.0);
    return lerp(c, haze(d), hz * 0.9);
}

dvec3 environment(dvec3 d, double footprint) {
    d = glm::normalize(d);
    const double groundHorizon = -std::atan(1.0 / kNearHills);
    const double e = elevation(d);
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
Image render_face(int face, int N) {
    constexpr int SS = 2;
    const double footprint = 2.0 / N * 0.7;  // about the angular size of a sample at a face centre
    Image image = opaque_image(N, N);
    for (int j = 0; j < N; ++j) {
        for (int i = 0; i < N; ++i) {
            dvec3 acc(0.0);
            for (int sj = 0; sj < SS; ++sj)
                for (int si = 0; si < SS; ++si) {
                    const double s = (i + (si + 0.5) / SS) / N, t = (j + (sj + 0.5) / SS) / N;
                    const dvec3 d = face_direction(face, 2.0 * s - 1.0, 2.0 * t - 1.0);
                    // samples towards the face corners subtend less angle
                    acc = acc + environment(d, footprint / glm::dot(d, d));
                }
            acc = acc * (1.0 / (SS * SS));
            set_pixel(image, i, j, {srgb(shoulder(acc.x)), srgb(shoulder(acc.y)), srgb(shoulder(acc.z))});
        }
    }
    return image;
}

}  // namespace

std::array<Image, 6> sky_faces(int size) {
    return faces_in_parallel([size](int face) { return render_face(face, size); });
}

}  // namespace envmap::textures

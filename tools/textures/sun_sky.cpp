// The HDR showcase environment: a sunny sky as an equirectangular panorama of linear radiance.
//
// A sun disc of radiance ~3000 (so that in a mirror it saturates to white at EV 0 under every tone
// map, and is still a round disc with a soft aureole 6 to 10 stops down), a blue sky brighter towards
// the horizon (radiance ~0.4 to 2), fair-weather cumulus whose edges towards the sun are lit to
// radiance 10 to 40 (white at EV 0, structured a few stops down), and below the horizon dark land
// (radiance ~0.05 to 0.3) fading into the haze. The sun stands ~31 degrees up, towards
// (0.70, 0.52, 0.49): from the default camera (eye 1.6, 0.9, 2.2 looking at the origin) it is
// behind and above the viewer's right shoulder, so the mirror sphere shows it on its face.
//
// The panorama is three.js's (core/environment.hpp): the pixel centre (u, v), v = 1 the top row,
// looks along (cos lat cos lon, sin lat, cos lat sin lon) with lon = (u - 1/2) 2 pi and
// lat = (v - 1/2) pi. Every value is computed from the direction, so the panorama wraps without a
// seam. Smooth areas are kept smooth (the noise is only in the clouds and, faintly, the land) so
// that the run-length Radiance file stays small.
#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include "generators.hpp"
#include "noise.hpp"

namespace envmap::textures {
namespace {

// The sun: azimuth 35 degrees from +X towards +Z, elevation 31 degrees.
const dvec3 kSun = glm::normalize(dvec3{std::cos(0.541) * std::cos(0.611), std::sin(0.541),
                                        std::cos(0.541) * std::sin(0.611)});
const dvec3 kSunColour = {1.0, 0.93, 0.82};
constexpr double kSunRadius = 0.045;    // angular radius of the disc, radians (~5 x the real sun)
constexpr double kSunRadiance = 3000.0;  // at the centre of the disc
constexpr double kCloudLift = 0.08;     // keeps the cloud plane's projection finite at the horizon

dvec3 horizontal(dvec3 d) {
    const double l = std::sqrt(d.x * d.x + d.z * d.z);
    if (l < 1e-9) return {1.0, 0.0, 0.0};
    return {d.x / l, 0.0, d.z / l};
}

const dvec3 kSunH = horizontal(kSun);

// The angle between d and the sun, radians.
double sun_angle(dvec3 d) { return std::acos(glm::clamp(glm::dot(d, kSun), -1.0, 1.0)); }

// The clear sky, without the sun's disc: a blue gradient that whitens and brightens towards the
// horizon and towards the sun, and the aureole round the sun. Defined for every direction (below
// the horizon it is the horizon's).
dvec3 clear_sky(dvec3 d, double theta) {
    const double y = std::max(d.y, 0.0);
    const double side = 0.5 + 0.5 * glm::dot(horizontal(d), kSunH);  // 0 away from the sun, 1 under it
    const dvec3 zenith = {0.16, 0.33, 0.80};
    const dvec3 horizon = lerp(dvec3{0.95, 1.15, 1.45}, dvec3{1.45, 1.45, 1.40}, side * side);
    const double t = std::pow(1.0 - y, 3.0);
    dvec3 c = lerp(zenith, horizon, t);
    // a deeper blue some way up, away from the sun
    c = c * (1.0 - 0.18 * std::sin(kPi * y) * (1.0 - side));
    // forward scattering: a broad brightening and the aureole close round the disc
    c = c + kSunColour * (0.9 * std::exp(-theta / 0.35) + 6.0 * std::exp(-theta / 0.07) +
                          150.0 * std::exp(-theta / 0.02));
    return c;
}

// The disc, with limb darkening and an edge softened over ~0.004 rad (about 2/3 of a pixel).
dvec3 sun_disc(double theta) {
    if (theta > kSunRadius + 0.003) return dvec3{0.0};
    const double cover = glm::smoothstep(kSunRadius + 0.002, kSunRadius - 0.002, theta);
    const double r = std::min(theta / kSunRadius, 1.0);
    const double limb = 0.6 + 0.4 * std::sqrt(1.0 - r * r);
    return kSunColour * (kSunRadiance * limb * cover);
}

// Fair-weather cumulus on a plane above the viewer: colour and coverage. Seen towards the sun their
// thin edges are lit far brighter than the sky (the silver lining); their cores and the clouds
// elsewhere are white to grey. None within ~0.12 rad of the sun, so that the disc stays round.
struct Cloud {
    dvec3 colour{0.0};
    double alpha = 0.0;
};

Cloud clouds(dvec3 d, double theta, double footprint) {
    Cloud out;
    if (d.y <= 0.02) return out;
    const double q = 1.0 / (d.y + kCloudLift);
    const double scale = 1.1;
    const double px = d.x * q * scale + 3.0, pz = d.z * q * scale + 5.0;
    const double fp = footprint * scale * q * q;
    // coverage: more in a broad band round the sun, sparse behind the viewer, none at the disc
    const double near = std::exp(-theta / 0.9);
    const double patch = fbm2(px * 0.21 - 6.0, pz * 0.21 + 2.0, 3, fp * 0.21, 612u);
    const double cover = 0.24 - 0.30 * near - 0.16 * patch;
    const double n = fbm2(px, pz, 7, fp, 611u, 0.5);
    const double density = glm::smoothstep(cover, cover + 0.22, n) * glm::smoothstep(0.10, 0.18, theta);
    if (density <= 0.0) return out;
    // self-shadowing: denser a little towards the sun is shaded
    const double n2 = fbm2(px + kSunH.x * 0.3, pz + kSunH.z * 0.3, 5, fp, 611u, 0.5);
    const double lit = clamp01(0.55 + 2.5 * (n - n2));
    const dvec3 base = lerp(dvec3{0.55, 0.60, 0.72}, dvec3{1.70, 1.66, 1.58}, lit);
    // the silver lining: strongest on thin cloud close to the sun
    const double thin = 1.0 - density;
    const double lining = 80.0 * std::exp(-theta / 0.2) * (0.25 + 0.75 * thin * thin) * (0.4 + 0.6 * lit);
    dvec3 c = base + kSunColour * lining;
    // far clouds melt into the haze of the horizon
    const double far = glm::smoothstep(0.25, 0.03, d.y);
    c = lerp(c, clear_sky(glm::normalize(dvec3{d.x, 0.02, d.z}), theta), far * 0.7);
    out.colour = c;
    out.alpha = density * glm::smoothstep(0.02, 0.10, d.y);
    return out;
}

// Below the horizon: dark land, green to brown in broad patches, hazier towards the horizon and
// brighter on the sun's side.
dvec3 ground(dvec3 d, double footprint) {
    const double t = -1.0 / std::min(d.y, -1e-4);  // the ground plane y = -1
    const double gx = d.x * t, gz = d.z * t;
    const double dist = std::sqrt(gx * gx + gz * gz);
    const double fp = footprint * t * t;
    // broad patches of green and brown, fields within them, and a fine grain near the viewer
    const double patches = fbm2(gx * 0.08 + 1.0, gz * 0.08 - 2.0, 4, fp * 0.08, 613u);
    const double fields = fbm2(gx * 0.7 - 4.0, gz * 0.7 + 3.0, 5, fp * 0.7, 614u);
    const double grain = fbm2(gx * 6.0, gz * 6.0, 3, fp * 6.0, 615u);
    const double brown = clamp01(0.5 + 1.4 * patches + 0.8 * fields);
    dvec3 land = lerp(dvec3{0.040, 0.075, 0.028}, dvec3{0.115, 0.092, 0.050}, brown);
    land = land * (0.85 + 0.45 * clamp01(0.5 + 1.5 * fields)) * (0.92 + 0.16 * clamp01(0.5 + grain));
    const double side = 0.5 + 0.5 * glm::dot(horizontal(d), kSunH);
    land = land * (0.8 + 0.5 * side);
    const dvec3 haze = clear_sky(glm::normalize(dvec3{d.x, 0.0, d.z}), sun_angle(glm::normalize(dvec3{d.x, 0.0, d.z})));
    const double hz = 1.0 - std::exp(-dist / 40.0);
    return lerp(land, haze * 0.22, hz);
}

dvec3 radiance(dvec3 d, double footprint) {
    d = glm::normalize(d);
    if (d.y < 0.0) {
        // a thin band of haze blends the land into the sky at the horizon
        const dvec3 g = ground(d, footprint);
        const double b = glm::smoothstep(-0.012, 0.0, d.y);
        return lerp(g, clear_sky(glm::normalize(dvec3{d.x, 0.0, d.z}), sun_angle(d)) * 0.6, b);
    }
    const double theta = sun_angle(d);
    dvec3 c = clear_sky(d, theta) + sun_disc(theta);
    const Cloud cl = clouds(d, theta, footprint);
    return lerp(c, cl.colour, cl.alpha);
}

// The rows [begin, end) of the panorama, 2x2 samples a pixel.
void render_rows(std::vector<float>& rgb, int width, int height, int begin, int end) {
    constexpr int SS = 2;
    for (int row = begin; row < end; ++row) {
        for (int col = 0; col < width; ++col) {
            dvec3 acc(0.0);
            for (int sj = 0; sj < SS; ++sj)
                for (int si = 0; si < SS; ++si) {
                    const double u = (col + (si + 0.5) / SS) / width;
                    const double v = 1.0 - (row + (sj + 0.5) / SS) / height;
                    const double lon = (u - 0.5) * 2.0 * kPi, lat = (v - 0.5) * kPi;
                    const double cl = std::cos(lat);
                    const dvec3 d = {cl * std::cos(lon), std::sin(lat), cl * std::sin(lon)};
                    // a sample's angular size: the rows' spacing (the columns' shrinks with cos lat)
                    acc = acc + radiance(d, kPi / height);
                }
            acc = acc * (1.0 / (SS * SS));
            float* p = &rgb[(std::size_t(row) * width + col) * 3];
            p[0] = static_cast<float>(acc.x);
            p[1] = static_cast<float>(acc.y);
            p[2] = static_cast<float>(acc.z);
        }
    }
}

}  // namespace

dvec3 sun_sky_sun_direction() { return kSun; }

std::vector<float> sun_sky_panorama(int width, int height) {
    std::vector<float> rgb(std::size_t(width) * height * 3, 0.0f);
    // rows are independent: render bands of them in parallel (the result does not depend on it)
    constexpr int kBands = 4;
    std::vector<std::thread> workers;
    for (int b = 0; b < kBands; ++b) {
        const int begin = height * b / kBands, end = height * (b + 1) / kBands;
        workers.emplace_back([&rgb, width, height, begin, end] { render_rows(rgb, width, height, begin, end); });
    }
    for (std::thread& w : workers) w.join();
    return rgb;
}

}  // namespace envmap::textures

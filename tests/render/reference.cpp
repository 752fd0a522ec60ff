#include "render/reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "core/rays.hpp"
#include "render/ibl_reference.hpp"

namespace envmap::reference {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The eye ray through a point of the picture, in pixels from its top-left corner, normalised.
struct Rays : EyeRays {
    using EyeRays::EyeRays;
    glm::dvec3 direction(double px, double py) const { return glm::normalize(EyeRays::direction(px, py)); }
};

// Distance along the unit ray from `origin` to the outside of the unit sphere, or < 0 for a miss.
// An eye inside the sphere sees only its inside, which the renderer culls: a miss.
double hit_sphere(const glm::dvec3& origin, const glm::dvec3& direction) {
    const double b = glm::dot(origin, direction);
    const double c = glm::dot(origin, origin) - 1.0;
    if (c <= 0.0) return -1.0;
    const double discriminant = b * b - c;
    if (discriminant < 0.0) return -1.0;
    const double t = -b - std::sqrt(discriminant);
    return t > 0.0 ? t : -1.0;
}

glm::dvec3 reflect(const glm::dvec3& d, const glm::dvec3& n) { return d - 2.0 * glm::dot(n, d) * n; }

}  // namespace

// The slides' rotate_to_normal, transcribed from the slides (double precision; sign(0) = 0 as GLSL).
glm::dvec3 rotate_to_normal(const glm::dvec3& n, const glm::dvec3& v) {
    const double z = n.z + 1.0e-12;
    const double sgn_nz = z > 0.0 ? 1.0 : (z < 0.0 ? -1.0 : 0.0);
    const double a = -1.0 / (1.0 + std::abs(n.z));
    const double b = n.x * n.y * a;
    return glm::dvec3(1.0 + n.x * n.x * a, b, -sgn_nz * n.x) * v.x +
           glm::dvec3(sgn_nz * b, sgn_nz * (1.0 + n.y * n.y * a), -n.y) * v.y + n * v.z;
}

glm::dvec2 spherical_uv(const glm::dvec3& n) {
    return {1.0 - std::atan2(n.z, n.x) / (2.0 * kPi), std::acos(std::clamp(n.y, -1.0, 1.0)) / kPi};
}

glm::dvec3 spherical_direction(const glm::dvec2& uv) {
    const double phi = 2.0 * kPi * (1.0 - uv.x), theta = kPi * uv.y;
    return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

glm::dvec3 refract(const glm::dvec3& i, const glm::dvec3& n, double eta) {
    const double cos_i = glm::dot(n, i);
    const double k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    if (k < 0.0) return glm::dvec3(0.0);
    return eta * i - (eta * cos_i + std::sqrt(k)) * n;
}

glm::dvec3 through_ball(const glm::dvec3& i, const glm::dvec3& n, double eta) {
    const glm::dvec3 t1 = refract(i, n, 1.0 / eta);
    const glm::dvec3 p2 = n - 2.0 * glm::dot(n, t1) * t1;
    const glm::dvec3 t2 = refract(t1, -p2, eta);
    return glm::dot(t2, t2) > 0.0 ? t2 : reflect(t1, -p2);
}

double schlick(double eta, double cos_theta) {
    const double f0 = ((eta - 1.0) / (eta + 1.0)) * ((eta - 1.0) / (eta + 1.0));
    return f0 + (1.0 - f0) * std::pow(1.0 - cos_theta, 5.0);
}

namespace {

std::uint8_t to_byte(double value) {
    return std::uint8_t(std::clamp(std::floor(value * 255.0 + 0.5), 0.0, 255.0));
}

glm::dvec3 texel(const Image& image, int i, int j) {
    const std::size_t at = (std::size_t(j) * image.width + i) * 4;
    if (!image.half.empty())
        return glm::dvec3(half_to_double(image.half[at]), half_to_double(image.half[at + 1]),
                          half_to_double(image.half[at + 2]));
    const std::uint8_t* p = &image.rgba[at];
    return glm::dvec3(p[0], p[1], p[2]) / 255.0;
}

// How a frame's values reach the screen: tone mapped (HDR, or exposure or a tone map given), and
// for 8-bit faces decoded from sRGB per lookup first.
struct Display {
    bool mapped = false;
    bool decode = false;
    double exposure = 0.0;
    Tonemap tonemap = Tonemap::Aces;

    // Part 6 is always tone mapped (its light adds up in linear values), and where no tone map is
    // asked for, an 8-bit environment's is the clamp: decoded, then encoded again.
    Display(const Frame& frame, bool hdr)
        : mapped(hdr || frame.exposure != 0.0f || frame.tonemap != Tonemap::Auto || frame.part == Part::Lit),
          decode(mapped && !hdr),
          exposure(frame.exposure),
          tonemap(frame.part == Part::Lit && !hdr && frame.tonemap == Tonemap::Auto ? Tonemap::Clamp : frame.tonemap) {}
    glm::dvec3 lookup(const glm::dvec3& value) const {  // one lookup's filtered value, made linear
        if (!decode) return value;
        return glm::dvec3(srgb_decode(value.x), srgb_decode(value.y), srgb_decode(value.z));
    }
    glm::dvec3 screen(const glm::dvec3& value) const {  // the final linear colour, to the screen
        if (!mapped) return value;
        return glm::dvec3(displayed(value.x, exposure, tonemap), displayed(value.y, exposure, tonemap),
                          displayed(value.z, exposure, tonemap));
    }
};

// Part 6's material, from the formulas (written here again, apart from the core's):
// e = E / pi, p = the prefiltered radiance, (a, b) = the DFG pair.
glm::dvec3 lit_colour(const Frame& frame, const glm::dvec3& e, const glm::dvec3& p, const glm::dvec2& ab) {
    const glm::dvec3 base(frame.base_color);
    const double metal = frame.metallic;
    const glm::dvec3 lambert = base * (1.0 - metal) * e;
    if (frame.lighting == Lighting::Diffuse) return lambert;
    glm::dvec3 out;
    for (int c = 0; c < 3; ++c) {
        const double f0 = 0.04 + (base[c] - 0.04) * metal;
        const double single = f0 * ab.x + ab.y;
        const double missing = 1.0 - ab.x - ab.y;
        const double average = f0 + (1.0 - f0) / 21.0;
        const double multiple = single * average * missing / (1.0 - average * missing);
        const double specular = single * p[c] + multiple * e[c];
        out[c] = frame.lighting == Lighting::Specular ? specular : specular + lambert[c] * (1.0 - single - multiple);
    }
    return out;
}

// Part 6's irradiance over pi at n from the reference's own projection: A_l / pi = 1, 2/3, 1/4,
// the window's weights 1, 0.75, 0.25 (Hanning), the sum clamped at 0.
glm::dvec3 lit_irradiance(const std::array<glm::dvec3, 9>& radiance, ShWindow window, const glm::dvec3& n) {
    const std::array<double, 9> y = real_sh(n);
    glm::dvec3 sum(0.0);
    for (int k = 0; k < 9; ++k) {
        const int band = k == 0 ? 0 : k < 4 ? 1 : 2;
        const double a = band == 0 ? 1.0 : band == 1 ? 2.0 / 3.0 : 0.25;
        const double w = window == ShWindow::Hanning ? (band == 0 ? 1.0 : band == 1 ? 0.75 : 0.25) : 1.0;
        sum += radiance[k] * (a * w * y[k]);
    }
    return glm::max(sum, glm::dvec3(0.0));
}

}  // namespace

double srgb_encode(double x) { return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055; }
double srgb_decode(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

double tone_curve(Tonemap tonemap, double x) {
    switch (tonemap) {
        case Tonemap::Auto:
        case Tonemap::Aces: return std::clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
        case Tonemap::Reinhard: return x / (1.0 + x);
        case Tonemap::Clamp: return std::min(1.0, x);
    }
    return x;
}

double displayed(double x, double exposure, Tonemap tonemap) {
    return srgb_encode(tone_curve(tonemap, std::exp2(exposure) * x));
}

double half_to_double(std::uint16_t bits) {
    const int exponent = (bits >> 10) & 0x1f, mantissa = bits & 0x3ff;
    const double sign = (bits & 0x8000) ? -1.0 : 1.0;
    if (exponent == 0) return sign * std::ldexp(double(mantissa), -24);  // subnormal
    if (exponent == 31) return mantissa ? std::nan("") : sign * HUGE_VAL;
    return sign * std::ldexp(double(1024 + mantissa), exponent - 25);
}

std::uint16_t double_to_half(double value) {
    const std::uint16_t sign = value < 0.0 ? 0x8000 : 0;
    const double magnitude = std::abs(value);
    if (magnitude < std::ldexp(1.0, -14))  // subnormal: steps of 2^-24 (nearbyint: ties to even)
        return std::uint16_t(sign | std::uint16_t(std::nearbyint(magnitude * std::ldexp(1.0, 24))));
    int exponent = 0;
    const double fraction = std::frexp(magnitude, &exponent);  // magnitude = fraction 2^exponent, fraction in [0.5, 1)
    int biased = exponent + 14;
    long mantissa = long(std::nearbyint((2.0 * fraction - 1.0) * 1024.0));
    if (mantissa == 1024) mantissa = 0, ++biased;
    if (biased >= 31) return std::uint16_t(sign | 0x7c00);  // beyond 65504 (rounded): infinity
    return std::uint16_t(sign | (biased << 10) | mantissa);
}

Image Picture::nearest_allowed(const Image& actual) const {
    if (actual.width != image.width || actual.height != image.height) return image;
    Image nearest = actual;
    for (std::size_t i = 0; i < nearest.rgba.size(); ++i)
        nearest.rgba[i] = std::clamp(nearest.rgba[i], low.rgba[i], high.rgba[i]);
    return nearest;
}

double Picture::compared_fraction() const {
    if (mask.empty()) return 0.0;
    return double(std::count(mask.begin(), mask.end(), std::uint8_t(1))) / double(mask.size());
}

void cube_face_coordinates(const glm::dvec3& r, int& face, double& s, double& t) {
    // OpenGL 4.5 core, table 8.19: major axis direction, target, sc, tc, ma.
    const double ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
    double sc = 0, tc = 0, ma = 0;
    if (ax >= ay && ax >= az) {
        face = r.x >= 0 ? 0 : 1;
        sc = r.x >= 0 ? -r.z : r.z;
        tc = -r.y;
        ma = ax;
    } else if (ay >= az) {
        face = r.y >= 0 ? 2 : 3;
        sc = r.x;
        tc = r.y >= 0 ? r.z : -r.z;
        ma = ay;
    } else {
        face = r.z >= 0 ? 4 : 5;
        sc = r.z >= 0 ? r.x : -r.x;
        tc = -r.y;
        ma = az;
    }
    s = 0.5 * (sc / ma + 1.0);
    t = 0.5 * (tc / ma + 1.0);
}

glm::dvec3 sample_bilinear(const Image& image, double u, double v, bool repeat_u) {
    const double x = u * image.width - 0.5, y = v * image.height - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y);
    const double fx = x - x0, fy = y - y0;
    auto column = [&](double i) {
        if (repeat_u) {
            const long wrapped = long(i) % image.width;
            return int(wrapped < 0 ? wrapped + image.width : wrapped);
        }
        return int(std::clamp(i, 0.0, double(image.width - 1)));
    };
    auto row = [&](double j) { return int(std::clamp(j, 0.0, double(image.height - 1))); };
    const int i0 = column(x0), i1 = column(x0 + 1), j0 = row(y0), j1 = row(y0 + 1);
    return (1 - fy) * ((1 - fx) * texel(image, i0, j0) + fx * texel(image, i1, j0)) +
           fy * ((1 - fx) * texel(image, i0, j1) + fx * texel(image, i1, j1));
}

CubeSample sample_cube(const CubeMap& cube_map, const glm::dvec3& direction) {
    CubeSample sample;
    cube_face_coordinates(direction, sample.face, sample.s, sample.t);
    const double n = cube_map.size();
    sample.edge_texels = std::min(std::min(sample.s, 1.0 - sample.s), std::min(sample.t, 1.0 - sample.t)) * n;
    sample.colour = sample_bilinear(cube_map.faces[sample.face], sample.s, sample.t, false);
    return sample;
}

glm::dvec3 room_exit(const Room& room, const glm::dvec3& p, const glm::dvec3& d) {
    double t = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k)
        if (d[k] != 0.0) t = std::min(t, ((d[k] > 0.0 ? double(room.max[k]) : double(room.min[k])) - p[k]) / d[k]);
    return p + t * d;
}

glm::dvec3 room_lookup(const Frame& frame, const glm::dvec3& p, const glm::dvec3& d) {
    if (!frame.room.on) return d;
    return room_exit(frame.room, p, d) - glm::dvec3(frame.probe);
}

namespace {

void put_colour(Image& image, std::size_t texel, const glm::dvec3& colour) {
    for (int c = 0; c < 3; ++c) image.rgba[texel * 4 + c] = to_byte(colour[c]);
    image.rgba[texel * 4 + 3] = 255;
}

}  // namespace

double hit_ball(const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec3& centre, double radius) {
    const glm::dvec3 u = glm::normalize(direction), o = origin - centre;
    const double b = glm::dot(o, u), c = glm::dot(o, o) - radius * radius;
    const double discriminant = b * b - c;
    if (c <= 0.0 || discriminant < 0.0) return -1.0;
    const double t = -b - std::sqrt(discriminant);
    return t > 0.0 ? t : -1.0;
}

CubeMap room_cube_map(const Frame& frame, Paint paint, int size) {
    CubeMap cube;
    const glm::dvec3 probe(frame.probe);
    for (int face = 0; face < kFaceCount; ++face) {
        Image& image = cube.faces[face];
        image = Image{size, size, std::vector<std::uint8_t>(std::size_t(size) * size * 4), {}};
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i)
                put_colour(image, std::size_t(j) * size + i,
                           paint(room_exit(frame.room, probe, texel_centre_direction(face, i, j, size))));
    }
    return cube;
}

Picture trace_room(const Frame& frame, Paint paint) {
    const Rays rays(frame);
    Picture picture;
    picture.image = Image{frame.width, frame.height, std::vector<std::uint8_t>(std::size_t(frame.width) * frame.height * 4), {}};
    picture.mask.assign(std::size_t(frame.width) * frame.height, 0);
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const glm::dvec3 d = rays.direction(x + 0.5, y + 0.5);
            const double t_hit = hit_sphere(rays.eye, d);
            bool comparable = true;
            for (int corner = 0; corner < 4 && comparable; ++corner)
                comparable = (hit_sphere(rays.eye, rays.direction(x + (corner & 1), y + (corner >> 1))) > 0.0) == (t_hit > 0.0);
            glm::dvec3 seen;
            if (t_hit > 0.0) {
                const glm::dvec3 n = rays.eye + t_hit * d;  // the hit point, and its normal
                seen = paint(room_exit(frame.room, n, reflect(d, n)));
            } else {
                seen = paint(room_exit(frame.room, rays.eye, d));
            }
            const std::size_t p = std::size_t(y) * frame.width + x;
            put_colour(picture.image, p, seen);
            picture.mask[p] = comparable ? 1 : 0;
        }
    picture.low = picture.high = picture.image;
    return picture;
}

Picture render(const Frame& frame, const CubeMap& cube_map, const Image& normal_map, const Margins& margins,
               const Mistaken& mistaken) {
    const Rays rays(frame);
    const int width = frame.width, height = frame.height;
    Picture picture;
    picture.image = Image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4), {}};
    picture.mask.assign(std::size_t(width) * height, 0);
    picture.low = picture.high = picture.image;

    // GL's t = 0 of the normal map is the image's bottom row (the renderer uploads it flipped).
    Image normal_texture = normal_map;
    flip_rows(normal_texture);

    const bool sphere_only = frame.part == Part::Sphere;
    // Part 6: the environment's own projection, and the DFG pair at the frame's roughness (by
    // quadrature) tabulated finely in n.v, linearly between (within 1e-6 of the quadrature).
    std::array<glm::dvec3, 9> radiance{};
    std::vector<glm::dvec2> dfg;
    constexpr int kDfgSteps = 1024;
    if (frame.part == Part::Lit) {
        radiance = sh_project(cube_map);
        for (int k = 0; k <= kDfgSteps; ++k) dfg.push_back(dfg_quadrature(std::max(1e-4, double(k) / kDfgSteps), frame.roughness));
    }
    auto dfg_at = [&](double n_dot_v) {
        const double x = std::clamp(n_dot_v, 0.0, 1.0) * kDfgSteps;
        const int k = std::min(int(x), kDfgSteps - 1);
        return glm::mix(dfg[k], dfg[k + 1], x - k);
    };
    const glm::dvec3 clear(frame.clear_colour);
    const Display display(frame, cube_map.faces[0].hdr());
    const bool debug_view = frame.view != View::Shaded;
    // A debug view's colour for a lookup direction, and whether it can be vouched for.
    auto view_colour = [&](const glm::dvec3& direction, bool& comparable) {
        if (frame.view == View::Direction) return 0.5 + 0.5 * glm::normalize(direction);
        int face = 0;
        double s = 0, t = 0;
        cube_face_coordinates(direction, face, s, t);
        if (std::min(std::min(s, 1.0 - s), std::min(t, 1.0 - t)) < margins.face_view_edge) comparable = false;
        return glm::dvec3(face_view_colour(face));
    };

    // The moon: what each eye ray meets first (0 the background, 1 the sphere, 2 the moon), and a
    // lookup of the mirror as the dynamic cube map at its centre shows it (see hit_ball).
    const bool moon = frame.moon.on;
    const glm::dvec3 moon_centre(frame.moon.centre);
    const double moon_radius = frame.moon.radius;
    auto front = [&](const glm::dvec3& direction) {
        const double t_sphere = hit_sphere(rays.eye, direction);
        const double t_ball = moon ? hit_ball(rays.eye, direction, moon_centre, moon_radius) : -1.0;
        if (t_ball > 0.0 && (t_sphere < 0.0 || t_ball < t_sphere)) return 2;
        return t_sphere > 0.0 ? 1 : 0;
    };
    auto seen_by_mirror = [&](const glm::dvec3& from, const glm::dvec3& direction) {
        if (!moon) return sample_cube(cube_map, direction);
        const glm::dvec3 origin = margins.moon_from_surface ? from : glm::dvec3(0.0), u = glm::normalize(direction);
        const double t = hit_ball(origin, u, moon_centre, moon_radius);
        CubeSample sample = sample_cube(cube_map, t > 0.0 ? (origin + t * u - moon_centre) / moon_radius : u);
        // Near the moon's outline, as the dynamic map's texels (90 degrees over dynamic_size) see it.
        const glm::dvec3 to = moon_centre - origin;
        const double along = glm::dot(to, u);
        const double texel = 1.5707963 / frame.dynamic_size * glm::length(to);
        if (along > 0.0 && std::abs(glm::length(to - along * u) - moon_radius) < margins.moon_outline_texels * texel)
            sample.edge_texels = 0.0;
        return sample;
    };

    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t p = std::size_t(y) * width + x;
            bool comparable = true;
            if (frame.part == Part::Lit && frame.lighting == Lighting::Dfg) {
                // The table over the frame: n.v across, roughness up, (A, B) as stored.
                const glm::dvec2 ab = dfg_quadrature(std::max(1e-4, (x + 0.5) / width), 1.0 - (y + 0.5) / height);
                for (Image* image : {&picture.image, &picture.low, &picture.high}) {
                    for (int channel = 0; channel < 3; ++channel)
                        image->rgba[p * 4 + channel] = to_byte(channel < 2 ? ab[channel] : 0.0);
                    image->rgba[p * 4 + 3] = 255;
                }
                picture.mask[p] = 1;
                continue;
            }

            // Silhouette: the pixel's four corners must agree with its centre (on the sphere, the
            // moon or the background).
            const glm::dvec3 d = rays.direction(x + 0.5, y + 0.5);
            const double t_hit = hit_sphere(rays.eye, d);
            const double t_moon = moon ? hit_ball(rays.eye, d, moon_centre, moon_radius) : -1.0;
            const bool on_moon = t_moon > 0.0 && (t_hit < 0.0 || t_moon < t_hit);
            const bool hit = t_hit > 0.0 && !on_moon;
            for (int corner = 0; corner < 4 && comparable; ++corner)
                if (front(rays.direction(x + (corner & 1), y + (corner >> 1))) != (on_moon ? 2 : hit ? 1 : 0))
                    comparable = false;

            glm::dvec3 colour(0.0), low(0.0), high(0.0);
            // The debug views: what they show is decided from the silhouette alone, and their
            // own margins (the face edges, the uv seam), not the texture's.
            const bool outline_ok = comparable;
            bool view_ok = outline_ok;
            glm::dvec3 view_low(0.0), view_high(0.0);
            bool shows_view = false;  // a debug view's colour is this pixel's (uv: part 4's sphere alone)
            auto show_direction = [&](const glm::dvec3& direction) {
                if (!debug_view || frame.view == View::Uv) return;
                view_low = view_high = view_colour(direction, view_ok);
                shows_view = true;
            };
            // A lookup; the mirror's (`from` its surface point) see the moon as the dynamic map does.
            auto look_up = [&](const glm::dvec3& direction, const glm::dvec3* from = nullptr) {
                const CubeSample sample = from ? seen_by_mirror(*from, direction) : sample_cube(cube_map, direction);
                if (sample.edge_texels < margins.face_edge_texels) comparable = false;
                colour = low = high = display.lookup(sample.colour);
                show_direction(direction);
            };

            bool shows_environment = true;
            if (on_moon) {
                look_up((rays.eye + t_moon * d - moon_centre) / moon_radius);  // part 1's lookup, by its normal
            } else if (!hit) {
                // The view's rotation: its rows are right, up and -forward (lookAt).
                auto view_rotation = [&](const glm::dvec3& w) {
                    return glm::dvec3(glm::dot(rays.right, w), glm::dot(rays.up, w), -glm::dot(rays.forward, w));
                };
                if (sphere_only) colour = low = high = clear, shows_environment = false;
                else look_up(room_lookup(frame, rays.eye, mistaken.view_not_inverted ? view_rotation(view_rotation(d)) : d));
            } else {
                const glm::dvec3 n = rays.eye + t_hit * d;  // on the unit sphere: its own normal
                // The mirror's look-up about a normal, or as a mistake has it.
                auto mirror = [&](const glm::dvec3& normal) {
                    const glm::dvec3 i = mistaken.eye_reversed ? -d : d;
                    if (mistaken.normal_lookup) return normal;
                    if (mistaken.reflect_arguments_swapped) return reflect(normal, i);
                    return reflect(i, normal);
                };
                switch (frame.part) {
                    case Part::Sphere:
                    case Part::Background:
                        look_up(n);
                        break;
                    case Part::Mirror: look_up(room_lookup(frame, n, mirror(n)), &n); break;
                    case Part::Lit: {
                        const glm::dvec3 r = room_lookup(frame, n, reflect(d, n));
                        look_up(r, &n);  // the prefiltered radiance: at roughness 0 the environment itself
                        colour = low = high = lit_colour(frame, lit_irradiance(radiance, frame.sh_window, n), colour,
                                                         dfg_at(-glm::dot(d, n)));
                        break;
                    }
                    case Part::Glass: {
                        const double ior = frame.ior, spread = frame.dispersion;
                        const double etas[3] = {std::max(1.0, ior - spread), ior, ior + spread};
                        const double cos_theta = std::clamp(-glm::dot(d, n), 0.0, 1.0);
                        // A lookup that counts must keep its footprint off the face edges; with
                        // Fresnel off the reflection does not count.
                        auto glass_lookup = [&](const glm::dvec3& direction, bool counts, const glm::dvec3& from) {
                            const CubeSample sample = seen_by_mirror(from, direction);
                            if (counts && sample.edge_texels < margins.face_edge_texels) comparable = false;
                            return display.lookup(sample.colour);
                        };
                        // In a room, each way out is looked up from where it leaves the ball.
                        auto exit_at = [&](double eta) {
                            const glm::dvec3 t1 = refract(d, n, 1.0 / eta);
                            return n - 2.0 * glm::dot(n, t1) * t1;
                        };
                        auto way_out = [&](double eta) { return room_lookup(frame, exit_at(eta), through_ball(d, n, eta)); };
                        const glm::dvec3 reflected = glass_lookup(room_lookup(frame, n, reflect(d, n)), frame.fresnel, n);
                        for (int c = 0; c < 3; ++c) {
                            const double transmitted = glass_lookup(way_out(etas[c]), true, exit_at(etas[c]))[c];
                            const double f = frame.fresnel ? schlick(etas[c], cos_theta) : 0.0;
                            colour[c] = f * reflected[c] + (1.0 - f) * transmitted;
                        }
                        low = high = colour;
                        show_direction(way_out(etas[1]));  // the way out, green's
                        break;
                    }
                    case Part::BumpMirror: {
                        const glm::dvec2 uv = spherical_uv(n);
                        const double u = uv.x, v = uv.y;
                        const glm::dvec3 c = sample_bilinear(normal_texture, u, v, true);
                        auto bumped_direction = [&](const glm::dvec3& c_used) {
                            if (mistaken.normal_map_not_rotated) return room_lookup(frame, n, mirror(glm::normalize(2.0 * c_used - 1.0)));
                            const glm::dvec3 tangent = mistaken.normal_map_not_decoded ? c_used : 2.0 * c_used - 1.0;
                            return room_lookup(frame, n, mirror(glm::normalize(rotate_to_normal(n, tangent))));
                        };
                        if (std::abs(n.z) < margins.frame_flip_z) comparable = view_ok = false;
                        look_up(bumped_direction(c), &n);
                        const double e = margins.normal_map_precision;
                        for (int corner = 0; corner < 8 && e > 0.0; ++corner) {
                            const glm::dvec3 offset((corner & 1) ? e : -e, (corner & 2) ? e : -e,
                                                    (corner & 4) ? e : -e);
                            const glm::dvec3 other_direction = bumped_direction(c + offset);
                            const glm::dvec3 other = display.lookup(seen_by_mirror(n, other_direction).colour);
                            low = glm::min(low, other);
                            high = glm::max(high, other);
                            if (debug_view && frame.view != View::Uv) {
                                bool ignored = true;  // the corners widen the range; the centre decides
                                const glm::dvec3 seen = view_colour(other_direction, ignored);
                                view_low = glm::min(view_low, seen);
                                view_high = glm::max(view_high, seen);
                            }
                        }
                        if (frame.view == View::Uv) {
                            const double wrapped = u - std::floor(u);  // u repeats, as the texture does
                            if (std::min(wrapped, 1.0 - wrapped) < margins.uv_seam) view_ok = false;
                            view_low = view_high = glm::dvec3(wrapped, v, 0.0);
                            shows_view = true;
                        }
                        break;
                    }
                }
            }

            if (shows_environment && shows_view) {
                colour = 0.5 * (view_low + view_high);
                low = view_low, high = view_high;
                comparable = view_ok;
            } else if (shows_environment) {  // the screen curve is monotonic: the range maps with it
                colour = display.screen(colour), low = display.screen(low), high = display.screen(high);
            }
            for (int channel = 0; channel < 3; ++channel) {
                picture.image.rgba[p * 4 + channel] = to_byte(colour[channel]);
                picture.low.rgba[p * 4 + channel] = to_byte(low[channel]);
                picture.high.rgba[p * 4 + channel] = to_byte(high[channel]);
            }
            picture.image.rgba[p * 4 + 3] = picture.low.rgba[p * 4 + 3] = picture.high.rgba[p * 4 + 3] = 255;
            picture.mask[p] = comparable ? 1 : 0;
        }
    }
    return picture;
}

GgxIntegral::GgxIntegral(const CubeMap& cube_map, int points_per_side) : hdr_(cube_map.faces[0].hdr()) {
    const int n = points_per_side;
    const std::size_t count = std::size_t(kFaceCount) * n * n;
    directions_.reserve(count), colours_.reserve(count), solid_angles_.reserve(count);
    for (int face = 0; face < kFaceCount; ++face) {
        for (int j = 0; j < n; ++j) {
            for (int i = 0; i < n; ++i) {
                const double sc = 2.0 * (i + 0.5) / n - 1.0, tc = 2.0 * (j + 0.5) / n - 1.0;
                // The GL spec's table run backwards: the direction with this face, sc and tc.
                const glm::dvec3 directions[kFaceCount] = {{1, -tc, -sc}, {-1, -tc, sc}, {sc, 1, tc},
                                                           {sc, -1, -tc}, {sc, -tc, 1},  {-sc, -tc, -1}};
                const glm::dvec3 direction = glm::normalize(directions[face]);
                // A cell of the face (side 2/n at distance 1 along the axis) subtends
                // (2/n)^2 / (1 + sc^2 + tc^2)^(3/2) steradians.
                const double q = 1.0 + sc * sc + tc * tc;
                solid_angles_.push_back((4.0 / (double(n) * n)) / (q * std::sqrt(q)));
                directions_.push_back(direction);
                colours_.push_back(sample_cube(cube_map, direction).colour);
            }
        }
    }
}

glm::dvec3 GgxIntegral::at(const glm::dvec3& r, double roughness) const {
    const double alpha = roughness * roughness, alpha2 = alpha * alpha;
    glm::dvec3 sum(0.0);
    double weight = 0.0;
    for (std::size_t k = 0; k < directions_.size(); ++k) {
        const double r_dot_l = glm::dot(r, directions_[k]);
        if (r_dot_l <= 0.0) continue;
        // h = normalize(r + l): (r.h)^2 = (1 + r.l) / 2 for unit r and l.
        const double rh2 = 0.5 * (1.0 + r_dot_l);
        const double denominator = rh2 * (alpha2 - 1.0) + 1.0;
        const double d = alpha2 / (kPi * denominator * denominator);
        const double w = d * r_dot_l * solid_angles_[k];
        sum += w * colours_[k];
        weight += w;
    }
    return weight > 0.0 ? sum / weight : glm::dvec3(0.0);
}

Picture render_glossy_mirror(const Frame& frame, const GgxIntegral& integral, int stride) {
    const Rays rays(frame);
    const Display display(frame, integral.hdr());
    const int width = frame.width, height = frame.height;
    Picture picture;
    picture.image = Image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4, 0), {}};
    picture.mask.assign(std::size_t(width) * height, 0);
    for (int y = stride / 2; y < height; y += stride) {
        for (int x = stride / 2; x < width; x += stride) {
            bool inside = true;
            for (int corner = 0; corner < 4 && inside; ++corner)
                inside = hit_sphere(rays.eye, rays.direction(x + (corner & 1), y + (corner >> 1))) > 0.0;
            if (!inside) continue;
            const glm::dvec3 d = rays.direction(x + 0.5, y + 0.5);
            const glm::dvec3 n = rays.eye + hit_sphere(rays.eye, d) * d;
            const glm::dvec3 colour =
                display.screen(display.lookup(integral.at(glm::normalize(reflect(d, n)), frame.roughness)));
            const std::size_t p = std::size_t(y) * width + x;
            for (int c = 0; c < 3; ++c) picture.image.rgba[p * 4 + c] = to_byte(colour[c]);
            picture.image.rgba[p * 4 + 3] = 255;
            picture.mask[p] = 1;
        }
    }
    picture.low = picture.high = picture.image;
    return picture;
}

}  // namespace envmap::reference

#include "render/reference.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace envmap::reference {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The eye ray through a point of the image plane given in pixels (x to the right, y down from the
// top row), built from the camera's own fields.
struct Rays {
    glm::dvec3 eye, forward, right, up;
    double half_height = 0, half_width = 0;  // tan(fovy/2), times the aspect for the width
    int width = 0, height = 0;

    explicit Rays(const Frame& frame) : width(frame.width), height(frame.height) {
        const Camera& camera = frame.camera;
        eye = glm::dvec3(camera.eye);
        forward = glm::normalize(glm::dvec3(camera.target) - eye);
        right = glm::normalize(glm::cross(forward, glm::dvec3(camera.up)));
        up = glm::cross(right, forward);
        half_height = std::tan(double(camera.fovy_degrees) * kPi / 360.0);
        half_width = half_height * double(width) / double(height);
    }

    // (px, py) in pixels from the top-left corner of the image: pixel (x, y)'s centre is
    // (x + 0.5, y + 0.5).
    glm::dvec3 direction(double px, double py) const {
        const double ndc_x = 2.0 * px / width - 1.0;
        const double ndc_y = 1.0 - 2.0 * py / height;
        return glm::normalize(forward + ndc_x * half_width * right + ndc_y * half_height * up);
    }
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

// The slides' rotate_to_normal, transcribed from the slides (double precision; sign(0) = 0 as GLSL).
glm::dvec3 rotate_to_normal(const glm::dvec3& n, const glm::dvec3& v) {
    const double z = n.z + 1.0e-12;
    const double sgn_nz = z > 0.0 ? 1.0 : (z < 0.0 ? -1.0 : 0.0);
    const double a = -1.0 / (1.0 + std::abs(n.z));
    const double b = n.x * n.y * a;
    return glm::dvec3(1.0 + n.x * n.x * a, b, -sgn_nz * n.x) * v.x +
           glm::dvec3(sgn_nz * b, sgn_nz * (1.0 + n.y * n.y * a), -n.y) * v.y + n * v.z;
}

}  // namespace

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
    const std::uint8_t* p = &image.rgba[(std::size_t(j) * image.width + i) * 4];
    return glm::dvec3(p[0], p[1], p[2]) / 255.0;
}

}  // namespace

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

Picture render(const Frame& frame, const CubeMap& cube_map, const Image& normal_map, const Margins& margins) {
    const Rays rays(frame);
    const int width = frame.width, height = frame.height;
    Picture picture;
    picture.image = Image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4)};
    picture.mask.assign(std::size_t(width) * height, 0);
    picture.low = picture.high = picture.image;

    // GL's t = 0 of the normal map is the image's bottom row (the renderer uploads it flipped).
    Image normal_texture = normal_map;
    flip_rows(normal_texture);

    const bool sphere_only = frame.part == Part::Sphere;
    const glm::dvec3 clear(frame.clear_colour);

    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t p = std::size_t(y) * width + x;
            bool comparable = true;

            // Silhouette: the pixel's four corners must agree with its centre.
            const glm::dvec3 d = rays.direction(x + 0.5, y + 0.5);
            const double t_hit = hit_sphere(rays.eye, d);
            const bool hit = t_hit > 0.0;
            for (int corner = 0; corner < 4 && comparable; ++corner)
                if ((hit_sphere(rays.eye, rays.direction(x + (corner & 1), y + (corner >> 1))) > 0.0) != hit)
                    comparable = false;

            glm::dvec3 colour(0.0), low(0.0), high(0.0);
            auto look_up = [&](const glm::dvec3& direction) {
                const CubeSample sample = sample_cube(cube_map, direction);
                if (sample.edge_texels < margins.face_edge_texels) comparable = false;
                colour = low = high = sample.colour;
            };

            if (!hit) {
                if (sphere_only) colour = low = high = clear;
                else look_up(d);
            } else {
                const glm::dvec3 n = rays.eye + t_hit * d;  // on the unit sphere: its own normal
                switch (frame.part) {
                    case Part::Sphere:
                    case Part::Background: look_up(n); break;
                    case Part::Mirror: look_up(reflect(d, n)); break;
                    case Part::Glass: {
                        const double ior = frame.ior, spread = frame.dispersion;
                        const double etas[3] = {std::max(1.0, ior - spread), ior, ior + spread};
                        const double cos_theta = std::clamp(-glm::dot(d, n), 0.0, 1.0);
                        // A lookup that counts must keep its footprint off the face edges; with
                        // Fresnel off the reflection does not count.
                        auto glass_lookup = [&](const glm::dvec3& direction, bool counts) {
                            const CubeSample sample = sample_cube(cube_map, direction);
                            if (counts && sample.edge_texels < margins.face_edge_texels) comparable = false;
                            return sample.colour;
                        };
                        const glm::dvec3 reflected = glass_lookup(reflect(d, n), frame.fresnel);
                        for (int c = 0; c < 3; ++c) {
                            const double transmitted = glass_lookup(through_ball(d, n, etas[c]), true)[c];
                            const double f = frame.fresnel ? schlick(etas[c], cos_theta) : 0.0;
                            colour[c] = f * reflected[c] + (1.0 - f) * transmitted;
                        }
                        low = high = colour;
                        break;
                    }
                    case Part::BumpMirror: {
                        const double u = 1.0 - std::atan2(n.z, n.x) / (2.0 * kPi);
                        const double v = std::acos(std::clamp(n.y, -1.0, 1.0)) / kPi;
                        const glm::dvec3 c = sample_bilinear(normal_texture, u, v, true);
                        auto bumped_lookup = [&](const glm::dvec3& c_used) {
                            const glm::dvec3 bumped = glm::normalize(rotate_to_normal(n, 2.0 * c_used - 1.0));
                            return sample_cube(cube_map, reflect(d, bumped)).colour;
                        };
                        if (std::abs(n.z) < margins.frame_flip_z) comparable = false;
                        look_up(reflect(d, glm::normalize(rotate_to_normal(n, 2.0 * c - 1.0))));
                        const double e = margins.normal_map_precision;
                        for (int corner = 0; corner < 8 && e > 0.0; ++corner) {
                            const glm::dvec3 offset((corner & 1) ? e : -e, (corner & 2) ? e : -e,
                                                    (corner & 4) ? e : -e);
                            const glm::dvec3 other = bumped_lookup(c + offset);
                            low = glm::min(low, other);
                            high = glm::max(high, other);
                        }
                        break;
                    }
                }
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

GgxIntegral::GgxIntegral(const CubeMap& cube_map, int points_per_side) {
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
    const int width = frame.width, height = frame.height;
    Picture picture;
    picture.image = Image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4, 0)};
    picture.mask.assign(std::size_t(width) * height, 0);
    for (int y = stride / 2; y < height; y += stride) {
        for (int x = stride / 2; x < width; x += stride) {
            bool inside = true;
            for (int corner = 0; corner < 4 && inside; ++corner)
                inside = hit_sphere(rays.eye, rays.direction(x + (corner & 1), y + (corner >> 1))) > 0.0;
            if (!inside) continue;
            const glm::dvec3 d = rays.direction(x + 0.5, y + 0.5);
            const glm::dvec3 n = rays.eye + hit_sphere(rays.eye, d) * d;
            const glm::dvec3 colour = integral.at(glm::normalize(reflect(d, n)), frame.roughness);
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

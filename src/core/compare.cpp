#include "compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "parse.hpp"
#include "rays.hpp"

namespace envmap {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The eye rays, and the angle each makes with the direction to the sphere's centre.
struct Rays : EyeRays {
    using EyeRays::EyeRays;
    glm::dvec3 direction(const glm::dvec2& p) const { return EyeRays::direction(p.x, p.y); }

    // The angle between the ray through p and the direction from the eye to the sphere's centre.
    double angle_to_centre(const glm::dvec2& p) const {
        const glm::dvec3 d = direction(p);
        return std::atan2(glm::length(glm::cross(d, -eye)), glm::dot(d, -eye));
    }
};

// The silhouette as the level set f = 0 of f(p) = (the angle between the ray through p and the
// direction to the sphere's centre) - asin(1 / |eye|): the rays tangent to the sphere.
struct Silhouette {
    Rays rays;
    double alpha = 0.0;
    bool visible = false;  // false with the eye inside the sphere (whose inside the renderer culls)

    explicit Silhouette(const Frame& frame) : rays(frame) {
        const double eye_distance = glm::length(rays.eye);
        visible = eye_distance > 1.0;
        if (visible) alpha = std::asin(1.0 / eye_distance);
    }

    double f(const glm::dvec2& p) const { return rays.angle_to_centre(p) - alpha; }

    // Forward differences: the angle is smooth away from the centre's own direction, and there the
    // gradient still has its full length.
    glm::dvec2 gradient(const glm::dvec2& p, double value) const {
        const double h = 1e-3;  // pixels
        return {(f(p + glm::dvec2(h, 0.0)) - value) / h, (f(p + glm::dvec2(0.0, h)) - value) / h};
    }

    // First order: |f| / |grad f|. Within a few pixels of the silhouette it is the distance to well
    // under a hundredth of a pixel; further away it only says "far".
    double estimate(const glm::dvec2& p) const {
        const double value = f(p);
        const double length = glm::length(gradient(p, value));
        return length > 0.0 && std::isfinite(length) ? std::abs(value) / length : kInfinity;
    }

    // Newton's method along the gradient walks from the point to the silhouette's nearest point.
    double distance(const glm::dvec2& start) const {
        const double far_away = 4.0 * std::max(rays.width, rays.height);
        glm::dvec2 p = start;
        for (int step = 0; step < 32; ++step) {
            const double value = f(p);
            const glm::dvec2 g = gradient(p, value);
            const double length2 = glm::dot(g, g);
            if (!(length2 > 0.0) || !std::isfinite(length2)) break;
            const glm::dvec2 move = value * g / length2;
            p -= move;
            if (!(glm::length(p - start) < far_away)) break;  // no silhouette in front of the camera
            if (glm::length(move) < 1e-9) return glm::length(p - start);
        }
        // No silhouette found in front of the camera (the sphere behind the eye, or out to the
        // side): the first-order estimate, which is far beyond any band then.
        return estimate(start);
    }
};

}  // namespace

double silhouette_distance(const Frame& frame, double px, double py) {
    const Silhouette silhouette(frame);
    return silhouette.visible ? silhouette.distance({px, py}) : kInfinity;
}

std::vector<std::uint8_t> comparison_mask(const Frame& frame, double band) {
    std::vector<std::uint8_t> mask(std::size_t(frame.width) * frame.height, 1);
    const Silhouette silhouette(frame);
    if (!silhouette.visible) return mask;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const glm::dvec2 centre(x + 0.5, y + 0.5);
            // Most pixels are clearly far from the silhouette: only the others need Newton's steps.
            if (silhouette.estimate(centre) > band + 4.0) continue;
            if (silhouette.distance(centre) <= band) mask[std::size_t(y) * frame.width + x] = 0;
        }
    return mask;
}

double default_min_psnr(Part part) { return part == Part::BumpMirror ? kBumpMirrorMinPsnr : kDefaultMinPsnr; }

Status check_picture_size(const Image& picture, int width, int height, const std::string& name) {
    if (picture.width == width && picture.height == height) return Ok{};
    auto size = [](int w, int h) { return std::to_string(w) + "x" + std::to_string(h); };
    return Error{name + ": the picture is " + size(picture.width, picture.height) + " but the view is " +
                 size(width, height) + " (--size " + size(picture.width, picture.height) + " compares at its size)"};
}

Result<Comparison> compare_pictures(const Image& reference, const Image& picture, const std::vector<std::uint8_t>& mask,
                                    const std::string& name, double min_psnr) {
    if (Status same = check_picture_size(picture, reference.width, reference.height, name); !same)
        return Error{same.error()};
    Comparison comparison;
    comparison.pixels = std::size_t(picture.width) * picture.height;
    comparison.min_psnr = min_psnr;
    double squares = 0.0;
    std::size_t off = 0;
    for (std::size_t p = 0; p < comparison.pixels; ++p) {
        if (!mask.empty() && !mask[p]) continue;
        ++comparison.compared;
        int largest = 0;
        for (int c = 0; c < 3; ++c) {
            const int d = std::abs(int(reference.rgba[p * 4 + c]) - int(picture.rgba[p * 4 + c]));
            squares += double(d) * d;
            largest = std::max(largest, d);
        }
        if (largest > kOffLevels) ++off;
        comparison.max_difference = std::max(comparison.max_difference, largest);
    }
    if (comparison.compared == 0)
        return Error{name + ": no pixel is left to compare outside the band at the sphere's silhouette (a larger --size)"};
    const double mean = squares / (3.0 * double(comparison.compared));
    comparison.psnr = mean == 0.0 ? kInfinity : 10.0 * std::log10(255.0 * 255.0 / mean);
    comparison.off_share = double(off) / double(comparison.compared);
    comparison.matches = comparison.psnr >= min_psnr;
    return comparison;
}

std::string comparison_line(const Comparison& c) {
    char psnr[32];
    if (std::isinf(c.psnr)) std::snprintf(psnr, sizeof psnr, "inf");
    else std::snprintf(psnr, sizeof psnr, "%.2f", c.psnr);
    char level[64] = "";
    if (c.subdivisions) std::snprintf(level, sizeof level, "; the reference's sphere at subdivision %d", c.subdivisions);
    char line[320];
    std::snprintf(line, sizeof line, "PSNR %s dB, %.2f%% of pixels more than %d levels off (%.1f%% left out at the "
                  "silhouette; threshold %g dB%s): %s",
                  psnr, 100.0 * c.off_share, kOffLevels,
                  c.pixels ? 100.0 * double(c.pixels - c.compared) / double(c.pixels) : 0.0, c.min_psnr, level,
                  c.matches ? "matches" : "differs");
    return line;
}

Image difference_map(const Image& reference, const Image& picture, const std::vector<std::uint8_t>& mask) {
    const int width = std::min(reference.width, picture.width), height = std::min(reference.height, picture.height);
    Image map{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4)};
    auto byte = [](double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t a = (std::size_t(y) * reference.width + x) * 4;
            const std::size_t b = (std::size_t(y) * picture.width + x) * 4;
            int largest = 0;
            for (int c = 0; c < 3; ++c)
                largest = std::max(largest, std::abs(int(reference.rgba[a + c]) - int(picture.rgba[b + c])));
            const double t = double(std::min(largest, kDifferenceMapWhite)) / kDifferenceMapWhite;  // 0..1
            std::uint8_t* out = &map.rgba[(std::size_t(y) * width + x) * 4];
            const std::size_t p = std::size_t(y) * width + x;
            if (!mask.empty() && p < mask.size() && !mask[p]) {
                out[0] = out[1] = out[2] = std::uint8_t(48 + std::lround(64.0 * t));
            } else {
                out[0] = byte(3.0 * t);        // black to red
                out[1] = byte(3.0 * t - 1.0);  // red to yellow
                out[2] = byte(3.0 * t - 2.0);  // yellow to white
            }
            out[3] = 255;
        }
    }
    return map;
}

Result<double> parse_min_psnr(std::string_view text) {
    Result<float> value = parse_float(text);
    if (!value || *value < kMinPsnrLowest || *value > kMinPsnrHighest) {
        char range[64];
        std::snprintf(range, sizeof range, "expected decibels from %g to %g, got \"", kMinPsnrLowest, kMinPsnrHighest);
        std::string shown(text.substr(0, 40));
        for (char& c : shown)
            if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
        return Error{range + shown + "\""};
    }
    return double(*value);
}

}  // namespace envmap

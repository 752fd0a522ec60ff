#include "render/ibl_reference.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include <glm/geometric.hpp>

#include "render/reference.hpp"

namespace envmap::reference {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A Gauss-Legendre rule on [0, 1]: nodes and weights (summing to 1).
struct Rule {
    std::vector<double> nodes, weights;
};

// The n-point rule, by Newton's method on the Legendre polynomial P_n, computed once per n (a map
// keeps earlier references valid when another n is added).
const Rule& gauss_legendre(int n) {
    thread_local std::map<int, Rule> rules;
    Rule& rule = rules[n];
    if (!rule.nodes.empty()) return rule;
    // P_n(z) and its derivative by the three-term recurrence.
    const auto legendre = [n](double z, double& derivative) {
        double p = 1.0, previous = 0.0;
        for (int m = 1; m <= n; ++m) {
            const double next = ((2.0 * m - 1.0) * z * p - (m - 1.0) * previous) / m;
            previous = p;
            p = next;
        }
        derivative = n * (z * p - previous) / (z * z - 1.0);
        return p;
    };
    for (int k = 0; k < n; ++k) {
        double z = std::cos(kPi * (k + 0.75) / (n + 0.5)), derivative = 0.0;
        for (int iteration = 0; iteration < 100; ++iteration) {
            const double step = legendre(z, derivative) / derivative;
            z -= step;
            if (std::abs(step) < 1e-16) break;
        }
        legendre(z, derivative);
        rule.nodes.push_back(0.5 * (1.0 - z));
        rule.weights.push_back(1.0 / ((1.0 - z * z) * derivative * derivative));  // 2 / (...) halved
    }
    return rule;
}

// A texel's linear radiance: HDR as stored, 8-bit decoded from sRGB.
glm::dvec3 texel_radiance(const Image& image, int i, int j) {
    const std::size_t at = (std::size_t(j) * std::size_t(image.width) + std::size_t(i)) * 4;
    glm::dvec3 radiance;
    for (int c = 0; c < 3; ++c)
        radiance[c] = image.hdr() ? half_to_double(image.half[at + std::size_t(c)])
                                  : srgb_decode(image.rgba[at + std::size_t(c)] / 255.0);
    return radiance;
}

// Height-correlated Smith visibility, G2 / (4 n.l n.v).
double smith_visibility(double n_dot_l, double n_dot_v, double a2) {
    return 0.5 / (n_dot_l * std::sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2) +
                  n_dot_v * std::sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2));
}

// A small, fixed-sequence generator (splitmix64), so the Monte Carlo is the same on every platform.
struct SplitMix {
    std::uint64_t state;
    double uniform() {  // [0, 1)
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        z ^= z >> 31;
        return double(z >> 11) * 0x1.0p-53;
    }
};

}  // namespace

glm::dvec3 cube_direction(int face, double sc, double tc) {
    // GL spec, table 8.19: +X (ma = x): sc = -z, tc = -y; -X: sc = z, tc = -y; +Y: sc = x, tc = z;
    // -Y: sc = x, tc = -z; +Z: sc = x, tc = -y; -Z: sc = -x, tc = -y; each with |ma| = 1.
    switch (face) {
        case 0: return {1.0, -tc, -sc};
        case 1: return {-1.0, -tc, sc};
        case 2: return {sc, 1.0, tc};
        case 3: return {sc, -1.0, -tc};
        case 4: return {sc, -tc, 1.0};
        default: return {-sc, -tc, -1.0};
    }
}

glm::dvec3 texel_centre_direction(int face, int i, int j, int size) {
    return glm::normalize(cube_direction(face, 2.0 * (i + 0.5) / size - 1.0, 2.0 * (j + 0.5) / size - 1.0));
}

double texel_solid_angle_quadrature(int i, int j, int size, int points) {
    const Rule& rule = gauss_legendre(points);
    // Cells at most 1/8 wide (a texel of a small face is split), each with points x points nodes.
    const int cells = std::max(1, int(std::ceil(16.0 / size)));
    const double side = 2.0 / size, cell = side / cells, x0 = -1.0 + side * i, y0 = -1.0 + side * j;
    double sum = 0.0;
    for (int p = 0; p < cells; ++p)
        for (int q = 0; q < cells; ++q)
            for (std::size_t a = 0; a < rule.nodes.size(); ++a)
                for (std::size_t b = 0; b < rule.nodes.size(); ++b) {
                    const double x = x0 + cell * (p + rule.nodes[a]), y = y0 + cell * (q + rule.nodes[b]);
                    const double r2 = 1.0 + x * x + y * y;
                    sum += rule.weights[a] * rule.weights[b] / (r2 * std::sqrt(r2));
                }
    return sum * cell * cell;
}

std::array<double, 9> real_sh(const glm::dvec3& d) {
    const double c0 = 0.5 / std::sqrt(kPi);           // 1 / (2 sqrt(pi))
    const double c1 = std::sqrt(3.0 / (4.0 * kPi));    // band 1
    const double c2 = 0.5 * std::sqrt(15.0 / kPi);     // xy, yz, xz
    const double c20 = 0.25 * std::sqrt(5.0 / kPi);    // 3z^2 - 1
    const double c22 = 0.25 * std::sqrt(15.0 / kPi);   // x^2 - y^2
    return {c0,
            c1 * d.y,
            c1 * d.z,
            c1 * d.x,
            c2 * d.x * d.y,
            c2 * d.y * d.z,
            c20 * (3.0 * d.z * d.z - 1.0),
            c2 * d.x * d.z,
            c22 * (d.x * d.x - d.y * d.y)};
}

std::array<glm::dvec3, 9> sh_project(const CubeMap& cube_map) {
    const int size = cube_map.size();
    // The solid angles are the same on every face: worked out once.
    std::vector<double> solid_angles(std::size_t(size) * std::size_t(size));
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i)
            solid_angles[std::size_t(j) * std::size_t(size) + std::size_t(i)] =
                texel_solid_angle_quadrature(i, j, size);
    std::array<glm::dvec3, 9> sum{};
    for (int face = 0; face < kFaceCount; ++face)
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const glm::dvec3 radiance = texel_radiance(cube_map.faces[std::size_t(face)], i, j);
                const double w = solid_angles[std::size_t(j) * std::size_t(size) + std::size_t(i)];
                const std::array<double, 9> y = real_sh(texel_centre_direction(face, i, j, size));
                for (std::size_t k = 0; k < 9; ++k) sum[k] += radiance * (y[k] * w);
            }
    return sum;
}

glm::dvec3 irradiance_over_pi_exact(const CubeMap& cube_map, const glm::dvec3& n, int points) {
    const Rule& rule = gauss_legendre(points);
    const int size = cube_map.size();
    const double side = 2.0 / size;
    glm::dvec3 sum(0.0);
    for (int face = 0; face < kFaceCount; ++face)
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                double weight = 0.0;  // the texel's integral of max(0, n.d) dw
                for (int a = 0; a < points; ++a)
                    for (int b = 0; b < points; ++b) {
                        const double sc = -1.0 + side * (i + rule.nodes[std::size_t(a)]);
                        const double tc = -1.0 + side * (j + rule.nodes[std::size_t(b)]);
                        const double q = 1.0 + sc * sc + tc * tc;
                        const double cosine = glm::dot(n, cube_direction(face, sc, tc)) / std::sqrt(q);
                        if (cosine > 0.0)
                            weight += cosine * rule.weights[std::size_t(a)] * rule.weights[std::size_t(b)] /
                                      (q * std::sqrt(q));
                    }
                if (weight > 0.0)
                    sum += texel_radiance(cube_map.faces[std::size_t(face)], i, j) * (weight * side * side);
            }
    return sum / kPi;
}

glm::dvec2 dfg_quadrature(double n_dot_v, double roughness, int points) {
    const double c = n_dot_v, s = std::sqrt(std::max(0.0, 1.0 - c * c));  // v = (s, 0, c), n = +z
    if (roughness <= 0.0) {  // the mirror: all of D at h = n, l the reflection, and the integrand is F
        const double f = std::pow(1.0 - c, 5.0);
        return {1.0 - f, f};
    }
    const double alpha = roughness * roughness, a2 = alpha * alpha;

    // The integrand per dx dphi at x = ln(tan theta_h / alpha): D sin(theta_h) d(theta_h) =
    // dx / (4 pi cosh^2 x cos theta_h), times 4 (v.h) V (n.l) and the Fresnel weights.
    const auto integrand = [&](double x, double phi) -> glm::dvec2 {
        const double tan_h = alpha * std::exp(x);
        const double cos_h = 1.0 / std::sqrt(1.0 + tan_h * tan_h), sin_h = tan_h * cos_h;
        const double v_dot_h = s * sin_h * std::cos(phi) + c * cos_h;
        const double n_dot_l = 2.0 * v_dot_h * cos_h - c;  // l = 2 (v.h) h - v
        if (n_dot_l <= 0.0 || v_dot_h <= 0.0) return glm::dvec2(0.0);
        const double cosh_x = std::cosh(x);
        const double measure = 1.0 / (4.0 * kPi * cosh_x * cosh_x * cos_h);
        const double value = measure * 4.0 * v_dot_h * smith_visibility(n_dot_l, c, a2) * n_dot_l;
        const double fresnel = std::pow(1.0 - v_dot_h, 5.0);
        return {value * (1.0 - fresnel), value * fresnel};
    };

    // The edge n.l = 0: s cos(phi) sin(2 theta) + c cos(2 theta) = 0. At phi = pi it is theta_0, the
    // lowest; at phi = 0 theta_1, the highest. Beyond theta_1 nothing counts.
    const double theta_0 = 0.5 * std::atan2(c, s), theta_1 = 0.5 * std::atan2(c, -s);
    const double x_0 = std::log(std::tan(theta_0) / alpha), x_1 = std::log(std::tan(theta_1) / alpha);
    // Below tan theta = 1e-5 alpha lies a fraction ~1e-10 of D's measure: left out.
    const double x_low = std::min(std::log(1e-5), x_0 - 1.0);

    // Gauss-Legendre on [0, 1] in panels of equal width, as many as `length` (the span in x) asks
    // for at kPanelWidth each: the integrand is analytic in a strip |Im x| < pi / 2 about the real
    // axis (there cosh x vanishes and cos theta_h's square root branches), and panels 2 wide keep each rule well
    // inside it, so every panel converges geometrically, whatever the span.
    constexpr double kPanelWidth = 2.0;
    const Rule& rule = gauss_legendre(points);
    const auto integrate = [&](double length, const auto& f) {  // integral of f(w) dw over [0, 1]
        const int panels = std::max(1, int(std::ceil(length / kPanelWidth)));
        glm::dvec2 total(0.0);
        for (int panel = 0; panel < panels; ++panel)
            for (std::size_t a = 0; a < rule.nodes.size(); ++a)
                total += f((panel + rule.nodes[a]) / panels) * (rule.weights[a] / panels);
        return total;
    };
    const auto integrate_phi = [&](double x, double phi_max) {  // over phi = 0..phi_max, doubled
        glm::dvec2 total(0.0);
        for (std::size_t b = 0; b < rule.nodes.size(); ++b)
            total += integrand(x, phi_max * rule.nodes[b]) * (rule.weights[b] * phi_max * 2.0);
        return total;
    };
    // Piece 1: theta_h up to theta_0, every phi (0..pi, doubled: the integrand is even in phi).
    glm::dvec2 sum = integrate(x_0 - x_low, [&](double w) {
        return integrate_phi(x_low + (x_0 - x_low) * w, kPi) * (x_0 - x_low);
    });
    // Piece 2: theta_0 to theta_1, phi up to the edge; x = x_0 + (x_1 - x_0)(1 - cos(pi w)) / 2 takes
    // away the square-root behaviour of the edge at both ends (its span in x is up to pi / 2 times
    // wider per unit of w).
    if (s > 0.0 && x_1 > x_0) {
        sum += integrate(0.5 * kPi * (x_1 - x_0), [&](double w) {
            const double x = x_0 + (x_1 - x_0) * 0.5 * (1.0 - std::cos(kPi * w));
            const double dx_dw = (x_1 - x_0) * 0.5 * kPi * std::sin(kPi * w);
            const double t = alpha * std::exp(x);  // tan theta_h
            // cos(phi) > kappa = -c cos(2 theta) / (s sin(2 theta)) = -c (1 - t^2) / (2 s t).
            const double kappa = -c * (1.0 - t * t) / (2.0 * s * t);
            return integrate_phi(x, std::acos(std::clamp(kappa, -1.0, 1.0))) * dx_dw;
        });
    }
    return sum;
}

glm::dvec3 single_scatter_monte_carlo(const glm::dvec3& f0, double n_dot_v, double roughness, int strata,
                                      std::uint64_t seed) {
    const double alpha = roughness * roughness, a2 = alpha * alpha;
    const glm::dvec3 v(std::sqrt(std::max(0.0, 1.0 - n_dot_v * n_dot_v)), 0.0, n_dot_v);
    SplitMix random{seed};
    glm::dvec3 sum(0.0);
    for (int a = 0; a < strata; ++a)
        for (int b = 0; b < strata; ++b) {
            // A jittered point of cell (a, b), mapped to the hemisphere with density n.l / pi.
            const double xi_1 = (a + random.uniform()) / strata, xi_2 = (b + random.uniform()) / strata;
            const double radius = std::sqrt(xi_1), phi = 2.0 * kPi * xi_2;
            const glm::dvec3 l(radius * std::cos(phi), radius * std::sin(phi), std::sqrt(1.0 - xi_1));
            if (l.z <= 0.0) continue;
            const glm::dvec3 h = glm::normalize(v + l);
            const double n_dot_h = h.z, v_dot_h = glm::dot(v, h);
            const double q = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
            const double d = a2 / (kPi * q * q);
            const glm::dvec3 fresnel = f0 + (1.0 - f0) * std::pow(1.0 - v_dot_h, 5.0);
            // f (n.l) / pdf = D V F (n.l) / (n.l / pi).
            sum += fresnel * (kPi * d * smith_visibility(l.z, n_dot_v, a2));
        }
    return sum / (double(strata) * double(strata));
}

glm::dvec3 furnace_reference(const glm::dvec3& base_color, double metallic, double n_dot_v, double roughness) {
    const glm::dvec2 dfg = dfg_quadrature(n_dot_v, roughness);
    const glm::dvec3 f0 = glm::dvec3(0.04) * (1.0 - metallic) + base_color * metallic;
    const glm::dvec3 single = f0 * dfg.x + glm::dvec3(dfg.y);  // F_ss E_ss
    const double missing = 1.0 - (dfg.x + dfg.y);             // E_ms: what single scattering loses
    const glm::dvec3 average = f0 + (glm::dvec3(1.0) - f0) / 21.0;  // hemispherical average of Schlick
    const glm::dvec3 multiple = single * average * missing / (glm::dvec3(1.0) - average * missing);
    const glm::dvec3 diffuse = base_color * (1.0 - metallic) * (glm::dvec3(1.0) - single - multiple);
    return single + multiple + diffuse;  // E / pi = 1, prefiltered = 1
}

}  // namespace envmap::reference

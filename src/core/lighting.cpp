#include "lighting.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/gtc/packing.hpp>
#include <glm/trigonometric.hpp>

namespace envmap {
namespace {

constexpr double kPi = 3.14159265358979323846;

// sRGB's decoding curve (IEC 61966-2-1) for each 8-bit value.
std::array<double, 256> srgb_decoding() {
    std::array<double, 256> table{};
    for (int i = 0; i < 256; ++i) {
        const double v = i / 255.0;
        table[i] = v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    }
    return table;
}

// The integral of the solid angle over the face square from its centre to (x, y) (-1..1 each).
double corner_angle(double x, double y) { return std::atan2(x * y, std::sqrt(x * x + y * y + 1.0)); }

// The Hammersley point k of n: (k / n, the bits of k reversed as a binary fraction).
glm::dvec2 hammersley(std::uint32_t k, std::uint32_t n) {
    std::uint32_t bits = k;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return {double(k) / double(n), double(bits) * 2.3283064365386963e-10};
}

}  // namespace

std::array<double, kShCount> sh_basis(const glm::dvec3& d) {
    const double x = d.x, y = d.y, z = d.z;
    return {0.282095,         0.488603 * y, 0.488603 * z, 0.488603 * x,
            1.092548 * x * y, 1.092548 * y * z, 0.315392 * (3.0 * z * z - 1.0),
            1.092548 * x * z, 0.546274 * (x * x - y * y)};
}

double texel_solid_angle(int i, int j, int size) {
    const double x0 = 2.0 * i / size - 1.0, x1 = 2.0 * (i + 1) / size - 1.0;
    const double y0 = 2.0 * j / size - 1.0, y1 = 2.0 * (j + 1) / size - 1.0;
    return corner_angle(x0, y0) - corner_angle(x0, y1) - corner_angle(x1, y0) + corner_angle(x1, y1);
}

Sh9 project_radiance(const CubeMap& cube_map) {
    static const std::array<double, 256> decode = srgb_decoding();
    const int size = cube_map.size();
    const bool hdr = cube_map.faces[0].hdr();
    Sh9 sum{};
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            // The same for texel (i, j) of every face: its solid angle, and the length of its
            // direction (one coordinate +-1, the others +-(2s - 1) and +-(2t - 1)).
            const double s = (i + 0.5) / size, t = (j + 0.5) / size;
            const double w = texel_solid_angle(i, j, size);
            const double inverse_length = 1.0 / std::sqrt(1.0 + (2 * s - 1) * (2 * s - 1) + (2 * t - 1) * (2 * t - 1));
            const std::size_t at = 4 * (std::size_t(j) * size + i);
            for (int face = 0; face < kFaceCount; ++face) {
                const Image& image = cube_map.faces[face];
                const auto [x, y, z] = face_direction(face, s, t);
                glm::dvec3 radiance;
                for (int c = 0; c < 3; ++c)
                    radiance[c] = hdr ? double(glm::unpackHalf1x16(image.half[at + c])) : decode[image.rgba[at + c]];
                const std::array<double, kShCount> y_lm = sh_basis(glm::dvec3(x, y, z) * inverse_length);
                radiance *= w;
                for (int k = 0; k < kShCount; ++k) sum[k] += radiance * y_lm[k];
            }
        }
    return sum;
}


Sh9 irradiance_over_pi(const Sh9& radiance, ShWindow window) {
    // A_l / pi: 1, 2/3, 1/4; Hanning's weights for a window 3 bands wide: 1, 0.75, 0.25.
    constexpr double kBand[3] = {1.0, 2.0 / 3.0, 0.25};
    constexpr double kHanning[3] = {1.0, 0.75, 0.25};
    Sh9 out{};
    for (int k = 0; k < kShCount; ++k) {
        const int l = sh_band(k);
        out[k] = radiance[k] * (kBand[l] * (window == ShWindow::Hanning ? kHanning[l] : 1.0));
    }
    return out;
}

glm::dvec3 evaluate_sh(const Sh9& coefficients, const glm::dvec3& n) {
    const std::array<double, kShCount> y_lm = sh_basis(n);
    glm::dvec3 sum(0.0);
    for (int k = 0; k < kShCount; ++k) sum += coefficients[k] * y_lm[k];
    return glm::max(sum, glm::dvec3(0.0));
}

glm::dvec2 dfg_integral(double n_dot_v, double roughness, int samples) {
    const double alpha = roughness * roughness, a2 = alpha * alpha;
    const glm::dvec3 v(std::sqrt(std::max(0.0, 1.0 - n_dot_v * n_dot_v)), 0.0, n_dot_v);  // n = +z
    glm::dvec2 sum(0.0);
    for (int k = 0; k < samples; ++k) {
        const glm::dvec2 xi = hammersley(std::uint32_t(k), std::uint32_t(samples));
        // h from D(h) (n.h): cos^2 theta_h = (1 - xi) / (1 + (a2 - 1) xi).
        const double cos_h = std::sqrt((1.0 - xi.x) / (1.0 + (a2 - 1.0) * xi.x));
        const double sin_h = std::sqrt(std::max(0.0, 1.0 - cos_h * cos_h)), phi = 2.0 * kPi * xi.y;
        const glm::dvec3 h(sin_h * std::cos(phi), sin_h * std::sin(phi), cos_h);
        const double v_dot_h = glm::dot(v, h);
        const glm::dvec3 l = 2.0 * v_dot_h * h - v;
        const double n_dot_l = l.z;
        if (n_dot_l <= 0.0 || v_dot_h <= 0.0) continue;
        const double visibility = 0.5 / (n_dot_l * std::sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2) +
                                         n_dot_v * std::sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2));
        // f (n.l) / pdf, with pdf(l) = D(h) (n.h) / (4 v.h): the D cancels.
        const double weight = 4.0 * visibility * n_dot_l * v_dot_h / cos_h;
        const double fresnel = std::pow(1.0 - v_dot_h, 5.0);
        sum += glm::dvec2((1.0 - fresnel) * weight, fresnel * weight);
    }
    return sum / double(samples);
}

double dfg_table_n_dot_v(int i) { return std::max(kDfgMinNdotV, double(i) / (kDfgSize - 1)); }
double dfg_table_roughness(int j) { return double(j) / (kDfgSize - 1); }

std::vector<glm::vec2> dfg_table() {
    std::vector<glm::vec2> table(std::size_t(kDfgSize) * kDfgSize);
    for (int j = 0; j < kDfgSize; ++j)
        for (int i = 0; i < kDfgSize; ++i)
            table[std::size_t(j) * kDfgSize + i] =
                glm::vec2(dfg_integral(dfg_table_n_dot_v(i), dfg_table_roughness(j), kDfgSamples));
    return table;
}

std::vector<std::uint16_t> dfg_texels() {
    const std::vector<glm::vec2> table = dfg_table();
    std::vector<std::uint16_t> texels(table.size() * 4);
    for (std::size_t i = 0; i < table.size(); ++i) {
        texels[4 * i + 0] = glm::packHalf1x16(table[i].x);
        texels[4 * i + 1] = glm::packHalf1x16(table[i].y);
        texels[4 * i + 3] = glm::packHalf1x16(1.0f);
    }
    return texels;
}

glm::dvec2 dfg_lookup(const std::vector<glm::vec2>& table, double n_dot_v, double roughness) {
    const auto axis = [](double coordinate, int& low, int& high, double& fraction) {
        const double x = std::clamp(coordinate, 0.0, 1.0) * (kDfgSize - 1);
        low = int(std::floor(x));
        high = std::min(low + 1, kDfgSize - 1);
        fraction = x - low;
    };
    int i0, i1, j0, j1;
    double fx, fy;
    axis(n_dot_v, i0, i1, fx);
    axis(roughness, j0, j1, fy);
    const auto at = [&](int i, int j) { return glm::dvec2(table[std::size_t(j) * kDfgSize + i]); };
    return glm::mix(glm::mix(at(i0, j0), at(i1, j0), fx), glm::mix(at(i0, j1), at(i1, j1), fx), fy);
}


glm::dvec3 shade(const Material& material, const glm::dvec3& e_over_pi, const glm::dvec3& prefiltered,
                 const glm::dvec2& dfg, Lighting lighting) {
    const glm::dvec3 base = material.base_color;
    const double metallic = material.metallic;
    if (lighting == Lighting::Dfg) return {dfg.x, dfg.y, 0.0};
    if (lighting == Lighting::Diffuse) return base * (1.0 - metallic) * e_over_pi;
    const glm::dvec3 f0 = glm::mix(glm::dvec3(0.04), base, metallic);
    const glm::dvec3 fss_ess = f0 * dfg.x + dfg.y;
    const double e_ms = 1.0 - (dfg.x + dfg.y);
    const glm::dvec3 f_avg = f0 + (1.0 - f0) / 21.0;
    const glm::dvec3 fms_ems = fss_ess * f_avg * e_ms / (1.0 - f_avg * e_ms);
    const glm::dvec3 specular = fss_ess * prefiltered + fms_ems * e_over_pi;
    if (lighting == Lighting::Specular) return specular;
    return specular + base * (1.0 - metallic) * (1.0 - fss_ess - fms_ems) * e_over_pi;
}

std::vector<GridCell> grid_cells(const Frame& frame) {
    std::vector<GridCell> cells;
    const auto edge = [](int size, int i, int count) { return int(std::int64_t(size) * i / count); };
    for (int row = 0; row < kGridRows; ++row) {
        for (int column = 0; column < kGridColumns; ++column) {
            GridCell cell;
            cell.frame = frame;
            cell.frame.grid = false;
            cell.frame.metallic = row == 0 ? 0.0f : 1.0f;
            cell.frame.roughness = float(column) / float(kGridColumns - 1);
            cell.x = edge(frame.width, column, kGridColumns);
            cell.frame.width = edge(frame.width, column + 1, kGridColumns) - cell.x;
            // Row 0 is the top one: its cell starts at the upper edge of row 1's.
            const int top = edge(frame.height, row, kGridRows), bottom = edge(frame.height, row + 1, kGridRows);
            cell.y = frame.height - bottom;
            cell.frame.height = bottom - top;
            // A cell narrower than it is tall shows the frame's field of view across it, not up it,
            // so that its ball fits: tan(fovy' / 2) = tan(fovy / 2) / aspect. (atan2, not atan: the
            // page's wasm takes it from the browser's Math.)
            const float aspect = float(cell.frame.width) / float(std::max(1, cell.frame.height));
            if (aspect < 1.0f)
                cell.frame.camera.fovy_degrees =
                    glm::degrees(2.0f * std::atan2(std::tan(glm::radians(frame.camera.fovy_degrees) / 2.0f), aspect));
            cells.push_back(cell);
        }
    }
    return cells;
}

CubeMap furnace_cube_map(int size) {
    CubeMap cube;
    constexpr std::uint16_t kHalfOne = 0x3c00;
    for (Image& face : cube.faces) {
        face.width = face.height = size;
        face.half.assign(std::size_t(size) * size * 4, kHalfOne);
    }
    return cube;
}

}  // namespace envmap

// Part 6, the environment as light (image-based lighting): a ball of glTF's metallic-roughness
// material lit by the whole environment. Platform-free; the renderers' shaders evaluate the same
// formulas (shaders/envmap.frag and envmap.wgsl), from the numbers worked out here, proven against
// the CPU reference (tests/core/lighting_test.cpp, tests/render/ibl_reference.hpp).
//
// - Diffuse: the environment's radiance L projected onto the real spherical harmonics to order 2
//   (9 coefficients per channel), each texel weighted by its solid angle. The irradiance is
//   E(n) = sum over l, m of A_l L_lm Y_lm(n), with A_0 = pi, A_1 = 2 pi / 3, A_2 = pi / 4
//   (Ramamoorthi and Hanrahan 2001), so that a Lambertian surface of albedo c sends c E(n) / pi.
// - Specular: the split sum. The prefiltered environment (the glossy map of parts 3-5, or the
//   environment itself at roughness 0) at the reflected direction, times F0 A + B, where A and B
//   are the DFG integrals below, F0 = mix(0.04, base colour, metallic).
// - Energy kept: Fdez-Aguera's (2019) multiple-scattering term, added to the specular lobe and
//   taken from the diffuse one (shade below), so that a white furnace gives 1 for every material
//   of white base colour.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "cubemap.hpp"
#include "frame.hpp"

namespace envmap {

// ---- Spherical harmonics ----

// The 9 real spherical harmonics of order 2 at the unit direction d = (x, y, z), in the order
// (l, m) = (0, 0), (1, -1), (1, 0), (1, 1), (2, -2), (2, -1), (2, 0), (2, 1), (2, 2):
//   0.282095;  0.488603 y, 0.488603 z, 0.488603 x;
//   1.092548 xy, 1.092548 yz, 0.315392 (3z^2 - 1), 1.092548 xz, 0.546274 (x^2 - y^2).
constexpr int kShCount = 9;
std::array<double, kShCount> sh_basis(const glm::dvec3& d);
// The band l of each coefficient: 0, 1, 1, 1, 2, 2, 2, 2, 2.
constexpr int sh_band(int index) { return index == 0 ? 0 : index < 4 ? 1 : 2; }

// Nine coefficients per channel (red, green, blue).
using Sh9 = std::array<glm::dvec3, kShCount>;

// The radiance's coefficients L_lm = sum over every texel of L(d) Y_lm(d) w, with d the direction
// through the texel's centre and w its exact solid angle. L is linear: HDR faces as stored, 8-bit
// faces decoded from sRGB.
Sh9 project_radiance(const CubeMap& cube_map);

// The exact solid angle of texel (i, j) of a face `size` texels a side (the same for every face).
double texel_solid_angle(int i, int j, int size);

// How the series is cut off (ShWindow, frame.hpp: --sh-window). None keeps it exact (under a bright
// sun it goes below 0 in places: the result is clamped at 0); Hanning weighs band l by
// (1 + cos(pi l / 3)) / 2, that is 1, 0.75 and 0.25 (Sloan 2008). For a point sun, in units of the
// constant term, the exact series is 1 + 2c + 5/8 (3c^2 - 1) at cos c from the sun: it dips to
// -0.158 at c = -8/15 and rises again to 1/4 opposite the sun (the ring); Hanning's,
// 1 + 3/2 c + 5/32 (3c^2 - 1), falls all the way, to -3/16 opposite the sun. So the window takes
// the ring away and less of the sphere goes below 0 (13% against 28% under tests/core's sun), but
// its lowest value is lower.

// The coefficients of E(n) / pi: A_l / pi times the window's weight times L_lm.
Sh9 irradiance_over_pi(const Sh9& radiance, ShWindow window);
// sum of c_lm Y_lm(n) for a unit n, each channel clamped at 0.
glm::dvec3 evaluate_sh(const Sh9& coefficients, const glm::dvec3& n);

// ---- The DFG table of the split sum ----

// The single-scattering integral of the GGX microfacet BRDF with Schlick's Fresnel F, over the
// hemisphere of l, for a view at cos theta_v = n.v:
//     integral of f_ss(v, l) (n.l) dl = F0 A + B,
// with D the GGX distribution (alpha = roughness^2), V the height-correlated Smith visibility
// 0.5 / (n.l sqrt(n.v^2 (1 - a2) + a2) + n.v sqrt(n.l^2 (1 - a2) + a2)), a2 = alpha^2, and
// F = F0 + (1 - F0)(1 - v.h)^5, so that A is the integral with the weight 1 - (1 - v.h)^5 and B with
// (1 - v.h)^5. Estimated by importance sampling D (h) with `samples` points of the Hammersley set.
glm::dvec2 dfg_integral(double n_dot_v, double roughness, int samples);

// The table the shaders read: kDfgSize x kDfgSize texels of (A, B), n.v across and roughness up,
// row j after row j - 1. Its first and last texels lie on the range's ends: texel (i, j) holds
// n.v = i / (kDfgSize - 1) (at least kDfgMinNdotV) and roughness j / (kDfgSize - 1), and a value x
// is read at texture coordinate (x (kDfgSize - 1) + 0.5) / kDfgSize, bilinearly (the shaders'
// dfg_coordinates), so that roughness 1 and n.v 1 are read exactly and nothing is clamped.
constexpr int kDfgSize = 32;
constexpr int kDfgSamples = 1024;
constexpr double kDfgMinNdotV = 1e-3;  // n.v = 0 itself is the view along the surface
double dfg_table_n_dot_v(int i);
double dfg_table_roughness(int j);
std::vector<glm::vec2> dfg_table();
// The table as the renderers' texture holds it: RGBA half floats (A, B, 0, 1) a texel, the same rows.
std::vector<std::uint16_t> dfg_texels();
// The table read at (n.v, roughness) as the shaders read it: GL's bilinear filter at those
// coordinates, the four texels around (n.v (kDfgSize - 1), roughness (kDfgSize - 1)) mixed.
glm::dvec2 dfg_lookup(const std::vector<glm::vec2>& table, double n_dot_v, double roughness);

// ---- The material and what the ball sends to the eye ----

// What part 6 draws (Lighting, frame.hpp: --lighting): both terms, the Lambert term alone
// (base (1 - metallic) E / pi, without the energy compensation's weight), the specular term alone,
// or the DFG table itself (A in red, B in green) over the frame.

struct Material {
    glm::dvec3 base_color{1.0, 1.0, 1.0};  // linear, 0-1
    double metallic = 0.0;                 // 0-1
};

// The radiance towards the eye for irradiance/pi `e_over_pi`, the prefiltered radiance
// `prefiltered` at the reflected direction, and the DFG pair (A, B) at this n.v and roughness:
//   F0 = mix(0.04, base, metallic); E_ss = A + B; FssEss = F0 A + B; E_ms = 1 - E_ss;
//   F_avg = F0 + (1 - F0) / 21; FmsEms = FssEss F_avg E_ms / (1 - F_avg E_ms);
//   specular = FssEss prefiltered + FmsEms e_over_pi;
//   diffuse = base (1 - metallic) (1 - FssEss - FmsEms) e_over_pi.
glm::dvec3 shade(const Material& material, const glm::dvec3& e_over_pi, const glm::dvec3& prefiltered,
                 const glm::dvec2& dfg, Lighting lighting);

// Part 6's materials on the page's buttons and the window's P key: linear base colours (the metals'
// are their measured reflectance at normal incidence), how metallic, and the roughness.
struct MaterialPreset {
    const char* name;
    glm::vec3 base_color;
    float metallic;
    float roughness;
};
inline constexpr MaterialPreset kMaterialPresets[] = {
    {"gold", {1.0f, 0.766f, 0.336f}, 1.0f, 0.3f},
    {"copper", {0.955f, 0.638f, 0.538f}, 1.0f, 0.35f},
    {"plastic", {0.8f, 0.1f, 0.1f}, 0.0f, 0.4f},
    {"chalk", {0.9f, 0.9f, 0.88f}, 0.0f, 1.0f},
};

// Part 6's material grid (--grid): kGridRows rows of kGridColumns balls, a dielectric above and a
// metal below, roughness 0, 0.25, ... 1 from the left, each the frame's own view (its camera, base
// colour and lighting) in a cell of its own. The cells tile the frame: cell (column c, row r from
// the top) spans x from c W / 5 to (c + 1) W / 5 and y from the top likewise, in whole pixels. A
// cell narrower than it is tall widens its vertical field of view so that the frame's fovy spans
// its width: each ball fits its cell.
constexpr int kGridColumns = 5, kGridRows = 2;
struct GridCell {
    int x = 0, y = 0;  // the cell's lower left corner, in pixels from the frame's lower left (GL's)
    Frame frame;       // its view: the frame at the cell's size, with its metallic and roughness, no grid
};
// Whether the frame is drawn as the grid (part 6 with --grid), and its cells, top row first.
inline bool drawn_as_grid(const Frame& frame) { return frame.grid && frame.part == Part::Lit; }
std::vector<GridCell> grid_cells(const Frame& frame);

// The white furnace (--furnace): an HDR cube map of constant radiance 1, `size` texels a side.
CubeMap furnace_cube_map(int size = 4);

}  // namespace envmap

// An independent CPU reference of part 6, image-based lighting (src/core/lighting.hpp), for the tests.
//
// It shares no formula's code with the core: only the plain inputs (CubeMap, Image) and reference.hpp's
// helpers (srgb_decode, half_to_double). Everything is double precision and worked out from the maths
// by a different route than the core takes:
//   - solid angles by Gauss-Legendre quadrature of dA / r^3 over each texel (the core: a closed form);
//   - the spherical harmonics from their textbook definitions with exact constants (the core: rounded);
//   - irradiance by brute force over every texel, without spherical harmonics;
//   - the DFG pair by a deterministic product quadrature in half-vector space with the hemisphere's
//     boundary solved exactly (the core: importance sampling with the Hammersley set);
//   - a brute-force Monte Carlo of the single-scattering lobe with cosine-weighted stratified samples of
//     l (no GGX importance sampling), to check the quadrature by a third route;
//   - the white furnace of the whole material from that quadrature.
#pragma once

#include <array>
#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/cubemap.hpp"

namespace envmap::reference {

// The direction (not unit length) through the face coordinates (sc, tc), -1..1, of GL face `face`:
// the GL spec's major-axis table (sc, tc, ma) run backwards, written out here on its own. Row t = 0 is
// the face image's first row, as CubeMap stores it.
glm::dvec3 cube_direction(int face, double sc, double tc);
// The unit direction through the centre of texel (i, j) of a face `size` texels a side.
glm::dvec3 texel_centre_direction(int face, int i, int j, int size);

// The solid angle of texel (i, j) of a face `size` texels a side, by quadrature: the face lies in the
// plane at distance 1 from the centre, where an element dA at (x, y) subtends
//     dw = dA cos / r^2 = dA / (1 + x^2 + y^2)^(3/2),
// integrated with `points` x `points` Gauss-Legendre nodes over each of the cells at most 1/8 wide
// that the texel is split into (one cell from 16 texels a side on). The integrand is analytic with
// its nearest poles ~1 off the real axis, 8 cell widths away, so 6 points are exact to rounding.
double texel_solid_angle_quadrature(int i, int j, int size, int points = 6);

// The 9 real spherical harmonics of order 2 from their standard definitions, with exact constants:
//   Y00 = 1 / (2 sqrt(pi));  Y1m = sqrt(3 / (4 pi)) (y, z, x) for m = -1, 0, 1;
//   Y2-2 = sqrt(15 / pi) / 2 xy,  Y2-1 = sqrt(15 / pi) / 2 yz,  Y20 = sqrt(5 / pi) / 4 (3z^2 - 1),
//   Y21 = sqrt(15 / pi) / 2 xz,   Y22 = sqrt(15 / pi) / 4 (x^2 - y^2),
// in lighting.hpp's order and sign convention (no Condon-Shortley phase), for a unit d.
std::array<double, 9> real_sh(const glm::dvec3& d);

// The radiance's SH9 coefficients L_lm = sum over all texels of L Y_lm(d) w, with d the direction
// through the texel's centre, w = texel_solid_angle_quadrature and L linear (8-bit faces decoded from
// sRGB, HDR faces as stored). The same discretisation as the core's, by other means, so the two agree
// to the rounding of the core's SH constants (~1e-6 relative).
std::array<glm::dvec3, 9> sh_project(const CubeMap& cube_map);

// The irradiance over pi at the unit normal n by brute force, with no spherical harmonics:
//     E(n) / pi = (1 / pi) sum of L(d) max(0, n.d) dw
// over `points` x `points` Gauss-Legendre nodes of every texel (d and dw at each node, L the texel's
// value: the environment as the piecewise-constant function the texels store).
glm::dvec3 irradiance_over_pi_exact(const CubeMap& cube_map, const glm::dvec3& n, int points = 2);

// The DFG pair (A, B) of the split sum at cos theta_v = n_dot_v (> 0), by deterministic quadrature:
//     F0 A + B = integral over the hemisphere of l of D(h) V(v, l) F(v.h) (n.l) dl,
// D = alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2), alpha = roughness^2, V the height-correlated Smith
// visibility 0.5 / (n.l sqrt(n.v^2 (1 - a2) + a2) + n.v sqrt(n.l^2 (1 - a2) + a2)), a2 = alpha^2, and
// F = F0 + (1 - F0)(1 - v.h)^5: A weighs by 1 - (1 - v.h)^5, B by (1 - v.h)^5.
// How: in half-vector space, dl = 4 (v.h) dh, in the variables x = ln(tan theta_h / alpha) and phi_h,
// where D sin(theta_h) d(theta_h) becomes dx / (4 pi cosh^2 x cos theta_h): smooth, and as wide for
// every roughness, so one grid follows the lobe from alpha = 1e-4 to 1. The edge n.l = 0 is
// solved exactly (tan 2 theta_h = -n.v / (sin theta_v cos phi_h)): below theta_0 (its value at
// phi = pi) the whole circle of phi counts; from theta_0 to theta_1 (at phi = 0) phi runs up to where
// n.l = 0, with a cosine map that smooths the square-root ends. Each piece is split along x into
// panels about 2 wide (the integrand is analytic within pi / 2 of the real axis), each with `points`
// Gauss-Legendre nodes, and `points` more along phi. Over the DFG table's texel centres, 16 points are
// within 2.3e-7 of 64 points, 24 within 2.5e-8, 32 within 4e-9; 8 points within 1.2e-5.
// Roughness 0 is the mirror: A = 1 - (1 - n.v)^5, B = (1 - n.v)^5.
glm::dvec2 dfg_quadrature(double n_dot_v, double roughness, int points = 16);

// Brute-force Monte Carlo of the same single-scattering integral, per channel of F0:
//     integral of f_ss(v, l) (n.l) dl, f_ss = D V F, for a constant environment L = 1,
// with `strata` x `strata` jittered samples of l cosine-weighted over the hemisphere (pdf n.l / pi:
// nothing about GGX), from a fixed seed. Its error grows as the lobe narrows: with 256 x 256 samples
// ~7e-4 at roughness 0.5 (n.v 0.3), ~1e-5 at roughness 1, but 4% low at roughness 0.25 and n.v 0.1.
// Roughness must be above 0. A third route to check dfg_quadrature by, where the lobe is wide.
glm::dvec3 single_scatter_monte_carlo(const glm::dvec3& f0, double n_dot_v, double roughness, int strata = 256,
                                      std::uint64_t seed = 1);

// The full material in the white furnace (L = 1 everywhere, so E / pi = 1 and the prefiltered
// radiance is 1), from dfg_quadrature's A and B:
//   F0 = mix(0.04, base, metallic); FssEss = F0 A + B; E_ms = 1 - (A + B); F_avg = F0 + (1 - F0) / 21;
//   FmsEms = FssEss F_avg E_ms / (1 - F_avg E_ms) (Fdez-Aguera 2019);
//   result = FssEss + FmsEms + base (1 - metallic) (1 - FssEss - FmsEms).
glm::dvec3 furnace_reference(const glm::dvec3& base_color, double metallic, double n_dot_v, double roughness);

}  // namespace envmap::reference

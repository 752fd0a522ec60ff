// Part 6, image-based lighting (core/lighting.hpp), against exact cases and against the independent
// reference of render/ibl_reference.hpp (its own solid angles, SH basis, brute-force irradiance, DFG
// quadrature and Monte Carlo).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core/lighting.hpp"
#include "render/ibl_reference.hpp"
#include "render/reference.hpp"

namespace envmap {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint16_t kHalfOne = 0x3c00;

// An HDR cube map of `size` texels a side with radiance L(d) at each texel centre's unit direction d,
// rounded to half floats as a decoded .hdr would be.
CubeMap hdr_cube_map(int size, const std::function<glm::dvec3(const glm::dvec3&)>& radiance) {
    CubeMap cube;
    for (int face = 0; face < kFaceCount; ++face) {
        Image& image = cube.faces[std::size_t(face)];
        image.width = image.height = size;
        image.half.resize(std::size_t(size) * std::size_t(size) * 4);
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const glm::dvec3 value = radiance(reference::texel_centre_direction(face, i, j, size));
                const std::size_t at = (std::size_t(j) * std::size_t(size) + std::size_t(i)) * 4;
                for (int c = 0; c < 3; ++c) image.half[at + std::size_t(c)] = reference::double_to_half(value[c]);
                image.half[at + 3] = kHalfOne;
            }
    }
    return cube;
}

// A deterministic, noisy byte per texel and channel (a 32-bit LCG over the texels).
CubeMap pattern_cube_map_8bit(int size) {
    CubeMap cube;
    std::uint32_t state = 12345u;
    for (Image& image : cube.faces) {
        image.width = image.height = size;
        image.rgba.resize(std::size_t(size) * std::size_t(size) * 4);
        for (std::size_t k = 0; k < image.rgba.size(); ++k) {
            state = state * 1664525u + 1013904223u;
            image.rgba[k] = (k % 4 == 3) ? std::uint8_t(255) : std::uint8_t(state >> 24);
        }
    }
    return cube;
}

// Normals to check at: the axes, and a few in between.
std::vector<glm::dvec3> test_normals() {
    std::vector<glm::dvec3> normals = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::dvec3& n : {glm::dvec3(1, 2, 3), glm::dvec3(-0.3, 0.8, -0.5), glm::dvec3(0.6, -0.7, 0.2)})
        normals.push_back(glm::normalize(n));
    return normals;
}

// 1000 directions spread evenly over the sphere (a Fibonacci lattice).
std::vector<glm::dvec3> sphere_directions(int count = 1000) {
    std::vector<glm::dvec3> directions;
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < count; ++k) {
        const double y = 1.0 - 2.0 * (k + 0.5) / count, r = std::sqrt(1.0 - y * y);
        directions.emplace_back(r * std::cos(golden * k), y, r * std::sin(golden * k));
    }
    return directions;
}

// The SH sum at n without evaluate_sh's clamp.
glm::dvec3 raw_sh_sum(const Sh9& coefficients, const glm::dvec3& n) {
    const std::array<double, kShCount> y = sh_basis(n);
    glm::dvec3 sum(0.0);
    for (int k = 0; k < kShCount; ++k) sum += coefficients[std::size_t(k)] * y[std::size_t(k)];
    return sum;
}

// The core's DFG table, built once for the suite (~35 ms).
const std::vector<glm::vec2>& table() {
    static const std::vector<glm::vec2> built = dfg_table();
    return built;
}

double max_abs(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// ---- Solid angles and the SH basis ----

TEST(Lighting, TexelSolidAnglesMatchTheQuadratureAndSumToTheSphere) {
    for (int size : {1, 2, 7, 16, 32, 64, 128}) {
        // The quadrature is exact to rounding (~1e-15). The closed form is a sum of four atan2 terms of
        // order 1 whose result is ~4 / size^2, so it keeps ~16 - log10(size^2) digits: measured 2e-14
        // relative at 16 texels a side, 8.6e-13 at 64, 3.4e-12 at 128.
        const double tolerance = 1e-14 + 4e-16 * size * size;
        double core_face = 0.0, reference_face = 0.0;
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const double core = texel_solid_angle(i, j, size);
                const double numeric = reference::texel_solid_angle_quadrature(i, j, size);
                ASSERT_NEAR(core, numeric, tolerance * numeric) << "size " << size << " texel " << i << ", " << j;
                core_face += core, reference_face += numeric;
            }
        EXPECT_NEAR(core_face, 4.0 * kPi / 6.0, 1e-12) << "size " << size;
        EXPECT_NEAR(reference_face, 4.0 * kPi / 6.0, 1e-12) << "size " << size;
        EXPECT_NEAR(6.0 * core_face, 4.0 * kPi, 1e-11) << "size " << size;
    }
}

TEST(Lighting, ReferenceTexelDirectionsLandInTheirOwnTexel) {
    // The test's environments are written through the reference's own face table; the render
    // reference's major-axis lookup (the GL spec's, written separately) must find each texel again.
    constexpr int kSize = 8;
    for (int face = 0; face < kFaceCount; ++face)
        for (int j = 0; j < kSize; ++j)
            for (int i = 0; i < kSize; ++i) {
                int found = -1;
                double s = 0.0, t = 0.0;
                reference::cube_face_coordinates(reference::texel_centre_direction(face, i, j, kSize), found, s, t);
                EXPECT_EQ(found, face);
                EXPECT_NEAR(s, (i + 0.5) / kSize, 1e-12) << "face " << face << " texel " << i << ", " << j;
                EXPECT_NEAR(t, (j + 0.5) / kSize, 1e-12) << "face " << face << " texel " << i << ", " << j;
            }
}

TEST(Lighting, ShBasisMatchesTheTextbookDefinitions) {
    // The core rounds the constants to 6 decimals (0.282095 for 0.2820948...): at most ~9e-7 off
    // (Y20 at the poles: 0.315392 for 0.3153916, times 2).
    for (const glm::dvec3& d : sphere_directions(200)) {
        const std::array<double, kShCount> core = sh_basis(d);
        const std::array<double, 9> exact = reference::real_sh(d);
        for (std::size_t k = 0; k < 9; ++k) ASSERT_NEAR(core[k], exact[k], 1e-6) << "Y index " << k;
    }
    EXPECT_EQ(sh_band(0), 0);
    for (int k = 1; k < 4; ++k) EXPECT_EQ(sh_band(k), 1);
    for (int k = 4; k < 9; ++k) EXPECT_EQ(sh_band(k), 2);
}

// ---- Irradiance of environments whose answer is known ----
//
// The environments are stored as half floats (relative rounding <= 2^-11 ~ 4.9e-4 per texel, so no
// weighted average of them is off by more) and sampled at texel centres, 64 a side, where projecting
// by texel centres is off by ~1e-5. 1e-3 of the largest radiance bounds both, whatever the rounding
// does; measured: the SH result within 1.4e-5 of the formula, the brute force within 1.5e-5, the two
// within 1.1e-5 of each other. The constant case, whose rounding is known exactly (the expected value
// is the stored half), is held to 1e-5 (the core's 6-decimal SH constants cost ~1.5e-6).

TEST(Lighting, ConstantRadianceGivesTheSameIrradianceOverPiEverywhere) {
    const CubeMap cube = hdr_cube_map(32, [](const glm::dvec3&) { return glm::dvec3(0.7, 0.25, 2.5); });
    const glm::dvec3 stored(reference::half_to_double(reference::double_to_half(0.7)),
                            reference::half_to_double(reference::double_to_half(0.25)),
                            reference::half_to_double(reference::double_to_half(2.5)));
    const Sh9 e = irradiance_over_pi(project_radiance(cube), ShWindow::None);
    for (const glm::dvec3& n : test_normals()) {
        EXPECT_LT(max_abs(evaluate_sh(e, n) - stored), 1e-5 * 2.5) << n.x << ", " << n.y << ", " << n.z;
        EXPECT_LT(max_abs(reference::irradiance_over_pi_exact(cube, n) - stored), 1e-5 * 2.5);
    }
    // The furnace's cube map is the constant 1.
    const Sh9 furnace = irradiance_over_pi(project_radiance(furnace_cube_map()), ShWindow::None);
    for (const glm::dvec3& n : test_normals()) EXPECT_LT(max_abs(evaluate_sh(furnace, n) - glm::dvec3(1.0)), 1e-5);
}

TEST(Lighting, LinearRadianceGivesAPlusTwoThirdsBTimesNy) {
    const double a = 0.5, b = 0.3;
    const CubeMap cube = hdr_cube_map(64, [&](const glm::dvec3& d) { return glm::dvec3(a + b * d.y); });
    const Sh9 e = irradiance_over_pi(project_radiance(cube), ShWindow::None);
    for (const glm::dvec3& n : test_normals()) {
        const double expected = a + 2.0 / 3.0 * b * n.y;
        const glm::dvec3 sh = evaluate_sh(e, n), exact = reference::irradiance_over_pi_exact(cube, n);
        EXPECT_NEAR(sh.x, expected, 1e-3 * (a + b)) << n.x << ", " << n.y << ", " << n.z;
        EXPECT_NEAR(exact.x, expected, 1e-3 * (a + b)) << n.x << ", " << n.y << ", " << n.z;
        EXPECT_NEAR(sh.x, exact.x, 1e-3 * (a + b)) << "SH against brute force";
    }
}

TEST(Lighting, QuadraticRadianceIsDampedToAQuarter) {
    const double c = 0.2;  // L = 1 + c (3 d_y^2 - 1) stays in 0.8..1.4
    const CubeMap cube =
        hdr_cube_map(64, [&](const glm::dvec3& d) { return glm::dvec3(1.0 + c * (3.0 * d.y * d.y - 1.0)); });
    const Sh9 e = irradiance_over_pi(project_radiance(cube), ShWindow::None);
    for (const glm::dvec3& n : test_normals()) {
        const double expected = 1.0 + c * (3.0 * n.y * n.y - 1.0) / 4.0;
        const glm::dvec3 sh = evaluate_sh(e, n), exact = reference::irradiance_over_pi_exact(cube, n);
        EXPECT_NEAR(sh.x, expected, 1e-3 * 1.4) << n.x << ", " << n.y << ", " << n.z;
        EXPECT_NEAR(exact.x, expected, 1e-3 * 1.4) << n.x << ", " << n.y << ", " << n.z;
        EXPECT_NEAR(sh.x, exact.x, 1e-3 * 1.4) << "SH against brute force";
    }
}

// ---- The projection against the reference's ----

TEST(Lighting, ProjectionMatchesTheReferenceOnNoisy8BitAndHdrMaps) {
    const CubeMap noisy_8bit = pattern_cube_map_8bit(16);
    const CubeMap noisy_hdr = hdr_cube_map(24, [](const glm::dvec3& d) {
        // Smooth variation plus a deterministic rattle: every band is populated.
        const double rattle = std::sin(37.0 * d.x + 11.0 * d.y * d.z) * std::cos(23.0 * d.z);
        return glm::dvec3(1.0 + 0.8 * rattle + d.x, 2.0 + d.y * d.z, 0.3 + 0.2 * d.z * d.z);
    });
    for (const CubeMap* cube : {&noisy_8bit, &noisy_hdr}) {
        const Sh9 core = project_radiance(*cube);
        const std::array<glm::dvec3, 9> ours = reference::sh_project(*cube);
        // The DC term sets the scale. The solid angles agree to ~1e-13, so what is left is the core's
        // 6-decimal constant for Y00 (7.4e-7 relative), which is what both maps measure. Bound: 2e-6.
        const double scale = max_abs(ours[0]);
        double worst = 0.0;
        for (std::size_t k = 0; k < 9; ++k) worst = std::max(worst, max_abs(core[k] - ours[k]));
        EXPECT_LT(worst, 2e-6 * scale) << (cube->faces[0].hdr() ? "HDR" : "8-bit");
        std::cout << (cube->faces[0].hdr() ? "HDR" : "8-bit") << " SH9: largest difference " << worst
                  << " (relative to L00 " << worst / scale << ")\n";
    }
}

// ---- Windowing and ringing ----

TEST(Lighting, HanningWindowScalesTheBandsByOneThreeQuartersAndAQuarter) {
    const CubeMap cube = hdr_cube_map(16, [](const glm::dvec3& d) {
        return glm::dvec3(1.0 + 0.5 * d.x + 0.3 * d.y * d.z, 0.5 + 0.2 * (d.x * d.x - d.y * d.y), 1.0 + 0.4 * d.z);
    });
    const Sh9 radiance = project_radiance(cube);
    const Sh9 plain = irradiance_over_pi(radiance, ShWindow::None);
    const Sh9 windowed = irradiance_over_pi(radiance, ShWindow::Hanning);
    const double weight[3] = {1.0, 0.75, 0.25};
    const double band[3] = {1.0, 2.0 / 3.0, 0.25};  // A_l / pi
    for (std::size_t k = 0; k < 9; ++k) {
        const int l = sh_band(int(k));
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(windowed[k][c], weight[l] * plain[k][c], 1e-15) << "coefficient " << k;
            EXPECT_NEAR(plain[k][c], band[l] * radiance[k][c], 1e-15) << "coefficient " << k;
        }
    }
    EXPECT_STREQ(sh_window_name(ShWindow::None), "none");
    EXPECT_STREQ(sh_window_name(ShWindow::Hanning), "hanning");
}

TEST(Lighting, BrightSunRingsBelowZeroWhichIsClampedAndHanningRemovesTheRing) {
    // A dim sky of 0.1 and a sun of 1e4 on the 2 x 2 texels at the centre of +Y (~0.016 sr).
    constexpr int kSize = 32;
    CubeMap cube = hdr_cube_map(kSize, [](const glm::dvec3&) { return glm::dvec3(0.1); });
    for (int j = kSize / 2 - 1; j <= kSize / 2; ++j)
        for (int i = kSize / 2 - 1; i <= kSize / 2; ++i)
            for (int c = 0; c < 3; ++c)
                cube.faces[2].half[(std::size_t(j) * kSize + std::size_t(i)) * 4 + std::size_t(c)] =
                    reference::double_to_half(1e4);
    const Sh9 radiance = project_radiance(cube);
    const Sh9 plain = irradiance_over_pi(radiance, ShWindow::None);
    const Sh9 windowed = irradiance_over_pi(radiance, ShWindow::Hanning);

    struct Lowest {
        double value = 1e300;
        glm::dvec3 at{0.0};
        double negative_fraction = 0.0;
    };
    const std::vector<glm::dvec3> directions = sphere_directions();
    const auto lowest = [&](const Sh9& e) {
        Lowest result;
        for (const glm::dvec3& d : directions) {
            const double value = raw_sh_sum(e, d).x;
            if (value < 0.0) result.negative_fraction += 1.0 / double(directions.size());
            if (value < result.value) result.value = value, result.at = d;
        }
        return result;
    };
    const Lowest none = lowest(plain), hanning = lowest(windowed);
    std::cout << "sun: lowest raw E/pi " << none.value << " (none), " << hanning.value << " (hanning); "
              << "negative over " << 100.0 * none.negative_fraction << "% and " << 100.0 * hanning.negative_fraction
              << "% of the sphere\n";
    ASSERT_LT(none.value, 0.0) << "the truncated series should ring below 0 under a bright sun";
    const glm::dvec3 clamped = evaluate_sh(plain, none.at);
    EXPECT_GE(clamped.x, 0.0);
    EXPECT_EQ(clamped, glm::dvec3(0.0)) << "all three channels are negative there, so all clamp to 0";
    EXPECT_GE(evaluate_sh(windowed, hanning.at).x, 0.0);

    // The ring itself. For a point sun the plain series is, in units of its DC term,
    // 1 + 2c + 5/8 (3c^2 - 1) with c the cosine to the sun: it falls to -0.158 at c = -8/15 and rises
    // again to +1/4 at the antipode (a ring). Hanning's, 1 + 3/2 c + 5/32 (3c^2 - 1), falls
    // monotonically and is negative on a smaller cap (c < -0.73), but reaches -3/16 there: its
    // lowest value is NOT less negative (measured here: -2.21 against -1.84). So Hanning is checked
    // for what it does do: no ring, and less of the sphere below 0.
    std::vector<double> profile_none, profile_hanning;
    for (int k = 0; k <= 180; ++k) {
        const double angle = kPi * k / 180.0;
        const glm::dvec3 d(std::sin(angle), std::cos(angle), 0.0);
        profile_none.push_back(raw_sh_sum(plain, d).x);
        profile_hanning.push_back(raw_sh_sum(windowed, d).x);
    }
    EXPECT_GT(profile_none.back(), *std::min_element(profile_none.begin(), profile_none.end()) + 1.0)
        << "the unwindowed series rises again behind its minimum";
    for (std::size_t k = 1; k < profile_hanning.size(); ++k)
        EXPECT_LE(profile_hanning[k], profile_hanning[k - 1] + 1e-9) << "Hanning rings at " << k << " degrees";
    EXPECT_LT(hanning.negative_fraction, none.negative_fraction);
}

// ---- The DFG table ----

TEST(Lighting, DfgQuadratureConvergesAndAgreesWithBruteForceMonteCarlo) {
    for (double n_dot_v : {0.02, 0.1, 0.5, 0.9, 1.0})
        for (double roughness : {0.02, 0.1, 0.3, 0.6, 1.0}) {
            const glm::dvec2 coarse = reference::dfg_quadrature(n_dot_v, roughness, 16);
            const glm::dvec2 fine = reference::dfg_quadrature(n_dot_v, roughness, 32);
            EXPECT_NEAR(coarse.x, fine.x, 1e-6) << "n.v " << n_dot_v << " roughness " << roughness;
            EXPECT_NEAR(coarse.y, fine.y, 1e-6) << "n.v " << n_dot_v << " roughness " << roughness;
            EXPECT_LE(fine.x + fine.y, 1.0 + 1e-9) << "single scattering cannot gain energy";
        }
    // A third route, cosine-weighted stratified samples of l (256 x 256): only for lobes wide enough
    // for it (at roughness 0.25 and n.v 0.1 it is still 4% low). Channels: F0 = 0 (B), 1 (A + B), 0.5.
    // Measured: at most 6.8e-4 (n.v 0.3, roughness 0.5), 1.2e-5 at roughness 1.
    for (double n_dot_v : {0.3, 0.6, 0.9})
        for (double roughness : {0.5, 0.75, 1.0}) {
            const glm::dvec2 q = reference::dfg_quadrature(n_dot_v, roughness);
            const glm::dvec3 mc = reference::single_scatter_monte_carlo(glm::dvec3(0.0, 1.0, 0.5), n_dot_v, roughness);
            const glm::dvec3 expected(q.y, q.x + q.y, 0.5 * q.x + q.y);
            EXPECT_LT(max_abs(mc - expected), 2e-3) << "n.v " << n_dot_v << " roughness " << roughness;
        }
    // Roughness 0: the mirror.
    const glm::dvec2 mirror = reference::dfg_quadrature(0.4, 0.0);
    EXPECT_NEAR(mirror.y, std::pow(0.6, 5.0), 1e-15);
    EXPECT_NEAR(mirror.x + mirror.y, 1.0, 1e-15);
}

TEST(Lighting, DfgTableMatchesTheQuadratureAbove50Db) {
    ASSERT_EQ(table().size(), std::size_t(kDfgSize) * kDfgSize);
    double squared = 0.0, worst = 0.0;
    for (int j = 0; j < kDfgSize; ++j)
        for (int i = 0; i < kDfgSize; ++i) {
            const glm::dvec2 exact = reference::dfg_quadrature(dfg_table_n_dot_v(i), dfg_table_roughness(j));
            const glm::dvec2 difference = glm::dvec2(table()[std::size_t(j) * kDfgSize + std::size_t(i)]) - exact;
            squared += glm::dot(difference, difference);
            worst = std::max({worst, std::abs(difference.x), std::abs(difference.y)});
        }
    const double mse = squared / (2.0 * kDfgSize * kDfgSize);
    const double psnr = 10.0 * std::log10(1.0 / mse);
    RecordProperty("dfg_psnr_db", std::to_string(psnr));
    std::cout << "DFG table against the quadrature: PSNR " << psnr << " dB, largest difference " << worst << "\n";
    EXPECT_GE(psnr, 50.0);
}

TEST(Lighting, DfgLookupIsTheTableAtCentresAndBilinearBetween) {
    const std::vector<glm::vec2>& t = table();
    const auto at = [&](int i, int j) { return glm::dvec2(t[std::size_t(j) * kDfgSize + std::size_t(i)]); };
    for (int j = 0; j < kDfgSize; ++j)
        for (int i = 0; i < kDfgSize; ++i) {
            const glm::dvec2 looked_up = dfg_lookup(t, double(i) / (kDfgSize - 1), double(j) / (kDfgSize - 1));
            ASSERT_EQ(looked_up, at(i, j)) << "texel " << i << ", " << j;
        }
    // Between centres: the four neighbours mixed by the fractions, n.v across and roughness up.
    for (const auto& [i, j, fx, fy] : {std::tuple{3, 7, 0.25, 0.6}, std::tuple{0, 0, 0.5, 0.5},
                                       std::tuple{30, 12, 0.9, 0.1}, std::tuple{17, 30, 0.33, 0.77}}) {
        const glm::dvec2 expected = (1 - fy) * ((1 - fx) * at(i, j) + fx * at(i + 1, j)) +
                                    fy * ((1 - fx) * at(i, j + 1) + fx * at(i + 1, j + 1));
        const glm::dvec2 looked_up = dfg_lookup(t, (i + fx) / (kDfgSize - 1), (j + fy) / (kDfgSize - 1));
        EXPECT_NEAR(looked_up.x, expected.x, 1e-12) << i << ", " << j;
        EXPECT_NEAR(looked_up.y, expected.y, 1e-12) << i << ", " << j;
    }
    // The ends of the range are the first and last texels: nothing is clamped inside 0..1.
    EXPECT_EQ(dfg_lookup(t, 0.0, 0.0), at(0, 0));
    EXPECT_EQ(dfg_lookup(t, 1.0, 1.0), at(kDfgSize - 1, kDfgSize - 1));
    EXPECT_EQ(dfg_lookup(t, 0.0, 1.0), at(0, kDfgSize - 1));
    EXPECT_EQ(dfg_lookup(t, -0.5, 2.0), at(0, kDfgSize - 1)) << "outside 0..1: the ends";
}

// ---- The material ----

TEST(Lighting, WhiteFurnaceGivesOneForWhiteMetalAndWhiteDielectric) {
    for (double metallic : {1.0, 0.0})
        for (double roughness : {0.0, 0.25, 0.5, 0.75, 1.0})
            for (double n_dot_v : {0.05, 0.2, 0.5, 0.8, 1.0}) {
                const glm::dvec2 dfg = dfg_lookup(table(), n_dot_v, roughness);
                const glm::dvec3 out = shade(Material{glm::dvec3(1.0), metallic}, glm::dvec3(1.0), glm::dvec3(1.0), dfg,
                                             Lighting::Both);
                EXPECT_LT(max_abs(out - glm::dvec3(1.0)), 1e-6)
                    << "metallic " << metallic << " roughness " << roughness << " n.v " << n_dot_v;
            }
}

TEST(Lighting, HalfGreyMetalInTheFurnaceMatchesTheReference) {
    // shade() with the reference's own (A, B) gives furnace_reference to rounding: the formulas agree.
    // What differs with the table: its Monte Carlo noise (1024 Hammersley samples a texel) and its
    // bilinear reading between texels (whose first and last lie on 0 and 1). Measured, for this
    // metal: at most 2.4e-3 inside (roughness 0..0.95, n.v 0.1..0.9; at roughness 0.5, n.v 0.1),
    // of which bilinear filtering alone (a table made from the quadrature) accounts for 3.3e-4: the
    // rest is the table's noise, largest at low n.v; 1.4e-3 at roughness or n.v 1 (before the table
    // spanned its range edge to edge, clamping there cost 1.1e-2). Bound: 3e-3.
    const Material metal{glm::dvec3(0.5), 1.0};
    double worst_inside = 0.0, worst_edge = 0.0;
    for (double roughness : {0.0, 0.1, 0.25, 0.5, 0.75, 0.95, 1.0})
        for (double n_dot_v : {0.1, 0.2, 0.35, 0.5, 0.7, 0.9, 1.0}) {
            const glm::dvec2 dfg = dfg_lookup(table(), n_dot_v, roughness);
            const glm::dvec3 core = shade(metal, glm::dvec3(1.0), glm::dvec3(1.0), dfg, Lighting::Both);
            const glm::dvec3 expected =
                reference::furnace_reference(metal.base_color, metal.metallic, n_dot_v, roughness);
            const glm::dvec3 exact_dfg = shade(metal, glm::dvec3(1.0), glm::dvec3(1.0),
                                               reference::dfg_quadrature(n_dot_v, roughness), Lighting::Both);
            EXPECT_LT(max_abs(exact_dfg - expected), 1e-14) << "roughness " << roughness << " n.v " << n_dot_v;
            EXPECT_LT(expected.x, 1.0) << "a grey metal absorbs";
            const double difference = max_abs(core - expected);
            const bool edge = roughness == 1.0 || n_dot_v == 1.0;
            if (edge) worst_edge = std::max(worst_edge, difference);
            else worst_inside = std::max(worst_inside, difference);
            EXPECT_LT(difference, 3e-3) << "roughness " << roughness << " n.v " << n_dot_v;
        }
    std::cout << "grey metal in the furnace, largest difference from the reference: " << worst_inside
              << " inside, " << worst_edge << " at roughness or n.v 1\n";
    RecordProperty("grey_metal_furnace_max_difference", std::to_string(worst_inside));
    RecordProperty("grey_metal_furnace_max_difference_at_edge", std::to_string(worst_edge));
}

TEST(Lighting, DiffuseSpecularAndDfgModesReturnTheirOwnTerms) {
    const Material material{glm::dvec3(0.8, 0.4, 0.2), 0.3};
    const glm::dvec3 e_over_pi(0.6, 0.9, 1.3), prefiltered(2.0, 0.5, 0.25);
    const glm::dvec2 dfg(0.7, 0.1);
    const glm::dvec3 diffuse = shade(material, e_over_pi, prefiltered, dfg, Lighting::Diffuse);
    EXPECT_EQ(diffuse, material.base_color * (1.0 - material.metallic) * e_over_pi);

    // The specular lobe and its multiple-scattering companion, worked out here.
    const glm::dvec3 f0 = 0.04 * (1.0 - material.metallic) + material.base_color * material.metallic;
    const glm::dvec3 single = f0 * dfg.x + dfg.y;
    const double lost = 1.0 - (dfg.x + dfg.y);
    const glm::dvec3 average = f0 + (1.0 - f0) / 21.0;
    const glm::dvec3 multiple = single * average * lost / (1.0 - average * lost);
    const glm::dvec3 specular = shade(material, e_over_pi, prefiltered, dfg, Lighting::Specular);
    EXPECT_LT(max_abs(specular - (single * prefiltered + multiple * e_over_pi)), 1e-14);

    const glm::dvec3 both = shade(material, e_over_pi, prefiltered, dfg, Lighting::Both);
    const glm::dvec3 weighted_diffuse = diffuse * (1.0 - single - multiple);  // less what the lobe took
    EXPECT_LT(max_abs(both - (specular + weighted_diffuse)), 1e-14);

    EXPECT_EQ(shade(material, e_over_pi, prefiltered, dfg, Lighting::Dfg), glm::dvec3(0.7, 0.1, 0.0));
    EXPECT_STREQ(lighting_name(Lighting::Both), "both");
    EXPECT_STREQ(lighting_name(Lighting::Diffuse), "diffuse");
    EXPECT_STREQ(lighting_name(Lighting::Specular), "specular");
    EXPECT_STREQ(lighting_name(Lighting::Dfg), "dfg");
}

// --grid: the cells tile the frame, each pixel once, a dielectric on top and a metal below, roughness
// 0 to 1 from the left, and nothing else of the frame changed.
TEST(MaterialGrid, CellsTileTheFrameWithTheirMaterials) {
    for (const auto& [width, height] : {std::pair{250, 120}, std::pair{7, 3}, std::pair{513, 512}}) {
        Frame frame;
        frame.part = Part::Lit;
        frame.grid = true;
        frame.width = width, frame.height = height;
        frame.base_color = glm::vec3(0.2f, 0.4f, 0.6f);
        ASSERT_TRUE(drawn_as_grid(frame));
        std::vector<int> covered(std::size_t(width) * height, 0);
        const std::vector<GridCell> cells = grid_cells(frame);
        ASSERT_EQ(cells.size(), std::size_t(kGridColumns * kGridRows));
        for (std::size_t k = 0; k < cells.size(); ++k) {
            const GridCell& cell = cells[k];
            const int row = int(k) / kGridColumns, column = int(k) % kGridColumns;
            EXPECT_EQ(cell.frame.metallic, row == 0 ? 0.0f : 1.0f) << k;
            EXPECT_FLOAT_EQ(cell.frame.roughness, column * 0.25f) << k;
            EXPECT_FALSE(cell.frame.grid);
            EXPECT_EQ(cell.frame.base_color, frame.base_color);
            EXPECT_EQ(cell.frame.part, Part::Lit);
            if (row == 0) {
                EXPECT_EQ(cell.y + cell.frame.height, height) << "the dielectrics are the top row";
            }
            for (int y = cell.y; y < cell.y + cell.frame.height; ++y)
                for (int x = cell.x; x < cell.x + cell.frame.width; ++x) ++covered[std::size_t(y) * width + x];
        }
        EXPECT_TRUE(std::all_of(covered.begin(), covered.end(), [](int n) { return n == 1; })) << width << "x" << height;
    }
    Frame mirror;
    mirror.part = Part::Mirror;
    mirror.grid = true;
    EXPECT_FALSE(drawn_as_grid(mirror)) << "the grid is part 6's";
}

}  // namespace
}  // namespace envmap

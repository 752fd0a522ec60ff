// Part 6, the environment as light, drawn by the GL renderer on OSMesa, against what must come out
// exactly and against the CPU reference (tests/render/reference.cpp, ibl_reference.cpp):
// - the white furnace: a white metal and a white dielectric show 255 (+-3) at every roughness;
// - a grey metal in the furnace: the DFG table against the reference's quadrature, per pixel;
// - the exact cases of the diffuse term (--lighting diffuse, no window): a constant environment L
//   gives L base, one linear in the direction a + b d_y gives (a + 2/3 b n_y) base, and a quadratic
//   term c (3 d_y^2 - 1) gives c (3 n_y^2 - 1) / 4, each against its formula at every pixel;
// - the DFG view against the reference's quadrature.
// The generic suites (render_test, tone_view_test) hold part 6 at roughness 0 to the reference in
// every layout, tone map, HDR and debug view.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include <gtest/gtest.h>

#include "core/lighting.hpp"
#include "core/rays.hpp"
#include "render/gl_fixture.hpp"
#include "render/ibl_reference.hpp"
#include "render/reference.hpp"
#include "support/test_support.hpp"

namespace envmap {
namespace {

using test::gl;
using test::keep;
using test::make_frame;

constexpr double kMinPsnr = 40.0;

// An HDR cube map of `size` texels a side whose radiance at direction d is radiance(d), per channel
// the same (grey), sampled at each texel's centre.
CubeMap radiance_cube(int size, const std::function<double(const glm::dvec3&)>& radiance) {
    CubeMap cube;
    for (int face = 0; face < kFaceCount; ++face) {
        Image& image = cube.faces[face];
        image.width = image.height = size;
        image.half.resize(std::size_t(size) * size * 4);
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const auto [x, y, z] = face_direction(face, (i + 0.5) / size, (j + 0.5) / size);
                const double value = radiance(glm::normalize(glm::dvec3(x, y, z)));
                std::uint16_t* texel = &image.half[4 * (std::size_t(j) * size + i)];
                texel[0] = texel[1] = texel[2] = reference::double_to_half(value);
                texel[3] = reference::double_to_half(1.0);
            }
    }
    return cube;
}

Frame lit_frame(int size = 128) {
    Frame frame = make_frame(Part::Lit, {1.2f, 0.8f, 2.5f}, {0.0f, 1.0f, 0.0f}, 40.0f, 7, size);
    frame.tonemap = Tonemap::Clamp;  // linear values shown as sRGB(min(x, 1)), exposure 0
    return frame;
}

// For every pixel whose ray, and whose four corners' rays, hit the unit sphere: the unit normal there.
template <class Visit>
void for_each_sphere_pixel(const Frame& frame, Visit&& visit) {
    const EyeRays rays(frame);
    const auto hit = [&](double px, double py, glm::dvec3* normal) {
        const glm::dvec3 d = glm::normalize(rays.direction(px, py));
        const double b = glm::dot(rays.eye, d), c = glm::dot(rays.eye, rays.eye) - 1.0, disc = b * b - c;
        if (disc <= 0.0) return false;
        if (normal) *normal = rays.eye + (-b - std::sqrt(disc)) * d;
        return true;
    };
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            glm::dvec3 n;
            bool inside = hit(x + 0.5, y + 0.5, &n);
            for (int corner = 0; corner < 4 && inside; ++corner) inside = hit(x + (corner & 1), y + (corner >> 1), nullptr);
            if (inside) visit(x, y, n);
        }
}

TEST(LitBall, WhiteMetalAndWhiteDielectricVanishInTheWhiteFurnace) {
    REQUIRE_GL();
    Renderer& renderer = *gl->renderer();
    renderer.set_cube_map(furnace_cube_map());
    for (float metallic : {1.0f, 0.0f})
        for (float roughness : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
            Frame frame = lit_frame(96);
            frame.base_color = glm::vec3(1.0f);
            frame.metallic = metallic;
            frame.roughness = roughness;
            const Image image = gl->draw(frame);
            int lowest = 255, highest = 0;
            for_each_sphere_pixel(frame, [&](int x, int y, const glm::dvec3&) {
                for (int c = 0; c < 3; ++c) {
                    const int value = image.rgba[4 * (std::size_t(y) * frame.width + x) + c];
                    lowest = std::min(lowest, value), highest = std::max(highest, value);
                }
            });
            std::printf("[ furnace  ] metallic %.0f roughness %.2f: the ball's pixels %d..%d\n", metallic, roughness,
                        lowest, highest);
            EXPECT_GE(lowest, 252) << "metallic " << metallic << " roughness " << roughness << "; kept at "
                                   << keep("furnace", image);
        }
}

// The material grid (--grid): each cell is its own view, drawn alone at the cell's size, in its
// place; the glossy cells too (the renderer's own single frames: the reference models part 6's
// glossy light only in the furnace), and the mirror-smooth dielectric against the reference.
TEST(LitBall, TheGridIsEachCellsOwnViewInItsPlace) {
    REQUIRE_GL();
    const CubeMap cube = test::random_cube_map(16, 11);
    gl->renderer()->set_cube_map(cube);
    Frame frame = lit_frame();
    frame.width = 253, frame.height = 121;  // cells of unequal sizes
    frame.grid = true;
    const Image grid = gl->draw(frame);
    const std::vector<GridCell> cells = grid_cells(frame);
    ASSERT_EQ(cells.size(), std::size_t(kGridColumns * kGridRows));
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const GridCell& cell = cells[k];
        const Image alone = gl->draw(cell.frame);
        Image crop;
        crop.width = cell.frame.width, crop.height = cell.frame.height;
        const int top = frame.height - cell.y - cell.frame.height;  // images are top row first
        for (int y = 0; y < crop.height; ++y)
            for (int x = 0; x < crop.width * 4; ++x)
                crop.rgba.push_back(grid.rgba[4 * (std::size_t(top + y) * frame.width + cell.x) + x]);
        const double db = test::psnr(crop, alone);
        std::printf("[ grid     ] cell %zu (metallic %.0f, roughness %.2f) against its own view: %.2f dB\n", k,
                    double(cell.frame.metallic), double(cell.frame.roughness), db);
        EXPECT_GE(db, 60.0) << "cell " << k << "; kept at " << keep("grid", grid) << " and " << keep("grid-cell", alone);
        if (k == 0) {
            const reference::Picture expected = reference::render(cell.frame, cube, solid_image(4, 4, 128, 128, 255));
            const double vs_reference = test::psnr(crop, expected.nearest_allowed(crop), expected.mask);
            std::printf("[ grid     ] cell 0 against the reference: %.2f dB\n", vs_reference);
            EXPECT_GE(vs_reference, kMinPsnr);
        }
    }
}

// The split sum against brute force, in an environment that is not constant: a white metal's
// specular term (--lighting specular), whose single scattering the reference integrates at every
// pixel by importance sampling the GGX lobe (4096 points, the cube map looked up bilinearly at each),
// plus the same energy term (for F0 = 1, E_ms E / pi with the order-2 E the renderer has). The
// split sum takes the lobe as seen along n (n = v = r) and the DFG table apart from the light: it
// errs most where the lobe stretches, at grazing angles and large roughness. Measured (llvmpipe):
// 48.8, 36.1, 31.7 and 32.6 dB at roughness 0.25, 0.5, 0.75 and 1, the mean error where n.v < 0.3
// about twice that elsewhere (10.4 against 5.4 of 255 at roughness 0.75); held at 28 dB.
TEST(LitBall, TheSplitSumAgainstBruteForcePerRoughness) {
    REQUIRE_GL();
    const glm::dvec3 sun = glm::normalize(glm::dvec3(1.0, 1.0, 0.5));
    const CubeMap sky = radiance_cube(32, [&](const glm::dvec3& d) {
        return 0.3 + 0.7 * std::max(0.0, d.y) + 3.0 * std::pow(std::max(0.0, glm::dot(d, sun)), 16.0);
    });
    gl->renderer()->set_cube_map(sky);
    const std::array<glm::dvec3, 9> radiance = reference::sh_project(sky);
    const auto e_over_pi = [&](const glm::dvec3& n) {
        constexpr double kBand[9] = {1.0, 2.0 / 3, 2.0 / 3, 2.0 / 3, 0.25, 0.25, 0.25, 0.25, 0.25};
        const std::array<double, 9> y = reference::real_sh(n);
        glm::dvec3 sum(0.0);
        for (int k = 0; k < 9; ++k) sum += radiance[k] * (kBand[k] * y[k]);
        return glm::max(sum, glm::dvec3(0.0));
    };
    for (const double roughness : {0.25, 0.5, 0.75, 1.0}) {
        Frame frame = lit_frame(64);
        frame.lighting = Lighting::Specular;
        frame.base_color = glm::vec3(1.0f);
        frame.metallic = 1.0f;
        frame.roughness = float(roughness);
        frame.exposure = -2.0f;  // the sun's lobe stays below 1
        const Image actual = gl->draw(frame);
        Image expected = actual;
        std::vector<std::uint8_t> mask(std::size_t(frame.width) * frame.height, 0);
        double grazing_error = 0.0, facing_error = 0.0;
        int grazing = 0, facing = 0;
        const double alpha = roughness * roughness, a2 = alpha * alpha;
        const EyeRays rays(frame);
        for_each_sphere_pixel(frame, [&](int x, int y, const glm::dvec3& n) {
            const glm::dvec3 v = glm::normalize(rays.eye - n);
            const double n_dot_v = std::max(glm::dot(n, v), 1e-4);
            // A frame around n: t, b, n.
            const glm::dvec3 t = glm::normalize(glm::cross(std::abs(n.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0), n));
            const glm::dvec3 b = glm::cross(n, t);
            glm::dvec3 single(0.0);
            constexpr int kSide = 64;
            for (int i = 0; i < kSide; ++i)
                for (int j = 0; j < kSide; ++j) {
                    const double u1 = (i + 0.5) / kSide, u2 = (j + 0.5) / kSide;
                    const double cos_h = std::sqrt((1.0 - u1) / (1.0 + (a2 - 1.0) * u1));
                    const double sin_h = std::sqrt(std::max(0.0, 1.0 - cos_h * cos_h)), phi = 2.0 * 3.14159265358979323846 * u2;
                    const glm::dvec3 h = t * (sin_h * std::cos(phi)) + b * (sin_h * std::sin(phi)) + n * cos_h;
                    const double v_dot_h = glm::dot(v, h);
                    const glm::dvec3 l = 2.0 * v_dot_h * h - v;
                    const double n_dot_l = glm::dot(n, l);
                    if (n_dot_l <= 0.0 || v_dot_h <= 0.0) continue;
                    // L V F 4 (v.h) (n.l) / (n.h), F = 1 (F0 = 1): the GGX-sampled estimator of L D V F (n.l).
                    const double visibility = 0.5 / (n_dot_l * std::sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2) +
                                                     n_dot_v * std::sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2));
                    single += reference::sample_cube(sky, l).colour * (visibility * 4.0 * v_dot_h * n_dot_l / cos_h);
                }
            single /= double(kSide * kSide);
            const glm::dvec2 dfg = reference::dfg_quadrature(n_dot_v, roughness);
            const glm::dvec3 value = single + (1.0 - dfg.x - dfg.y) * e_over_pi(n);  // FmsEms E / pi for F0 = 1
            const std::size_t at = std::size_t(y) * frame.width + x;
            double error = 0.0;
            for (int c = 0; c < 3; ++c) {
                expected.rgba[4 * at + c] = std::uint8_t(std::lround(255.0 * reference::displayed(value[c], -2.0, Tonemap::Clamp)));
                error += std::abs(double(expected.rgba[4 * at + c]) - actual.rgba[4 * at + c]) / 3.0;
            }
            mask[at] = 1;
            (n_dot_v < 0.3 ? grazing_error : facing_error) += error;
            ++(n_dot_v < 0.3 ? grazing : facing);
        });
        const double db = test::psnr(actual, expected, mask);
        std::printf("[ split sum] roughness %.2f: %.2f dB against brute force; mean error %.2f/255 where n.v < 0.3, "
                    "%.2f/255 elsewhere\n",
                    roughness, db, grazing_error / std::max(grazing, 1), facing_error / std::max(facing, 1));
        EXPECT_GE(db, 28.0) << "roughness " << roughness << "; kept at " << keep("split-sum-actual", actual) << " and "
                            << keep("split-sum-brute-force", expected);
        if (roughness >= 0.5) {
            EXPECT_GT(grazing_error / std::max(grazing, 1), facing_error / std::max(facing, 1))
                << "the split sum errs most at grazing angles";
        }
    }
}

// The grey metal: the table (32 x 32, bilinear) against the quadrature, through the whole renderer.
// In a constant environment the reference's picture is exact at any roughness (the prefiltered
// radiance is 1 whatever the lobe).
TEST(LitBall, GreyMetalInTheFurnaceMatchesTheReferenceAtEveryRoughness) {
    REQUIRE_GL();
    const CubeMap furnace = furnace_cube_map();
    gl->renderer()->set_cube_map(furnace);
    const Image flat = solid_image(4, 4, 128, 128, 255);
    for (float roughness : {0.0f, 0.25f, 0.5f, 1.0f}) {
        Frame frame = lit_frame();
        frame.base_color = glm::vec3(0.5f);
        frame.metallic = 1.0f;
        frame.roughness = roughness;
        const Image actual = gl->draw(frame);
        const reference::Picture expected = reference::render(frame, furnace, flat);
        const double db = test::psnr(actual, expected.image, expected.mask);
        std::printf("[ psnr     ] grey metal in the furnace, roughness %.2f: %.2f dB\n", roughness, db);
        EXPECT_GE(db, kMinPsnr) << "roughness " << roughness << "; kept at " << keep("furnace-grey-actual", actual)
                                << " and " << keep("furnace-grey-expected", expected.image);
    }
}

// The exact cases: E / pi of an environment of order 2 or less is exact in spherical harmonics.
TEST(LitBall, DiffuseOfLowOrderEnvironmentsIsTheirExactIrradiance) {
    REQUIRE_GL();
    const glm::dvec3 base(0.9, 0.6, 0.3);
    const struct {
        const char* name;
        std::function<double(const glm::dvec3&)> radiance, irradiance_over_pi;
    } cases[] = {
        {"constant", [](const glm::dvec3&) { return 0.7; }, [](const glm::dvec3&) { return 0.7; }},
        {"linear", [](const glm::dvec3& d) { return 0.5 + 0.4 * d.y; },
         [](const glm::dvec3& n) { return 0.5 + 2.0 / 3.0 * 0.4 * n.y; }},
        {"quadratic", [](const glm::dvec3& d) { return 0.6 + 0.3 * (3.0 * d.y * d.y - 1.0); },
         [](const glm::dvec3& n) { return 0.6 + 0.3 * (3.0 * n.y * n.y - 1.0) / 4.0; }},
    };
    for (const auto& c : cases) {
        gl->renderer()->set_cube_map(radiance_cube(32, c.radiance));
        Frame frame = lit_frame();
        frame.base_color = glm::vec3(base);
        frame.lighting = Lighting::Diffuse;
        const Image actual = gl->draw(frame);
        Image expected = actual;
        std::vector<std::uint8_t> mask(std::size_t(frame.width) * frame.height, 0);
        for_each_sphere_pixel(frame, [&](int x, int y, const glm::dvec3& n) {
            const std::size_t p = std::size_t(y) * frame.width + x;
            for (int k = 0; k < 3; ++k)
                expected.rgba[4 * p + k] = std::uint8_t(std::lround(
                    255.0 * reference::displayed(base[k] * c.irradiance_over_pi(n), 0.0, Tonemap::Clamp)));
            mask[p] = 1;
        });
        const double db = test::psnr(actual, expected, mask);
        std::printf("[ psnr     ] diffuse of the %s environment against its formula: %.2f dB\n", c.name, db);
        EXPECT_GE(db, 45.0) << c.name << "; kept at " << keep(std::string("diffuse-") + c.name, actual);
    }
}

TEST(LitBall, TheDfgViewIsTheTable) {
    REQUIRE_GL();
    Frame frame = lit_frame();
    frame.lighting = Lighting::Dfg;
    const Image actual = gl->draw(frame);
    const reference::Picture expected = reference::render(frame, furnace_cube_map(), solid_image(4, 4, 128, 128, 255));
    const double db = test::psnr(actual, expected.image, expected.mask);
    std::printf("[ psnr     ] the DFG view against the quadrature: %.2f dB\n", db);
    EXPECT_GE(db, kMinPsnr) << "kept at " << keep("dfg-actual", actual) << " and " << keep("dfg-expected", expected.image);
}

}  // namespace
}  // namespace envmap

// Exposure, tone maps and the debug views, rendered on OSMesa (llvmpipe): constant-radiance HDR
// environments against the formulas (and numbers worked out by hand), 8-bit environments
// with and without tone mapping, every debug view of every part against the independent CPU
// reference (reference.hpp), the face view's colours at the face centres, and HDR environments
// with mipmaps and glossy reflections.
//
// ENVMAP_RENDER_TEST_DUMP=DIR writes every compared render and its reference there, to look at.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "core/cubemap.hpp"
#include "core/frame.hpp"
#include "core/image.hpp"
#include "gl/renderer.hpp"
#include "native/files.hpp"
#include "render/gl_fixture.hpp"
#include "render/reference.hpp"
#include "support/test_support.hpp"

namespace envmap {
namespace {

namespace fs = std::filesystem;
using test::gl;
using test::keep;
using test::kViews;
using test::make_frame;
using test::psnr;
using test::Viewpoint;

// The bar of the reference tests (render_test.cpp's kMinPsnr).
constexpr double kMinPsnr = 40.0;

void dump(const std::string& name, const Image& render, const Image& expected) {
    const char* dir = std::getenv("ENVMAP_RENDER_TEST_DUMP");
    if (!dir || !*dir) return;
    fs::create_directories(dir);
    const std::string prefix = std::string(dir) + "/" + name;
    for (const Status& written : {write_png(prefix + "-render.png", render), write_png(prefix + "-reference.png", expected)})
        if (!written) ADD_FAILURE() << written.error();
}

// A cube map of half-float faces, every texel (r, g, b) of the bits given.
CubeMap constant_hdr_cube_map(int size, double r, double g, double b) {
    CubeMap cube;
    const std::uint16_t bits[3] = {reference::double_to_half(r), reference::double_to_half(g),
                                   reference::double_to_half(b)};
    for (Image& face : cube.faces) {
        face.width = face.height = size;
        face.half.resize(std::size_t(size) * size * 4);
        for (std::size_t p = 0; p < face.half.size(); p += 4)
            face.half[p] = bits[0], face.half[p + 1] = bits[1], face.half[p + 2] = bits[2], face.half[p + 3] = 0x3c00;
    }
    return cube;
}

// Every texel a random radiance from 1/8 to 16, spread evenly in stops (deterministic for a seed).
CubeMap random_hdr_cube_map(int size, std::uint32_t seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> stops(-3.0, 4.0);
    CubeMap cube = constant_hdr_cube_map(size, 0, 0, 0);
    for (Image& face : cube.faces)
        for (std::size_t p = 0; p < face.half.size(); p += 4)
            for (int c = 0; c < 3; ++c) face.half[p + c] = reference::double_to_half(std::exp2(stops(random)));
    return cube;
}

// HDR faces whose texel centres hold a smooth radiance of their own direction d (0.1 to about 6).
CubeMap smooth_hdr_cube_map(int size) {
    CubeMap cube = constant_hdr_cube_map(size, 0, 0, 0);
    for (int f = 0; f < kFaceCount; ++f) {
        for (int j = 0; j < size; ++j) {
            for (int i = 0; i < size; ++i) {
                const double sc = 2.0 * (i + 0.5) / size - 1.0, tc = 2.0 * (j + 0.5) / size - 1.0;
                const glm::dvec3 directions[kFaceCount] = {{1, -tc, -sc}, {-1, -tc, sc}, {sc, 1, tc},
                                                           {sc, -1, -tc}, {sc, -tc, 1},  {-sc, -tc, -1}};
                const glm::dvec3 d = glm::normalize(directions[f]);
                const glm::dvec3 radiance(0.1 + 3.0 * (1.0 + std::sin(3.0 * d.x + 1.0) * std::cos(2.0 * d.y)),
                                          0.1 + 2.0 * (1.0 + d.y), 0.1 + 1.5 * (1.0 + std::cos(5.0 * d.z - 2.0 * d.x)));
                for (int c = 0; c < 3; ++c)
                    cube.faces[f].half[(std::size_t(j) * size + i) * 4 + c] = reference::double_to_half(radiance[c]);
            }
        }
    }
    return cube;
}

// A constant 8-bit cube map.
CubeMap constant_cube_map(int size, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    CubeMap cube;
    for (Image& face : cube.faces) face = solid_image(size, size, r, g, b);
    return cube;
}

// The largest channel difference from `expected` over all pixels (RGB).
int largest_difference(const Image& image, const glm::ivec3& expected) {
    int worst = 0;
    for (std::size_t p = 0; p < image.rgba.size(); p += 4)
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(image.rgba[p + c]) - expected[c]));
    return worst;
}

int to_level(double value) { return int(std::floor(std::clamp(value, 0.0, 1.0) * 255.0 + 0.5)); }

// ---------------------------------------------------------------------------------------------
// The formulas, checked against numbers worked out by hand.

TEST(ToneCurves, ReferenceGivesTheNumbersWorkedOutByHand) {
    // ACES at 1: 1 (2.51 + 0.03) / (1 (2.43 + 0.59) + 0.14) = 2.54 / 3.16 = 0.803797;
    // sRGB: 1.055 * 0.803797^(1/2.4) - 0.055 = 0.908230; * 255 = 231.6 -> 232.
    EXPECT_NEAR(reference::tone_curve(Tonemap::Aces, 1.0), 2.54 / 3.16, 1e-12);
    EXPECT_NEAR(reference::displayed(1.0, 0.0, Tonemap::Aces), 0.908230, 1e-6);
    // 0.5 at EV -2 through ACES: x = 0.125, 0.125 (0.31375 + 0.03) / (0.125 (0.30375 + 0.59) + 0.14)
    // = 0.0429688 / 0.251719 = 0.170701; sRGB 0.450070 -> 114.77 -> 115.
    EXPECT_NEAR(reference::displayed(0.5, -2.0, Tonemap::Aces), 0.450070, 1e-6);
    // 4 at EV +1 through Reinhard: 8 / 9 = 0.888889; sRGB 0.949474 -> 242.12 -> 242.
    EXPECT_NEAR(reference::displayed(4.0, 1.0, Tonemap::Reinhard), 0.949474, 1e-6);
    // 0.5 at EV +2 through Reinhard: 2 / 3; sRGB 0.836007 -> 213.18 -> 213.
    EXPECT_NEAR(reference::displayed(0.5, 2.0, Tonemap::Reinhard), 0.836007, 1e-6);
    // 1 at EV -1 through clamp: 0.5; sRGB 1.055 * 0.5^(1/2.4) - 0.055 = 0.735357 -> 187.52 -> 188.
    EXPECT_NEAR(reference::displayed(1.0, -1.0, Tonemap::Clamp), 0.735357, 1e-6);
    // 16 at EV -2 through clamp: min(1, 4) = 1 -> 255.
    EXPECT_NEAR(reference::displayed(16.0, -2.0, Tonemap::Clamp), 1.0, 1e-12);
    // The sRGB curve's two pieces meet: 0.0031308 * 12.92 = 0.04045.
    EXPECT_NEAR(reference::srgb_encode(0.0031308), 0.04045, 1e-6);
    EXPECT_NEAR(reference::srgb_decode(reference::srgb_encode(0.25)), 0.25, 1e-12);
    // 128/255 decoded: ((0.501961 + 0.055) / 1.055)^2.4 = 0.215861.
    EXPECT_NEAR(reference::srgb_decode(128.0 / 255.0), 0.215861, 1e-6);
    // Half floats: 1 is 0x3c00, 0.5 0x3800, 4 0x4400, 16 0x4c00, 65504 0x7bff.
    EXPECT_EQ(reference::double_to_half(1.0), 0x3c00);
    EXPECT_EQ(reference::double_to_half(0.5), 0x3800);
    EXPECT_EQ(reference::double_to_half(4.0), 0x4400);
    EXPECT_EQ(reference::double_to_half(16.0), 0x4c00);
    EXPECT_EQ(reference::half_to_double(0x7bff), 65504.0);
    EXPECT_EQ(reference::half_to_double(reference::double_to_half(0.1)), 0.0999755859375);
}

// ---------------------------------------------------------------------------------------------
// A constant radiance L: every pixel of the sphere and the background is srgb(curve(2^EV L)).

TEST(ToneMaps, ConstantRadianceShowsTheCurveAtEveryPixel) {
    REQUIRE_GL();
    // Worked out by hand (above): (L, EV, tone map) -> level.
    struct Known {
        double radiance;
        float exposure;
        Tonemap tonemap;
        int level;
    };
    const Known known[] = {{1.0, 0.0f, Tonemap::Aces, 232},    {0.5, -2.0f, Tonemap::Aces, 115},
                           {4.0, 1.0f, Tonemap::Reinhard, 242}, {0.5, 2.0f, Tonemap::Reinhard, 213},
                           {1.0, -1.0f, Tonemap::Clamp, 188},   {16.0, -2.0f, Tonemap::Clamp, 255}};
    for (const double radiance : {0.5, 1.0, 4.0, 16.0}) {
        gl->renderer()->set_cube_map(constant_hdr_cube_map(4, radiance, radiance, radiance));
        EXPECT_TRUE(gl->renderer()->hdr_environment());
        for (const Tonemap tonemap : {Tonemap::Auto, Tonemap::Aces, Tonemap::Reinhard, Tonemap::Clamp}) {
            for (int ev = -2; ev <= 2; ++ev) {
                Frame frame = make_frame(Part::Background, {1.2f, 0.8f, 2.5f}, {0, 1, 0}, 45.0f, 4, 32);
                frame.exposure = float(ev);
                frame.tonemap = tonemap;
                const int expected = to_level(reference::displayed(radiance, ev, tonemap));
                for (const Known& k : known)
                    if (k.radiance == radiance && k.exposure == float(ev) && k.tonemap == tonemap) {
                        EXPECT_EQ(expected, k.level) << "the reference against the number worked out by hand";
                    }
                const Image actual = gl->draw(frame);
                const int worst = largest_difference(actual, {expected, expected, expected});
                EXPECT_LE(worst, 1) << "L " << radiance << ", EV " << ev << ", " << tonemap_name(tonemap)
                                    << ": expected level " << expected << " everywhere";
            }
        }
    }
    // Each channel on its own: (0.5, 4, 16) at EV 0 through Reinhard.
    gl->renderer()->set_cube_map(constant_hdr_cube_map(4, 0.5, 4.0, 16.0));
    Frame frame = make_frame(Part::Mirror, {1.2f, 0.8f, 2.5f}, {0, 1, 0}, 45.0f, 4, 32);
    frame.tonemap = Tonemap::Reinhard;
    const glm::ivec3 expected(to_level(reference::displayed(0.5, 0, Tonemap::Reinhard)),
                              to_level(reference::displayed(4.0, 0, Tonemap::Reinhard)),
                              to_level(reference::displayed(16.0, 0, Tonemap::Reinhard)));
    EXPECT_LE(largest_difference(gl->draw(frame), expected), 1);
}

// Part 1's clear colour is not the environment: never tone mapped.
TEST(ToneMaps, ClearColourIsNotToneMapped) {
    REQUIRE_GL();
    gl->renderer()->set_cube_map(constant_hdr_cube_map(4, 4.0, 4.0, 4.0));
    Frame frame = make_frame(Part::Sphere, {0.0f, 0.0f, 3.0f}, {0, 1, 0}, 45.0f, 4, 32);
    frame.exposure = 2.0f;
    const Image actual = gl->draw(frame);
    const std::uint8_t* corner = &actual.rgba[0];
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(corner[c], to_level(frame.clear_colour[c]), 1) << "channel " << c;
    const std::uint8_t* centre = &actual.rgba[(16 * 32 + 16) * 4];
    EXPECT_NEAR(centre[0], to_level(reference::displayed(4.0, 2.0, Tonemap::Aces)), 1);
}

// ---------------------------------------------------------------------------------------------
// 8-bit environments: as stored by default; decoded from sRGB first with exposure or a tone map.

TEST(ToneMaps, EightBitShownAsStoredUnlessAsked) {
    REQUIRE_GL();
    gl->renderer()->set_cube_map(constant_cube_map(4, 128, 64, 200));
    EXPECT_FALSE(gl->renderer()->hdr_environment());
    Frame frame = make_frame(Part::Background, {1.2f, 0.8f, 2.5f}, {0, 1, 0}, 45.0f, 4, 32);
    EXPECT_EQ(largest_difference(gl->draw(frame), {128, 64, 200}), 0) << "as stored";

    auto expected = [](float exposure, Tonemap tonemap) {
        glm::ivec3 levels;
        const int stored[3] = {128, 64, 200};
        for (int c = 0; c < 3; ++c)
            levels[c] = to_level(reference::displayed(reference::srgb_decode(stored[c] / 255.0), exposure, tonemap));
        return levels;
    };
    frame.exposure = 1.0f;  // aces, by default
    const glm::ivec3 brighter = expected(1.0f, Tonemap::Aces);
    // By hand: 128 decodes to 0.215861, times 2 = 0.431721, ACES 0.567199, sRGB 0.777995 -> 198.
    EXPECT_EQ(brighter.x, 198);
    EXPECT_LE(largest_difference(gl->draw(frame), brighter), 1);
    frame.exposure = 0.0f;
    frame.tonemap = Tonemap::Clamp;  // decoded and encoded again: as stored, within rounding
    EXPECT_LE(largest_difference(gl->draw(frame), expected(0.0f, Tonemap::Clamp)), 1);
    EXPECT_LE(largest_difference(gl->draw(frame), {128, 64, 200}), 1);
    frame.tonemap = Tonemap::Reinhard;
    frame.exposure = -1.5f;
    EXPECT_LE(largest_difference(gl->draw(frame), expected(-1.5f, Tonemap::Reinhard)), 1);
}

// 8-bit random environments, tone mapped, in every part against the reference: part 5's Fresnel
// mix is of decoded lookups.
TEST(ToneMaps, EightBitToneMappedMatchesTheReferenceInEveryPart) {
    REQUIRE_GL();
    const CubeMap cube = test::random_cube_map(16, 4242);
    const Image normal_map = test::random_normal_map(32, 16, 4243);
    gl->renderer()->set_cube_map(cube);
    gl->renderer()->set_normal_map(normal_map);
    for (int part = 1; part <= kPartCount; ++part) {
        const Viewpoint& camera = kViews[part % 2];
        Frame frame = make_frame(Part(part), camera.eye, camera.up, camera.fovy, camera.subdivisions);
        frame.exposure = part == 5 ? 0.0f : 1.5f;
        frame.tonemap = part % 2 ? Tonemap::Reinhard : Tonemap::Aces;
        frame.dispersion = part == 5 ? 0.05f : 0.0f;
        const Image actual = gl->draw(frame);
        const reference::Picture expected = reference::render(frame, cube, normal_map);
        const double db = psnr(actual, expected.nearest_allowed(actual), expected.mask);
        const std::string name = "tonemapped8-part" + std::to_string(part);
        std::printf("[ psnr     ] %-28s %6.2f dB over %5.1f%% of the pixels\n", name.c_str(), db,
                    100.0 * expected.compared_fraction());
        dump(name, actual, expected.image);
        EXPECT_GT(expected.compared_fraction(), 0.5) << name;
        EXPECT_GE(db, kMinPsnr) << name << ": render kept at " << keep(name + "-actual", actual);
    }
}

// HDR random environments in every part against the reference, with mipmaps off and on (on a
// magnified view they change nothing: not part 4's, whose bumps minify the reflection in places,
// 38 dB measured).
TEST(Hdr, RandomRadianceMatchesTheReferenceInEveryPartWithAndWithoutMipmaps) {
    REQUIRE_GL();
    const CubeMap cube = random_hdr_cube_map(16, 5151);
    const Image normal_map = test::random_normal_map(32, 16, 5152);
    gl->renderer()->set_cube_map(cube);
    gl->renderer()->set_normal_map(normal_map);
    for (const bool mipmaps : {false, true}) {
        for (int part = 1; part <= kPartCount; ++part) {
            if (mipmaps && part == 4) continue;
            const Viewpoint& camera = kViews[part % 2];
            Frame frame = make_frame(Part(part), camera.eye, camera.up, camera.fovy, camera.subdivisions);
            frame.mipmaps = mipmaps;
            frame.exposure = -1.0f;
            frame.tonemap = part == 3 ? Tonemap::Clamp : Tonemap::Auto;
            const Image actual = gl->draw(frame);
            const reference::Picture expected = reference::render(frame, cube, normal_map);
            const double db = psnr(actual, expected.nearest_allowed(actual), expected.mask);
            const std::string name = "hdr-part" + std::to_string(part) + (mipmaps ? "-mipmaps" : "");
            std::printf("[ psnr     ] %-28s %6.2f dB over %5.1f%% of the pixels\n", name.c_str(), db,
                        100.0 * expected.compared_fraction());
            dump(name, actual, expected.image);
            EXPECT_GT(expected.compared_fraction(), 0.5) << name;
            EXPECT_GE(db, kMinPsnr) << name << ": render kept at " << keep(name + "-actual", actual);
        }
    }
}

// Glossy reflections prefiltered from half floats, tone mapped after: near the brute-force
// integral of the radiance (render_test.cpp asks 35 dB of 8-bit ones; the tone map and the
// prefilter's RGBA16F levels change little, and "roughly" is 30 dB here).
TEST(Hdr, GlossyFromHalfFloatsRoughlyMatchesTheIntegral) {
    REQUIRE_GL();
    const CubeMap cube = smooth_hdr_cube_map(64);
    gl->renderer()->set_cube_map(cube);
    const reference::GgxIntegral integral(cube, 96);
    for (const double roughness : {0.5, 1.0}) {
        Frame frame = make_frame(Part::Mirror, kViews[0].eye, kViews[0].up, kViews[0].fovy, 6, 160);
        frame.roughness = float(roughness);
        frame.mipmaps = true;
        const Image actual = gl->draw(frame);
        ASSERT_TRUE(gl->renderer()->glossy_state().built) << "the glossy map was not made";
        const reference::Picture expected = reference::render_glossy_mirror(frame, integral, 4);
        const double db = psnr(actual, expected.image, expected.mask);
        char name[64];
        std::snprintf(name, sizeof name, "hdr-glossy-r%.2f", roughness);
        std::printf("[ psnr     ] %-28s %6.2f dB\n", name, db);
        dump(name, actual, expected.image);
        EXPECT_GE(db, 30.0) << name << ": render kept at " << keep(std::string(name) + "-actual", actual);
    }
}

// ---------------------------------------------------------------------------------------------
// The debug views in every part against the reference.

TEST(DebugViews, EveryViewOfEveryPartMatchesTheReference) {
    REQUIRE_GL();
    const CubeMap cube = test::random_cube_map(16, 6161);
    const Image normal_map = test::random_normal_map(32, 16, 6162);
    gl->renderer()->set_cube_map(cube);
    gl->renderer()->set_normal_map(normal_map);
    for (int part = 1; part <= kPartCount; ++part) {
        for (const View view : {View::Direction, View::Face, View::Uv}) {
            if (view == View::Uv && part != 4) continue;
            for (const Viewpoint& camera : kViews) {
                Frame frame = make_frame(Part(part), camera.eye, camera.up, camera.fovy, camera.subdivisions);
                frame.view = view;
                frame.exposure = 2.0f;  // debug views are not tone mapped
                frame.dispersion = part == 5 ? 0.1f : 0.0f;
                const Image actual = gl->draw(frame);
                const reference::Picture expected = reference::render(frame, cube, normal_map);
                const double db = psnr(actual, expected.nearest_allowed(actual), expected.mask);
                const std::string name = std::string("view-") + view_name(view) + "-part" + std::to_string(part) +
                                         "-" + camera.name;
                std::printf("[ psnr     ] %-36s %6.2f dB over %5.1f%% of the pixels\n", name.c_str(), db,
                            100.0 * expected.compared_fraction());
                dump(name, actual, expected.image);
                EXPECT_GT(expected.compared_fraction(), 0.5) << name;
                EXPECT_GE(db, kMinPsnr) << name << ": render kept at " << keep(name + "-actual", actual)
                                        << ", reference at " << keep(name + "-expected", expected.image);
            }
        }
    }
}

// Looking from the centre along each axis: the centre pixel is that face's colour, exactly.
TEST(DebugViews, FaceViewShowsEachFacesColourAtItsCentre) {
    REQUIRE_GL();
    gl->renderer()->set_cube_map(random_hdr_cube_map(8, 7171));  // whatever the environment holds
    const struct {
        glm::vec3 forward, up;
    } axes[kFaceCount] = {{{1, 0, 0}, {0, 1, 0}}, {{-1, 0, 0}, {0, 1, 0}}, {{0, 1, 0}, {0, 0, 1}},
                          {{0, -1, 0}, {0, 0, 1}}, {{0, 0, 1}, {0, 1, 0}}, {{0, 0, -1}, {0, 1, 0}}};
    for (int face = 0; face < kFaceCount; ++face) {
        Frame frame = make_frame(Part::Background, glm::vec3(0.0f), axes[face].up, 60.0f, 3, 33);
        frame.camera.target = axes[face].forward;  // the eye at the origin, inside the (culled) sphere
        frame.view = View::Face;
        const Image actual = gl->draw(frame);
        const glm::vec3 colour = face_view_colour(face);
        const std::uint8_t* centre = &actual.rgba[(std::size_t(16) * 33 + 16) * 4];
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(int(centre[c]), to_level(colour[c])) << "face " << face_label(Face(face)) << ", channel " << c;
        // The whole view (60 degrees, inside the face's 90) is that one colour.
        EXPECT_EQ(largest_difference(actual, {to_level(colour.r), to_level(colour.g), to_level(colour.b)}), 0)
            << "face " << face_label(Face(face));
    }
}

// uv outside part 4 (refused by the options) draws the shaded picture rather than nonsense.
TEST(DebugViews, UvWhereThereIsNoNormalMapDrawsTheShadedPicture) {
    REQUIRE_GL();
    gl->renderer()->set_cube_map(test::random_cube_map(16, 8181));
    Frame frame = make_frame(Part::Mirror, kViews[0].eye, kViews[0].up, kViews[0].fovy, 5, 64);
    const Image shaded = gl->draw(frame);
    frame.view = View::Uv;
    EXPECT_EQ(gl->draw(frame).rgba, shaded.rgba);
}

}  // namespace
}  // namespace envmap

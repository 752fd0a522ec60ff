// Renders on OSMesa (llvmpipe) compared with the independent CPU reference (reference.hpp), the
// orientation of the cube map, the course layout, the flat normal map, and golden images.
//
// One context, one renderer for the whole run (gl_fixture.hpp); frames are drawn in-process.
// ENVMAP_RENDER_TEST_DUMP=DIR writes every compared render, its reference and mask there, to look at.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <tuple>
#include <utility>

#include <gtest/gtest.h>

#include "core/cubemap.hpp"
#include "core/frame.hpp"
#include "core/image.hpp"
#include "gl/renderer.hpp"
#include "native/assets.hpp"
#include "render/gl_fixture.hpp"
#include "render/reference.hpp"
#include "support/test_support.hpp"
#include "core/text_matchers.hpp"

namespace envmap {
namespace {

namespace fs = std::filesystem;
using test::gl;
using test::keep;
using test::kViews;
using test::make_frame;
using test::psnr;
using test::Viewpoint;

// ---------------------------------------------------------------------------------------------
// Helpers.

int max_channel_difference(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask = {}) {
    if (a.width != b.width || a.height != b.height) return 256;
    int worst = 0;
    for (std::size_t p = 0; p < std::size_t(a.width) * a.height; ++p) {
        if (!mask.empty() && !mask[p]) continue;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c])));
    }
    return worst;
}

// The mask as a picture: compared pixels white.
Image mask_image(const std::vector<std::uint8_t>& mask, int width, int height) {
    Image image = solid_image(width, height, 0, 0, 0);
    for (std::size_t p = 0; p < mask.size(); ++p)
        for (int c = 0; c < 3; ++c) image.rgba[p * 4 + c] = mask[p] ? 255 : 0;
    return image;
}

void dump(const std::string& name, const Image& render, const reference::Picture& expected) {
    const char* dir = std::getenv("ENVMAP_RENDER_TEST_DUMP");
    if (!dir || !*dir) return;
    fs::create_directories(dir);
    const std::string prefix = std::string(dir) + "/" + name;
    for (const Status& written :
         {write_png(prefix + "-render.png", render), write_png(prefix + "-reference.png", expected.image),
          write_png(prefix + "-mask.png", mask_image(expected.mask, expected.image.width, expected.image.height))})
        if (!written) ADD_FAILURE() << written.error();
}

// A short name of a layout for test names and files: posx, px, right, course.
std::string layout_tag(const CubeMapLayout& layout) {
    return layout.flip_rows ? "course" : layout.stems[0];
}

// ---------------------------------------------------------------------------------------------
// Every part, every folder layout, two views: the render matches the reference.

// The bar every render meets. Measured here (Mesa 22.3.6 llvmpipe): 45-61 dB. What is left is rounding, the mesh's
// facets against the exact sphere (largest at grazing angles on the mirror) and llvmpipe's 8-bit
// filter weights; part 4's 8-bit normal-map filtering is allowed for by the reference (Margins).
constexpr double kMinPsnr = 40.0;

class ReferenceMatch : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(ReferenceMatch, RandomCubeMapThroughEveryLayout) {
    REQUIRE_GL();
    const Part part = Part(std::get<0>(GetParam()));
    const CubeMapLayout& layout = kCubeMapLayouts[std::get<1>(GetParam())];

    // Random faces written in this layout, and read back through layout detection (and the
    // course layout's flip). 16x16 faces: every texel covers many pixels.
    const std::uint32_t seed = 1000 + 10 * std::uint32_t(part) + std::uint32_t(std::get<1>(GetParam()));
    const CubeMap written = test::random_cube_map(16, seed);
    test::TempDir dir;
    test::write_cube_map(dir.path(), layout, written);
    Result<CubeMap> loaded = load_cube_map(dir.path());
    ASSERT_TRUE(loaded) << loaded.error();
    const Image normal_map = test::random_normal_map(32, 16, seed + 1);
    gl->renderer()->set_cube_map(*loaded);
    gl->renderer()->set_normal_map(normal_map);

    for (const Viewpoint& view : kViews) {
        const Frame frame = make_frame(part, view.eye, view.up, view.fovy, view.subdivisions);
        const Image actual = gl->draw(frame);
        // The reference gets the cube map as written, not as loaded: a wrong flip or face order
        // in the loader shows up here.
        const reference::Picture expected = reference::render(frame, written, normal_map);
        const Image allowed = expected.nearest_allowed(actual);
        const double db = psnr(actual, allowed, expected.mask);
        const std::string name = std::string("part") + std::to_string(int(part)) + "-" + layout_tag(layout) + "-" +
                                 view.name;
        std::printf("[ psnr     ] %-28s %6.2f dB over %5.1f%% of the pixels (max diff %d)\n", name.c_str(), db,
                    100.0 * expected.compared_fraction(), max_channel_difference(actual, allowed, expected.mask));
        dump(name, actual, expected);
        EXPECT_GT(expected.compared_fraction(), 0.5) << name << ": the mask leaves too little to compare";
        EXPECT_GE(db, kMinPsnr) << name << ": render kept at " << keep(name + "-actual", actual) << ", reference at "
                                << keep(name + "-expected", expected.image);
    }
}

INSTANTIATE_TEST_SUITE_P(AllPartsAllLayouts, ReferenceMatch,
                         ::testing::Combine(::testing::Range(1, kPartCount + 1), ::testing::Range(0, 4)),
                         [](const ::testing::TestParamInfo<std::tuple<int, int>>& info) {
                             return "Part" + std::to_string(std::get<0>(info.param)) + "_" +
                                    layout_tag(kCubeMapLayouts[std::get<1>(info.param)]);
                         });

// ---------------------------------------------------------------------------------------------
// Orientation: from the centre of the cube, looking along each axis with a 90-degree lens, the view
// is exactly that axis's face. The GL spec's table (sc, tc per major axis) makes the face seen from
// inside appear mirrored left to right with its top row (t = 0) at the top, for all six faces when
// "up" is +Y for the side faces, -Z looking up (+Y) and +Z looking down (-Y). Checked on a grid of
// pixels against the face files themselves, decoded here, not through load_cube_map.

struct AxisView {
    Face face;
    glm::vec3 forward, up;
};
const AxisView kAxisViews[] = {
    {Face::PositiveX, {1, 0, 0}, {0, 1, 0}},  {Face::NegativeX, {-1, 0, 0}, {0, 1, 0}},
    {Face::PositiveY, {0, 1, 0}, {0, 0, -1}}, {Face::NegativeY, {0, -1, 0}, {0, 0, 1}},
    {Face::PositiveZ, {0, 0, 1}, {0, 1, 0}},  {Face::NegativeZ, {0, 0, -1}, {0, 1, 0}},
};

// Six faces of our own, if textures/debug is not there: a colour per face and a bright block in the
// top-left corner of the image, so that a flip or a turn shows.
void write_labelled_faces(const std::string& folder) {
    CubeMap cube;
    for (int i = 0; i < kFaceCount; ++i) {
        cube.faces[i] =
            solid_image(32, 32, std::uint8_t(40 * i), std::uint8_t(200 - 30 * i), std::uint8_t(90 + 25 * i));
        for (int y = 0; y < 12; ++y)
            for (int x = 0; x < 8; ++x)
                for (int c = 0; c < 3; ++c) cube.faces[i].rgba[(std::size_t(y) * 32 + x) * 4 + c] = 255;
    }
    test::write_cube_map(folder, kCubeMapLayouts[0], cube);
}

TEST(Orientation, LookingAlongEachAxisShowsThatFace) {
    REQUIRE_GL();
    test::TempDir scratch;
    std::string folder = debug_cubemap_dir();
    if (!fs::is_directory(folder)) {
        std::printf("[ note     ] %s is missing: using faces written by the test\n", folder.c_str());
        folder = scratch.path();
        write_labelled_faces(folder);
    }
    Result<CubeMapFiles> files = find_cube_map_files(folder);
    ASSERT_TRUE(files) << files.error();
    ASSERT_FALSE(files->layout->flip_rows) << "the check below reads the files as GL orientation";
    std::array<Image, kFaceCount> decoded;
    for (int i = 0; i < kFaceCount; ++i) {
        Result<Image> face = load_image(files->paths[i]);
        ASSERT_TRUE(face) << face.error();
        decoded[i] = std::move(face).value();
    }
    Result<CubeMap> loaded = load_cube_map(folder);
    ASSERT_TRUE(loaded) << loaded.error();
    gl->renderer()->set_cube_map(*loaded);

    // The test means something only if the faces' centres tell the faces apart.
    auto centre_colour = [&](int face) { return reference::sample_bilinear(decoded[face], 0.5, 0.5, false) * 255.0; };
    for (int i = 0; i < kFaceCount; ++i)
        for (int j = i + 1; j < kFaceCount; ++j)
            ASSERT_GT(glm::length(centre_colour(i) - centre_colour(j)), 30.0)
                << face_label(Face(i)) << " and " << face_label(Face(j)) << " have alike centres in " << folder;

    constexpr int kSize = 129;  // odd: the centre pixel looks straight down the axis
    for (const AxisView& axis : kAxisViews) {
        Frame frame = make_frame(Part::Background, glm::vec3(0.0f), axis.up, 90.0f, 4, kSize);
        frame.camera.target = axis.forward;  // eye at the origin, inside the (culled) sphere
        const Image actual = gl->draw(frame);
        const Image& face = decoded[int(axis.face)];
        const char* label = face_label(axis.face);

        // The centre pixel: the colour at the middle of that face's file.
        const std::uint8_t* centre = &actual.rgba[(std::size_t(kSize / 2) * kSize + kSize / 2) * 4];
        const glm::dvec3 expected_centre = centre_colour(int(axis.face));
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(centre[c], expected_centre[c], 2.0) << "looking along " << label << ", channel " << c;

        // A grid over the view: pixel (x, y) at NDC (a, b) shows the face at s = (1 - a)/2,
        // t = (1 - b)/2 (mirrored left-right, top row on top).
        int worst = 0, worst_x = 0, worst_y = 0;
        for (int y = 4; y < kSize; y += 8) {
            for (int x = 4; x < kSize; x += 8) {
                const double a = 2.0 * (x + 0.5) / kSize - 1.0, b = 1.0 - 2.0 * (y + 0.5) / kSize;
                const glm::dvec3 expected =
                    reference::sample_bilinear(face, (1.0 - a) / 2.0, (1.0 - b) / 2.0, false) * 255.0;
                for (int c = 0; c < 3; ++c) {
                    const double got = actual.rgba[(std::size_t(y) * kSize + x) * 4 + c];
                    const int difference = int(std::lround(std::abs(got - expected[c])));
                    if (difference > worst) worst = difference, worst_x = x, worst_y = y;
                }
            }
        }
        // Face texels are about one pixel here: the grid and letters have sharp edges, where a
        // hundredth of a texel of difference in position is a couple of levels (measured: at most 2).
        std::printf("[ face     ] looking along %s: largest difference %d on the grid\n", label, worst);
        EXPECT_LE(worst, 8) << "looking along " << label << ": pixel (" << worst_x << ", " << worst_y
                            << ") is not the face's texel; render kept at "
                            << keep(std::string("orientation-") + (label[0] == '+' ? "pos" : "neg") +
                                        char(std::tolower(label[1])), actual);
    }
}

// ---------------------------------------------------------------------------------------------
// The course layout (cm_* files stored upside down, flipped on load) and the standard layout of
// the same faces give the same picture, bit for bit.

TEST(CourseLayout, SameFacesGiveTheIdenticalPicture) {
    REQUIRE_GL();
    const CubeMap cube = test::random_cube_map(16, 77);
    test::TempDir standard_dir, course_dir;
    const CubeMapLayout& standard = kCubeMapLayouts[0];
    const CubeMapLayout& course = kCubeMapLayouts[3];
    ASSERT_TRUE(course.flip_rows);
    test::write_cube_map(standard_dir.path(), standard, cube);
    test::write_cube_map(course_dir.path(), course, cube);

    // The files really differ: the course's are stored upside down.
    Result<Image> standard_file = load_image(standard_dir.file(std::string(standard.stems[0]) + ".png"));
    Result<Image> course_file = load_image(course_dir.file(std::string(course.stems[0]) + ".png"));
    ASSERT_TRUE(standard_file && course_file);
    Image unflipped = *course_file;
    flip_rows(unflipped);
    EXPECT_NE(standard_file->rgba, course_file->rgba);
    EXPECT_EQ(standard_file->rgba, unflipped.rgba);

    Result<CubeMap> from_standard = load_cube_map(standard_dir.path());
    Result<CubeMap> from_course = load_cube_map(course_dir.path());
    ASSERT_TRUE(from_standard) << from_standard.error();
    ASSERT_TRUE(from_course) << from_course.error();
    const Image normal_map = test::random_normal_map(32, 16, 78);
    gl->renderer()->set_normal_map(normal_map);
    for (int part = 1; part <= kPartCount; ++part) {
        const Frame frame = make_frame(Part(part), kViews[0].eye, kViews[0].up, kViews[0].fovy, 6);
        gl->renderer()->set_cube_map(*from_standard);
        const Image a = gl->draw(frame);
        gl->renderer()->set_cube_map(*from_course);
        const Image b = gl->draw(frame);
        EXPECT_EQ(max_channel_difference(a, b), 0) << "part " << part;
    }
}

// ---------------------------------------------------------------------------------------------
// A flat normal map makes part 4 part 3's picture.
//
// Not bit for bit: (128, 128, 255) decodes to n = (2*128/255 - 1, .., 1) = (0.0039, 0.0039, 1), a
// tilt of 0.0055 rad that the mirror doubles, and no 8-bit value decodes to 0. How much that shows
// depends on the environment's detail: the default sky's sharp clouds and horizon give ~33 dB, a
// 16x16 random cube ~31 dB (measured). So the check uses an environment that varies smoothly with
// direction (colour = (1 + direction) / 2, about 127 levels per radian): there the tilt costs a
// level or two (~52 dB measured), and we require 45 dB. What it guards against are real differences
// in the bump path for a flat map (a missing 2c - 1, an sRGB decode of the map, a frame whose third
// column is not n), which tilt the normal by tenths of a radian: tens of levels.

// A cube map whose texel centres hold a colour made from their own unit direction d: `levels(d)`,
// each channel in 0..255.
template <class Levels>
CubeMap cube_map_of_directions(int size, Levels levels) {
    CubeMap cube;
    for (int f = 0; f < kFaceCount; ++f) {
        cube.faces[f] = solid_image(size, size, 0, 0, 0);
        for (int j = 0; j < size; ++j) {
            for (int i = 0; i < size; ++i) {
                const double sc = 2.0 * (i + 0.5) / size - 1.0, tc = 2.0 * (j + 0.5) / size - 1.0;
                // The GL spec's table run backwards: the direction with this face, sc and tc.
                const glm::dvec3 directions[kFaceCount] = {{1, -tc, -sc}, {-1, -tc, sc}, {sc, 1, tc},
                                                           {sc, -1, -tc}, {sc, -tc, 1},  {-sc, -tc, -1}};
                const glm::dvec3 colour = levels(glm::normalize(directions[f]));
                for (int c = 0; c < 3; ++c)
                    cube.faces[f].rgba[(std::size_t(j) * size + i) * 4 + c] = std::uint8_t(std::lround(colour[c]));
            }
        }
    }
    return cube;
}

// The colour (1 + d) / 2 of each texel's own direction d.
CubeMap direction_cube_map(int size) {
    return cube_map_of_directions(size, [](const glm::dvec3& d) { return (1.0 + d) * 127.5; });
}

TEST(FlatNormalMap, BumpMirrorEqualsMirror) {
    REQUIRE_GL();
    gl->renderer()->set_cube_map(direction_cube_map(64));
    gl->renderer()->set_normal_map(solid_image(64, 32, 128, 128, 255));
    for (const Viewpoint& view : kViews) {
        const Image mirror = gl->draw(make_frame(Part::Mirror, view.eye, view.up, view.fovy, view.subdivisions));
        const Image bumped = gl->draw(make_frame(Part::BumpMirror, view.eye, view.up, view.fovy, view.subdivisions));
        const double db = psnr(bumped, mirror);
        std::printf("[ psnr     ] flat normal map, %-14s %6.2f dB (max diff %d)\n", view.name, db,
                    max_channel_difference(bumped, mirror));
        EXPECT_GE(db, 45.0) << view.name << ": part 4 kept at " << keep(std::string("flat-part4-") + view.name, bumped)
                            << ", part 3 at " << keep(std::string("flat-part3-") + view.name, mirror);
    }
}

// ---------------------------------------------------------------------------------------------
// Part 5, the glass ball, with its settings: the render matches the reference on three views.

struct GlassSetting {
    const char* name;
    float ior, dispersion;
    bool fresnel;
};
const GlassSetting kGlassSettings[] = {
    {"default", 1.5f, 0.0f, true},        // eta 1.5, no dispersion, Fresnel on
    {"fresnel-off", 1.5f, 0.0f, false},   // the light through the ball alone
    {"dispersion", 1.5f, 0.05f, true},    // red, green, blue at 1.45, 1.5, 1.55
    {"air", 1.0f, 0.0f, true},            // eta 1: straight through, F0 = 0, only the grazing rim reflects
    {"diamond", 2.4f, 0.2f, false},       // a strong lens and the widest dispersion
    {"densest", 3.0f, 0.0f, true},
};
// A third view for the glass: close and from above, with a wide lens, where the ball fills the view.
const Viewpoint kGlassViews[] = {
    kViews[0],
    kViews[1],
    {"close-above", {0.35f, 1.55f, 1.25f}, {0.0f, 1.0f, 0.0f}, 70.0f, 6},
};

TEST(Glass, EverySettingMatchesTheReferenceOnThreeViews) {
    REQUIRE_GL();
    const CubeMap cube = test::random_cube_map(16, 501);
    const Image normal_map = test::random_normal_map(32, 16, 502);
    gl->renderer()->set_cube_map(cube);
    gl->renderer()->set_normal_map(normal_map);
    for (const GlassSetting& setting : kGlassSettings) {
        for (const Viewpoint& view : kGlassViews) {
            Frame frame = make_frame(Part::Glass, view.eye, view.up, view.fovy, view.subdivisions);
            frame.ior = setting.ior, frame.dispersion = setting.dispersion, frame.fresnel = setting.fresnel;
            const Image actual = gl->draw(frame);
            const reference::Picture expected = reference::render(frame, cube, normal_map);
            const double db = psnr(actual, expected.image, expected.mask);
            const std::string name = std::string("glass-") + setting.name + "-" + view.name;
            std::printf("[ psnr     ] %-28s %6.2f dB over %5.1f%% of the pixels (max diff %d)\n", name.c_str(), db,
                        100.0 * expected.compared_fraction(), max_channel_difference(actual, expected.image, expected.mask));
            dump(name, actual, expected);
            EXPECT_GT(expected.compared_fraction(), 0.5) << name << ": the mask leaves too little to compare";
            EXPECT_GE(db, kMinPsnr) << name << ": render kept at " << keep(name + "-actual", actual)
                                    << ", reference at " << keep(name + "-expected", expected.image);
        }
    }
}

// The settings do what they say, seen in the pictures themselves: Fresnel off takes the reflection
// out (darker at the rim against a bright sky seen in reflection), dispersion splits the channels.
TEST(Glass, FresnelAndDispersionChangeThePicture) {
    REQUIRE_GL();
    gl->renderer()->set_cube_map(test::random_cube_map(16, 503));
    Frame frame = make_frame(Part::Glass, kViews[0].eye, kViews[0].up, kViews[0].fovy, 6);
    const Image plain = gl->draw(frame);
    frame.fresnel = false;
    const Image without_fresnel = gl->draw(frame);
    frame.fresnel = true, frame.dispersion = 0.1f;
    const Image dispersed = gl->draw(frame);
    EXPECT_LT(psnr(plain, without_fresnel), 40.0) << "Fresnel off changes the picture";
    EXPECT_LT(psnr(plain, dispersed), 40.0) << "dispersion changes the picture";
    // Green uses eta itself: dispersion leaves the green channel as it was.
    int green_difference = 0;
    for (std::size_t p = 0; p < plain.rgba.size(); p += 4)
        green_difference = std::max(green_difference, std::abs(int(plain.rgba[p + 1]) - int(dispersed.rgba[p + 1])));
    EXPECT_LE(green_difference, 1) << "green sees eta, not eta +- S";
}

// ---------------------------------------------------------------------------------------------
// Glossy reflections: the prefiltered cube map against the brute-force integral of the GGX lobe
// (reference::GgxIntegral), at sampled directions: the reflected directions of a grid of pixels of
// the mirror (part 3) with that roughness.

// Two environments: white noise (every texel its own random colour: the hardest to filter) and a
// smooth one with detail at every scale (the colour of a direction and a few harmonics of it).
CubeMap harmonic_cube_map(int size) {
    return cube_map_of_directions(size, [](const glm::dvec3& d) {
        const glm::dvec3 colour(0.5 + 0.5 * std::sin(3.0 * d.x + 1.0) * std::cos(2.0 * d.y),
                                0.5 + 0.45 * std::sin(7.0 * d.y + 2.0 * d.z),
                                0.5 + 0.5 * std::cos(13.0 * d.z - 5.0 * d.x));
        return 255.0 * glm::clamp(colour, 0.0, 1.0);
    });
}

// The bar of the issue: 35 dB against the exact integral. The map's levels are 1/6 apart in r
// (kGlossyLevels = 7): of the roughnesses tested only 0.5 and 1 lie on a level, the others
// are blends of two levels, which is where the approximation is weakest (measured, Mesa 22.3.6
// llvmpipe: 38.4-49 dB from r = 0.25 up). Below the first level (0 < r < 1/6) the blend is of the
// mirror and the first blur, and an 0.1 lobe is narrower than a texel of these environments: there
// 30-34 dB was measured, and 28 dB is asked.
constexpr double kMinGlossyPsnr = 35.0;
constexpr double kMinGlossyPsnrBelowFirstLevel = 28.0;

class GlossyMatch : public ::testing::TestWithParam<std::tuple<int, double>> {};

TEST_P(GlossyMatch, PrefilteredMapMatchesTheBruteForceIntegral) {
    REQUIRE_GL();
    const int environment = std::get<0>(GetParam());
    const double roughness = std::get<1>(GetParam());
    const CubeMap cube = environment == 0 ? test::random_cube_map(64, 601) : harmonic_cube_map(128);
    const char* label = environment == 0 ? "noise64" : "harmonic128";
    gl->renderer()->set_cube_map(cube);
    // Two points per texel a side: the lobe at r = 0.25 (about 9 degrees wide) spans many of them.
    const reference::GgxIntegral integral(cube, 2 * cube.size());
    for (const Viewpoint& view : kViews) {
        Frame frame = make_frame(Part::Mirror, view.eye, view.up, view.fovy, view.subdivisions, 160);
        frame.roughness = float(roughness);
        const Image actual = gl->draw(frame);
        ASSERT_TRUE(gl->renderer()->glossy_state().built) << "the glossy map was not made";
        const reference::Picture expected = reference::render_glossy_mirror(frame, integral, 4);
        const double db = psnr(actual, expected.image, expected.mask);
        char name[96];
        std::snprintf(name, sizeof name, "glossy-%s-r%.3f-%s", label, roughness, view.name);
        std::printf("[ psnr     ] %-36s %6.2f dB at %zu directions (max diff %d)\n", name, db,
                    std::size_t(std::count(expected.mask.begin(), expected.mask.end(), 1)),
                    max_channel_difference(actual, expected.image, expected.mask));
        dump(name, actual, expected);
        const double bar = roughness < 1.0 / (kGlossyLevels - 1) ? kMinGlossyPsnrBelowFirstLevel : kMinGlossyPsnr;
        EXPECT_GE(db, bar) << name << ": render kept at " << keep(std::string(name) + "-actual", actual)
                                      << ", reference at " << keep(std::string(name) + "-expected", expected.image);
    }
}

// The 0.25, 0.5 and 1, and roughnesses between them and below the first level.
INSTANTIATE_TEST_SUITE_P(Roughnesses, GlossyMatch,
                         ::testing::Combine(::testing::Values(0, 1), ::testing::Values(0.1, 0.25, 0.375, 0.5, 0.6, 0.75, 0.9, 1.0)),
                         [](const ::testing::TestParamInfo<std::tuple<int, double>>& info) {
                             return std::string(std::get<0>(info.param) == 0 ? "Noise" : "Harmonic") + "_r" +
                                    std::to_string(int(std::lround(std::get<1>(info.param) * 100)));
                         });

// The glossy map is made on the first frame that needs it, once per cube map, and a roughness of 0
// draws today's exact mirror: the same pixels before and after.
TEST(Glossy, MadeOnFirstUseOncePerCubeMapAndRoughnessZeroIsTheMirror) {
    REQUIRE_GL();
    Renderer* renderer = gl->renderer();
    renderer->set_cube_map(test::random_cube_map(16, 611));
    const int builds = renderer->glossy_state().builds;
    Frame frame = make_frame(Part::Mirror, kViews[0].eye, kViews[0].up, kViews[0].fovy, 6);
    const Image mirror = gl->draw(frame);
    for (Part part : {Part::Sphere, Part::Background}) {  // no lobe on parts 1 and 2
        Frame flat = frame;
        flat.part = part, flat.roughness = 0.5f;
        gl->draw(flat);
    }
    EXPECT_EQ(renderer->glossy_state().builds, builds) << "made without a glossy frame";
    EXPECT_FALSE(renderer->glossy_state().built);

    frame.roughness = 0.5f;
    const Image glossy = gl->draw(frame);
    EXPECT_EQ(renderer->glossy_state().builds, builds + 1);
    EXPECT_LT(psnr(glossy, mirror), 30.0) << "a roughness of 0.5 blurs the mirror";
    for (float roughness : {0.5f, 0.2f, 1.0f}) {
        frame.roughness = roughness;
        for (Part part : {Part::Mirror, Part::BumpMirror, Part::Glass}) {
            frame.part = part;
            gl->draw(frame);
        }
    }
    EXPECT_EQ(renderer->glossy_state().builds, builds + 1) << "made again for the same cube map";

    frame.part = Part::Mirror, frame.roughness = 0.0f;
    EXPECT_EQ(max_channel_difference(gl->draw(frame), mirror), 0) << "roughness 0 after a glossy frame";

    renderer->set_cube_map(test::random_cube_map(16, 612));
    EXPECT_FALSE(renderer->glossy_state().built) << "a new cube map needs a new glossy map";
    gl->draw(frame);
    EXPECT_EQ(renderer->glossy_state().builds, builds + 1) << "roughness 0 makes none";
    frame.roughness = 0.3f;
    gl->draw(frame);
    EXPECT_EQ(renderer->glossy_state().builds, builds + 2);
    std::printf("[ glossy   ] %s render targets\n", renderer->glossy_state().half_float ? "RGBA16F" : "RGBA8");
}

// ---------------------------------------------------------------------------------------------
// Mipmaps: on a magnified view they change nothing; on a minified high-contrast checker they bring
// the pixels towards the checker's mean, where without them the view sparkles.

// Looking along +Z from the centre (the sphere culled): the background alone.
Frame background_view(int size) {
    Frame frame = make_frame(Part::Background, glm::vec3(0.0f), {0.0f, 1.0f, 0.0f}, 90.0f, 4, size);
    frame.camera.target = {0.3f, 0.2f, 1.0f};
    return frame;
}

CubeMap checker_cube_map(int size) {
    CubeMap cube;
    for (Image& face : cube.faces) {
        face = solid_image(size, size, 0, 0, 0);
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i)
                for (int c = 0; c < 3; ++c) face.rgba[(std::size_t(j) * size + i) * 4 + c] = ((i + j) & 1) ? 255 : 0;
    }
    return cube;
}

struct Spread {
    double mean = 0, deviation = 0;
};
Spread spread(const Image& image) {
    double sum = 0, squares = 0;
    const std::size_t count = std::size_t(image.width) * image.height * 3;
    for (std::size_t p = 0; p < std::size_t(image.width) * image.height; ++p)
        for (int c = 0; c < 3; ++c) sum += image.rgba[p * 4 + c], squares += double(image.rgba[p * 4 + c]) * image.rgba[p * 4 + c];
    const double mean = sum / count;
    return {mean, std::sqrt(std::max(0.0, squares / count - mean * mean))};
}

TEST(Mipmaps, OnAMagnifiedViewOnEqualsOff) {
    REQUIRE_GL();
    gl->renderer()->set_cube_map(test::random_cube_map(16, 621));  // a texel covers ~8 pixels
    // The background, and the middle of the sphere close up (its rim, seen edge on, is minified).
    for (Part part : {Part::Background, Part::Sphere}) {
        Frame frame = part == Part::Background ? background_view(128)
                                               : make_frame(Part::Sphere, {0.0f, 0.0f, 1.6f}, {0, 1, 0}, 30.0f, 6, 128);
        frame.mipmaps = false;
        const Image off = gl->draw(frame);
        frame.mipmaps = true;
        const Image on = gl->draw(frame);
        std::printf("[ mipmaps  ] magnified part %d: largest difference on/off %d\n", int(part),
                    max_channel_difference(on, off));
        EXPECT_LE(max_channel_difference(on, off), 1) << "part " << int(part);
    }
}

TEST(Mipmaps, OnAMinifiedCheckerOnSmoothsTowardsTheMeanAndOffSparkles) {
    REQUIRE_GL();
    gl->renderer()->set_cube_map(checker_cube_map(256));  // about 8 texels a pixel below
    for (Part part : {Part::Background, Part::Mirror}) {
        Frame frame = part == Part::Background ? background_view(32)
                                               : make_frame(Part::Mirror, {0.0f, 0.0f, 2.0f}, {0, 1, 0}, 40.0f, 6, 32);
        frame.mipmaps = false;
        const Spread off = spread(gl->draw(frame));
        frame.mipmaps = true;
        const Spread on = spread(gl->draw(frame));
        std::printf("[ mipmaps  ] minified checker, part %d: off mean %.1f deviation %.1f; on mean %.1f deviation %.1f\n",
                    int(part), off.mean, off.deviation, on.mean, on.deviation);
        EXPECT_GT(off.deviation, 40.0) << "without mipmaps a minified checker sparkles";
        EXPECT_LT(on.deviation, 0.25 * off.deviation) << "part " << int(part);
        EXPECT_NEAR(on.mean, 127.5, 12.0) << "part " << int(part);
    }
}

// ---------------------------------------------------------------------------------------------
// Programs are built when a frame first needs one: the first frame compiles what it draws and no
// more, a part whose block is broken fails when it is first drawn (and says which), and
// reload_shaders checks every program at once.

// The project's shaders with `line` of envmap.frag replaced by `replacement`.
ShaderSources edited_fragment(const std::string& line, const std::string& replacement) {
    Result<ShaderSources> shaders = load_shaders();
    EXPECT_TRUE(shaders) << shaders.error();
    ShaderSources edited = *shaders;
    const std::size_t at = edited.fragment.text.find(line);
    EXPECT_NE(at, std::string::npos) << "envmap.frag no longer has: " << line << " (update this test)";
    if (at != std::string::npos) edited.fragment.text.replace(at, line.size(), replacement);
    return edited;
}

ShaderSources broken_in_glass_block() {
    return edited_fragment("vec3 reflected = environment(reflect(i, n));",
                           "vec3 reflected = environment(reflect(i, n)) + this_is_not_glsl;");
}

// A uniform the renderer sets for a variant that the variant's program lost (not declared, or no
// longer used, so that GL would ignore the renderer's value in silence) fails the build, naming it;
// each variant has its own set (PLAIN has no tone map uniforms, MODE_NORMAL no u_eye).
TEST(LazyPrograms, AUniformAVariantLostIsNamed) {
    REQUIRE_GL();
    const ShaderSources drifted = edited_fragment("environment(reflect(v_position - u_eye, normalize(v_normal)))",
                                                 "environment(reflect(v_position - vec3(0.0, 0.0, 3.0), normalize(v_normal)))");
    Frame sphere = make_frame(Part::Sphere, kViews[0].eye, kViews[0].up, kViews[0].fovy, 5, 64);
    Result<Renderer> renderer = Renderer::create(drifted, sphere);
    ASSERT_TRUE(renderer) << "part 1 uses no u_eye: " << renderer.error();
    Frame mirror = sphere;
    mirror.part = Part::Mirror;
    Status prepared = renderer->prepare(renderer->describe(mirror));
    ASSERT_FALSE(prepared) << "the mirror's program lost u_eye";
    EXPECT_CONTAINS(prepared.error(), "envmap.frag (MODE 2)");
    EXPECT_CONTAINS(prepared.error(), "has no uniform u_eye");
}

TEST(LazyPrograms, TheFirstFrameCompilesWhatItDraws) {
    REQUIRE_GL();
    Result<ShaderSources> shaders = load_shaders();
    ASSERT_TRUE(shaders) << shaders.error();
    struct Case {
        Part part;
        float roughness;
        int programs;
    };
    // Part 1: the sphere's; 2 and 3: the sphere's and the background's; glossy: and the glossy
    // sphere's and the prefilter.
    for (const Case& c : {Case{Part::Sphere, 0.0f, 1}, Case{Part::Background, 0.0f, 2}, Case{Part::Mirror, 0.0f, 2},
                          Case{Part::Glass, 0.0f, 2}, Case{Part::Mirror, 0.5f, 4}}) {
        Frame frame;
        frame.part = c.part, frame.roughness = c.roughness;
        Result<Renderer> renderer = Renderer::create(*shaders, frame);
        ASSERT_TRUE(renderer) << renderer.error();
        EXPECT_EQ(renderer->built_programs(), c.programs) << "part " << int(c.part) << ", roughness " << c.roughness;
    }
    Result<Renderer> renderer = Renderer::create(*shaders, Frame{});
    ASSERT_TRUE(renderer) << renderer.error();
    EXPECT_EQ(renderer->built_programs(), 2) << "the default frame is part 3";
    Frame glass;
    glass.part = Part::Glass;
    ASSERT_TRUE(renderer->prepare(renderer->describe(glass)));
    EXPECT_EQ(renderer->built_programs(), 3) << "part 5's program, on first use";
    ASSERT_TRUE(renderer->reload_shaders(*shaders));
    EXPECT_EQ(renderer->built_programs(), 12) << "reload builds all: 7 modes, 4 glossy variants, the prefilter";
}

TEST(LazyPrograms, ABrokenPartFailsWhenFirstNeededAndReloadSaysSoAtOnce) {
    REQUIRE_GL();
    const ShaderSources broken = broken_in_glass_block();
    gl->renderer()->set_cube_map(test::random_cube_map(16, 631));
    Frame mirror = make_frame(Part::Mirror, kViews[0].eye, kViews[0].up, kViews[0].fovy, 5, 64);
    const Image expected = gl->draw(mirror);

    Result<Renderer> lazy = Renderer::create(broken, mirror);
    ASSERT_TRUE(lazy) << "part 3 does not need the glass block: " << lazy.error();
    lazy->set_cube_map(test::random_cube_map(16, 631));
    Frame glass = mirror;
    glass.part = Part::Glass;
    Status prepared = lazy->prepare(lazy->describe(glass));
    ASSERT_FALSE(prepared) << "the glass block is broken";
    EXPECT_CONTAINS(prepared.error(), "envmap.frag (MODE 4)");
    EXPECT_CONTAINS(prepared.error(), "failed to compile");
    EXPECT_CONTAINS(prepared.error(), "this_is_not_glsl");
    EXPECT_FALSE(lazy->prepare(lazy->describe(glass))) << "the failure is kept, not tried again and forgotten";
    // The renderer draws on: part 3 as before.
    Result<RenderTarget> target = RenderTarget::create(64, 64);
    ASSERT_TRUE(target) << target.error();
    target->bind();
    lazy->draw(lazy->describe(mirror));
    EXPECT_EQ(max_channel_difference(read_pixels(64, 64), expected), 0);

    EXPECT_FALSE(Renderer::create(broken, glass)) << "a first frame of part 5 needs the glass block";

    // reload_shaders checks every program: the broken glass block fails at once, and what was in
    // use stays in use.
    Result<ShaderSources> good = load_shaders();
    ASSERT_TRUE(good) << good.error();
    Result<Renderer> renderer = Renderer::create(*good, mirror);
    ASSERT_TRUE(renderer) << renderer.error();
    renderer->set_cube_map(test::random_cube_map(16, 631));
    Status reloaded = renderer->reload_shaders(broken);
    ASSERT_FALSE(reloaded);
    EXPECT_CONTAINS(reloaded.error(), "envmap.frag (MODE 4)");
    EXPECT_CONTAINS(reloaded.error(), "this_is_not_glsl");
    ASSERT_TRUE(renderer->prepare(renderer->describe(glass))) << "the good sources stay: " << renderer->prepare(renderer->describe(glass)).error();
    target->bind();
    renderer->draw(renderer->describe(mirror));
    EXPECT_EQ(max_channel_difference(read_pixels(64, 64), expected), 0);
}

TEST(LazyPrograms, WithoutThePrefilterShaderARoughSurfaceIsTheMirror) {
    REQUIRE_GL();
    Result<ShaderSources> shaders = load_shaders();
    ASSERT_TRUE(shaders) << shaders.error();
    ShaderSources two{shaders->vertex, shaders->fragment};  // as a shell that has no prefilter.frag
    Result<Renderer> renderer = Renderer::create(two);
    ASSERT_TRUE(renderer) << renderer.error();
    renderer->set_cube_map(test::random_cube_map(16, 641));
    Frame frame = make_frame(Part::Mirror, kViews[0].eye, kViews[0].up, kViews[0].fovy, 5, 64);
    Result<RenderTarget> target = RenderTarget::create(64, 64);
    ASSERT_TRUE(target) << target.error();
    target->bind();
    renderer->draw(renderer->describe(frame));
    const Image mirror = read_pixels(64, 64);
    frame.roughness = 0.6f;
    Status prepared = renderer->prepare(renderer->describe(frame));
    ASSERT_FALSE(prepared);
    EXPECT_CONTAINS(prepared.error(), "prefilter.frag");
    renderer->draw(renderer->describe(frame));
    EXPECT_EQ(max_channel_difference(read_pixels(64, 64), mirror), 0);
    EXPECT_TRUE(renderer->reload_shaders(two)) << "no prefilter source is no error for reload";
}

// ---------------------------------------------------------------------------------------------
// Golden images: each part with the default textures (textures/sky, textures/normalmap.png),
// 256x256, from an oblique view. ENVMAP_UPDATE_GOLDEN=1 rewrites them (after checking them against
// the reference, so that a broken render is never blessed).

// The tolerance, per part. The golden images were made with Debian 12's Mesa 22.3.6 llvmpipe; CI
// and other machines may run another Mesa, or a GPU through EGL, whose texture filtering has another
// precision (llvmpipe's 8-bit AoS path against its float SoA path is a fair model of the spread:
// GALLIVM_PERF=no_aos_sampling switches to the latter).
//   Parts 1-3 and 5: that switch changes nothing here; a level or two of cube filtering, and sharp sky
//   details (cloud edges, flowers) moving by a fraction of a texel, stay far inside 45 dB and a
//   largest difference of 32 levels.
//   Part 4: the bumpy mirror turns the normal map's filter precision into visible shifts of the
//   reflection: with that switch, 34.6 dB and a largest difference of 112 levels. So only PSNR is
//   bounded, at 30 dB. That still tells the default look apart from a flipped normal map (20.5 dB)
//   or a wrong tangent frame (26 dB); part 4's exact maths is checked by the reference tests.
struct GoldenTolerance {
    double min_psnr;
    int max_difference;
};
GoldenTolerance golden_tolerance(Part part) {
    return part == Part::BumpMirror ? GoldenTolerance{30.0, 255} : GoldenTolerance{45.0, 32};
}

std::string golden_path(Part part) {
    return std::string(ENVMAP_TEST_DIR) + "/render/golden/part" + std::to_string(int(part)) + ".png";
}

class Golden : public ::testing::TestWithParam<int> {};

TEST_P(Golden, DefaultTexturesMatchTheGoldenImage) {
    REQUIRE_GL();
    const Part part = Part(GetParam());
    Result<CubeMap> sky = load_cube_map(default_cubemap_dir());
    ASSERT_TRUE(sky) << sky.error();
    Result<Image> normal_map = load_image(default_normalmap());
    ASSERT_TRUE(normal_map) << normal_map.error();
    gl->renderer()->set_cube_map(*sky);
    gl->renderer()->set_normal_map(*normal_map);
    const Frame frame = make_frame(part, {1.2f, 0.8f, 2.5f}, {0.0f, 1.0f, 0.0f}, 45.0f, 6);
    const Image actual = gl->draw(frame);
    const std::string path = golden_path(part);
    const std::string name = "golden-part" + std::to_string(GetParam());

    const char* update = std::getenv("ENVMAP_UPDATE_GOLDEN");
    if (update && std::string(update) == "1") {
        const reference::Picture expected = reference::render(frame, *sky, *normal_map);
        const double db = psnr(actual, expected.nearest_allowed(actual), expected.mask);
        ASSERT_GE(db, kMinPsnr) << "not updating " << path << ": the render does not match the reference ("
                                << db << " dB); kept at " << keep(name + "-actual", actual);
        fs::create_directories(fs::path(path).parent_path());
        const Status written = write_png(path, actual);
        ASSERT_TRUE(written) << written.error();
        std::printf("[ updated  ] %s (%.2f dB against the reference)\n", path.c_str(), db);
        RecordProperty("updated", path);
        return;
    }

    Result<Image> golden = load_image(path);
    ASSERT_TRUE(golden) << golden.error() << "\n  (run with ENVMAP_UPDATE_GOLDEN=1 to create it; this render kept at "
                        << keep(name + "-actual", actual) << ")";
    ASSERT_EQ(golden->width, actual.width);
    ASSERT_EQ(golden->height, actual.height);
    const double db = psnr(actual, *golden);
    const int worst = max_channel_difference(actual, *golden);
    std::printf("[ psnr     ] %s: %.2f dB against the golden image (max diff %d)\n", name.c_str(), db, worst);
    const GoldenTolerance tolerance = golden_tolerance(part);
    const bool same = db >= tolerance.min_psnr && worst <= tolerance.max_difference;
    EXPECT_TRUE(same) << path << ": " << db << " dB (need " << tolerance.min_psnr << "), max channel difference "
                      << worst << " (allowed " << tolerance.max_difference << "); the render is kept at "
                      << keep(name + "-actual", actual)
                      << "; if the change is intended, run with ENVMAP_UPDATE_GOLDEN=1";
}

INSTANTIATE_TEST_SUITE_P(EveryPart, Golden, ::testing::Range(1, kPartCount + 1),
                         [](const ::testing::TestParamInfo<int>& info) { return "Part" + std::to_string(info.param); });

}  // namespace
}  // namespace envmap

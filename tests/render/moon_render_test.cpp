// Near things in the mirror (issue 24), the dynamic cube map: a second sphere, the moon
// (--moon), drawn with the background into a cube map at the mirror's centre each frame, which the
// mirror's exact lookups read. Drawn by the GL renderer on OSMesa, against the CPU reference's model
// of what a cube map at the centre can show (reference::render with the moon: the ray from the
// origin along r meets the moon or the environment), at 35 dB or more, for two moon positions: one
// in the main view and the mirror, one behind the eye, seen only in the mirror. The technique's own
// error, against true ray tracing (the ray from the surface point), is printed beside it.
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include "core/draw.hpp"
#include "render/gl_fixture.hpp"
#include "render/reference.hpp"
#include "support/test_support.hpp"

namespace envmap {
namespace {

using test::gl;
using test::keep;
using test::make_frame;

struct MoonPlace {
    const char* name;
    Moon moon;
    bool only_in_mirror;  // behind the eye: no eye ray meets it
};
// From the front-oblique eye (1.2, 0.8, 2.5): a moon beside and behind the sphere, one between
// the eye and the sphere (in front of it), and one behind the eye.
constexpr MoonPlace kMoons[] = {
    {"behind-the-sphere", {true, {-1.6f, 0.2f, -1.0f}, 0.5f}, false},
    {"in-front", {true, {0.37f, 0.73f, 1.55f}, 0.35f}, false},
    {"behind-the-eye", {true, {2.2f, 1.6f, 4.4f}, 0.8f}, true},
};

Frame moon_frame(Part part, const MoonPlace& place) {
    const test::Viewpoint& view = test::kViews[0];
    Frame frame = make_frame(part, view.eye, view.up, view.fovy, view.subdivisions);
    frame.moon = place.moon;
    return frame;
}

// The same faces as linear radiance in half floats, up to `scale` (an HDR environment).
CubeMap hdr_copy(const CubeMap& cube, double scale) {
    CubeMap hdr = cube;
    for (Image& face : hdr.faces) {
        face.half.resize(face.rgba.size());
        for (std::size_t i = 0; i < face.rgba.size(); ++i)
            face.half[i] = reference::double_to_half(i % 4 == 3 ? 1.0 : scale * std::pow(face.rgba[i] / 255.0, 2.2));
        face.rgba.clear();
    }
    return hdr;
}

// How many pixels of the two pictures differ by more than 8 in some channel (of those in `mask`, if
// one is given).
int pixels_apart(const Image& a, const Image& b, const std::vector<std::uint8_t>* mask = nullptr) {
    int count = 0;
    for (std::size_t p = 0; p * 4 < a.rgba.size(); ++p)
        for (int c = 0; c < 3 && (!mask || (*mask)[p]); ++c)
            if (std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c])) > 8) {
                ++count;
                break;
            }
    return count;
}

TEST(Moon, TheMirrorShowsTheMoonAsACubeMapAtItsCentreDoes) {
    REQUIRE_GL();
    const CubeMap cube = test::random_cube_map(16, 2404);
    gl->renderer()->set_cube_map(cube);
    for (const MoonPlace& place : kMoons) {
        const Frame frame = moon_frame(Part::Mirror, place);
        const Image actual = gl->draw(frame);
        const reference::Picture expected = reference::render(frame, cube, Image{});
        reference::Margins traced_margins;
        traced_margins.moon_from_surface = true;
        const reference::Picture traced = reference::render(frame, cube, Image{}, traced_margins);
        Frame moonless = frame;
        moonless.moon = Moon{};
        const reference::Picture without = reference::render(moonless, cube, Image{});

        const double db = test::psnr(actual, expected.image, expected.mask);
        const double db_traced = test::psnr(actual, traced.image, traced.mask);
        const std::string name = std::string("moon-") + place.name;
        const int moon_pixels = pixels_apart(expected.image, without.image);
        std::printf("[ moon     ] %-24s %6.2f dB against the centre's model over %5.1f%% of the pixels; %6.2f dB against "
                    "ray tracing; the moon changes %d pixels\n",
                    name.c_str(), db, 100.0 * expected.compared_fraction(), db_traced, moon_pixels);
        EXPECT_GE(db, 35.0) << name << ": kept at " << keep(name + "-actual", actual) << " and "
                            << keep(name + "-expected", expected.image);
        EXPECT_GT(expected.compared_fraction(), 0.85) << name;
        EXPECT_GT(moon_pixels, 150) << name << ": the moon must be seen";
        // Behind the eye, the moon is in the mirror alone: the picture without the mirror's
        // reflections (part 2's sphere) has no moon.
        Frame direct = frame;
        direct.part = Part::Background;
        moonless.part = Part::Background;
        const int direct_pixels = pixels_apart(reference::render(direct, cube, Image{}).image,
                                               reference::render(moonless, cube, Image{}).image);
        if (place.only_in_mirror) {
            EXPECT_EQ(direct_pixels, 0) << name;
        } else {
            EXPECT_GT(direct_pixels, 150) << name << ": the moon in the main view";
        }
        // The main view's moon, drawn by the renderer too.
        const Image actual_direct = gl->draw(direct);
        EXPECT_GE(test::psnr(actual_direct, reference::render(direct, cube, Image{}).image,
                             reference::render(direct, cube, Image{}).mask), 35.0)
            << name << ": part 2 kept at " << keep(name + "-part2", actual_direct);
    }
}

TEST(Moon, EveryMirrorOfPartsThreeToSixSeesIt) {
    REQUIRE_GL();
    const CubeMap cube = test::random_cube_map(16, 2405);
    const Image normal_map = test::random_normal_map(32, 16, 2406);
    gl->renderer()->set_cube_map(cube);
    gl->renderer()->set_normal_map(normal_map);
    for (const Part part : {Part::Sphere, Part::BumpMirror, Part::Glass, Part::Lit}) {
        Frame frame = moon_frame(part, kMoons[1]);
        frame.dispersion = part == Part::Glass ? 0.04f : 0.0f;
        const Image actual = gl->draw(frame);
        const reference::Picture expected = reference::render(frame, cube, normal_map);
        const double db = test::psnr(actual, expected.nearest_allowed(actual), expected.mask);
        const std::string name = std::string("moon-part") + std::to_string(int(part));
        std::printf("[ psnr     ] %-24s %6.2f dB over %5.1f%% of the pixels\n", name.c_str(), db,
                    100.0 * expected.compared_fraction());
        EXPECT_GT(expected.compared_fraction(), 0.8) << name;
        EXPECT_GE(db, 35.0) << name << ": kept at " << keep(name + "-actual", actual) << " and "
                            << keep(name + "-expected", expected.image);
    }
}

TEST(Moon, AnHdrEnvironmentKeepsItsRadianceInTheDynamicMap) {
    REQUIRE_GL();
    const CubeMap cube = hdr_copy(test::random_cube_map(16, 2407), 8.0);
    gl->renderer()->set_cube_map(cube);
    const Frame frame = moon_frame(Part::Mirror, kMoons[2]);
    const Image actual = gl->draw(frame);
    const reference::Picture expected = reference::render(frame, cube, Image{});
    const double db = test::psnr(actual, expected.image, expected.mask);
    std::printf("[ moon     ] hdr %6.2f dB, dynamic map in %s\n", db,
                gl->renderer()->dynamic_state().half_float ? "half floats" : "RGBA8");
    EXPECT_TRUE(gl->renderer()->dynamic_state().half_float);
    EXPECT_GE(db, 35.0) << "kept at " << keep("moon-hdr-actual", actual) << " and " << keep("moon-hdr-expected", expected.image);
}

// K faces a frame, round robin: a moon that moved is all there after 6 / K frames, not before.
TEST(Moon, KFacesAFrameCatchUpWithAMovedMoonRoundRobin) {
    REQUIRE_GL();
    const CubeMap cube = test::random_cube_map(16, 2408);
    gl->renderer()->set_cube_map(cube);  // a new environment: the next frame draws all six faces
    Frame frame = moon_frame(Part::Mirror, kMoons[0]);
    frame.dynamic_faces = 2;
    static_cast<void>(gl->draw(frame));
    int drawn = gl->renderer()->dynamic_state().faces_drawn;
    frame.moon = kMoons[2].moon;
    const reference::Picture expected = reference::render(frame, cube, Image{});
    Image last;
    for (int k = 1; k <= 3; ++k) {
        const Image actual = last = gl->draw(frame);
        const int faces = gl->renderer()->dynamic_state().faces_drawn - drawn;
        drawn += faces;
        const int wrong = pixels_apart(actual, expected.image, &expected.mask);
        const double db = test::psnr(actual, expected.image, expected.mask);
        std::printf("[ moon     ] frame %d after the moon moved, 2 faces a frame: %d faces drawn, %5d pixels apart, %6.2f dB\n",
                    k, faces, wrong, db);
        EXPECT_EQ(faces, 2);
        if (k == 1) {
            EXPECT_GT(wrong, 100) << "one frame after the move, four faces still hold the old moon";
        } else if (k == 3) {
            EXPECT_GE(db, 35.0) << "three frames of two faces draw all six: kept at " << keep("moon-round-robin", actual);
        }
    }
    frame.dynamic_faces = 6;  // every face drawn again: the same picture
    EXPECT_EQ(pixels_apart(last, gl->draw(frame)), 0);
}

}  // namespace
}  // namespace envmap

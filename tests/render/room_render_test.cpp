// Near things in the mirror (issue 24), box projection: the environment is a box room (--room)
// whose cube map was captured at a probe inside it (--probe), drawn by the GL renderer on OSMesa.
// - Against ray tracing: the room's six faces are rendered by the CPU reference from the probe
//   (reference::room_cube_map, the walls painted by a function of position); the mirror with box
//   projection then matches the reference's ray-traced reflection of the room (trace_room, no cube
//   map) at 35 dB or more, and without projection (the same faces as a cube map at infinity) it is
//   at least 8 dB further off. Both with the probe at the origin and with one 0.3-0.5 away from the
//   origin and from the box's centre.
// - Against the reference's formula (reference::render with the room): every look-up made from a
//   point, in parts 2 to 6 (the background from the eye, the mirrors, the glass's ways out from
//   where they leave the ball, part 6's specular).
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include "render/gl_fixture.hpp"
#include "render/reference.hpp"
#include "support/test_support.hpp"

namespace envmap {
namespace {

using test::gl;
using test::keep;
using test::make_frame;

// The walls, painted by position: smooth colours that change along every wall and between walls,
// slowly enough that 256² faces hold them (a cube map's bilinear filter is then all its error).
glm::dvec3 paint(const glm::dvec3& h) {
    return {0.5 + 0.4 * std::sin(1.7 * h.x + 0.5 * h.z + 0.3), 0.5 + 0.4 * std::sin(1.9 * h.y - 0.6 * h.x + 1.1),
            0.5 + 0.4 * std::cos(1.3 * h.z + 0.7 * h.y - 0.4)};
}

// A room not centred on the sphere: its centre is (0.5, 0.5, -0.25).
Frame room_frame(Part part, const test::Viewpoint& view, glm::vec3 probe) {
    Frame frame = make_frame(part, view.eye, view.up, view.fovy, view.subdivisions);
    frame.room = Room{true, {-3.0f, -2.0f, -4.0f}, {4.0f, 3.0f, 3.5f}};
    frame.probe = probe;
    return frame;
}

struct Probe {
    const char* name;
    glm::vec3 at;
};
// The origin; and 0.40 from the origin, 0.35 from the box's centre.
constexpr Probe kProbes[] = {{"probe-at-origin", {0.0f, 0.0f, 0.0f}}, {"probe-off-centre", {0.3f, 0.25f, -0.1f}}};

// The mask of the sphere's pixels alone: the mirror's reflection, not the background.
std::vector<std::uint8_t> sphere_pixels(const Frame& frame, const std::vector<std::uint8_t>& mask) {
    Frame sphere_only = frame;
    sphere_only.part = Part::Sphere;  // the clear colour where the sphere is not
    sphere_only.room = Room{};
    sphere_only.clear_colour = glm::vec3(1.0f, 0.0f, 1.0f);
    const reference::Picture outline = reference::render(sphere_only, reference::room_cube_map(frame, paint, 4), Image{});
    std::vector<std::uint8_t> out = mask;
    for (std::size_t p = 0; p < out.size(); ++p)
        if (outline.image.rgba[p * 4] == 255 && outline.image.rgba[p * 4 + 1] == 0 && outline.image.rgba[p * 4 + 2] == 255)
            out[p] = 0;
    return out;
}

TEST(Room, TheMirrorWithBoxProjectionIsTheRayTracedRoom) {
    REQUIRE_GL();
    for (const Probe& probe : kProbes) {
        for (const test::Viewpoint& view : test::kViews) {
            const Frame frame = room_frame(Part::Mirror, view, probe.at);
            gl->renderer()->set_cube_map(reference::room_cube_map(frame, paint, 256));
            const reference::Picture traced = reference::trace_room(frame, paint);
            const std::vector<std::uint8_t> mirror = sphere_pixels(frame, traced.mask);

            const Image projected = gl->draw(frame);
            Frame at_infinity = frame;
            at_infinity.room = Room{};
            const Image unprojected = gl->draw(at_infinity);
            const double db = test::psnr(projected, traced.image, mirror);
            const double db_without = test::psnr(unprojected, traced.image, mirror);
            const double db_whole = test::psnr(projected, traced.image, traced.mask);
            const std::string name = std::string("room-") + probe.name + "-" + view.name;
            std::printf("[ room     ] %-34s mirror %6.2f dB with box projection, %6.2f dB without; whole picture %6.2f dB\n",
                        name.c_str(), db, db_without, db_whole);
            EXPECT_GE(db, 35.0) << name << ": kept at " << keep(name + "-actual", projected) << " and "
                                << keep(name + "-traced", traced.image);
            EXPECT_GE(db - db_without, 8.0) << name << ": without projection kept at " << keep(name + "-unprojected", unprojected);
            EXPECT_GE(db_whole, 35.0) << name << ": the background too";
        }
    }
}

TEST(Room, EveryLookUpFromAPointIsTheReferencesBoxProjection) {
    REQUIRE_GL();
    const Image normal_map = test::random_normal_map(32, 16, 2402);
    gl->renderer()->set_normal_map(normal_map);
    for (const Part part : {Part::Background, Part::Mirror, Part::BumpMirror, Part::Glass, Part::Lit}) {
        for (const test::Viewpoint& view : test::kViews) {
            Frame frame = room_frame(part, view, kProbes[1].at);
            frame.dispersion = part == Part::Glass ? 0.04f : 0.0f;
            const CubeMap cube = reference::room_cube_map(frame, paint, 64);
            gl->renderer()->set_cube_map(cube);
            const Image actual = gl->draw(frame);
            const reference::Picture expected = reference::render(frame, cube, normal_map);
            const Image allowed = expected.nearest_allowed(actual);
            const double db = test::psnr(actual, allowed, expected.mask);
            const std::string name = std::string("room-part") + std::to_string(int(part)) + "-" + view.name;
            std::printf("[ psnr     ] %-28s %6.2f dB over %5.1f%% of the pixels\n", name.c_str(), db,
                        100.0 * expected.compared_fraction());
            EXPECT_GT(expected.compared_fraction(), 0.5) << name;
            EXPECT_GE(db, 40.0) << name << ": render kept at " << keep(name + "-actual", actual) << ", reference at "
                                << keep(name + "-expected", expected.image);
        }
    }
}

}  // namespace
}  // namespace envmap

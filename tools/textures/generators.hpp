// The generators of envmap-make-textures. Each computes its pixels in memory (opaque RGBA, or linear
// RGB floats for the HDR panorama); make_textures.cpp encodes and writes them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

#include "core/image.hpp"
#include "maths.hpp"

namespace envmap::textures {

// The six faces of the sky (sky.cpp): a sunny afternoon above a lake in a meadow, hills and snowy
// mountains all round; size x size each, rendered in parallel.
std::array<Image, 6> sky_faces(int size);

// One face of the debug cube map (debug_faces.cpp), 256x256: a colour per face, a grid, its label,
// a corner marker and the labels of its neighbours.
Image debug_face(int face);

// The hammered-metal normal map (normal_map.cpp), 512x256, for the sphere's (u, v).
Image hammered_metal_normals();

// The HDR showcase (sun_sky.cpp): a sunny sky as a width x height equirectangular panorama (three.js's
// convention, core/environment.hpp) of linear radiance, 3 floats a pixel, top row first: a sun disc
// of radiance ~3000 with its aureole, a blue sky (~0.4 to 2), cumulus with bright edges near the sun,
// dark land below the horizon (~0.05 to 0.3). Rendered in parallel, deterministically.
std::vector<float> sun_sky_panorama(int width, int height);
// The unit direction towards the centre of its sun.
dvec3 sun_sky_sun_direction();

// The default room (room.cpp), for box projection (--room, --probe): its corners and its probe,
// in metres, and its six faces rendered from the probe, size x size each. make_textures.cpp writes
// the corners and the probe beside the faces (room/room.txt), as options.
inline constexpr dvec3 kRoomMin{-4.0, -1.5, -5.0}, kRoomMax{4.0, 3.0, 4.0}, kRoomProbe{0.2, 0.1, -0.3};
std::array<Image, 6> room_faces(int size);

// The six faces of a cube map, each made by render(face) on a thread of its own (the faces are
// independent, and the result does not depend on the threads).
template <class Render>
std::array<Image, 6> faces_in_parallel(Render render) {
    std::array<Image, 6> faces;
    std::vector<std::thread> workers;
    for (int face = 0; face < 6; ++face) workers.emplace_back([&faces, &render, face] { faces[face] = render(face); });
    for (std::thread& worker : workers) worker.join();
    return faces;
}

// An opaque black image.
inline Image opaque_image(int width, int height) {
    Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4, 0)};
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
    return image;
}

// Sets pixel (x, y) from a colour in [0, 1] (clamped), alpha left opaque.
inline void set_pixel(Image& image, int x, int y, dvec3 c) {
    std::uint8_t* p = &image.rgba[(std::size_t(y) * image.width + x) * 4];
    p[0] = to_byte(c.x);
    p[1] = to_byte(c.y);
    p[2] = to_byte(c.z);
}

}  // namespace envmap::textures

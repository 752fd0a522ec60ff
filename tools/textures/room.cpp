// The default room (issue 24's box projection): a box room painted by a function of position on
// its walls, and its six faces rendered from the probe. A tiled floor, a light panel in the
// ceiling, four plaster walls of their own colours with a skirting board and a rail, a window with
// a sky and hills in the -Z wall, a door in the +X wall and a picture on the +Z wall. Each texel
// is the mean of 3x3 rays through it, so that the edges are antialiased; nothing is random.
#include <array>
#include <cmath>

#include "cube_face.hpp"
#include "generators.hpp"

namespace envmap::textures {
namespace {

// 1 inside [a, b], 0 outside, with edges `soft` wide.
double band(double x, double a, double b, double soft) {
    return glm::smoothstep(a - soft, a + soft, x) * (1.0 - glm::smoothstep(b - soft, b + soft, x));
}

// 1 inside the rectangle [x0, x1] x [y0, y1] of a wall's (u, v), with soft edges.
double rectangle(double u, double v, double u0, double u1, double v0, double v1, double soft) {
    return band(u, u0, u1, soft) * band(v, v0, v1, soft);
}

constexpr double kSoft = 0.01;  // metres of an edge's blur

// A wall's plaster with the skirting board and the rail, at height y.
dvec3 plaster(dvec3 colour, double y) {
    const double above_floor = y - kRoomMin.y;
    dvec3 c = lerp(colour, colour * 0.82, band(above_floor, 0.9, 0.95, kSoft));  // the rail
    return lerp(c, dvec3(0.30, 0.19, 0.11), 1.0 - glm::smoothstep(0.15 - kSoft, 0.15 + kSoft, above_floor));
}

// The window's view at (u, v) in metres across the -Z wall: a sky over green hills.
dvec3 outside(double u, double v) {
    const double hills = 0.55 + 0.18 * std::sin(1.7 * u + 0.6) + 0.07 * std::sin(4.3 * u + 1.9);
    const dvec3 sky = lerp(dvec3(0.80, 0.88, 0.95), dvec3(0.38, 0.60, 0.92), clamp01((v - 0.5) / 1.7));
    return lerp(sky, dvec3(0.32, 0.52, 0.26), 1.0 - glm::smoothstep(hills - kSoft, hills + kSoft, v));
}

dvec3 window_wall(double x, double y) {
    dvec3 c = plaster(dvec3(0.64, 0.71, 0.78), y);
    const double u0 = -1.6, u1 = 1.6, v0 = 0.2, v1 = 2.2, frame = 0.07;
    const double pane = rectangle(x, y, u0 + frame, u1 - frame, v0 + frame, v1 - frame, kSoft) *
                        (1.0 - band(x, -frame / 2, frame / 2, kSoft)) * (1.0 - band(y, 1.25 - frame / 2, 1.25 + frame / 2, kSoft));
    c = lerp(c, dvec3(0.93, 0.93, 0.91), rectangle(x, y, u0, u1, v0, v1, kSoft));  // the frame
    return lerp(c, outside(x, y - v0), pane);
}

dvec3 door_wall(double z, double y) {
    dvec3 c = plaster(dvec3(0.82, 0.64, 0.60), y);
    const double top = kRoomMin.y + 2.1;
    c = lerp(c, dvec3(0.90, 0.88, 0.84), rectangle(z, y, -1.15, 0.35, kRoomMin.y, top + 0.08, kSoft));  // the frame
    c = lerp(c, dvec3(0.45, 0.29, 0.17), rectangle(z, y, -1.05, 0.25, kRoomMin.y, top, kSoft));
    const double handle = std::hypot(z - 0.1, y - (kRoomMin.y + 1.0));
    return lerp(c, dvec3(0.85, 0.75, 0.35), 1.0 - glm::smoothstep(0.04 - kSoft, 0.04 + kSoft, handle));
}

dvec3 picture_wall(double x, double y) {
    dvec3 c = plaster(dvec3(0.62, 0.70, 0.56), y);
    c = lerp(c, dvec3(0.16, 0.12, 0.10), rectangle(x, y, -1.1, 1.1, 0.4, 1.8, kSoft));  // the frame
    const dvec3 stripes = lerp(dvec3(0.92, 0.62, 0.18), dvec3(0.18, 0.36, 0.62), 0.5 + 0.5 * std::sin(5.0 * (x + 0.5 * y)));
    return lerp(c, stripes, rectangle(x, y, -1.0, 1.0, 0.5, 1.7, kSoft));
}

dvec3 floor_tiles(double x, double z) {
    const double size = 0.5, grout = 0.012;
    const double fx = x / size - std::floor(x / size), fz = z / size - std::floor(z / size);
    const bool odd = (int(std::floor(x / size)) + int(std::floor(z / size))) % 2 != 0;
    const dvec3 tile = odd ? dvec3(0.62, 0.34, 0.22) : dvec3(0.86, 0.79, 0.66);
    const double edge = std::min(std::min(fx, 1.0 - fx), std::min(fz, 1.0 - fz)) * size;  // metres to the tile's edge
    return lerp(dvec3(0.36, 0.34, 0.31), tile, glm::smoothstep(grout - kSoft / 2, grout + kSoft / 2, edge));
}

dvec3 ceiling(double x, double z) {
    return lerp(dvec3(0.92, 0.90, 0.86), dvec3(1.0), rectangle(x, z, -0.8, 0.8, -0.8, 0.8, kSoft));
}

// What is painted where the ray from the probe along d meets the room.
dvec3 paint(dvec3 d) {
    double t = 1e30;
    int wall = 0;
    for (int k = 0; k < 3; ++k) {
        if (d[k] == 0.0) continue;
        const double tk = ((d[k] > 0.0 ? kRoomMax[k] : kRoomMin[k]) - kRoomProbe[k]) / d[k];
        if (tk < t) t = tk, wall = 2 * k + (d[k] > 0.0 ? 0 : 1);
    }
    const dvec3 h = kRoomProbe + t * d;
    switch (wall) {
        case 0: return door_wall(h.z, h.y);     // +X
        case 1: return plaster(dvec3(0.86, 0.76, 0.60), h.y);  // -X
        case 2: return ceiling(h.x, h.z);       // +Y
        case 3: return floor_tiles(h.x, h.z);   // -Y
        case 4: return picture_wall(h.x, h.y);  // +Z
        default: return window_wall(h.x, h.y);  // -Z
    }
}

}  // namespace

std::array<Image, 6> room_faces(int size) {
    return faces_in_parallel([size](int face) {
        Image image = opaque_image(size, size);
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                dvec3 sum(0.0);
                for (int j = 0; j < 3; ++j)
                    for (int i = 0; i < 3; ++i)
                        sum += paint(face_direction(face, 2.0 * (x + (i + 0.5) / 3.0) / size - 1.0,
                                                    2.0 * (y + (j + 0.5) / 3.0) / size - 1.0));
                set_pixel(image, x, y, sum / 9.0);
            }
        return image;
    });
}

}  // namespace envmap::textures

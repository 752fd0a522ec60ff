// The plain description of one frame: everything the renderer needs to draw it, nothing more.
// Every shell (web, desktop, headless) turns its inputs into a Frame; the renderer draws it.
#pragma once

#include "camera.hpp"

#include <glm/vec3.hpp>

namespace envmap {

// The four week-7 exercises.
enum class Part : int {
    Sphere = 1,      // W07P1: sphere coloured by the cube map, looked up with its world normal
    Background = 2,  // W07P2: adds the far-plane background quad, looked up through M_tex
    Mirror = 3,      // W07P3: the sphere reflects: lookup reflect(p_w - e, n_w)
    BumpMirror = 4,  // W07P4: the mirror with a normal map rotated to world space
};
constexpr int kPartCount = 4;

// "W07P3", "mirror sphere": used in window titles, the page and messages.
const char* part_code(Part part);
const char* part_title(Part part);

// Subdivision levels of the tetrahedron that the renderer accepts (4*4^L triangles).
constexpr int kMinSubdivisions = 0;
constexpr int kMaxSubdivisions = 8;

struct Frame {
    Part part = Part::Mirror;
    Camera camera;
    int width = 512;
    int height = 512;
    int subdivisions = 6;
    // W07P1 has no background quad: what is behind the sphere is this colour.
    glm::vec3 clear_colour{0.09f, 0.10f, 0.12f};
};

}  // namespace envmap

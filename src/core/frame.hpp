// The plain description of one frame: everything the renderer needs to draw it, nothing more.
// Every shell (web, desktop, headless) turns its inputs into a Frame; the renderer draws it.
#pragma once

#include "camera.hpp"

#include <glm/vec3.hpp>

namespace envmap {

// The four week-7 exercises, and one beyond them.
enum class Part : int {
    Sphere = 1,      // W07P1: sphere coloured by the cube map, looked up with its world normal
    Background = 2,  // W07P2: adds the far-plane background quad, looked up through M_tex
    Mirror = 3,      // W07P3: the sphere reflects: lookup reflect(p_w - e, n_w)
    BumpMirror = 4,  // W07P4: the mirror with a normal map rotated to world space
    Glass = 5,       // beyond week 7: a solid glass ball, refracted in and out, with Fresnel and dispersion
};
constexpr int kPartCount = 5;

// "W07P3", "mirror sphere" ("Glass", "glass sphere" for part 5): used in window titles, the page
// and messages.
const char* part_code(Part part);
const char* part_title(Part part);

// The glass of part 5 and the surface of parts 3-5, as the options, the URL and the viewer take them.
constexpr float kMinIor = 1.0f;         // index of refraction eta
constexpr float kMaxIor = 3.0f;
constexpr float kMaxDispersion = 0.2f;  // S: red, green and blue see eta - S, eta, eta + S (eta - S >= 1)
constexpr float kMaxRoughness = 1.0f;   // GGX roughness r, alpha = r^2; 0 is the exact mirror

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

    // Part 5, the glass ball: the index of refraction eta, the dispersion S (the red, green and blue
    // channels use eta - S, eta and eta + S, both for the Fresnel term and for the way through; eta - S
    // is at least 1), and Schlick's Fresnel term on (reflection and transmission mixed) or off (the
    // transmitted colour alone).
    float ior = 1.5f;
    float dispersion = 0.0f;
    bool fresnel = true;
    // Parts 3-5: the roughness of the surface. 0 is the exact mirror (and exact glass); above 0 the
    // sphere's lookups read the environment prefiltered with the GGX lobe.
    float roughness = 0.0f;
    // Trilinear filtering (mipmaps) of the environment; off as in the course, where a minified
    // environment sparkles.
    bool mipmaps = false;
};

// Whether the frame's sphere is drawn glossy (roughness above 0 on a part that reflects).
inline bool glossy(const Frame& frame) {
    return frame.roughness > 0.0f && (frame.part == Part::Mirror || frame.part == Part::BumpMirror ||
                                      frame.part == Part::Glass);
}

}  // namespace envmap

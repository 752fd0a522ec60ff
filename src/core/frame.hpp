// The plain description of one frame: everything the renderer needs to draw it, nothing more.
// Every shell (web, desktop, headless) turns its inputs into a Frame; the renderer draws it.
#pragma once

#include "camera.hpp"

#include <glm/vec3.hpp>

namespace envmap {

// The four week-7 exercises, and two beyond them.
enum class Part : int {
    Sphere = 1,      // W07P1: sphere coloured by the cube map, looked up with its world normal
    Background = 2,  // W07P2: adds the far-plane background quad, looked up through M_tex
    Mirror = 3,      // W07P3: the sphere reflects: lookup reflect(p_w - e, n_w)
    BumpMirror = 4,  // W07P4: the mirror with a normal map rotated to world space
    Glass = 5,       // beyond week 7: a solid glass ball, refracted in and out, with Fresnel and dispersion
    Lit = 6,         // beyond week 7: a ball of any material lit by the environment (core/lighting.hpp)
};
constexpr int kPartCount = 6;
// The part the course page opens on (its address's part= says another).
constexpr Part kPagePart = Part::Mirror;

// "W07P3", "mirror sphere" ("Glass", "glass sphere" for part 5; "Light", "environment as light" for
// part 6): used in window titles, the page and messages.
const char* part_code(Part part);
const char* part_title(Part part);
// What the course page calls each part beside its title: "W07P1" to "W07P4", "Part 5", "Part 6".
const char* part_label(Part part);

// The glass of part 5 and the surface of parts 3-5, as the options, the URL and the viewer take them.
constexpr float kMinIor = 1.0f;         // index of refraction eta
constexpr float kMaxIor = 3.0f;
constexpr float kMaxDispersion = 0.2f;  // S: red, green and blue see eta - S, eta, eta + S (eta - S >= 1)
constexpr float kMaxRoughness = 1.0f;   // GGX roughness r, alpha = r^2; 0 is the exact mirror
// One key press's (or a slider's) step of each (Viewer::step_ior and the others; the option table's).
constexpr float kIorStep = 0.05f;
constexpr float kDispersionStep = 0.01f;
constexpr float kRoughnessStep = 0.05f;
constexpr float kMetallicStep = 0.05f;

// Subdivision levels of the tetrahedron that the renderer accepts (4*4^L triangles).
constexpr int kMinSubdivisions = 0;
constexpr int kMaxSubdivisions = 8;

// How the environment's values become the screen's (--tonemap, tonemap=). HDR sources are linear
// radiance L, shown as srgb_encode(tonemap(2^exposure * L)) per channel. 8-bit sources are shown as
// stored unless an exposure other than 0 or a tone map is given; then their values are decoded from
// sRGB to linear first and shown the same way. Auto: aces for HDR sources, nothing for 8-bit ones.
enum class Tonemap : int {
    Auto = 0,
    Aces = 1,      // Narkowicz 2015: x(2.51x + 0.03) / (x(2.43x + 0.59) + 0.14), clamped to [0, 1]
    Reinhard = 2,  // x / (1 + x)
    Clamp = 3,     // min(1, x)
};
constexpr float kMinExposure = -16.0f;  // EV, stops
constexpr float kMaxExposure = 16.0f;
constexpr float kExposureStep = 0.5f;  // EV per press of [ or ]

// What the picture shows (--view, view=): the shaded picture, or a debug view of every lookup of
// the environment: its direction d as colour 0.5 + 0.5 d, or which face it lands on (face_colour in
// cubemap.hpp); in part 4, uv shows the normal map's (u, v) as (u, v, 0). In part 5 the direction
// and face views show the refracted exit ray t2 (of the green channel).
enum class View : int { Shaded = 0, Direction = 1, Face = 2, Uv = 3 };

// Part 6 (core/lighting.hpp): what is drawn (--lighting): both terms, the Lambert term alone, the
// specular term alone, or the DFG table over the frame; and how the spherical-harmonic series of
// the irradiance is cut off (--sh-window): exactly (negative values clamped at 0), or with Hanning's
// window, which rings less under a bright sun.
enum class Lighting : int { Both = 0, Diffuse = 1, Specular = 2, Dfg = 3 };
enum class ShWindow : int { None = 0, Hanning = 1 };

// Near things in the mirror (--room, --probe): the environment is an axis-aligned box room with
// these corners in world space, its cube map captured at `probe` inside it. Every look-up made from
// a point p along d (the mirror, the glass, part 6's specular; the background from the eye) then
// reads the cube map in the direction from the probe to where the ray leaves the box (box
// projection, a parallax-corrected local cube map), not d itself. Off: the cube map is the world at
// infinity, as in the course. The shaders' toward() is the formula: the ray leaves the box at
// p + t d, t the nearest of the three far slabs, max((min - p) / d, (max - p) / d) per axis.
struct Room {
    bool on;
    glm::vec3 min, max;  // the corners, min < max on every axis (when on)
};
// Whether p is inside the room's box by more than `margin` on every axis.
inline bool inside(const Room& room, const glm::vec3& p, float margin = 0.0f) {
    for (int k = 0; k < 3; ++k)
        if (!(p[k] > room.min[k] + margin && p[k] < room.max[k] - margin)) return false;
    return true;
}

// Near things in the mirror (--moon): a second sphere, the moon, of `radius` at `centre`, lit as part
// 1 lights its sphere (the environment looked up with the moon's own normal). Each frame draws the
// background and the moon into a dynamic cube map at the mirror's centre (the origin), and the
// mirror's exact lookups (parts 3-6 at roughness 0) read that map instead of the environment; the
// main view draws the moon too. Off: no moon, as in the course.
struct Moon {
    bool on;
    glm::vec3 centre;
    float radius;  // above 0 (when on)
};
// The dynamic cube map's texels a side (--dynamic-size), and how many of its faces are drawn again
// each frame, round robin (--dynamic-faces-per-frame; a still always has all six).
// While the animation runs the moon orbits the y axis at this speed (Viewer::advance), faster than
// the eye (kOrbitAnimationSpeed, 0.5).
constexpr float kMoonOrbitSpeed = 0.8f;  // radians per second
constexpr int kMinDynamicSize = 16;
constexpr int kMaxDynamicSize = 2048;

// The option values, for the options and messages: "aces", "reinhard", "clamp" ("auto" for Auto);
// "shaded", "direction", "face", "uv"; "both", "diffuse", "specular", "dfg"; "none", "hanning".
const char* tonemap_name(Tonemap tonemap);
const char* view_name(View view);
const char* lighting_name(Lighting lighting);
const char* sh_window_name(ShWindow window);

// The colour of cube face `face` (GL order: +X, -X, +Y, -Y, +Z, -Z) in the face view: six flat,
// distinct colours whose channels are multiples of 0.2, so that 8 bits hold them exactly (k * 51).
// shaders/envmap.frag has the same numbers (FACE_COLOURS). The face is the GL major-axis rule's,
// ties going to x before y before z, and 0 to the positive face.
glm::vec3 face_view_colour(int face);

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

    // Part 6: glTF's metallic-roughness material (with `roughness` above): the base colour, linear
    // 0-1, and how metallic it is, 0-1; what is drawn; the environment as a white furnace (a constant
    // radiance of 1); the spherical harmonics' window.
    glm::vec3 base_color{0.8f, 0.1f, 0.1f};
    float metallic = 0.0f;
    Lighting lighting = Lighting::Both;
    bool furnace = false;
    bool grid = false;  // part 6's material grid (--grid; core/lighting.hpp's grid_cells)
    ShWindow sh_window = ShWindow::None;

    // The box room and the point its cube map was captured at (see Room).
    Room room{};  // off
    glm::vec3 probe{0.0f};
    // The moon and its dynamic cube map (see Moon).
    Moon moon{};  // off
    int dynamic_size = 256;
    int dynamic_faces = 6;

    // Exposure (EV) and tone map of the environment's values; the debug view.
    float exposure = 0.0f;
    Tonemap tonemap = Tonemap::Auto;
    View view = View::Shaded;
};
// Every default of a Frame, as data: SceneOptions copies its frame from here. In the page's first
// frame that is one copy, where Frame's constructor was 326 B of stores.
inline constexpr Frame kDefaultFrame{};

// Whether the environment's values are tone mapped (see Tonemap), and with which curve.
inline bool tone_mapped(const Frame& frame, bool hdr_source) {
    return hdr_source || frame.tonemap != Tonemap::Auto || frame.exposure != 0.0f;
}
inline Tonemap effective_tonemap(const Frame& frame) {
    return frame.tonemap == Tonemap::Auto ? Tonemap::Aces : frame.tonemap;
}

// Whether the frame's sphere is drawn glossy (roughness above 0 on a part that reflects; part 6's
// material grid, whose balls have every roughness).
inline bool glossy(const Frame& frame) {
    const bool rough = frame.roughness > 0.0f || (frame.grid && frame.part == Part::Lit);  // the grid's balls are
    return rough && (frame.part == Part::Mirror || frame.part == Part::BumpMirror || frame.part == Part::Glass ||
                     frame.part == Part::Lit);
}

}  // namespace envmap

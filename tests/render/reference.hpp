// An independent CPU reference of the four week-7 pictures and the glass sphere of part 5, and the
// brute-force integral that glossy reflections approximate, for the render tests.
//
// It shares nothing with the renderer but the plain inputs (Frame, CubeMap, Image): no shaders, no
// glm::lookAt, no envmap::texture_matrix, no mesh. It shoots a ray through the centre of every
// pixel, intersects the exact unit sphere, and looks the cube map up with the GL spec's major-axis
// table and bilinear filtering, in double precision.
//
// Beside the picture it returns a mask of the pixels it can vouch for. Left out are
//   - silhouette pixels (the pixel's corners do not all agree on sphere or background);
//   - pixels whose bilinear footprint of a cube lookup reaches within `face_edge_texels` of a face
//     edge: the renderer filters across faces there (seamless), the reference clamps inside a face;
//   - for part 4, pixels whose normal lies within `frame_flip_z` of the plane z = 0: the slides'
//     rotate_to_normal switches sign(n.z) there, so the bumped normal is discontinuous, and a tiny
//     difference between the mesh's normal and the true one picks the other side.
// Nothing else: the normal map's u seam and poles need no exclusion (REPEAT in u and CLAMP in v
// are modelled, and measured to match), nor do grazing angles on the mirror.
//
// Part 5 follows the formulas in double precision: i = the unit eye ray, n = the hit
// point's normal (= the point); r = reflect(i, n); t1 = refract(i, n, 1/eta); the chord to
// p2 = n - 2 (n.t1) t1; t2 = refract(t1, -p2, eta) (reflect(t1, -p2) should that be 0); Schlick's
// F = F0 + (1 - F0)(1 - cos)^5 with cos = -i.n and F0 = ((eta - 1)/(eta + 1))^2; the colour
// F C(r) + (1 - F) C(t2), or C(t2) with Fresnel off; with dispersion S, red, green and blue each
// use their own eta (eta - S, eta, eta + S) for F and t2. Each lookup that counts is subject to the
// face-edge margin above. The roughness is not modelled here (see GgxIntegral).
//
// The reference draws what the frame asks for with mipmaps off; mipmaps are tested otherwise (on a
// magnified view they change nothing, on a minified one they smooth).
//
// For part 4 it also returns the range of colours that an 8-bit filtered normal map allows
// (Margins::normal_map_precision); compare with Picture::nearest_allowed.
//
// Exposure and tone maps, as the issue words them: HDR faces (half floats) are linear radiance L,
// shown as srgb_encode(curve(2^EV L)) per channel; 8-bit faces are shown as stored unless an
// exposure other than 0 or a tone map is given, and then every lookup's filtered value is decoded
// from sRGB first (before Fresnel's mix). The clear colour of part 1 is never tone mapped. The debug
// views (Frame::view) replace the colour of every pixel that shows the environment: direction
// 0.5 + 0.5 d of the lookup direction d, face the core's face_view_colour of the major-axis face, uv
// (part 4) the normal map's (fract(u), v, 0); part 5 shows the green channel's exit ray t2. They
// are not tone mapped. Pixels too close to a face edge (face view) or to the normal map's u seam
// (uv view) to tell are left out (Margins).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/cubemap.hpp"
#include "core/frame.hpp"
#include "core/image.hpp"

namespace envmap::reference {

struct Margins {
    // Distance, in texels, from a face edge within which a cube lookup's footprint is not trusted.
    // 0.5 is exactly where bilinear filtering starts to need the neighbouring face. The renderer's
    // lookup direction differs slightly (mesh normals, float precision), but no wider margin was
    // needed: 0.75 texels gained under 0.5 dB and cost 5% of the pixels.
    double face_edge_texels = 0.5;
    // Part 4: |n.z| below this is too close to rotate_to_normal's sign switch (0 costs ~1 dB).
    double frame_flip_z = 1e-3;
    // Part 4: how far the filtered normal-map value c (0..1 per channel) may be off. llvmpipe
    // filters 8-bit textures in 8-bit fixed point (its AoS path: 8-bit weights, 8-bit result), so
    // c is only good to about one step, and a reflection off a bumpy mirror turns that into a visible
    // shift of the cube lookup. The reference evaluates c at the corners of this box around the
    // exact value and allows any colour in between (see Picture::low/high).
    double normal_map_precision = 1.0 / 255.0;
    // The face view: (s, t) within this of a face edge (0..1 across the face) could be either face.
    double face_view_edge = 2e-3;
    // The uv view: fract(u) within this of 0 or 1 (the normal map's seam) could be either side.
    double uv_seam = 5e-3;
    // The moon (Frame::moon): a lookup whose ray passes within this many texels of the dynamic
    // cube map (Frame::dynamic_size a side) of the moon's outline could be either.
    double moon_outline_texels = 2.0;
    // The moon: the mirror's lookups meet it from the sphere's surface point (true ray tracing, to
    // measure the technique's own error), not from its centre (what a cube map there shows).
    bool moon_from_surface = false;
};

// sRGB's piecewise curve (IEC 61966-2-1), both ways.
double srgb_encode(double linear);
double srgb_decode(double encoded);
// The tone curves of Tonemap (Aces: Narkowicz 2015, clamped to [0, 1]; Reinhard; Clamp).
double tone_curve(Tonemap tonemap, double x);
// What the screen shows for the linear value x at this exposure (EV) and tone map (Auto: aces):
// srgb_encode(curve(2^EV x)), 0..1.
double displayed(double x, double exposure, Tonemap tonemap);

// IEEE binary16 bits to their value, and a value to the nearest bits (round to nearest even; the
// test's environments are built with it).
double half_to_double(std::uint16_t bits);
std::uint16_t double_to_half(double value);

struct Picture {
    Image image;                     // the exact picture, top row first like read_pixels
    std::vector<std::uint8_t> mask;  // 1 where the pixel is compared, one byte per pixel
    // Per channel, the darkest and brightest colour that the filter precision above allows (equal to
    // `image` where there is no such uncertainty: parts 1-3, the background).
    Image low, high;
    double compared_fraction() const;
    // `actual` moved, per channel, to the nearest colour allowed by low/high: what `actual` is
    // compared with. Identical to `image` for parts 1-3.
    Image nearest_allowed(const Image& actual) const;
};

// The look-ups as a student may get them wrong (core/mistakes.hpp), each from its own formula here,
// for the tests that a picture's likely mistake is named from a picture not made by the renderer.
struct Mistaken {
    // view-not-inverted: the background's direction from M_tex built with V, not V^-1: the view's
    // rotation applied twice to the eye ray, R_V (R_V d).
    bool view_not_inverted = false;
    // The look-ups of parts 3 and 4 (shaders/mistakes.frag's), with i = p - e and n the (bumped) normal:
    bool eye_reversed = false;            // i = e - p
    bool reflect_arguments_swapped = false;  // reflect(n, i/|i|) = n - 2 (i.n) i / |i|^2
    bool normal_lookup = false;           // n itself
    bool normal_map_not_rotated = false;  // part 4: n = normalize(2c - 1)
    bool normal_map_not_decoded = false;  // part 4: n = normalize(rotate_to_normal(n, c))
};

// The picture of `frame` (part, camera, size, clear colour) with these textures. The normal map is
// only used for part 4; it is given as decoded (top row first) and sampled as the renderer uploads
// it (row-flipped: GL's t = 0 is the image's bottom row).
Picture render(const Frame& frame, const CubeMap& cube_map, const Image& normal_map, const Margins& margins = {},
               const Mistaken& mistaken = {});

// The direction GLSL's refract(i, n, eta) gives (unit i and n): zero for total internal reflection.
glm::dvec3 refract(const glm::dvec3& i, const glm::dvec3& n, double eta);
// The way out of the unit ball at the origin for the unit ray i entering at n, glass of index eta.
glm::dvec3 through_ball(const glm::dvec3& i, const glm::dvec3& n, double eta);
// Schlick's reflected fraction for cos theta = -i.n.
double schlick(double eta, double cos_theta);

// W07P4's two mappings, the C++ twins of envmap.frag's and envmap.wgsl's (the project has no other):
// the slides' tangent-to-world rotation (the frame [t b n] built from n alone, applied to v) and
// the spherical inverse mapping of a unit normal, u = 1 - atan(z, x) / 2pi, v = acos(y) / pi, with
// its inverse (sin(pi v) cos(2pi(1-u)), cos(pi v), sin(pi v) sin(2pi(1-u))).
glm::dvec3 rotate_to_normal(const glm::dvec3& n, const glm::dvec3& v);
glm::dvec2 spherical_uv(const glm::dvec3& n);
glm::dvec3 spherical_direction(const glm::dvec2& uv);

// Glossy reflections, exactly: the GGX lobe of the split-sum approximation (n = v = the reflected
// direction r) integrated by brute force over the whole sphere of directions,
//     P(r) = sum of L(l) D(h) (r.l) dw / sum of D(h) (r.l) dw over the l with r.l > 0,
//     h = normalize(r + l), D(h) = alpha^2 / (pi ((r.h)^2 (alpha^2 - 1) + 1)^2), alpha = roughness^2,
// with L the cube map's bilinear lookup (as sample_cube) at `points_per_side`^2 points of each face
// (each of solid angle dw). No importance sampling, no mipmaps: what the renderer estimates.
class GgxIntegral {
public:
    GgxIntegral(const CubeMap& cube_map, int points_per_side);
    glm::dvec3 at(const glm::dvec3& r, double roughness) const;
    bool hdr() const { return hdr_; }  // of linear radiance (half-float faces)

private:
    bool hdr_ = false;
    std::vector<glm::dvec3> directions_, colours_;
    std::vector<double> solid_angles_;
};

// Part 3 with a roughness above 0: the integral at the reflected direction of every `stride`-th
// pixel (x and y) of the sphere whose corners all hit it, with the mask set there alone. Tone
// mapped as the frame asks (an 8-bit environment's integral decoded from sRGB, as the renderer
// decodes its prefiltered lookup).
Picture render_glossy_mirror(const Frame& frame, const GgxIntegral& integral, int stride);

// Near things in the mirror (issue 24): with Frame::room on, render() reads every lookup made from
// a point as box projection has it. The ray from p (inside the box) along d leaves the room at
// h = p + t d, t = min over the axes k with d_k != 0 of (d_k > 0 ? max_k - p_k : min_k - p_k) / d_k,
// and the cube map, captured at the probe, is read in the direction h - probe. The points: the
// sphere's hit point (the mirror, the bumpy mirror, part 6's specular, the glass's reflection),
// where each of the glass's ways out leaves the ball (p2), and the eye (the background).
glm::dvec3 room_exit(const Room& room, const glm::dvec3& p, const glm::dvec3& d);
glm::dvec3 room_lookup(const Frame& frame, const glm::dvec3& p, const glm::dvec3& d);

// A room painted by a function of position on its walls: what the ray tracer below sees.
using Paint = glm::dvec3 (*)(const glm::dvec3& point);
// The room's cube map, rendered from the frame's probe: 8-bit faces of `size` texels a side in GL's
// order and orientation, each texel paint(h) (0..1, stored as is) at the point h that the ray from
// the probe through its centre meets.
CubeMap room_cube_map(const Frame& frame, Paint paint, int size);
// The mirror of part 3 in the room, ray traced: a pixel that hits the unit sphere shows paint() where
// the reflected ray from the hit point meets the walls, one that misses where the eye ray meets
// them; no cube map. Shown as stored (the frame's tone map is not applied). The mask leaves out the
// silhouette, as render()'s.
Picture trace_room(const Frame& frame, Paint paint);

// Near things in the mirror (issue 24), the moon: with Frame::moon on, render() draws the moon in
// the main view (a pixel whose eye ray meets it before the sphere shows the environment looked up
// with the moon's normal, as part 1 shows its sphere), and reads every lookup of the mirror (parts
// 3-6) as a cube map at the mirror's centre can show it: the ray from the origin along the lookup
// direction r meets the moon (its colour, as above) or not (the environment in r). The distance
// along the ray, or where the ray starts: t of the nearest hit of the ball (centre, radius), or -1.
double hit_ball(const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec3& centre, double radius);

// One cube-map lookup as the GL spec describes it, with clamp-to-edge inside the chosen face.
struct CubeSample {
    glm::dvec3 colour;       // 0..1 (8-bit faces, as stored), or linear radiance (HDR faces)
    int face = 0;            // GL order, +X first
    double s = 0, t = 0;     // face coordinates, 0..1
    double edge_texels = 0;  // distance of (s, t) to the nearest face edge, in texels
};
CubeSample sample_cube(const CubeMap& cube_map, const glm::dvec3& direction);

// The face and (s, t) of the GL spec's major-axis table, without sampling.
void cube_face_coordinates(const glm::dvec3& direction, int& face, double& s, double& t);

// Bilinear sample of an image at normalized (u, v) with GL's texel centres at (i + 0.5) / size.
// Rows are indexed as GL's t: row j of `image` is t index j. Wrap: REPEAT if `repeat_u`, otherwise
// clamp to edge; v always clamps.
glm::dvec3 sample_bilinear(const Image& image, double u, double v, bool repeat_u);

}  // namespace envmap::reference

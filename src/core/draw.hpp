// What a frame draws, worked out once for every renderer: the GL renderer (src/gl) and the
// page's WebGPU renderer (web/webgpu.js, which gets these bytes from the wasm as they are). Which
// lookup the sphere uses, whether the background quad is drawn, the matrices, and the values of
// the shaders' uniforms (shaders/envmap.frag and shaders/envmap.wgsl). Platform-free.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "camera.hpp"  // ClipDepth
#include "frame.hpp"
#include "lighting.hpp"

namespace envmap {

// ClipDepth (camera.hpp, through frame.hpp): GL's clip depth runs from -1 to 1, WebGPU's from 0 to
// 1; the projection, and M_tex from its inverse, are built for the one that draws.

// The MODE values of shaders/envmap.frag and envmap.wgsl: what the cube map is looked up with.
// Lit: part 6's ball of a material lit by the environment; Dfg: part 6's DFG table over the frame,
// drawn with the background's quad.
enum class LookupMode : std::int32_t { Normal = 0, Background = 1, Mirror = 2, BumpMirror = 3, Glass = 4, Lit = 5, Dfg = 6 };

// The uniforms of one draw, laid out as envmap.wgsl's `struct Uniforms` (WGSL's alignment: every
// mat4x4<f32> and vec4<f32> on 16 bytes; 480 bytes in all), so that the page copies them into a
// uniform buffer as they are. The GL renderer sets the same values one by one.
// It has no initializers of its own: DrawDescription's `uniforms{}` makes every field zero (one
// memset in the page's code), and describe_draw sets each one that a drawn mode reads.
struct DrawUniforms {
    glm::mat4 view;                // the sphere's; the background quad is drawn with identity
    glm::mat4 projection;          // for the ClipDepth asked for
    glm::mat4 texture_matrix;      // the background's M_tex = [(V^-1)3x3 0; 0 0] * P^-1 (the sphere's is I)
    glm::vec4 eye;                 // xyz: the eye e
    glm::vec4 ior;                 // xyz: eta - S, eta, eta + S (part 5); w: Fresnel 1 or 0
    glm::vec4 clear_colour;        // rgb, a = 1: what part 1 shows behind the sphere
    float exposure;                // 2^EV
    std::int32_t tonemap;          // 0: shown as stored; else Tonemap (aces 1, reinhard 2, clamp 3)
    std::int32_t decode_srgb;      // 1: an 8-bit environment tone mapped, each lookup decoded first
    std::int32_t sphere_view;      // View of the sphere's draw (uv only where the normal map is used)
    std::int32_t background_view;  // View of the background's draw (never uv)
    float glossy_lod;              // a glossy draw's level of the glossy map: roughness * (kGlossyLevels - 1)
    // Part 6 (core/lighting.hpp): what is drawn (Lighting: both, diffuse or specular), the roughness
    // the DFG table is read at, the material (rgb: the base colour, linear; a: metallic), and the
    // spherical-harmonic coefficients of the irradiance over pi, E(n) / pi (xyz; the window applied).
    std::int32_t lighting;
    float roughness;
    glm::vec4 material;
    glm::vec4 irradiance[kShCount];
    // The box room's corners and its cube map's probe (xyz), for the draws whose DrawCall::room is 1.
    glm::vec4 room_min, room_max, probe;
};
static_assert(sizeof(DrawUniforms) == 480, "the layout of envmap.wgsl's struct Uniforms");

// The texture units (GL) a draw samples; the WebGPU bindings are kWgslBindings (shader_interface.hpp).
// Dynamic is no unit of its own: a draw with its bit reads the dynamic cube map (DynamicMap below)
// where it would read the environment, on unit 0.
enum class TextureUnit : std::int32_t { CubeMap = 0, NormalMap = 1, Glossy = 2, Dfg = 3, Dynamic = 4 };
constexpr std::int32_t texture_bit(TextureUnit unit) { return std::int32_t(1) << std::int32_t(unit); }

// The glossy environment (roughness above 0 on parts 3-5): the cube map prefiltered with the GGX lobe
// into kGlossyLevels mip levels, level k holding roughness k / (kGlossyLevels - 1).
// Level 0 is kGlossyBaseSize texels a side, halved at each level. Every renderer draws it alike,
// from the same sample pattern (shaders/prefilter.frag and its twin prefilter.wgsl).
constexpr int kGlossyLevels = 7;
constexpr int kGlossyBaseSize = 256;
// Samples of the GGX lobe per texel, by level (level 0 is the mirror: one lookup). With filtered
// importance sampling the narrow lobes need few; the wide ones need more (at r = 1, 64 samples
// were 36 dB from the exact integral, 512 are 38-46 dB) and cost little, their levels being
// small: the 128x128 faces of level 1 are most of the work. Measured on llvmpipe: 135 ms for all
// levels from the default 512x512 sky, 145 ms from 1024x1024 faces.
constexpr int kGlossySamples[kGlossyLevels] = {1, 64, 96, 128, 256, 512, 512};

// The background quad of the slides: the whole NDC square, just in front of the far plane, as a
// triangle strip of four corners (x, y, z).
constexpr float kBackgroundQuad[12] = {-1, -1, 0.999f, 1, -1, 0.999f, -1, 1, 0.999f, 1, 1, 0.999f};

// One draw: the program (MODE, and its PLAIN and GLOSSY variants) and the textures it samples.
struct DrawCall {
    LookupMode mode = LookupMode::Normal;
    // 1: the course's own look (shaded, values shown as stored: no tone map, no sRGB decoding, no
    // debug view), so that a renderer may draw it with those folded away (SwiftShader runs every
    // branch on a uniform).
    std::int32_t plain = 0;
    // 1: the lookups read the glossy environment at DrawUniforms::glossy_lod (a renderer that has
    // no glossy map yet draws the exact lookups).
    std::int32_t glossy = 0;
    std::int32_t textures = 0;  // texture_bit of each TextureUnit it samples
    // 1: the lookups are made from points inside Frame::room (box projection: the ROOM variant).
    std::int32_t room = 0;
};

// With a moon (Frame::moon): the dynamic cube map at the mirror's centre, drawn before the frame's
// draws, face by face, as the background (its program, PLAIN: the environment's values as stored)
// and then the moon over it (part 1's program, PLAIN, back faces culled: no depth is needed, the
// moon being convex); then, in the frame, the moon after the sphere with part 1's program as the
// background's (its PLAIN and view). Face f's camera sits at the origin, looking along the face's
// axis with GL's orientation of a cube face (window row j is the face's t row j).
struct DynamicMap {
    std::int32_t size = 0;   // texels a side; 0: no moon, and nothing of this is drawn
    std::int32_t faces = 0;  // faces drawn again this frame, round robin (all six while the map is new)
    std::int32_t hdr = 0;    // 1: half floats (the environment is HDR), else RGBA8
    // A bit per face (GL order) whose view the moon may be in: the others are drawn without it.
    std::int32_t moon_faces = 0;
    // Set by describe_draw where size is not 0, else left as they are (not read): a frame without
    // a moon spends nothing on them.
    glm::mat4 moon_view;        // the frame's view times the moon's placing: V T(centre) S(radius)
    glm::mat4 face_projection;  // 90 degrees, square, near and far around the moon
    glm::mat4 face_view[6];     // face f's camera times the moon's placing
    glm::mat4 face_texture[6];  // face f's background M_tex (from its camera and face_projection)
};
static_assert(sizeof(DynamicMap) == 16 + 14 * 64, "the layout web/webgpu.js reads");

// The GL spec's major-axis table (8.13), run backwards: face `face` (GL order) holds the direction
// major + sc s + tc t for its (sc, tc) in [-1, 1] (window row j of a face drawn into is its t row j).
struct CubeFaceAxes {
    glm::vec3 s, t, major;
};
CubeFaceAxes cube_face_axes(int face);
// The view of cube face `face` from the origin: its rows are the face's s axis, its t axis and
// minus its major axis, so that with a 90-degree square projection the face's (s, t) lands on NDC
// (x, y).
glm::mat4 cube_face_view(int face);

// One frame: its draws in order (the sphere, then, unless part 1, the background quad, so that
// depth testing spares the background's hidden pixels), into a width x height viewport cleared to
// uniforms.clear_colour. Everything a renderer needs: it reads no Frame.
struct DrawDescription {
    std::int32_t width = 0, height = 0, subdivisions = 0;
    std::int32_t mipmaps = 0;     // 1: trilinear filtering of the environment (its mipmaps made)
    std::int32_t draw_count = 0;  // the draws below that are drawn: 1 or 2
    float roughness = 0.0f;       // GGX roughness of the glossy draws (0: none is glossy)
    // Where the viewport's lower left corner is, in pixels from the target's (a cell of part 6's
    // material grid: grid_cells; else 0, 0).
    std::int32_t x = 0, y = 0;
    DrawCall draws[2];            // [0] the sphere (part 6's DFG view: its quad), [1] the background quad
    DrawUniforms uniforms{};      // all zero until describe_draw fills it in
    DynamicMap dynamic;           // the moon's (size 0: none)
};
static_assert(sizeof(DrawCall) == 20, "the layout web/webgpu.js reads");
static_assert(sizeof(DrawDescription) == 72 + 480 + sizeof(DynamicMap), "the layout web/webgpu.js reads");
constexpr int kSphereDraw = 0, kBackgroundDraw = 1;

// The sphere's lookup for `frame`: part 4 without its normal map is drawn as part 3 (Mirror).
LookupMode sphere_mode(const Frame& frame, bool has_normal_map);

// `hdr_environment`: the cube map holds half floats (linear radiance); `has_normal_map`: part 4
// can bump (else it is drawn as part 3, as the renderer does until the normal map is there);
// `radiance`: part 6's spherical-harmonic coefficients of the environment (project_radiance), or
// null where they are not known yet (the diffuse light is then 0).
DrawDescription describe_draw(const Frame& frame, bool hdr_environment, bool has_normal_map, ClipDepth depth,
                              const Sh9* radiance = nullptr);

// The descriptions of part 6's material grid (grid_cells), cell by cell, into `descriptions` (which
// they replace), each as `describe` (a renderer's own description of a frame: GL's, WebGPU's)
// makes it for the cell's frame, placed at its cell (DrawDescription::x, y).
template <class Describe>
void describe_grid(const Frame& frame, Describe&& describe, std::vector<DrawDescription>& descriptions) {
    descriptions.clear();
    for (const GridCell& cell : grid_cells(frame)) {
        descriptions.push_back(describe(cell.frame));
        descriptions.back().x = cell.x;
        descriptions.back().y = cell.y;
    }
}

}  // namespace envmap

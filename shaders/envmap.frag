#version 300 es
precision highp float;
precision highp int;

// MODE picks what the cube map is looked up with. The renderer builds one program per mode from
// this file, defining MODE above its first line, so that each program holds only its own lines
// (a GPU, or a software renderer, may run every branch of an `if` on a uniform). It builds each
// program the first time a frame needs it.
#define MODE_NORMAL 0       // W07P1/P2 sphere: the world-space normal
#define MODE_BACKGROUND 1   // W07P2 background: the direction M_tex * p_ndc
#define MODE_MIRROR 2       // W07P3: reflect(p_w - e, n_w)
#define MODE_BUMP_MIRROR 3  // W07P4: reflect(p_w - e, n_bump), n_bump from the normal map
#define MODE_GLASS 4        // beyond week 7: a solid glass ball, refracted in and out, with Fresnel
#define MODE_LIT 5          // beyond week 7: a ball of any material lit by the environment
#define MODE_DFG 6          // part 6's DFG table over the frame (on the background's quad)
#ifndef MODE
#error MODE is not defined: the renderer (src/gl/renderer.cpp) defines it for each program
#endif
// GLOSSY 1 (defined by the renderer beside MODE, for the sphere of parts 3-5 with a roughness
// above 0): the sphere's lookups read the environment prefiltered with the GGX lobe
// (shaders/prefilter.frag) at the surface's roughness, instead of the environment itself.
#ifndef GLOSSY
#define GLOSSY 0
#endif
// ROOM (defined by the renderer beside MODE, for a frame with --room): the environment is a box
// room whose cube map was captured at a probe inside it, and every lookup made from a point reads
// it where the ray meets the room's walls (box projection: toward() below).

uniform samplerCube u_cube_map;  // texture unit 0
uniform sampler2D u_normal_map;  // texture unit 1, linear data (never sRGB-decoded)
uniform vec3 u_eye;
#if GLOSSY
uniform samplerCube u_glossy;  // texture unit 2: mip level k prefiltered for roughness k / (levels - 1)
uniform float u_glossy_lod;    // roughness * (levels - 1): the level, between two levels interpolated
#endif
#ifdef ROOM
uniform vec3 u_room_min;       // the box room's corners, world space
uniform vec3 u_room_max;
uniform vec3 u_probe;          // where its cube map was captured
#endif
#if MODE == MODE_GLASS
uniform vec3 u_ior;            // eta for red, green, blue: eta - S, eta, eta + S (dispersion S)
uniform float u_fresnel;       // 1: Schlick's reflection mixed in; 0: the light through the ball alone
#endif
#if MODE == MODE_DFG
uniform sampler2D u_dfg;       // texture unit 3: the split sum's (A, B), n.v across, roughness up
#define DFG_SIZE 32            // the DFG table's texels a side (core/lighting.hpp's kDfgSize)
#endif
#if MODE == MODE_LIT
// The material's weights come from the vertex stage (envmap.vert's shade_lit): they vary slowly.
in vec3 v_specular;            // the prefiltered environment's weight
in vec3 v_ambient;             // the light that does not depend on the reflected ray
#endif
#define TONEMAP_NONE 0
#define TONEMAP_ACES 1
#define TONEMAP_REINHARD 2
#define TONEMAP_CLAMP 3
#define VIEW_SHADED 0
#define VIEW_DIRECTION 1       // the lookup direction d as 0.5 + 0.5 d
#define VIEW_FACE 2            // the cube face the lookup lands on, as FACE_COLOURS
#define VIEW_UV 3              // part 4: the normal map's (u, v)
// How the environment's values reach the screen (--exposure, --tonemap) and the debug views (--view).
// PLAIN 1 (the renderer's choice for the course's own view: shaded, shown as stored) makes them
// constants, and the compiler folds their branches away: SwiftShader runs a uniform's branches, and
// they cost the page's W07P3 frame a third of its time.
#ifndef PLAIN
#define PLAIN 0
#endif
#if PLAIN
const int u_tonemap = TONEMAP_NONE;
const float u_exposure = 1.0;
const bool u_decode_srgb = false;
const int u_debug_view = VIEW_SHADED;
#else
uniform int u_tonemap;         // TONEMAP_*: NONE shows the values as stored (8-bit, no exposure given)
uniform float u_exposure;      // 2^EV, times the linear value before the tone map
uniform bool u_decode_srgb;    // 8-bit environment tone mapped: each lookup decoded to linear first
uniform int u_debug_view;      // VIEW_*
#endif

in vec3 v_position;
in vec3 v_normal;
in vec3 v_direction;

out vec4 frag_colour;

const float PI = 3.14159265358979;

#if MODE == MODE_BUMP_MIRROR
// part 4: the normal map's two mappings
// The slides' tangent-to-world rotation: the columns t, b, n of a frame built from n alone.
vec3 rotate_to_normal(vec3 n, vec3 v) {
    float sgn_nz = sign(n.z + 1.0e-12);
    float a = -1.0/(1.0 + abs(n.z));
    float b = n.x*n.y*a;
    return vec3(1.0 + n.x*n.x*a, b, -sgn_nz*n.x)*v.x
         + vec3(sgn_nz*b, sgn_nz*(1.0 + n.y*n.y*a), -n.y)*v.y
         + n*v.z;
}

// Spherical inverse mapping of a unit normal to the normal map's (u, v).
vec2 spherical_uv(vec3 n) {
    return vec2(1.0 - atan(n.z, n.x)/(2.0*PI), acos(clamp(n.y, -1.0, 1.0))/PI);
}
// end of part 4
#endif

// The face view's colours, in GL face order +X, -X, +Y, -Y, +Z, -Z (core's face_view_colour).
const vec3 FACE_COLOURS[6] = vec3[6](vec3(1.0, 0.2, 0.2), vec3(0.0, 0.8, 0.8), vec3(0.2, 0.8, 0.2),
                                     vec3(0.8, 0.2, 0.8), vec3(0.2, 0.4, 1.0), vec3(1.0, 0.8, 0.0));

// The face a lookup lands on: the GL major-axis rule, ties to x before y before z.
int cube_face(vec3 d) {
    vec3 a = abs(d);
    if (a.x >= a.y && a.x >= a.z) return d.x >= 0.0 ? 0 : 1;
    if (a.y >= a.z) return d.y >= 0.0 ? 2 : 3;
    return d.z >= 0.0 ? 4 : 5;
}

// What one lookup in `direction` gives: its value (decoded from sRGB to linear when an 8-bit
// environment is tone mapped), or in a debug view the direction itself.
vec3 seen(vec3 value, vec3 direction) {
    if (u_debug_view == VIEW_DIRECTION) return 0.5 + 0.5*normalize(direction);
    if (u_debug_view == VIEW_FACE) return FACE_COLOURS[cube_face(direction)];
    if (!u_decode_srgb) return value;
    return mix(value/12.92, pow((value + 0.055)/1.055, vec3(2.4)), step(0.04045, value));
}

// The direction in which a lookup from the point p along d reads the cube map. A cube map at
// infinity: d itself. In a box room (ROOM), the ray leaves the box at h = p + t d, t the nearest of
// the three far slabs, max((min - p)/d, (max - p)/d) per axis; the cube map, captured at the probe,
// holds what is at h in the direction h - probe.
vec3 toward(vec3 p, vec3 d) {
#ifdef ROOM
    vec3 inverse = (2.0*step(0.0, d) - 1.0)/max(abs(d), 1.0e-8);  // 1/d, and finite where d is 0
    vec3 far = max((u_room_min - p)*inverse, (u_room_max - p)*inverse);
    d = p + min(min(far.x, far.y), far.z)*d - u_probe;
#endif
    return d;
}

// The colour seen from the point p in a direction: the environment, or with roughness its
// GGX-blurred copy; in a box room, where the ray meets the walls.
vec3 environment_from(vec3 p, vec3 direction) {
    vec3 d = toward(p, direction);
#if GLOSSY
    return seen(textureLod(u_glossy, d, u_glossy_lod).rgb, d);
#else
    return seen(texture(u_cube_map, d).rgb, d);
#endif
}

// The colour the sphere sees in a direction, from its surface point.
vec3 environment(vec3 direction) { return environment_from(v_position, direction); }

// Linear radiance to the screen: exposure, the tone map, then the sRGB encoding.
vec3 tone_map(vec3 radiance) {
    if (u_tonemap == TONEMAP_NONE) return radiance;
    vec3 x = u_exposure*radiance;
    if (u_tonemap == TONEMAP_ACES) x = clamp(x*(2.51*x + 0.03)/(x*(2.43*x + 0.59) + 0.14), 0.0, 1.0);  // Narkowicz 2015
    else if (u_tonemap == TONEMAP_REINHARD) x = x/(1.0 + x);
    else x = min(x, 1.0);
    return mix(12.92*x, 1.055*pow(x, vec3(1.0/2.4)) - 0.055, step(0.0031308, x));
}

#if MODE == MODE_GLASS
// part 5: the glass ball's way through, and its Fresnel term
// The way out of the unit ball for the unit ray i that enters at n (n is also the point: the
// sphere is at the origin) into glass of index eta: refract in, cross the chord to
// p2 = n + L*t1 with L = -2 n.t1, refract out through the inner normal -p2. A ball entered from
// outside never reflects totally inside; should refract() return 0 through rounding, reflect.
vec3 through_ball(vec3 i, vec3 n, float eta) {
    vec3 t1 = refract(i, n, 1.0/eta);
    vec3 p2 = n - 2.0*dot(n, t1)*t1;
    vec3 t2 = refract(t1, -p2, eta);
    return dot(t2, t2) > 0.0 ? t2 : reflect(t1, -p2);  // a select, not a branch around a lookup
}

// Where that way out leaves the ball: p2 = n - 2 (n.t1) t1 (the ball's centre is the origin).
vec3 exit_point(vec3 i, vec3 n, float eta) {
    vec3 t1 = refract(i, n, 1.0/eta);
    return n - 2.0*dot(n, t1)*t1;
}

// Schlick's approximation of the reflected fraction: F0 + (1 - F0)(1 - cos theta)^5.
float schlick(float eta, float cos_theta) {
    float f0 = (eta - 1.0)/(eta + 1.0);
    f0 *= f0;
    return f0 + (1.0 - f0)*pow(1.0 - cos_theta, 5.0);
}
// end of part 5
#endif

#if MODE == MODE_DFG
// Where the DFG table holds (n.v, roughness): its first and last texels lie on 0 and 1.
vec2 dfg_coordinates(float n_dot_v, float roughness) {
    return (vec2(n_dot_v, roughness)*float(DFG_SIZE - 1) + 0.5)/float(DFG_SIZE);
}
#endif


void main() {
#if MODE == MODE_NORMAL
    // part 1: the sphere looked up with its world-space normal
    vec3 colour = seen(texture(u_cube_map, normalize(v_normal)).rgb, v_normal);  // interpolation shortens the normal
    // end of part 1
#elif MODE == MODE_BACKGROUND
    // part 2: the background quad, looked up with M_tex p
    vec3 d = toward(u_eye, v_direction);  // the direction itself; in a room, from the eye
    vec3 colour = seen(texture(u_cube_map, d).rgb, d);
    // end of part 2
#elif MODE == MODE_MIRROR
    // part 3: the mirror, looked up with the reflected eye ray
    vec3 colour = environment(reflect(v_position - u_eye, normalize(v_normal)));
    // end of part 3
#elif MODE == MODE_BUMP_MIRROR
    // part 4: the bumpy mirror, its normal from the normal map
    vec3 n = normalize(v_normal);
    vec2 uv = spherical_uv(n);
    vec3 n_tangent = 2.0*texture(u_normal_map, uv).rgb - 1.0;
    // 8-bit texels are not quite unit length; reflect() needs a unit normal.
    vec3 colour = environment(reflect(v_position - u_eye, normalize(rotate_to_normal(n, n_tangent))));
    if (u_debug_view == VIEW_UV) colour = vec3(fract(uv), 0.0);  // u repeats, as the normal map does
    // end of part 4
#elif MODE == MODE_GLASS
    // part 5: the glass ball, reflected and refracted
    vec3 n = normalize(v_normal);
    vec3 i = normalize(v_position - u_eye);
    vec3 reflected = environment(reflect(i, n));
    // Each channel goes its own way through the ball (dispersion): red with eta - S, blue with eta + S.
    // In a room, each way out is looked up from where it leaves the ball.
    vec3 transmitted = vec3(environment_from(exit_point(i, n, u_ior.r), through_ball(i, n, u_ior.r)).r,
                            environment_from(exit_point(i, n, u_ior.g), through_ball(i, n, u_ior.g)).g,
                            environment_from(exit_point(i, n, u_ior.b), through_ball(i, n, u_ior.b)).b);
    float cos_theta = clamp(-dot(i, n), 0.0, 1.0);
    vec3 fresnel = u_fresnel*vec3(schlick(u_ior.r, cos_theta), schlick(u_ior.g, cos_theta),
                                  schlick(u_ior.b, cos_theta));
    vec3 colour = mix(transmitted, reflected, fresnel);  // F C(r) + (1 - F) C(t2)
    if (u_debug_view != VIEW_SHADED)  // the way out, green's
        colour = seen(colour, toward(exit_point(i, n, u_ior.g), through_ball(i, n, u_ior.g)));
    // end of part 5
#elif MODE == MODE_LIT
    // part 6: the ball lit by the environment: diffuse from the irradiance, specular by the split sum
    vec3 prefiltered = environment(reflect(v_position - u_eye, normalize(v_normal)));
    vec3 colour = u_debug_view == VIEW_SHADED ? v_specular*prefiltered + v_ambient : prefiltered;
    // end of part 6
#elif MODE == MODE_DFG
    // part 6: the DFG table over the frame, n.v across and roughness up; A in red, B in green
    vec2 at = 0.5 + 0.5*v_position.xy;
    vec3 colour = vec3(texture(u_dfg, dfg_coordinates(at.x, at.y)).rg, 0.0);
    // end of part 6
#endif
    // The debug views show their colours as they are; the picture is tone mapped (the DFG table's
    // draw is described with no tone map: shown as stored).
    frag_colour = vec4(u_debug_view == VIEW_SHADED ? tone_map(colour) : colour, 1.0);
}

// The WebGPU twin of envmap.vert + envmap.frag: the same lookups, line for line, in WGSL. The page's
// WebGPU renderer (web/webgpu.js) builds one pipeline per MODE from this file, setting the override
// constant MODE, so that each pipeline holds only its own branch, as the GL renderer's programs do.
// The uniforms are core/draw.hpp's DrawUniforms, copied as bytes; clip space's depth runs from 0
// to 1 here, and the projection and M_tex are built for it (describe_draw, ClipDepth::ZeroToOne).

const MODE_NORMAL: i32 = 0;       // W07P1/P2 sphere: the world-space normal
const MODE_BACKGROUND: i32 = 1;   // W07P2 background: the direction M_tex * p_ndc
const MODE_MIRROR: i32 = 2;       // W07P3: reflect(p_w - e, n_w)
const MODE_BUMP_MIRROR: i32 = 3;  // W07P4: reflect(p_w - e, n_bump), n_bump from the normal map
const MODE_GLASS: i32 = 4;        // beyond week 7: a solid glass ball, refracted in and out, with Fresnel
const MODE_LIT: i32 = 5;          // beyond week 7: a ball of any material lit by the environment
const MODE_DFG: i32 = 6;          // part 6's DFG table over the frame (on the background's quad)
override MODE: i32 = MODE_NORMAL;
// PLAIN true (the description's choice for the course's own view: shaded, shown as stored) makes
// the tone map, the sRGB decoding and the debug view constants, as envmap.frag's PLAIN does, and
// their branches fold away: SwiftShader runs a uniform's branches.
override PLAIN: bool = false;
// GLOSSY true (for the sphere of parts 3-5 with a roughness above 0) reads the lookups from the
// environment prefiltered with the GGX lobe (shaders/prefilter.wgsl), as envmap.frag's GLOSSY.
override GLOSSY: bool = false;
// ROOM true (for a frame with --room) reads every lookup made from a point where its ray meets the
// box room's walls (box projection: toward() below), as envmap.frag's ROOM.
override ROOM: bool = false;

const DFG_SIZE: i32 = 32;         // the DFG table's texels a side (core/lighting.hpp's kDfgSize)
const LIGHTING_BOTH: i32 = 0;
const LIGHTING_DIFFUSE: i32 = 1;  // the Lambert term alone: base (1 - metallic) E / pi
const LIGHTING_SPECULAR: i32 = 2; // the split sum alone, with the multiple-scattering term
const TONEMAP_NONE: i32 = 0;
const TONEMAP_ACES: i32 = 1;
const TONEMAP_REINHARD: i32 = 2;
const TONEMAP_CLAMP: i32 = 3;
const VIEW_SHADED: i32 = 0;
const VIEW_DIRECTION: i32 = 1;    // the lookup direction d as 0.5 + 0.5 d
const VIEW_FACE: i32 = 2;         // the cube face the lookup lands on, as FACE_COLOURS
const VIEW_UV: i32 = 3;           // part 4: the normal map's (u, v)

struct Uniforms {
    view: mat4x4<f32>,            // the sphere's view; the background quad needs none
    projection: mat4x4<f32>,
    texture_matrix: mat4x4<f32>,  // M_tex = [(V^-1)3x3 0; 0 0] * P^-1, for the background
    eye: vec4<f32>,               // xyz: the eye e
    ior: vec4<f32>,               // xyz: eta for red, green, blue (eta - S, eta, eta + S); w: Fresnel on (1) or off (0)
    clear_colour: vec4<f32>,
    exposure: f32,                // 2^EV, times the linear value before the tone map
    tonemap: i32,                 // TONEMAP_*: NONE shows the values as stored
    decode_srgb: i32,             // 1: an 8-bit environment tone mapped, each lookup decoded to linear first
    sphere_view: i32,             // VIEW_* of the sphere
    background_view: i32,         // VIEW_* of the background
    glossy_lod: f32,              // under GLOSSY: roughness * (levels - 1), the glossy map's level
    lighting: i32,                // part 6: LIGHTING_*
    roughness: f32,               // part 6: where the DFG table is read
    material: vec4<f32>,          // part 6: rgb the base colour (linear), a metallic
    irradiance: array<vec4<f32>, 9>,  // part 6: E(n) / pi in spherical harmonics (xyz), the window applied
    room_min: vec4<f32>,          // under ROOM: xyz the box room's corners (world space)
    room_max: vec4<f32>,
    probe: vec4<f32>,             // under ROOM: xyz where its cube map was captured
}

@group(0) @binding(0) var<uniform> u: Uniforms;
@group(0) @binding(1) var cube_sampler: sampler;
@group(0) @binding(2) var cube_map: texture_cube<f32>;
@group(0) @binding(3) var normal_sampler: sampler;  // u repeats, v is clamped
@group(0) @binding(4) var normal_map: texture_2d<f32>;  // linear data (never sRGB-decoded)
@group(0) @binding(5) var glossy_sampler: sampler;  // trilinear
@group(0) @binding(6) var glossy_map: texture_cube<f32>;  // mip level k prefiltered for roughness k / (levels - 1)
@group(0) @binding(7) var dfg_map: texture_2d<f32>;  // part 6: the split sum's (A, B), n.v across, roughness up (glossy_sampler)

struct Varyings {
    @builtin(position) clip: vec4<f32>,
    @location(0) position: vec3<f32>,   // world-space position p_w
    @location(1) normal: vec3<f32>,     // world-space normal n_w
    @location(2) direction: vec3<f32>,  // M_tex * p: the background's lookup direction
    @location(3) specular: vec3<f32>,   // part 6: the prefiltered environment's weight, per vertex
    @location(4) ambient: vec3<f32>,    // part 6: the light that does not depend on the reflected ray, per vertex
}

// The sphere: a_position is the vertex of the unit sphere (its own normal; the model matrix is I).
// The background: a_position is an NDC corner (x, y, 0.999), and M_tex turns it into a direction.
@vertex
fn vertex_main(@location(0) a_position: vec3<f32>) -> Varyings {
    var out: Varyings;
    let p = vec4<f32>(a_position, 1.0);
    out.position = a_position;
    out.normal = a_position;
    out.direction = (u.texture_matrix * p).xyz;
    out.clip = u.projection * u.view * p;
    if (MODE == MODE_BACKGROUND || MODE == MODE_DFG) { out.clip = p; }  // the corner is in clip space already
    if (MODE == MODE_LIT) {
        // part 6: the terms that depend on n and n.v alone, per vertex (the fragment stage reads
        // the environment around the reflected ray, per pixel, and weighs it: specular C(r) + ambient)
        let n = normalize(a_position);
        let n_dot_v = clamp(dot(n, normalize(u.eye.xyz - a_position)), 0.0, 1.0);
        let dfg = textureSampleLevel(dfg_map, glossy_sampler, dfg_coordinates(n_dot_v, u.roughness), 0.0).rg;
        let lit = shade_lit(irradiance_sh(n), dfg);
        out.specular = lit.specular;
        out.ambient = lit.ambient;
        // end of part 6
    }
    return out;
}

const PI: f32 = 3.14159265358979;

// part 4: the normal map's two mappings
// The slides' tangent-to-world rotation: the columns t, b, n of a frame built from n alone.
fn rotate_to_normal(n: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    let sgn_nz = sign(n.z + 1.0e-12);
    let a = -1.0 / (1.0 + abs(n.z));
    let b = n.x * n.y * a;
    return vec3<f32>(1.0 + n.x * n.x * a, b, -sgn_nz * n.x) * v.x
         + vec3<f32>(sgn_nz * b, sgn_nz * (1.0 + n.y * n.y * a), -n.y) * v.y
         + n * v.z;
}

// Spherical inverse mapping of a unit normal to the normal map's (u, v).
fn spherical_uv(n: vec3<f32>) -> vec2<f32> {
    return vec2<f32>(1.0 - atan2(n.z, n.x) / (2.0 * PI), acos(clamp(n.y, -1.0, 1.0)) / PI);
}
// end of part 4

// The face view's colours, in GL face order +X, -X, +Y, -Y, +Z, -Z (core's face_view_colour).
fn face_colour(face: i32) -> vec3<f32> {
    var colours = array<vec3<f32>, 6>(vec3<f32>(1.0, 0.2, 0.2), vec3<f32>(0.0, 0.8, 0.8), vec3<f32>(0.2, 0.8, 0.2),
                                      vec3<f32>(0.8, 0.2, 0.8), vec3<f32>(0.2, 0.4, 1.0), vec3<f32>(1.0, 0.8, 0.0));
    return colours[face];
}

// The face a lookup lands on: the GL major-axis rule, ties to x before y before z.
fn cube_face(d: vec3<f32>) -> i32 {
    let a = abs(d);
    if (a.x >= a.y && a.x >= a.z) { return select(1, 0, d.x >= 0.0); }
    if (a.y >= a.z) { return select(3, 2, d.y >= 0.0); }
    return select(5, 4, d.z >= 0.0);
}

fn debug_view() -> i32 {
    if (PLAIN) { return VIEW_SHADED; }
    if (MODE == MODE_BACKGROUND) { return u.background_view; }
    return u.sphere_view;
}

// What one lookup in `direction` gives: its value (decoded from sRGB to linear when an 8-bit
// environment is tone mapped), or in a debug view the direction itself.
fn seen(value: vec3<f32>, direction: vec3<f32>) -> vec3<f32> {
    let view = debug_view();
    if (view == VIEW_DIRECTION) { return 0.5 + 0.5 * normalize(direction); }
    if (view == VIEW_FACE) { return face_colour(cube_face(direction)); }
    if (PLAIN || u.decode_srgb == 0) { return value; }
    return select(value / 12.92, pow((value + 0.055) / 1.055, vec3<f32>(2.4)), value >= vec3<f32>(0.04045));
}


// The direction in which a lookup from the point p along d reads the cube map. A cube map at
// infinity: d itself. In a box room (ROOM), the ray leaves the box at h = p + t d, t the nearest of
// the three far slabs, max((min - p)/d, (max - p)/d) per axis; the cube map, captured at the probe,
// holds what is at h in the direction h - probe.
fn toward(p: vec3<f32>, d: vec3<f32>) -> vec3<f32> {
    if (!ROOM) { return d; }
    let inverse = (2.0 * step(vec3<f32>(0.0), d) - 1.0) / max(abs(d), vec3<f32>(1.0e-8));  // 1/d, and finite where d is 0
    let far = max((u.room_min.xyz - p) * inverse, (u.room_max.xyz - p) * inverse);
    return p + min(min(far.x, far.y), far.z) * d - u.probe.xyz;
}

// The colour seen from the point p in a direction: the environment, or with roughness its
// GGX-blurred copy; in a box room, where the ray meets the walls. The environment is sampled at
// level 0 or, with mipmaps, at the level the footprint asks for: the sampler decides (web/webgpu.js).
fn environment_from(p: vec3<f32>, direction: vec3<f32>) -> vec3<f32> {
    let d = toward(p, direction);
    if (GLOSSY) { return seen(textureSampleLevel(glossy_map, glossy_sampler, d, u.glossy_lod).rgb, d); }
    return seen(textureSample(cube_map, cube_sampler, d).rgb, d);
}

// The fragment's world-space position, set first thing in fragment_main (GLSL's v_position).
var<private> surface_point: vec3<f32>;

// The colour the sphere sees in a direction, from its surface point.
fn environment(direction: vec3<f32>) -> vec3<f32> { return environment_from(surface_point, direction); }

// Linear radiance to the screen: exposure, the tone map, then the sRGB encoding.
fn tone_map(radiance: vec3<f32>) -> vec3<f32> {
    if (PLAIN || u.tonemap == TONEMAP_NONE) { return radiance; }
    var x = u.exposure * radiance;
    if (u.tonemap == TONEMAP_ACES) {
        x = clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), vec3<f32>(0.0), vec3<f32>(1.0));  // Narkowicz 2015
    } else if (u.tonemap == TONEMAP_REINHARD) {
        x = x / (1.0 + x);
    } else {  // TONEMAP_CLAMP
        x = min(x, vec3<f32>(1.0));
    }
    return select(12.92 * x, 1.055 * pow(x, vec3<f32>(1.0 / 2.4)) - 0.055, x >= vec3<f32>(0.0031308));
}

// part 5: the glass ball's way through, and its Fresnel term
// The way out of the unit ball for the unit ray i that enters at n into glass of index eta:
// refract in, cross the chord to p2 = n - 2 (n.t1) t1, refract out through the inner normal -p2.
// Should refract() give 0 through rounding, reflect: a select, not a branch, so that the lookup
// after it stays in uniform control flow (WGSL requires it of textureSample).
fn through_ball(i: vec3<f32>, n: vec3<f32>, eta: f32) -> vec3<f32> {
    let t1 = refract(i, n, 1.0 / eta);
    let p2 = n - 2.0 * dot(n, t1) * t1;
    let t2 = refract(t1, -p2, eta);
    return select(reflect(t1, -p2), t2, dot(t2, t2) > 0.0);
}

// Where that way out leaves the ball: p2 = n - 2 (n.t1) t1 (the ball's centre is the origin).
fn exit_point(i: vec3<f32>, n: vec3<f32>, eta: f32) -> vec3<f32> {
    let t1 = refract(i, n, 1.0 / eta);
    return n - 2.0 * dot(n, t1) * t1;
}

// Schlick's approximation of the reflected fraction: F0 + (1 - F0)(1 - cos theta)^5.
fn schlick(eta: f32, cos_theta: f32) -> f32 {
    var f0 = (eta - 1.0) / (eta + 1.0);
    f0 *= f0;
    return f0 + (1.0 - f0) * pow(1.0 - cos_theta, 5.0);
}
// end of part 5

// Where the DFG table holds (n.v, roughness): its first and last texels lie on 0 and 1.
fn dfg_coordinates(n_dot_v: f32, roughness: f32) -> vec2<f32> {
    return (vec2<f32>(n_dot_v, roughness) * f32(DFG_SIZE - 1) + 0.5) / f32(DFG_SIZE);
}

// part 6: the environment as light
// E(n) / pi: the nine real spherical harmonics of order 2 at n, weighted by their coefficients.
fn irradiance_sh(n: vec3<f32>) -> vec3<f32> {
    let c = u.irradiance;
    let e = c[0].xyz * 0.282095
          + 0.488603 * (c[1].xyz * n.y + c[2].xyz * n.z + c[3].xyz * n.x)
          + 1.092548 * (c[4].xyz * n.x * n.y + c[5].xyz * n.y * n.z + c[7].xyz * n.x * n.z)
          + c[6].xyz * (0.315392 * (3.0 * n.z * n.z - 1.0)) + c[8].xyz * (0.546274 * (n.x * n.x - n.y * n.y));
    return max(e, vec3<f32>(0.0));  // the series rings below 0 under a bright sun
}

// glTF's metallic-roughness material by the split sum, energy kept (Fdez-Aguera 2019), from `e`,
// E(n) / pi, and `dfg`, the table's (A, B) at n.v: the weights of the prefiltered environment C(r),
// colour = specular C(r) + ambient. The specular weight F0 A + B is linear in the table, so
// interpolated between vertices it is the pixel's own; the ambient's terms vary as slowly.
struct Lit {
    specular: vec3<f32>,
    ambient: vec3<f32>,
}
fn shade_lit(e: vec3<f32>, dfg: vec2<f32>) -> Lit {
    let base = u.material.rgb;
    let metallic = u.material.a;
    let diffuse = base * (1.0 - metallic) * e;
    let f0 = mix(vec3<f32>(0.04), base, metallic);
    let fss_ess = f0 * dfg.x + dfg.y;
    let e_ms = 1.0 - (dfg.x + dfg.y);
    let f_avg = f0 + (1.0 - f0) / 21.0;
    let fms_ems = fss_ess * f_avg * e_ms / (1.0 - f_avg * e_ms);
    if (u.lighting == LIGHTING_DIFFUSE) { return Lit(vec3<f32>(0.0), diffuse); }
    if (u.lighting == LIGHTING_SPECULAR) { return Lit(fss_ess, fms_ems * e); }
    return Lit(fss_ess, fms_ems * e + diffuse * (1.0 - fss_ess - fms_ems));
}
// end of part 6

@fragment
fn fragment_main(in: Varyings) -> @location(0) vec4<f32> {
    surface_point = in.position;
    var colour: vec3<f32>;
    if (MODE == MODE_NORMAL) {
        // part 1: the sphere looked up with its world-space normal
        colour = seen(textureSample(cube_map, cube_sampler, normalize(in.normal)).rgb, in.normal);  // interpolation shortens the normal
        // end of part 1
    } else if (MODE == MODE_BACKGROUND) {
        // part 2: the background quad, looked up with M_tex p
        let d = toward(u.eye.xyz, in.direction);  // the direction itself; in a room, from the eye
        colour = seen(textureSample(cube_map, cube_sampler, d).rgb, d);
        // end of part 2
    } else if (MODE == MODE_MIRROR) {
        // part 3: the mirror, looked up with the reflected eye ray
        colour = environment(reflect(in.position - u.eye.xyz, normalize(in.normal)));
        // end of part 3
    } else if (MODE == MODE_BUMP_MIRROR) {
        // part 4: the bumpy mirror, its normal from the normal map
        let n = normalize(in.normal);
        let uv = spherical_uv(n);
        let n_tangent = 2.0 * textureSample(normal_map, normal_sampler, uv).rgb - 1.0;
        // 8-bit texels are not quite unit length; reflect() needs a unit normal.
        colour = environment(reflect(in.position - u.eye.xyz, normalize(rotate_to_normal(n, n_tangent))));
        if (debug_view() == VIEW_UV) { colour = vec3<f32>(fract(uv), 0.0); }  // u repeats, as the normal map does
        // end of part 4
    } else if (MODE == MODE_LIT) {
        // part 6: the ball lit by the environment: diffuse from the irradiance, specular by the split sum
        let prefiltered = environment(reflect(in.position - u.eye.xyz, normalize(in.normal)));
        colour = select(prefiltered, in.specular * prefiltered + in.ambient, debug_view() == VIEW_SHADED);
        // end of part 6
    } else if (MODE == MODE_DFG) {
        // part 6: the DFG table over the frame, n.v across and roughness up; A in red, B in green
        let at = 0.5 + 0.5 * in.position.xy;
        colour = vec3<f32>(textureSampleLevel(dfg_map, glossy_sampler, dfg_coordinates(at.x, at.y), 0.0).rg, 0.0);
        // end of part 6
    } else {  // MODE_GLASS
        // part 5: the glass ball, reflected and refracted
        let n = normalize(in.normal);
        let i = normalize(in.position - u.eye.xyz);
        let reflected = environment(reflect(i, n));
        // Each channel goes its own way through the ball (dispersion): red with eta - S, blue with eta + S.
        // In a room, each way out is looked up from where it leaves the ball.
        let transmitted = vec3<f32>(environment_from(exit_point(i, n, u.ior.x), through_ball(i, n, u.ior.x)).r,
                                    environment_from(exit_point(i, n, u.ior.y), through_ball(i, n, u.ior.y)).g,
                                    environment_from(exit_point(i, n, u.ior.z), through_ball(i, n, u.ior.z)).b);
        let cos_theta = clamp(-dot(i, n), 0.0, 1.0);
        let fresnel = u.ior.w * vec3<f32>(schlick(u.ior.x, cos_theta), schlick(u.ior.y, cos_theta),
                                          schlick(u.ior.z, cos_theta));
        colour = mix(transmitted, reflected, fresnel);  // F C(r) + (1 - F) C(t2)
        if (debug_view() != VIEW_SHADED) {  // the way out, green's
            colour = seen(colour, toward(exit_point(i, n, u.ior.y), through_ball(i, n, u.ior.y)));
        }
        // end of part 5
    }
    // The debug views show their colours as they are; the picture is tone mapped.
    if (debug_view() != VIEW_SHADED) { return vec4<f32>(colour, 1.0); }
    return vec4<f32>(tone_map(colour), 1.0);
}

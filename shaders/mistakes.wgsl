// The WebGPU twin of mistakes.frag: the look-ups of parts 3 and 4 as students get them wrong (the
// named mistakes of src/core/mistakes.hpp that are a changed look-up), line for line, in WGSL. It
// takes envmap.wgsl's uniforms and bindings, and the override constants MODE and MISTAKE. The
// course's own look only (shaded, values as stored), as mistakes.frag.

const MODE_BACKGROUND: i32 = 1;   // the background, as envmap.wgsl draws it
const MODE_MIRROR: i32 = 2;       // W07P3
const MODE_BUMP_MIRROR: i32 = 3;  // W07P4
const MISTAKE_EYE_REVERSED: i32 = 1;               // the eye ray e - p instead of p - e
const MISTAKE_REFLECT_ARGUMENTS_SWAPPED: i32 = 2;  // reflect(n, i) instead of reflect(i, n)
const MISTAKE_NORMAL_LOOKUP: i32 = 3;              // looked up with the (bumped) normal, not the reflected ray
const MISTAKE_NORMAL_MAP_NOT_ROTATED: i32 = 4;     // part 4: 2c - 1 used as the world normal
const MISTAKE_NORMAL_MAP_NOT_DECODED: i32 = 5;     // part 4: c rotated instead of 2c - 1
override MODE: i32 = MODE_MIRROR;
override MISTAKE: i32 = MISTAKE_EYE_REVERSED;

struct Uniforms {
    view: mat4x4<f32>,
    projection: mat4x4<f32>,
    texture_matrix: mat4x4<f32>,
    eye: vec4<f32>,
    ior: vec4<f32>,
    clear_colour: vec4<f32>,
    exposure: f32,
    tonemap: i32,
    decode_srgb: i32,
    sphere_view: i32,
    background_view: i32,
}

@group(0) @binding(0) var<uniform> u: Uniforms;
@group(0) @binding(1) var cube_sampler: sampler;
@group(0) @binding(2) var cube_map: texture_cube<f32>;
@group(0) @binding(3) var normal_sampler: sampler;
@group(0) @binding(4) var normal_map: texture_2d<f32>;

struct Varyings {
    @builtin(position) clip: vec4<f32>,
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) direction: vec3<f32>,
}

@vertex
fn vertex_main(@location(0) a_position: vec3<f32>) -> Varyings {
    var out: Varyings;
    let p = vec4<f32>(a_position, 1.0);
    out.position = a_position;
    out.normal = a_position;
    out.direction = (u.texture_matrix * p).xyz;
    out.clip = u.projection * u.view * p;
    if (MODE == MODE_BACKGROUND) { out.clip = p; }
    return out;
}

const PI: f32 = 3.14159265358979;

// envmap.wgsl's: the slides' tangent-to-world rotation, and the spherical inverse mapping.
fn rotate_to_normal(n: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    let sgn_nz = sign(n.z + 1.0e-12);
    let a = -1.0 / (1.0 + abs(n.z));
    let b = n.x * n.y * a;
    return vec3<f32>(1.0 + n.x * n.x * a, b, -sgn_nz * n.x) * v.x
         + vec3<f32>(sgn_nz * b, sgn_nz * (1.0 + n.y * n.y * a), -n.y) * v.y
         + n * v.z;
}

fn spherical_uv(n: vec3<f32>) -> vec2<f32> {
    return vec2<f32>(1.0 - atan2(n.z, n.x) / (2.0 * PI), acos(clamp(n.y, -1.0, 1.0)) / PI);
}

@fragment
fn fragment_main(in: Varyings) -> @location(0) vec4<f32> {
    var d = in.direction;
    if (MODE != MODE_BACKGROUND) {
        var n = normalize(in.normal);
        var i = in.position - u.eye.xyz;
        if (MISTAKE == MISTAKE_EYE_REVERSED) { i = u.eye.xyz - in.position; }
        if (MODE == MODE_BUMP_MIRROR) {
            let c = textureSample(normal_map, normal_sampler, spherical_uv(n)).rgb;
            if (MISTAKE == MISTAKE_NORMAL_MAP_NOT_ROTATED) {
                n = normalize(2.0 * c - 1.0);
            } else if (MISTAKE == MISTAKE_NORMAL_MAP_NOT_DECODED) {
                n = normalize(rotate_to_normal(n, c));
            } else {
                n = normalize(rotate_to_normal(n, 2.0 * c - 1.0));
            }
        }
        if (MISTAKE == MISTAKE_REFLECT_ARGUMENTS_SWAPPED) {
            d = reflect(n, normalize(i));  // WGSL's reflect(e1, e2) = e1 - 2 dot(e2, e1) e2, with them swapped
        } else if (MISTAKE == MISTAKE_NORMAL_LOOKUP) {
            d = n;
        } else {
            d = reflect(i, n);
        }
    }
    return vec4<f32>(textureSample(cube_map, cube_sampler, d).rgb, 1.0);
}

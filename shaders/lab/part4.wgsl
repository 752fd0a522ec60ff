// Try it yourself, W07P4, in WGSL: a bump-mapped mirror (the twin of part4.frag).
// The normal map holds a normal per texel in tangent space, stored as 0.5 + 0.5 n. It is wrapped
// around the sphere by spherical_uv, and rotate_to_normal turns a tangent-space vector into world
// space about the sphere's normal (both from the slides, given below). The struct, the bindings
// and vertex_main are the renderer's (shaders/envmap.wgsl's): leave them as they are.

struct Uniforms {
    view: mat4x4<f32>,            // the sphere's view
    projection: mat4x4<f32>,
    texture_matrix: mat4x4<f32>,  // M_tex, for the background
    eye: vec4<f32>,               // xyz: the camera's position, in world space
    ior: vec4<f32>,
    clear_colour: vec4<f32>,
    exposure: f32,
    tonemap: i32,
    decode_srgb: i32,
    sphere_view: i32,
    background_view: i32,
    glossy_lod: f32,
}

@group(0) @binding(0) var<uniform> u: Uniforms;
@group(0) @binding(1) var cube_sampler: sampler;
@group(0) @binding(2) var cube_map: texture_cube<f32>;  // the environment: six faces
@group(0) @binding(3) var normal_sampler: sampler;
@group(0) @binding(4) var normal_map: texture_2d<f32>;

const MODE_BACKGROUND: i32 = 1;
override MODE: i32 = 0;  // set by the renderer: MODE_BACKGROUND for the background quad, another for the sphere

struct Varyings {
    @builtin(position) clip: vec4<f32>,
    @location(0) position: vec3<f32>,   // the point on the sphere, in world space
    @location(1) normal: vec3<f32>,     // its normal (interpolated, so not quite unit length)
    @location(2) direction: vec3<f32>,  // the background's direction (part 2)
}

// The renderer's vertex stage, as in shaders/envmap.wgsl: the unit sphere's vertex is its own
// normal; the background's corner is in clip space already.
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
    var colour: vec3<f32>;
    if (MODE == MODE_BACKGROUND) {
        colour = textureSample(cube_map, cube_sampler, in.direction).rgb;
    } else {
        let n = normalize(in.normal);
        let uv = spherical_uv(n);
        let c = textureSample(normal_map, normal_sampler, uv).rgb;
        // TODO: decode c to a tangent-space normal, rotate it to world space about n, and
        // reflect the eye ray about that bumped normal instead of n.
        let bumped = n;  // for now: the smooth sphere's normal (part 3's mirror)
        colour = textureSample(cube_map, cube_sampler, reflect(in.position - u.eye.xyz, bumped)).rgb;
    }
    return vec4<f32>(colour, 1.0);
}

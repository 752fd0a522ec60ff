// Try it yourself, W07P1, in WGSL: a sphere textured by the cube map (the twin of part1.frag).
// The renderer draws the sphere with this module's fragment_main; in.normal is its world-space
// normal. The picture shows your program as soon as it builds, and the check below it says
// whether it matches the course's reference. The struct, the bindings and vertex_main are the
// renderer's (shaders/envmap.wgsl's): leave them as they are.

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

@fragment
fn fragment_main(in: Varyings) -> @location(0) vec4<f32> {
    let n = normalize(in.normal);
    // TODO: look the cube map up in the direction of the normal (textureSample(cube_map, cube_sampler, d)).
    let colour = 0.5 + 0.5 * n;  // for now: the normal as a colour
    return vec4<f32>(colour, 1.0);
}

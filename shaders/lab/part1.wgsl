// Try it yourself, W07P1, in WGSL: a sphere textured by the cube map (the twin of part1.frag).
// The renderer draws the sphere with this file's lab_main; in.normal is its world-space normal.
// The picture shows your program as soon as it builds, and the check below it says whether it
// matches the course's reference. Like shaders/mistakes.wgsl, this file holds only its entry
// point: it is compiled after shaders/envmap.wgsl, whose uniforms u, bindings (cube_map,
// cube_sampler, ...), struct Varyings, constants and helpers it uses.

@fragment
fn lab_main(in: Varyings) -> @location(0) vec4<f32> {
    let n = normalize(in.normal);
    // TODO: look the cube map up in the direction of the normal (textureSample(cube_map, cube_sampler, d)).
    let colour = 0.5 + 0.5 * n;  // for now: the normal as a colour
    return vec4<f32>(colour, 1.0);
}

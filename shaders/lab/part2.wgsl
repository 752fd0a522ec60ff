// Try it yourself, W07P2, in WGSL: the environment behind the sphere (the twin of part2.frag).
// The renderer draws two things with lab_main: the sphere and a quad over the whole screen at the
// far plane (MODE == MODE_BACKGROUND). For the quad, in.direction is M_tex * p: the world-space
// direction that pixel looks in (M_tex = [(V^-1)3x3 0; 0 0] P^-1). Like shaders/mistakes.wgsl,
// this file holds only its entry point: it is compiled after shaders/envmap.wgsl, whose uniforms,
// bindings, struct Varyings, constants and helpers it uses.

@fragment
fn lab_main(in: Varyings) -> @location(0) vec4<f32> {
    var colour: vec3<f32>;
    if (MODE == MODE_BACKGROUND) {
        // TODO: look the cube map up in the direction in.direction.
        colour = vec3<f32>(0.1);  // for now: grey
    } else {
        // The sphere, as in part 1.
        colour = textureSample(cube_map, cube_sampler, normalize(in.normal)).rgb;
    }
    return vec4<f32>(colour, 1.0);
}

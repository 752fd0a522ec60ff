// Try it yourself, W07P3, in WGSL: a mirror ball (the twin of part3.frag).
// A mirror shows what the eye ray sees once it is reflected about the normal. The background
// (MODE_BACKGROUND) is part 2's, already done. Like shaders/mistakes.wgsl, this file holds only
// its entry point: it is compiled after shaders/envmap.wgsl, whose uniforms (u.eye: the camera's
// position), bindings, struct Varyings, constants and helpers it uses.

@fragment
fn lab_main(in: Varyings) -> @location(0) vec4<f32> {
    var colour: vec3<f32>;
    if (MODE == MODE_BACKGROUND) {
        colour = textureSample(cube_map, cube_sampler, in.direction).rgb;
    } else {
        let n = normalize(in.normal);
        // TODO: the incident ray from the eye (u.eye.xyz) to this point, reflected about n (WGSL's reflect(e1, e2)).
        let direction = n;  // for now: the normal, as in part 1
        colour = textureSample(cube_map, cube_sampler, direction).rgb;
    }
    return vec4<f32>(colour, 1.0);
}

// Try it yourself, W07P4, in WGSL: a bump-mapped mirror (the twin of part4.frag).
// The normal map holds a normal per texel in tangent space, stored as 0.5 + 0.5 n. It is wrapped
// around the sphere by spherical_uv, and rotate_to_normal turns a tangent-space vector into world
// space about the sphere's normal (both from the slides, in shaders/envmap.wgsl). Like
// shaders/mistakes.wgsl, this file holds only its entry point: it is compiled after
// shaders/envmap.wgsl, whose uniforms, bindings, struct Varyings, constants and helpers it uses.

@fragment
fn lab_main(in: Varyings) -> @location(0) vec4<f32> {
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

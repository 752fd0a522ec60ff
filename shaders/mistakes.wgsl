// The WebGPU twin of mistakes.frag: the look-ups of parts 3 and 4 as students get them wrong (the
// named mistakes of src/core/mistakes.hpp that are a changed look-up), line for line, in WGSL. Like
// mistakes.frag it holds only the mistakes' entry point: a module is envmap.wgsl followed by this
// file (envmap.wgsl's uniforms, bindings, vertex_main, rotate_to_normal and spherical_uv, and its
// override MODE), and a pipeline takes the fragment entry point mistake_main with the override
// constant MISTAKE. The course's own look only (shaded, values as stored), as mistakes.frag.

const MISTAKE_EYE_REVERSED: i32 = 1;               // the eye ray e - p instead of p - e
const MISTAKE_REFLECT_ARGUMENTS_SWAPPED: i32 = 2;  // reflect(n, i) instead of reflect(i, n)
const MISTAKE_NORMAL_LOOKUP: i32 = 3;              // looked up with the (bumped) normal, not the reflected ray
const MISTAKE_NORMAL_MAP_NOT_ROTATED: i32 = 4;     // part 4: 2c - 1 used as the world normal
const MISTAKE_NORMAL_MAP_NOT_DECODED: i32 = 5;     // part 4: c rotated instead of 2c - 1
override MISTAKE: i32 = MISTAKE_EYE_REVERSED;

@fragment
fn mistake_main(in: Varyings) -> @location(0) vec4<f32> {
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

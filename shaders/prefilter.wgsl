// The WebGPU twin of prefilter.frag: glossy reflections, the environment prefiltered with the GGX
// lobe, as the split-sum approximation has it (n = v = r, the reflected direction). web/webgpu.js
// draws one full-face triangle per face and level of its glossy cube map with this module; level k
// holds roughness r = k / (levels - 1). The estimate is prefilter.frag's, sample for sample:
//     P(n) = integral of L(l) D(h) (n.l) dl / integral of D(h) (n.l) dl,   h = normalize(n + l),
//     D(h) = alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2),   alpha = r^2,
// with `samples` half vectors h drawn from D(h)(n.h) (a Hammersley set, the same for every texel),
// each l = reflect(-n, h) weighted by n.l and looked up in the environment's mipmap level that covers
// the solid angle the sample stands for (filtered importance sampling).

struct Level {
    roughness: f32,    // r of the level being drawn
    source_size: f32,  // the environment's face size in texels
    min_lod: f32,      // log2(source size / this level's size): no sample is sharper than a texel here
    size: f32,         // this level's face size in texels
    samples: u32,
    face: u32,         // the face drawn, in GL order +X, -X, +Y, -Y, +Z, -Z
}

@group(0) @binding(0) var<uniform> level: Level;
@group(0) @binding(1) var environment_sampler: sampler;  // trilinear
@group(0) @binding(2) var environment: texture_cube<f32>;  // with its mipmaps

const PI: f32 = 3.14159265358979;
const HALF_MAX: f32 = 65504.0;  // the largest half float: an rgba16float target keeps nothing above it

// A triangle that covers the face: corners (-1, -1), (3, -1), (-1, 3).
@vertex
fn vertex_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    return vec4<f32>(f32((i << 1u) & 2u) * 2.0 - 1.0, f32(i & 2u) * 2.0 - 1.0, 0.0, 1.0);
}

// The direction of a face's point (sc, tc): the GL spec's major-axis table run backwards. Row j of
// a face (j from the top, as WebGPU counts a target's rows) is its t row j, tc = 2 t - 1.
fn face_direction(face: u32, sc: f32, tc: f32) -> vec3<f32> {
    switch face {
        case 0u: { return vec3<f32>(1.0, -tc, -sc); }
        case 1u: { return vec3<f32>(-1.0, -tc, sc); }
        case 2u: { return vec3<f32>(sc, 1.0, tc); }
        case 3u: { return vec3<f32>(sc, -1.0, -tc); }
        case 4u: { return vec3<f32>(sc, -tc, 1.0); }
        default: { return vec3<f32>(-sc, -tc, -1.0); }
    }
}

// Point k of n of the Hammersley set: (k / n, k's bits mirrored about the binary point).
fn hammersley(k: u32, n: u32) -> vec2<f32> {
    return vec2<f32>(f32(k) / f32(n), f32(reverseBits(k)) * 2.3283064365386963e-10);
}

@fragment
fn fragment_main(@builtin(position) pixel: vec4<f32>) -> @location(0) vec4<f32> {
    let st = 2.0 * pixel.xy / level.size - 1.0;  // pixel.xy is the texel's centre
    let n = normalize(face_direction(level.face, st.x, st.y));
    if (level.roughness == 0.0) {  // the mirror: the environment itself, at this level's resolution
        return vec4<f32>(min(textureSampleLevel(environment, environment_sampler, n, level.min_lod).rgb, vec3<f32>(HALF_MAX)), 1.0);
    }
    let alpha = level.roughness * level.roughness;
    let alpha2 = alpha * alpha;
    // A frame (t, b, n) for turning half vectors from tangent space to world space.
    let helper = select(vec3<f32>(1.0, 0.0, 0.0), vec3<f32>(0.0, 0.0, 1.0), abs(n.z) < 0.999);
    let t = normalize(cross(helper, n));
    let b = cross(n, t);
    let texel_solid_angle = 4.0 * PI / (6.0 * level.source_size * level.source_size);

    var sum = vec3<f32>(0.0);
    var weight = 0.0;
    for (var k = 0u; k < level.samples; k++) {
        let xi = hammersley(k, level.samples);
        // GGX: cos(theta_h)^2 = (1 - xi) / (1 + (alpha^2 - 1) xi), drawn with density D(h)(n.h).
        let cos_h = sqrt((1.0 - xi.y) / (1.0 + (alpha2 - 1.0) * xi.y));
        let sin_h = sqrt(max(1.0 - cos_h * cos_h, 0.0));
        let phi = 2.0 * PI * xi.x;
        let h = t * (sin_h * cos(phi)) + b * (sin_h * sin(phi)) + n * cos_h;
        let l = 2.0 * cos_h * h - n;
        // Density of l: D(h)(n.h) / (4 v.h) with v = n, i.e. D(h) / 4. The sample stands for
        // 1 / (samples * density) steradians: the mipmap level whose texels are that large.
        let d = cos_h * cos_h * (alpha2 - 1.0) + 1.0;
        let density = alpha2 / (PI * d * d) / 4.0;
        let lod = max(0.5 * log2(1.0 / (f32(level.samples) * density * texel_solid_angle)), level.min_lod);
        // The weight is 0 below the horizon: no branch around the lookup.
        let w = max(dot(n, l), 0.0);
        sum += w * textureSampleLevel(environment, environment_sampler, l, lod).rgb;
        weight += w;
    }
    return vec4<f32>(min(sum / max(weight, 1.0e-6), vec3<f32>(HALF_MAX)), 1.0);
}

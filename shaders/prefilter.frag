#version 300 es
precision highp float;
precision highp int;

// Glossy reflections: the environment prefiltered with the GGX lobe, as the split-sum approximation
// has it (n = v = r, the reflected direction). The renderer draws the background quad once per face
// and level of its glossy cube map with this program and shaders/envmap.vert, M_tex turning the
// quad's corners into the face's directions; level k holds roughness r = k / (levels - 1).
//
// For a texel of direction n the value is
//     P(n) = integral of L(l) D(h) (n.l) dl / integral of D(h) (n.l) dl,   h = normalize(n + l),
//     D(h) = alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2),   alpha = r^2,
// over the directions l with n.l > 0. It is estimated with u_samples half vectors h drawn from
// D(h)(n.h) (a Hammersley set, the same for every texel), each l = reflect(-n, h) weighted by n.l,
// and each looked up in a mipmap level of the environment that covers the solid angle the sample
// stands for (filtered importance sampling), so that few samples give a smooth result.

uniform samplerCube u_cube_map;  // texture unit 0: the environment, with its mipmaps
uniform float u_roughness;       // r of the level being drawn
uniform float u_source_size;     // the environment's face size in texels
uniform float u_min_lod;         // log2(source size / this level's size): no sample is sharper than a texel here
uniform int u_samples;

in vec3 v_direction;

out vec4 frag_colour;

const float PI = 3.14159265358979;
const float HALF_MAX = 65504.0;  // the largest half float: an RGBA16F target keeps nothing above it

// Point k of n of the Hammersley set: (k / n, k's bits mirrored about the binary point).
vec2 hammersley(uint k, uint n) {
    uint bits = k;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return vec2(float(k)/float(n), float(bits)*2.3283064365386963e-10);
}

void main() {
    vec3 n = normalize(v_direction);
    if (u_roughness == 0.0) {  // the mirror: the environment itself, at this level's resolution
        frag_colour = vec4(min(textureLod(u_cube_map, n, u_min_lod).rgb, HALF_MAX), 1.0);
        return;
    }
    float alpha = u_roughness*u_roughness;
    float alpha2 = alpha*alpha;
    // A frame (t, b, n) for turning half vectors from tangent space to world space.
    vec3 helper = abs(n.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
    vec3 t = normalize(cross(helper, n));
    vec3 b = cross(n, t);
    float texel_solid_angle = 4.0*PI/(6.0*u_source_size*u_source_size);

    vec3 sum = vec3(0.0);
    float weight = 0.0;
    uint count = uint(u_samples);
    for (uint k = 0u; k < count; ++k) {
        vec2 xi = hammersley(k, count);
        // GGX: cos(theta_h)^2 = (1 - xi) / (1 + (alpha^2 - 1) xi), drawn with density D(h)(n.h).
        float cos_h = sqrt((1.0 - xi.y)/(1.0 + (alpha2 - 1.0)*xi.y));
        float sin_h = sqrt(max(1.0 - cos_h*cos_h, 0.0));
        float phi = 2.0*PI*xi.x;
        vec3 h = t*(sin_h*cos(phi)) + b*(sin_h*sin(phi)) + n*cos_h;
        vec3 l = 2.0*cos_h*h - n;
        float n_dot_l = dot(n, l);
        // Density of l: D(h)(n.h) / (4 v.h) with v = n, i.e. D(h) / 4. The sample stands for
        // 1 / (count * density) steradians: the mipmap level whose texels are that large.
        float d = (cos_h*cos_h*(alpha2 - 1.0) + 1.0);
        float density = alpha2/(PI*d*d)/4.0;
        float lod = max(0.5*log2(1.0/(float(count)*density*texel_solid_angle)), u_min_lod);
        // The weight is 0 below the horizon: no branch around the lookup.
        float w = max(n_dot_l, 0.0);
        sum += w*textureLod(u_cube_map, l, lod).rgb;
        weight += w;
    }
    frag_colour = vec4(min(sum/max(weight, 1.0e-6), HALF_MAX), 1.0);
}

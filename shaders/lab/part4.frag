#version 300 es
precision highp float;

// Try it yourself, W07P4: a bump-mapped mirror.
// The normal map holds a normal per texel in tangent space, stored as 0.5 + 0.5 n. It is
// wrapped around the sphere by spherical_uv, and rotate_to_normal turns a tangent-space
// vector into world space about the sphere's normal (both from the slides, given below).

#define MODE_BACKGROUND 1

uniform samplerCube u_cube_map;
uniform sampler2D u_normal_map;  // texture unit 1
uniform vec3 u_eye;

in vec3 v_position;
in vec3 v_normal;
in vec3 v_direction;

out vec4 frag_colour;

const float PI = 3.14159265358979;

vec3 rotate_to_normal(vec3 n, vec3 v) {
    float sgn_nz = sign(n.z + 1.0e-12);
    float a = -1.0/(1.0 + abs(n.z));
    float b = n.x*n.y*a;
    return vec3(1.0 + n.x*n.x*a, b, -sgn_nz*n.x)*v.x
         + vec3(sgn_nz*b, sgn_nz*(1.0 + n.y*n.y*a), -n.y)*v.y
         + n*v.z;
}

vec2 spherical_uv(vec3 n) {
    return vec2(1.0 - atan(n.z, n.x)/(2.0*PI), acos(clamp(n.y, -1.0, 1.0))/PI);
}

void main() {
#if MODE == MODE_BACKGROUND
    vec3 colour = texture(u_cube_map, v_direction).rgb;
#else
    vec3 n = normalize(v_normal);
    vec2 uv = spherical_uv(n);
    vec3 c = texture(u_normal_map, uv).rgb;
    // TODO: decode c to a tangent-space normal, rotate it to world space about n, and
    // reflect the eye ray about that bumped normal instead of n.
    vec3 bumped = n;  // for now: the smooth sphere's normal (part 3's mirror)
    vec3 colour = texture(u_cube_map, reflect(v_position - u_eye, bumped)).rgb;
#endif
    frag_colour = vec4(colour, 1.0);
}

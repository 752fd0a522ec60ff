#version 300 es
precision highp float;
precision highp int;

// MODE picks what the cube map is looked up with. The renderer builds one program per mode from
// this file, defining MODE above its first line, so that each program holds only its own lines
// (a GPU, or a software renderer, may run every branch of an `if` on a uniform).
#define MODE_NORMAL 0       // W07P1/P2 sphere: the world-space normal
#define MODE_BACKGROUND 1   // W07P2 background: the direction M_tex * p_ndc
#define MODE_MIRROR 2       // W07P3: reflect(p_w - e, n_w)
#define MODE_BUMP_MIRROR 3  // W07P4: reflect(p_w - e, n_bump), n_bump from the normal map
#ifndef MODE
#error MODE is not defined: the renderer (src/gl/renderer.cpp) defines it for each program
#endif

uniform samplerCube u_cube_map;  // texture unit 0
uniform sampler2D u_normal_map;  // texture unit 1, linear data (never sRGB-decoded)
uniform vec3 u_eye;

in vec3 v_position;
in vec3 v_normal;
in vec3 v_direction;

out vec4 frag_colour;

const float PI = 3.14159265358979;

// The slides' tangent-to-world rotation: the columns t, b, n of a frame built from n alone.
vec3 rotate_to_normal(vec3 n, vec3 v) {
    float sgn_nz = sign(n.z + 1.0e-12);
    float a = -1.0/(1.0 + abs(n.z));
    float b = n.x*n.y*a;
    return vec3(1.0 + n.x*n.x*a, b, -sgn_nz*n.x)*v.x
         + vec3(sgn_nz*b, sgn_nz*(1.0 + n.y*n.y*a), -n.y)*v.y
         + n*v.z;
}

// Spherical inverse mapping of a unit normal to the normal map's (u, v).
vec2 spherical_uv(vec3 n) {
    return vec2(1.0 - atan(n.z, n.x)/(2.0*PI), acos(clamp(n.y, -1.0, 1.0))/PI);
}

void main() {
#if MODE == MODE_NORMAL
    vec3 direction = normalize(v_normal);  // interpolation shortens the normal
#elif MODE == MODE_BACKGROUND
    vec3 direction = v_direction;
#elif MODE == MODE_MIRROR
    vec3 direction = reflect(v_position - u_eye, normalize(v_normal));
#elif MODE == MODE_BUMP_MIRROR
    vec3 n = normalize(v_normal);
    vec3 n_tangent = 2.0*texture(u_normal_map, spherical_uv(n)).rgb - 1.0;
    // 8-bit texels are not quite unit length; reflect() needs a unit normal.
    vec3 direction = reflect(v_position - u_eye, normalize(rotate_to_normal(n, n_tangent)));
#endif
    frag_colour = vec4(texture(u_cube_map, direction).rgb, 1.0);
}

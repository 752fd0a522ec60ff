#version 300 es
precision highp float;
precision highp int;

// The look-ups of parts 3 and 4 as students get them wrong: the named mistakes of
// src/core/mistakes.hpp that are a changed look-up. envmap-render --compare draws each as a variant
// of the reference, to name the likely mistake in a picture that differs. The renderer builds it as
// it builds envmap.frag, defining MODE (the background, the mirror or the bumpy mirror) and MISTAKE
// above its first line. It draws the course's own look only (shaded, values as stored), as envmap.frag's
// PLAIN programs do.
#define MODE_BACKGROUND 1   // the background, as envmap.frag draws it
#define MODE_MIRROR 2       // W07P3
#define MODE_BUMP_MIRROR 3  // W07P4
#define MISTAKE_EYE_REVERSED 1               // the eye ray e - p instead of p - e
#define MISTAKE_REFLECT_ARGUMENTS_SWAPPED 2  // reflect(n, i) instead of reflect(i, n)
#define MISTAKE_NORMAL_LOOKUP 3              // looked up with the (bumped) normal, not the reflected ray
#define MISTAKE_NORMAL_MAP_NOT_ROTATED 4     // part 4: 2c - 1 used as the world normal
#define MISTAKE_NORMAL_MAP_NOT_DECODED 5     // part 4: c rotated instead of 2c - 1
#if !defined(MODE) || !defined(MISTAKE)
#error MODE and MISTAKE are defined by the renderer (src/headless/main.cpp's variants)
#endif

uniform samplerCube u_cube_map;  // texture unit 0
uniform sampler2D u_normal_map;  // texture unit 1
uniform vec3 u_eye;

in vec3 v_position;
in vec3 v_normal;
in vec3 v_direction;

out vec4 frag_colour;

const float PI = 3.14159265358979;

// envmap.frag's: the slides' tangent-to-world rotation, and the spherical inverse mapping.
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
    vec3 d = v_direction;
#else
    vec3 n = normalize(v_normal);
    vec3 i = v_position - u_eye;
#if MISTAKE == MISTAKE_EYE_REVERSED
    i = u_eye - v_position;
#endif
#if MODE == MODE_BUMP_MIRROR
    vec3 c = texture(u_normal_map, spherical_uv(n)).rgb;
#if MISTAKE == MISTAKE_NORMAL_MAP_NOT_ROTATED
    n = normalize(2.0*c - 1.0);
#elif MISTAKE == MISTAKE_NORMAL_MAP_NOT_DECODED
    n = normalize(rotate_to_normal(n, c));
#else
    n = normalize(rotate_to_normal(n, 2.0*c - 1.0));
#endif
#endif
#if MISTAKE == MISTAKE_REFLECT_ARGUMENTS_SWAPPED
    vec3 d = reflect(n, normalize(i));  // GLSL's reflect(I, N) = I - 2 dot(N, I) N, with I and N swapped
#elif MISTAKE == MISTAKE_NORMAL_LOOKUP
    vec3 d = n;
#else
    vec3 d = reflect(i, n);
#endif
#endif
    frag_colour = vec4(texture(u_cube_map, d).rgb, 1.0);
}

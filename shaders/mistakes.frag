#version 300 es
// The look-ups of parts 3 and 4 as students get them wrong: the named mistakes of
// src/core/mistakes.hpp that are a changed look-up. envmap-render --compare draws each as a variant
// of the reference, to name the likely mistake in a picture that differs. This file is only the
// mistakes' main(): the renderer compiles it after envmap.frag's declarations and helpers (its
// uniforms, inputs, rotate_to_normal and spherical_uv: everything before envmap.frag's own main),
// with MODE (the background, the mirror or the bumpy mirror) and MISTAKE defined, as
// core/mistakes.cpp's mistake_shader puts them together. The course's own look only (shaded, values
// as stored), as envmap.frag's PLAIN programs.
#define MISTAKE_EYE_REVERSED 1               // the eye ray e - p instead of p - e
#define MISTAKE_REFLECT_ARGUMENTS_SWAPPED 2  // reflect(n, i) instead of reflect(i, n)
#define MISTAKE_NORMAL_LOOKUP 3              // looked up with the (bumped) normal, not the reflected ray
#define MISTAKE_NORMAL_MAP_NOT_ROTATED 4     // part 4: 2c - 1 used as the world normal
#define MISTAKE_NORMAL_MAP_NOT_DECODED 5     // part 4: c rotated instead of 2c - 1
#ifndef MISTAKE
#error MISTAKE is defined by the renderer (core/mistakes.cpp's mistake_shader)
#endif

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

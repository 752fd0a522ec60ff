#version 300 es
precision highp float;

// Try it yourself, W07P3: a mirror ball.
// A mirror shows what the eye ray sees once it is reflected about the normal.
// The background (MODE 1) is part 2's, already done.

#define MODE_BACKGROUND 1

uniform samplerCube u_cube_map;
uniform vec3 u_eye;  // the camera's position, in world space

in vec3 v_position;
in vec3 v_normal;
in vec3 v_direction;

out vec4 frag_colour;

void main() {
#if MODE == MODE_BACKGROUND
    vec3 colour = texture(u_cube_map, v_direction).rgb;
#else
    vec3 n = normalize(v_normal);
    // TODO: the incident ray from the eye to this point, reflected about n (GLSL's reflect(I, N)).
    vec3 direction = n;  // for now: the normal, as in part 1
    vec3 colour = texture(u_cube_map, direction).rgb;
#endif
    frag_colour = vec4(colour, 1.0);
}

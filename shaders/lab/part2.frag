#version 300 es
precision highp float;

// Try it yourself, W07P2: the environment behind the sphere.
// The renderer draws two things with this program: the sphere (MODE 0) and a quad over the
// whole screen at the far plane (MODE 1). For the quad, v_direction is M_tex * p: the
// world-space direction that pixel looks in (M_tex = [(V^-1)3x3 0; 0 0] P^-1).

#define MODE_SPHERE 0
#define MODE_BACKGROUND 1

uniform samplerCube u_cube_map;

in vec3 v_position;
in vec3 v_normal;
in vec3 v_direction;

out vec4 frag_colour;

void main() {
#if MODE == MODE_BACKGROUND
    // TODO: look the cube map up in the direction v_direction.
    vec3 colour = vec3(0.1);  // for now: grey
#else
    // The sphere, as in part 1.
    vec3 colour = texture(u_cube_map, normalize(v_normal)).rgb;
#endif
    frag_colour = vec4(colour, 1.0);
}

#version 300 es
precision highp float;

// Try it yourself, W07P1: a sphere textured by the cube map.
// The renderer draws the sphere with this program; v_normal is its world-space normal.
// The picture shows your program as soon as it builds, and the check below it says
// whether it matches the course's reference.

uniform samplerCube u_cube_map;  // the environment: six faces, texture unit 0

in vec3 v_position;  // the point on the sphere, in world space
in vec3 v_normal;    // its normal (interpolated, so not quite unit length)
in vec3 v_direction; // the background's direction (part 2)

out vec4 frag_colour;

void main() {
    vec3 n = normalize(v_normal);
    // TODO: look the cube map up in the direction of the normal (texture(samplerCube, vec3)).
    vec3 colour = 0.5 + 0.5*n;  // for now: the normal as a colour
    frag_colour = vec4(colour, 1.0);
}

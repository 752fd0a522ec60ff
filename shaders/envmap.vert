#version 300 es
precision highp float;
precision highp int;

// The vertex stage of every program of week 7: the sphere, and the background quad at the far plane.
//   sphere:     a_position is the object-space vertex (= its normal on the unit sphere);
//               model, view and projection as usual, M_tex = I.
//   background: a_position is an NDC corner (x, y, 0.999); model, view and projection are
//               identity, and M_tex = [(V^-1)3x3 0; 0 0] * P^-1 turns it into a world direction.

layout(location = 0) in vec3 a_position;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform mat4 u_texture_matrix;

out vec3 v_position;   // world-space position p_w
out vec3 v_normal;     // world-space normal n_w
out vec3 v_direction;  // M_tex * p: the background's lookup direction

void main() {
    vec4 p = vec4(a_position, 1.0);
    vec4 p_world = u_model * p;
    v_position = p_world.xyz;
    v_normal = mat3(u_model) * a_position;  // the model matrix is a rotation: no inverse transpose
    v_direction = (u_texture_matrix * p).xyz;
    gl_Position = u_projection * u_view * p_world;
}

#version 300 es
precision highp float;
precision highp int;

// The vertex stage of every program of week 7: the sphere, and the background quad at the far plane.
//   sphere:     a_position is the object-space vertex (= its normal on the unit sphere);
//               model, view and projection as usual, M_tex = I.
//   background: a_position is an NDC corner (x, y, 0.999); model, view and projection are
//               identity, and M_tex = [(V^-1)3x3 0; 0 0] * P^-1 turns it into a world direction.

// MODE_LIT's programs get their own vertex stage, built with MODE defined as for envmap.frag: it
// works out part 6's material, whose terms vary slowly over the ball. Every other program shares
// the one built without MODE.
#define MODE_LIT 5
#ifndef MODE
#define MODE 0
#endif

layout(location = 0) in vec3 a_position;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform mat4 u_texture_matrix;

out vec3 v_position;   // world-space position p_w
out vec3 v_normal;     // world-space normal n_w
out vec3 v_direction;  // M_tex * p: the background's lookup direction

#if MODE == MODE_LIT
// part 6: the terms that depend on n and n.v alone, per vertex (the fragment stage reads the
// environment around the reflected ray, per pixel, and weighs it: specular C(r) + ambient)
uniform vec3 u_eye;
uniform vec3 u_irradiance[9];  // E(n) / pi in spherical harmonics (core/lighting.hpp), the window applied
uniform sampler2D u_dfg;       // texture unit 3: the split sum's (A, B), n.v across, roughness up
uniform float u_roughness;     // the roughness, where the DFG table is read
uniform vec3 u_base_color;     // the material's base colour, linear
uniform float u_metallic;      // 0 a dielectric, 1 a metal
uniform int u_lighting;        // LIGHTING_*
#define DFG_SIZE 32            // the DFG table's texels a side (core/lighting.hpp's kDfgSize)
#define LIGHTING_BOTH 0
#define LIGHTING_DIFFUSE 1     // the Lambert term alone: base (1 - metallic) E / pi
#define LIGHTING_SPECULAR 2    // the split sum alone, with the multiple-scattering term
out vec3 v_specular;           // the prefiltered environment's weight
out vec3 v_ambient;            // the light that does not depend on the reflected ray

// E(n) / pi: the nine real spherical harmonics of order 2 at n, weighted by their coefficients.
vec3 irradiance_sh(vec3 n) {
    vec3 e = u_irradiance[0]*0.282095
           + 0.488603*(u_irradiance[1]*n.y + u_irradiance[2]*n.z + u_irradiance[3]*n.x)
           + 1.092548*(u_irradiance[4]*n.x*n.y + u_irradiance[5]*n.y*n.z + u_irradiance[7]*n.x*n.z)
           + u_irradiance[6]*(0.315392*(3.0*n.z*n.z - 1.0)) + u_irradiance[8]*(0.546274*(n.x*n.x - n.y*n.y));
    return max(e, 0.0);  // the series rings below 0 under a bright sun
}

// Where the DFG table holds (n.v, roughness): its first and last texels lie on 0 and 1.
vec2 dfg_coordinates(float n_dot_v, float roughness) {
    return (vec2(n_dot_v, roughness)*float(DFG_SIZE - 1) + 0.5)/float(DFG_SIZE);
}

// glTF's metallic-roughness material by the split sum, energy kept (Fdez-Aguera 2019), from `e`,
// E(n) / pi, and `dfg`, the table's (A, B) at n.v: the weights of the prefiltered environment C(r),
// colour = specular C(r) + ambient. The specular weight F0 A + B is linear in the table, so
// interpolated between vertices it is the pixel's own; the ambient's terms vary as slowly.
void shade_lit(vec3 e, vec2 dfg, out vec3 specular, out vec3 ambient) {
    vec3 base = u_base_color;
    float metallic = u_metallic;
    vec3 diffuse = base*(1.0 - metallic)*e;
    vec3 f0 = mix(vec3(0.04), base, metallic);
    vec3 fss_ess = f0*dfg.x + dfg.y;
    float e_ms = 1.0 - (dfg.x + dfg.y);
    vec3 f_avg = f0 + (1.0 - f0)/21.0;
    vec3 fms_ems = fss_ess*f_avg*e_ms/(1.0 - f_avg*e_ms);
    specular = fss_ess;
    if (u_lighting == LIGHTING_DIFFUSE) { specular = vec3(0.0); ambient = diffuse; return; }
    if (u_lighting == LIGHTING_SPECULAR) { ambient = fms_ems*e; return; }
    ambient = fms_ems*e + diffuse*(1.0 - fss_ess - fms_ems);
}
// end of part 6
#endif

void main() {
    vec4 p = vec4(a_position, 1.0);
    vec4 p_world = u_model * p;
    v_position = p_world.xyz;
    v_normal = mat3(u_model) * a_position;  // the model matrix is a rotation: no inverse transpose
    v_direction = (u_texture_matrix * p).xyz;
    gl_Position = u_projection * u_view * p_world;
#if MODE == MODE_LIT
    vec3 n = normalize(v_normal);
    vec2 dfg = textureLod(u_dfg, dfg_coordinates(clamp(dot(n, normalize(u_eye - v_position)), 0.0, 1.0), u_roughness), 0.0).rg;
    shade_lit(irradiance_sh(n), dfg, v_specular, v_ambient);
#endif
}

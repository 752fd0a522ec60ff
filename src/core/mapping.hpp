// The two mappings of W07P4, written once for the CPU. The shader has its own copy in GLSL
// (shaders/envmap.frag); the tests check both against the same expectations.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace envmap {

// Spherical inverse mapping of a unit vector: u = 1 - atan(z, x) / 2pi, v = acos(y) / pi.
glm::vec2 spherical_uv(const glm::vec3& n);

// The inverse of spherical_uv: (sin(pi v) cos(2pi(1-u)), cos(pi v), sin(pi v) sin(2pi(1-u))).
glm::vec3 spherical_direction(const glm::vec2& uv);

// The slides' tangent-to-world rotation: the frame [t b n] built from n alone, applied to v.
glm::vec3 rotate_to_normal(const glm::vec3& n, const glm::vec3& v);

}  // namespace envmap

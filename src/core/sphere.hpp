// The unit sphere of the slides: a tetrahedron subdivided recursively, every new vertex pushed out
// onto the sphere. The normal of a vertex is its position.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace envmap {

struct SphereMesh {
    std::vector<glm::vec3> positions;    // shared vertices, each on the unit sphere
    std::vector<std::uint32_t> indices;  // counter-clockwise seen from outside, 3 per triangle
};

// 4 * 4^level triangles and 2 * 4^level + 2 vertices.
SphereMesh make_sphere(int level);
constexpr int sphere_triangle_count(int level) { return 4 << (2 * level); }

}  // namespace envmap

#include "sphere.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>

#include <glm/geometric.hpp>

namespace envmap {
namespace {

// Splits every triangle into four at its edge midpoints. Midpoints are shared between the two
// triangles of an edge, so the mesh stays closed and indexed: the first triangle with an edge
// makes its midpoint, and the other finds it in the list of edges kept at the edge's lower vertex
// (at most six edges meet at a vertex). No sort and no hash map: small code, which counts on the
// web.
void subdivide(SphereMesh& mesh) {
    constexpr std::uint32_t none = ~0u;
    struct Edge {
        std::uint32_t other, next;  // the upper vertex; the next edge of the same lower vertex
    };
    const auto first = std::uint32_t(mesh.positions.size());
    std::vector<std::uint32_t> edges_at(first, none);  // each vertex's first edge (its midpoint: first + edge)
    std::vector<Edge> edges;
    edges.reserve(mesh.indices.size() / 2);  // a closed mesh has 3/2 edges per triangle
    mesh.positions.reserve(first + mesh.indices.size() / 2);
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
        if (b < a) std::swap(a, b);
        std::uint32_t e = edges_at[a];
        while (e != none && edges[e].other != b) e = edges[e].next;
        if (e == none) {
            e = std::uint32_t(edges.size());
            edges.push_back({b, edges_at[a]});
            edges_at[a] = e;
            mesh.positions.push_back(glm::normalize(mesh.positions[a] + mesh.positions[b]));
        }
        return first + e;
    };

    std::vector<std::uint32_t> finer(mesh.indices.size() * 4);
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
        const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
        const std::uint32_t four[12] = {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca};
        std::copy(four, four + 12, finer.begin() + std::ptrdiff_t(4 * i));
    }
    mesh.indices = std::move(finer);
}

}  // namespace

SphereMesh make_sphere(int level) {
    SphereMesh mesh;
    // The slides' tetrahedron: one vertex at the +z pole, three below it.
    mesh.positions = {{0.0f, 0.0f, 1.0f},
                      {0.0f, 0.942809f, -0.333333f},
                      {-0.816497f, -0.471405f, -0.333333f},
                      {0.816497f, -0.471405f, -0.333333f}};
    for (glm::vec3& p : mesh.positions) p = glm::normalize(p);
    // Counter-clockwise seen from outside, so that back faces can be culled.
    mesh.indices = {0, 2, 3, 0, 3, 1, 0, 1, 2, 1, 3, 2};
    for (int i = 0; i < level; ++i) subdivide(mesh);
    return mesh;
}

}  // namespace envmap

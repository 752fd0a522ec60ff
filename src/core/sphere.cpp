#include "sphere.hpp"

#include <algorithm>
#include <cstdint>

#include <glm/geometric.hpp>

namespace envmap {
namespace {

// Splits every triangle into four at its edge midpoints. Midpoints are shared between the two
// triangles of an edge, so the mesh stays closed and indexed: every edge is listed once, sorted,
// and its midpoint is vertex (count so far + its place in the list). A sorted list is smaller
// code than a hash map, which counts on the web.
void subdivide(SphereMesh& mesh) {
    auto edge = [](std::uint32_t a, std::uint32_t b) {
        return a < b ? (std::uint64_t(a) << 32) | b : (std::uint64_t(b) << 32) | a;
    };
    std::vector<std::uint64_t> edges;
    edges.reserve(mesh.indices.size());
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3)
        for (int k = 0; k < 3; ++k) edges.push_back(edge(mesh.indices[i + k], mesh.indices[i + (k + 1) % 3]));
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

    const auto first = std::uint32_t(mesh.positions.size());
    for (std::uint64_t e : edges)
        mesh.positions.push_back(glm::normalize(mesh.positions[e >> 32] + mesh.positions[e & 0xffffffffu]));
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
        return first + std::uint32_t(std::lower_bound(edges.begin(), edges.end(), edge(a, b)) - edges.begin());
    };

    std::vector<std::uint32_t> finer;
    finer.reserve(mesh.indices.size() * 4);
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
        const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
        finer.insert(finer.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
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

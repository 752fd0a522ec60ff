// The slides' sphere: a subdivided tetrahedron, closed, outward-facing, every vertex on the sphere.
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core/sphere.hpp"

namespace envmap {
namespace {

class SphereLevel : public ::testing::TestWithParam<int> {};

TEST_P(SphereLevel, HasTheRightCounts) {
    const int level = GetParam();
    const SphereMesh mesh = make_sphere(level);
    const std::size_t four_to_level = std::size_t(1) << (2 * level);
    EXPECT_EQ(mesh.indices.size(), 3 * 4 * four_to_level) << "4 * 4^L triangles";
    EXPECT_EQ(mesh.positions.size(), 2 * four_to_level + 2) << "2 * 4^L + 2 vertices";
    for (std::uint32_t index : mesh.indices) ASSERT_LT(index, mesh.positions.size());
}

TEST_P(SphereLevel, EveryVertexIsOnTheUnitSphereAndDistinct) {
    const SphereMesh mesh = make_sphere(GetParam());
    std::set<std::tuple<long, long, long>> seen;
    for (const glm::vec3& p : mesh.positions) {
        ASSERT_LT(std::abs(double(glm::length(p)) - 1.0), 1e-6) << p.x << ", " << p.y << ", " << p.z;
        const auto key = std::make_tuple(std::lround(p.x * 1e5), std::lround(p.y * 1e5), std::lround(p.z * 1e5));
        EXPECT_TRUE(seen.insert(key).second) << "duplicate vertex " << p.x << ", " << p.y << ", " << p.z;
    }
}

TEST_P(SphereLevel, TrianglesAreCounterClockwiseSeenFromOutside) {
    const SphereMesh mesh = make_sphere(GetParam());
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const glm::vec3 a = mesh.positions[mesh.indices[i]], b = mesh.positions[mesh.indices[i + 1]],
                        c = mesh.positions[mesh.indices[i + 2]];
        const glm::vec3 normal = glm::cross(b - a, c - a);
        ASSERT_GT(glm::dot(normal, (a + b + c) / 3.0f), 0.0f) << "triangle " << i / 3 << " faces inwards";
        ASSERT_GT(glm::length(normal), 0.0f) << "triangle " << i / 3 << " is degenerate";
    }
}

TEST_P(SphereLevel, IsClosedWithEveryEdgeSharedByExactlyTwoTriangles) {
    const SphereMesh mesh = make_sphere(GetParam());
    // Each directed edge once (consistent orientation), each undirected edge twice (closed).
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed, undirected;
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t from = mesh.indices[i + k], to = mesh.indices[i + (k + 1) % 3];
            ASSERT_NE(from, to);
            ++directed[{from, to}];
            ++undirected[{std::min(from, to), std::max(from, to)}];
        }
    }
    for (const auto& [edge, count] : directed) ASSERT_EQ(count, 1) << edge.first << "->" << edge.second;
    for (const auto& [edge, count] : undirected) ASSERT_EQ(count, 2) << edge.first << "-" << edge.second;
    // Euler: V - E + F = 2 for a closed surface of genus 0.
    EXPECT_EQ(long(mesh.positions.size()) - long(undirected.size()) + long(mesh.indices.size() / 3), 2);
}

INSTANTIATE_TEST_SUITE_P(Levels0To6, SphereLevel, ::testing::Range(0, 7));

TEST(Sphere, StartsFromTheSlidesTetrahedron) {
    const SphereMesh mesh = make_sphere(0);
    const glm::vec3 slides[] = {{0.0f, 0.0f, 1.0f},
                                {0.0f, 0.942809f, -0.333333f},
                                {-0.816497f, -0.471405f, -0.333333f},
                                {0.816497f, -0.471405f, -0.333333f}};
    ASSERT_EQ(mesh.positions.size(), 4u);
    for (int i = 0; i < 4; ++i) EXPECT_LT(glm::length(mesh.positions[i] - slides[i]), 2e-6f) << "vertex " << i;
}

TEST(Sphere, FinerLevelsKeepTheCoarserVertices) {
    // Subdivision only adds midpoints: every level-2 vertex is still a vertex at level 4.
    const SphereMesh coarse = make_sphere(2), fine = make_sphere(4);
    for (const glm::vec3& p : coarse.positions) {
        bool found = false;
        for (const glm::vec3& q : fine.positions) found = found || glm::length(p - q) < 1e-6f;
        EXPECT_TRUE(found) << p.x << ", " << p.y << ", " << p.z;
    }
}

TEST(Sphere, LevelSixIsRoundEnough) {
    // The default level: no triangle's centroid sinks more than 0.1 % below the sphere.
    const SphereMesh mesh = make_sphere(6);
    float lowest = 1.0f;
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const glm::vec3 centroid = (mesh.positions[mesh.indices[i]] + mesh.positions[mesh.indices[i + 1]] +
                                    mesh.positions[mesh.indices[i + 2]]) / 3.0f;
        lowest = std::min(lowest, glm::length(centroid));
    }
    EXPECT_GT(lowest, 0.999f);
}

}  // namespace
}  // namespace envmap

// W07P4's two mappings: the spherical inverse mapping and the slides' rotate_to_normal, as the
// project's CPU reference has them (tests/render/reference.hpp: the C++ twin of the shaders').
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "render/reference.hpp"

namespace envmap {
namespace {

using reference::rotate_to_normal;
using reference::spherical_direction;
using reference::spherical_uv;

constexpr double kPi = 3.14159265358979323846;

std::string text(const glm::dvec3& v) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "(%.9g, %.9g, %.9g)", v.x, v.y, v.z);
    return buffer;
}

// Evenly spread unit vectors (a Fibonacci spiral from pole to pole, poles included).
std::vector<glm::dvec3> sphere_points(int count) {
    std::vector<glm::dvec3> points;
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
        const double y = 1.0 - 2.0 * i / (count - 1);
        const double r = std::sqrt(std::max(0.0, 1.0 - y * y));
        points.emplace_back(float(r * std::cos(golden * i)), float(y), float(r * std::sin(golden * i)));
    }
    return points;
}

// Distance between two u values on the circle (u and u + 1 are the same place).
double wrapped_distance(double a, double b) {
    const double d = std::abs(a - b) - std::floor(std::abs(a - b));
    return std::min(d, 1.0 - d);
}

TEST(SphericalUv, MatchesTheSlidesFormulaOnTheAxes) {
    // u = 1 - atan(z, x) / 2pi, v = acos(y) / pi.
    struct Case {
        glm::dvec3 n;
        float u, v;
    } cases[] = {
        {{1, 0, 0}, 1.0f, 0.5f},  {{0, 0, 1}, 0.75f, 0.5f}, {{-1, 0, 0}, 0.5f, 0.5f},
        {{0, 0, -1}, 1.25f, 0.5f}, {{0, 1, 0}, 1.0f, 0.0f},  {{0, -1, 0}, 1.0f, 1.0f},
    };
    for (const Case& c : cases) {
        const glm::dvec2 uv = spherical_uv(c.n);
        EXPECT_NEAR(uv.x, c.u, 1e-6) << text(c.n);
        EXPECT_NEAR(uv.y, c.v, 1e-6) << text(c.n);
    }
}

TEST(SphericalUv, IsExactlyTheSlidesFormulaEverywhere) {
    for (const glm::dvec3& n : sphere_points(500)) {
        const glm::dvec2 uv = spherical_uv(n);
        EXPECT_NEAR(uv.x, 1.0 - std::atan2(double(n.z), double(n.x)) / (2 * kPi), 1e-6) << text(n);
        EXPECT_NEAR(uv.y, std::acos(std::clamp(double(n.y), -1.0, 1.0)) / kPi, 1e-6) << text(n);
    }
}

TEST(SphericalUv, DirectionToUvToDirectionRoundTripsOverTheWholeSphere) {
    for (const glm::dvec3& n : sphere_points(2000)) {
        const glm::dvec3 back = spherical_direction(spherical_uv(n));
        EXPECT_LT(glm::length(back - n), 2e-6f) << text(n) << " came back as " << text(back);
    }
    // Just off the poles, where u is decided by a small x, z. (Much closer, y rounds to 1 in
    // float and acos(y) loses the offset: a float limit, not the mapping's.) The error of acos
    // grows as 1 / sin(theta) there, hence the looser bound.
    for (float y : {1.0f, -1.0f}) {
        const glm::dvec3 n = glm::normalize(glm::dvec3(1e-2f, y, -2e-2f));
        EXPECT_LT(glm::length(spherical_direction(spherical_uv(n)) - n), 1e-5f) << text(n);
    }
    // The poles themselves.
    EXPECT_LT(glm::length(spherical_direction(spherical_uv({0, 1, 0})) - glm::dvec3(0, 1, 0)), 1e-6f);
    EXPECT_LT(glm::length(spherical_direction(spherical_uv({0, -1, 0})) - glm::dvec3(0, -1, 0)), 1e-6f);
}

TEST(SphericalUv, UvToDirectionToUvRoundTripsAwayFromTheSeamAndPoles) {
    for (int i = 1; i < 40; ++i) {
        for (int j = 1; j < 20; ++j) {
            const glm::dvec2 uv(float(i) / 40.0f, float(j) / 20.0f);
            const glm::dvec3 n = spherical_direction(uv);
            EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
            const glm::dvec2 back = spherical_uv(n);
            // u comes back in [0.5, 1.5): the same place on the texture, which repeats in s.
            EXPECT_LT(wrapped_distance(back.x, uv.x), 2e-6) << uv.x << ", " << uv.y;
            EXPECT_NEAR(back.y, uv.y, 2e-6) << uv.x << ", " << uv.y;
        }
    }
}

struct Frame3 {
    glm::dvec3 t, b, n;
};

Frame3 frame_of(const glm::dvec3& n) {
    return {rotate_to_normal(n, {1, 0, 0}), rotate_to_normal(n, {0, 1, 0}), rotate_to_normal(n, {0, 0, 1})};
}

void expect_orthonormal_right_handed_frame(const glm::dvec3& n) {
    SCOPED_TRACE("n = " + text(n));
    const Frame3 f = frame_of(n);
    EXPECT_LT(glm::length(f.n - n), 1e-7f) << "third column is n";
    EXPECT_NEAR(glm::length(f.t), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(f.b), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(f.t, f.b), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(f.t, f.n), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(f.b, f.n), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(glm::cross(f.t, f.b), f.n), 1.0f, 1e-5f) << "right-handed: t x b = n";
    // Linear: any tangent-space vector goes to the same combination of the columns.
    const glm::dvec3 v(0.3f, -0.5f, 0.81f);
    EXPECT_LT(glm::length(rotate_to_normal(n, v) - (v.x * f.t + v.y * f.b + v.z * f.n)), 1e-6f);
}

TEST(RotateToNormal, GivesAnOrthonormalFrameWithNAsItsThirdColumnAllOverTheSphere) {
    for (const glm::dvec3& n : sphere_points(3000)) expect_orthonormal_right_handed_frame(n);
}

TEST(RotateToNormal, HoldsAtThePolesExactly) {
    expect_orthonormal_right_handed_frame({0, 0, 1});
    expect_orthonormal_right_handed_frame({0, 0, -1});
    // The poles themselves: the frame of n = +z is the identity.
    const Frame3 top = frame_of({0, 0, 1});
    EXPECT_EQ(top.t, glm::dvec3(1, 0, 0));
    EXPECT_EQ(top.b, glm::dvec3(0, 1, 0));
}

TEST(RotateToNormal, HoldsNextToThePoles) {
    for (float z : {1.0f, -1.0f}) {
        for (float e : {1e-7f, 1e-5f, 1e-3f}) {
            expect_orthonormal_right_handed_frame(glm::normalize(glm::dvec3(e, 0, z)));
            expect_orthonormal_right_handed_frame(glm::normalize(glm::dvec3(0, -e, z)));
            expect_orthonormal_right_handed_frame(glm::normalize(glm::dvec3(-e, e, z)));
        }
    }
}

TEST(RotateToNormal, HoldsOnAndNearTheEquator) {
    // (Not n.z = -1e-12 exactly: there the slides' sign(n.z + 1e-12) is sign(0) = 0 and the frame
    // collapses, in GLSL as here. The offset moves sign's zero off n.z = 0 but not away.)
    for (float z : {0.0f, -0.0f, 1e-7f, -1e-7f, 1e-12f, 1e-4f, -1e-4f}) {
        for (int i = 0; i < 24; ++i) {
            const double angle = 2 * kPi * i / 24.0;
            const double r = std::sqrt(1.0 - double(z) * z);
            expect_orthonormal_right_handed_frame({float(r * std::cos(angle)), float(r * std::sin(angle)), z});
        }
    }
}

TEST(RotateToNormal, FlatNormalGivesTheSurfaceNormal) {
    // The flat normal map (128, 128, 255) decodes to about (0, 0, 1): the mirror of W07P3.
    for (const glm::dvec3& n : sphere_points(200)) {
        const glm::dvec3 flat(2 * 128 / 255.0f - 1, 2 * 128 / 255.0f - 1, 1.0f);
        EXPECT_GT(glm::dot(glm::normalize(rotate_to_normal(n, flat)), n), 0.9999f) << text(n);
    }
}

TEST(RotateToNormal, ReproducesTheSlidesCodeOnAKnownNormal) {
    // Worked by hand from the slides' code for n = (0.6, 0, 0.8): a = -1/1.8, b = 0, sgn = 1.
    const glm::dvec3 n(0.6f, 0.0f, 0.8f);
    const Frame3 f = frame_of(n);
    EXPECT_NEAR(f.t.x, 1.0 - 0.36 / 1.8, 1e-6);
    EXPECT_NEAR(f.t.y, 0.0, 1e-6);
    EXPECT_NEAR(f.t.z, -0.6, 1e-6);
    EXPECT_NEAR(f.b.x, 0.0, 1e-6);
    EXPECT_NEAR(f.b.y, 1.0, 1e-6);
    EXPECT_NEAR(f.b.z, 0.0, 1e-6);
    // And below the equator the sign flips the tangent's z and the bitangent's y.
    const Frame3 g = frame_of({0.0f, 0.6f, -0.8f});
    EXPECT_NEAR(g.t.x, 1.0, 1e-6);
    EXPECT_NEAR(g.t.z, 0.0, 1e-6);
    EXPECT_NEAR(g.b.y, -(1.0 - 0.36 / 1.8), 1e-6);
    EXPECT_NEAR(g.b.z, -0.6, 1e-6);
}

}  // namespace
}  // namespace envmap

// The camera of the slides and W07P2's M_tex, checked against geometry worked out here from eye,
// target, up, fovy and aspect alone (no GLM matrices in the expectations).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include "core/camera.hpp"

namespace envmap {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Vec3d {
    double x, y, z;
};
Vec3d operator+(Vec3d a, Vec3d b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3d operator-(Vec3d a, Vec3d b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3d operator*(double s, Vec3d a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(Vec3d a, Vec3d b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3d cross(Vec3d a, Vec3d b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec3d normalized(Vec3d a) { return (1.0 / std::sqrt(dot(a, a))) * a; }
Vec3d from(const glm::vec3& v) { return {v.x, v.y, v.z}; }

struct CameraCase {
    std::string name;
    Camera camera;
    double aspect;
};

std::vector<CameraCase> camera_cases() {
    std::vector<CameraCase> cases;
    cases.push_back({"default", Camera{}, 1.0});
    Camera oblique;
    oblique.eye = {-1.2f, 0.8f, 2.5f};
    oblique.target = {0.1f, -0.2f, 0.3f};
    oblique.fovy_degrees = 60.0f;
    cases.push_back({"oblique 2:1", oblique, 2.0});
    Camera rolled;  // up neither unit nor perpendicular to the line of sight: the frame is rolled
    rolled.eye = {2.0f, -1.0f, -3.0f};
    rolled.target = {0.0f, 0.5f, 0.0f};
    rolled.up = {0.6f, 2.0f, 0.4f};
    rolled.fovy_degrees = 30.0f;
    rolled.near_plane = 0.5f;
    rolled.far_plane = 20.0f;
    cases.push_back({"rolled 3:4", rolled, 0.75});
    Camera below;  // looking up at the sphere from under it, wide and short
    below.eye = {0.3f, -2.8f, 0.9f};
    below.up = {0.0f, 0.0f, 1.0f};
    below.fovy_degrees = 90.0f;
    cases.push_back({"from below 16:9", below, 16.0 / 9.0});
    return cases;
}

// The world-space direction of the ray through the NDC point (sx, sy): forward plus the offsets
// along the camera's right and true-up axes, scaled by the half extents of the frustum.
Vec3d frustum_direction(const Camera& camera, double aspect, double sx, double sy) {
    const Vec3d forward = normalized(from(camera.target) - from(camera.eye));
    const Vec3d right = normalized(cross(forward, from(camera.up)));
    const Vec3d true_up = cross(right, forward);
    const double half_height = std::tan(camera.fovy_degrees * kPi / 360.0);
    const double half_width = aspect * half_height;
    return normalized(forward + (sx * half_width) * right + (sy * half_height) * true_up);
}

TEST(TextureMatrix, MapsNdcCornersToFrustumCornerDirections) {
    for (const CameraCase& c : camera_cases()) {
        SCOPED_TRACE(c.name);
        const glm::mat4 m_tex = texture_matrix(c.camera.view(), c.camera.projection(float(c.aspect)));
        const double points[][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {0, 0}, {0.5, -0.25}};
        for (const auto& p : points) {
            SCOPED_TRACE("ndc " + std::to_string(p[0]) + ", " + std::to_string(p[1]));
            const glm::vec4 mapped = m_tex * glm::vec4(float(p[0]), float(p[1]), 0.999f, 1.0f);
            EXPECT_EQ(mapped.w, 0.0f) << "M_tex must give a direction (w = 0)";
            const Vec3d got = normalized(from(glm::vec3(mapped)));
            const Vec3d want = frustum_direction(c.camera, c.aspect, p[0], p[1]);
            EXPECT_NEAR(got.x, want.x, 2e-5);
            EXPECT_NEAR(got.y, want.y, 2e-5);
            EXPECT_NEAR(got.z, want.z, 2e-5);
            EXPECT_GT(dot(got, want), 0.99999) << "same direction, not the opposite one";
        }
    }
}

TEST(TextureMatrix, DirectionDoesNotDependOnNdcDepth) {
    // Every point of a pixel's ray maps to the same direction: the quad's z = 0.999 is not special.
    for (const CameraCase& c : camera_cases()) {
        SCOPED_TRACE(c.name);
        const glm::mat4 m_tex = texture_matrix(c.camera.view(), c.camera.projection(float(c.aspect)));
        const Vec3d at_far = normalized(from(glm::vec3(m_tex * glm::vec4(0.7f, -0.9f, 0.999f, 1.0f))));
        for (float z : {-0.9f, 0.0f, 0.5f}) {
            const Vec3d other = normalized(from(glm::vec3(m_tex * glm::vec4(0.7f, -0.9f, z, 1.0f))));
            EXPECT_GT(dot(at_far, other), 0.99999) << "z = " << z;
        }
    }
}

// The closed form against glm's general 4x4 inverse, and P times it against the identity, for every
// camera case and both clip-depth conventions.
TEST(TextureMatrix, InversePerspectiveIsTheInverse) {
    for (const CameraCase& c : camera_cases()) {
        for (const ClipDepth depth : {ClipDepth::MinusOneToOne, ClipDepth::ZeroToOne}) {
            SCOPED_TRACE(c.name + (depth == ClipDepth::ZeroToOne ? ", zero to one" : ", minus one to one"));
            const glm::mat4 p = c.camera.projection(float(c.aspect), depth);
            const glm::mat4 closed = inverse_perspective(p), general = glm::inverse(p), product = p * closed;
            for (int column = 0; column < 4; ++column)
                for (int row = 0; row < 4; ++row) {
                    const float scale = std::max(1.0f, std::abs(general[column][row]));
                    EXPECT_NEAR(closed[column][row], general[column][row], 1e-5f * scale) << column << ", " << row;
                    EXPECT_NEAR(product[column][row], column == row ? 1.0f : 0.0f, 1e-5f) << column << ", " << row;
                }
        }
    }
}

TEST(TextureMatrix, LastRowAndColumnAreZero) {
    const Camera camera = camera_cases()[2].camera;
    const glm::mat4 m_tex = texture_matrix(camera.view(), camera.projection(0.75f));
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(m_tex[i][3], 0.0f) << "row 3, column " << i;
    }
}

TEST(Camera, DefaultsAreTheSlides) {
    const Camera camera;
    EXPECT_EQ(camera.eye, glm::vec3(0, 0, 3));
    EXPECT_EQ(camera.target, glm::vec3(0, 0, 0));
    EXPECT_EQ(camera.up, glm::vec3(0, 1, 0));
    EXPECT_EQ(camera.fovy_degrees, 45.0f);
    EXPECT_EQ(camera.near_plane, 0.1f);
    EXPECT_EQ(camera.far_plane, 10.0f);
}

TEST(Camera, ViewAndProjectionPutTheTargetAtTheCentre) {
    for (const CameraCase& c : camera_cases()) {
        SCOPED_TRACE(c.name);
        const glm::mat4 view_projection = c.camera.projection(float(c.aspect)) * c.camera.view();
        const glm::vec4 clip = view_projection * glm::vec4(c.camera.target, 1.0f);
        ASSERT_GT(clip.w, 0.0f) << "the target is in front of the eye";
        EXPECT_NEAR(clip.x / clip.w, 0.0, 1e-5);
        EXPECT_NEAR(clip.y / clip.w, 0.0, 1e-5);
        // A point on the near plane along the line of sight lands at NDC z = -1 (GL clip space).
        const Vec3d forward = normalized(from(c.camera.target) - from(c.camera.eye));
        const Vec3d near_point = from(c.camera.eye) + double(c.camera.near_plane) * forward;
        const glm::vec4 near_clip = c.camera.projection(float(c.aspect)) * c.camera.view() *
                                    glm::vec4(float(near_point.x), float(near_point.y), float(near_point.z), 1.0f);
        EXPECT_NEAR(near_clip.z / near_clip.w, -1.0, 1e-4);
    }
}

TEST(Camera, OrbitKeepsTheDistanceAndTurnsAboutUp) {
    const Camera camera;
    const Camera turned = orbit(camera, float(kPi / 2), 0.0f);
    EXPECT_NEAR(glm::length(turned.eye - turned.target), 3.0, 1e-5);
    EXPECT_NEAR(turned.eye.y, 0.0, 1e-5) << "a pure yaw stays in the horizontal plane";
    EXPECT_NEAR(std::abs(turned.eye.x), 3.0, 1e-5) << "a quarter turn from +z ends on the x axis";
    const Camera raised = orbit(camera, 0.0f, 10.0f);  // far past the pole: clamped short of it
    EXPECT_NEAR(glm::length(raised.eye - raised.target), 3.0, 1e-5);
    EXPECT_GT(raised.eye.y, 2.9f);
    EXPECT_GT(glm::length(glm::cross(raised.eye - raised.target, raised.up)), 1e-3f)
        << "the eye never reaches the up axis, so lookAt stays well defined";
}

TEST(Camera, ZoomScalesTheDistanceWithinItsLimits) {
    const Camera camera;
    EXPECT_NEAR(zoom(camera, 0.5f).eye.z, 1.5, 1e-6);
    EXPECT_NEAR(zoom(camera, 0.01f).eye.z, kMinZoomDistance, 1e-6);
    EXPECT_NEAR(zoom(camera, 100.0f).eye.z, kMaxZoomDistance, 1e-6);
    EXPECT_EQ(zoom(camera, 0.0f).eye, camera.eye) << "a factor of 0 is ignored";
}

}  // namespace
}  // namespace envmap

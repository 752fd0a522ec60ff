#include "camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace envmap {

glm::mat4 Camera::view() const { return glm::lookAt(eye, target, up); }

glm::mat4 Camera::projection(float aspect, ClipDepth depth) const {
    const float fovy = glm::radians(fovy_degrees);
    return depth == ClipDepth::ZeroToOne ? glm::perspectiveRH_ZO(fovy, aspect, near_plane, far_plane)
                                         : glm::perspectiveRH_NO(fovy, aspect, near_plane, far_plane);
}

glm::mat4 inverse_perspective(const glm::mat4& p) {
    // Column-major, m[column][row]. The z and w rows of P, over its columns 2 and 3, are
    // [[A, B], [C, 0]] (A = p[2][2], B = p[3][2], C = p[2][3], which is -1 for a right-handed P);
    // their inverse is [[0, 1/C], [1/B, -A/(B C)]].
    glm::mat4 inverse(0.0f);
    inverse[0][0] = 1.0f / p[0][0];
    inverse[1][1] = 1.0f / p[1][1];
    inverse[3][2] = 1.0f / p[2][3];
    inverse[2][3] = 1.0f / p[3][2];
    inverse[3][3] = -p[2][2] / (p[3][2] * p[2][3]);
    return inverse;
}

glm::mat4 texture_matrix(const glm::mat4& view, const glm::mat4& projection) {
    glm::mat4 rotation(0.0f);  // the bottom row and the last column stay zero
    for (int column = 0; column < 3; ++column)
        for (int row = 0; row < 3; ++row) rotation[column][row] = view[row][column];  // V's rotation, transposed
    // rotation * P^-1, the product written out: P^-1's columns 0 and 1 pick rotation's columns 0
    // and 1, its column 2 picks rotation's column 3 (zero), and its column 3 picks column 2 (its
    // term of column 3 is zero too). The same floats as the full product, without the page's first
    // module holding a 4x4 multiply (about 0.4 KB gzip) for this one use.
    const glm::mat4 inverse = inverse_perspective(projection);
    glm::mat4 m(0.0f);
    m[0] = rotation[0] * inverse[0][0];
    m[1] = rotation[1] * inverse[1][1];
    m[3] = rotation[2] * inverse[3][2];
    return m;
}

Camera orbit(const Camera& camera, float yaw_radians, float pitch_radians) {
    const glm::vec3 up = glm::normalize(camera.up);
    const glm::vec3 offset = camera.eye - camera.target;
    const float distance = glm::length(offset);
    if (distance <= 0.0f) return camera;

    // Spherical coordinates of the eye about the target, with `up` as the pole.
    const glm::vec3 direction = offset / distance;
    glm::vec3 reference = glm::cross(up, glm::vec3(0.0f, 0.0f, 1.0f));
    if (glm::length(reference) < 1e-4f) reference = glm::cross(up, glm::vec3(1.0f, 0.0f, 0.0f));
    const glm::vec3 side = glm::normalize(glm::cross(reference, up));  // azimuth 0
    const glm::vec3 front = glm::cross(up, side);                     // azimuth 90 degrees

    const float limit = glm::radians(89.0f);
    float elevation = std::asin(std::clamp(glm::dot(direction, up), -1.0f, 1.0f));
    float azimuth = std::atan2(glm::dot(direction, front), glm::dot(direction, side));
    elevation = std::clamp(elevation + pitch_radians, -limit, limit);
    azimuth -= yaw_radians;

    Camera moved = camera;
    moved.eye = camera.target + distance * (std::cos(elevation) * (std::cos(azimuth) * side +
                                                                   std::sin(azimuth) * front) +
                                            std::sin(elevation) * up);
    return moved;
}

Camera zoom(const Camera& camera, float factor) {
    const glm::vec3 offset = camera.eye - camera.target;
    const float distance = glm::length(offset);
    if (distance <= 0.0f || !(factor > 0.0f)) return camera;
    const float wanted = std::clamp(distance * factor, kMinZoomDistance, kMaxZoomDistance);
    Camera moved = camera;
    moved.eye = camera.target + offset * (wanted / distance);
    return moved;
}

Camera orbit_by_drag(const Camera& camera, float dx, float dy, float view_height) {
    if (!(view_height > 0.0f)) return camera;
    const float radians_per_unit = glm::pi<float>() / view_height;
    return orbit(camera, dx * radians_per_unit, dy * radians_per_unit);
}

Camera zoom_by_steps(const Camera& camera, float steps) { return zoom(camera, std::pow(0.9f, steps)); }

Camera animate_orbit(const Camera& camera, float seconds) {
    return orbit(camera, kOrbitAnimationSpeed * seconds, 0.0f);
}

}  // namespace envmap

#include "mapping.hpp"

#include <algorithm>
#include <cmath>

namespace envmap {

constexpr float kPi = 3.14159265358979323846f;

glm::vec2 spherical_uv(const glm::vec3& n) {
    return {1.0f - std::atan2(n.z, n.x) / (2.0f * kPi), std::acos(std::clamp(n.y, -1.0f, 1.0f)) / kPi};
}

glm::vec3 spherical_direction(const glm::vec2& uv) {
    const float theta = kPi * uv.y, phi = 2.0f * kPi * (1.0f - uv.x);
    return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

glm::vec3 rotate_to_normal(const glm::vec3& n, const glm::vec3& v) {
    const float sgn_nz = (n.z + 1.0e-12f) > 0.0f ? 1.0f : ((n.z + 1.0e-12f) < 0.0f ? -1.0f : 0.0f);
    const float a = -1.0f / (1.0f + std::abs(n.z));
    const float b = n.x * n.y * a;
    return glm::vec3(1.0f + n.x * n.x * a, b, -sgn_nz * n.x) * v.x +
           glm::vec3(sgn_nz * b, sgn_nz * (1.0f + n.y * n.y * a), -n.y) * v.y + n * v.z;
}

}  // namespace envmap

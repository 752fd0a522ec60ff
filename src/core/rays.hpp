// The eye rays of a frame's camera, in double precision, built from the camera's own fields (as
// lookAt and perspective place them), not from the matrices the renderers use. For the checks
// that work from the picture's geometry: the silhouette of the fair check (compare.cpp) and the
// CPU reference (tests/render/reference.cpp).
#pragma once

#include <cmath>

#include <glm/glm.hpp>

#include "frame.hpp"

namespace envmap {

struct EyeRays {
    glm::dvec3 eye, forward, right, up;
    double half_width = 0, half_height = 0;  // tan(fovy / 2), times the aspect for the width
    double width = 0, height = 0;

    explicit EyeRays(const Frame& frame) : width(frame.width), height(frame.height) {
        const Camera& camera = frame.camera;
        eye = glm::dvec3(camera.eye);
        forward = glm::normalize(glm::dvec3(camera.target) - eye);
        right = glm::normalize(glm::cross(forward, glm::dvec3(camera.up)));
        up = glm::cross(right, forward);
        half_height = std::tan(double(camera.fovy_degrees) * 3.14159265358979323846 / 360.0);
        half_width = half_height * width / height;
    }

    // The ray through (px, py), in pixels from the picture's top-left corner (x to the right, y
    // down; pixel (x, y)'s centre is (x + 0.5, y + 0.5)). Not normalised.
    glm::dvec3 direction(double px, double py) const {
        return forward + (2.0 * px / width - 1.0) * half_width * right + (1.0 - 2.0 * py / height) * half_height * up;
    }
};

}  // namespace envmap

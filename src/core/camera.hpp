// The camera of the slides: view = lookAt(eye, target, up), projection = perspective(fovy, aspect,
// near, far), right-handed with GL clip space (or WebGPU's, ClipDepth::ZeroToOne). Orbit and zoom
// live here so that every shell (mouse, touch, animation) moves the camera the same way.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace envmap {

// Clip space's depth: GL's runs from -1 to 1, WebGPU's from 0 to 1 (the projection, and M_tex from
// its inverse, are built for the one that draws).
enum class ClipDepth : int { MinusOneToOne, ZeroToOne };

struct Camera {
    glm::vec3 eye{0.0f, 0.0f, 3.0f};
    glm::vec3 target{0.0f, 0.0f, 0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovy_degrees = 45.0f;
    float near_plane = 0.1f;
    float far_plane = 10.0f;

    glm::mat4 view() const;
    // perspective(fovy, aspect, near, far) with near at clip depth -1 (GL) or 0 (WebGPU), far at 1.
    glm::mat4 projection(float aspect, ClipDepth depth = ClipDepth::MinusOneToOne) const;
};

// M_tex = [(V^-1)^3x3 0; 0 0] * P^-1: maps an NDC position on the far-plane quad to the world-space
// direction of the ray through that pixel (W07P2). P^-1 is the inverse of the projection given, so
// that M_tex is right for either ClipDepth. V's rotation is orthonormal: its inverse is its
// transpose.
glm::mat4 texture_matrix(const glm::mat4& view, const glm::mat4& projection);

// P^-1 of a perspective projection (Camera::projection, either ClipDepth): P has five entries that
// are not zero (x and y scaled; z and w from z alone), and so has its inverse, in closed form.
// glm::inverse's general 4x4 gives the same, with 1 KB more in the page's first module.
glm::mat4 inverse_perspective(const glm::mat4& projection);

// Turns the eye about the target: yaw about the up vector, pitch towards it. The elevation stays
// short of the poles so that lookAt keeps a well-defined frame.
Camera orbit(const Camera& camera, float yaw_radians, float pitch_radians);

// Moves the eye along the line of sight: distance * factor, kept within [min, max].
constexpr float kMinZoomDistance = 1.25f;
constexpr float kMaxZoomDistance = 8.0f;
Camera zoom(const Camera& camera, float factor);

// The feel of the pointer, the wheel and the animation, shared by the shells so that a drag or a
// notch moves the camera alike on the desktop and on the web page.
// A drag across the full height of the view turns the eye by pi (yaw from dx, pitch from dy, both
// in the same units as view_height, y down the screen, as window and page coordinates run).
Camera orbit_by_drag(const Camera& camera, float dx, float dy, float view_height);
// One wheel notch towards the screen (positive steps) brings the eye 10% closer; negative steps move it away.
Camera zoom_by_steps(const Camera& camera, float steps);
// The orbit animation: the eye turns about the up vector at kOrbitAnimationSpeed for `seconds`.
constexpr float kOrbitAnimationSpeed = 0.5f;  // radians per second
Camera animate_orbit(const Camera& camera, float seconds);

}  // namespace envmap

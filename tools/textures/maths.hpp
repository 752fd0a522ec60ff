// The maths the texture generators share beside glm: glm::dvec3 for points, directions and linear
// colours, and the few formulas that glm lacks or rounds differently. The committed textures are
// compared bit for bit, so every formula here is part of their definition.
#pragma once

#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

namespace envmap::textures {

using glm::dvec3;

constexpr double kPi = 3.14159265358979323846;

inline double clamp01(double x) { return glm::clamp(x, 0.0, 1.0); }

// a + (b - a) t, for numbers and colours. glm::mix computes a (1 - t) + b t, which rounds
// differently and would change the textures.
template <class T>
T lerp(T a, T b, double t) {
    return a + (b - a) * t;
}

// 6t^5 - 15t^4 + 10t^3: zero first and second derivatives at 0 and 1.
inline double quintic(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

// glm::smoothstep with the quintic instead of the cubic.
inline double smootherstep(double e0, double e1, double x) { return quintic(clamp01((x - e0) / (e1 - e0))); }

// A channel in [0, 1] (clamped) as the nearest byte.
inline std::uint8_t to_byte(double x) { return static_cast<std::uint8_t>(std::lround(clamp01(x) * 255.0)); }

}  // namespace envmap::textures

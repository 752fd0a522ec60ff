// Deterministic noise for the texture generators: an integer hash, gradient noise in 2-D and 3-D,
// and fbm with a footprint (the size of one output sample in noise units) so that octaves finer
// than a texel fade out instead of aliasing. Nothing is random: the same input gives the same
// value on every run and machine.
#pragma once

#include <cstdint>

#include "maths.hpp"

namespace envmap::textures {

std::uint32_t mix32(std::uint32_t h);
std::uint32_t hash3(int x, int y, int z, std::uint32_t seed);

// Uniform in [0, 1).
double unit(std::uint32_t h);

// floor(x) as an int.
int ifloor(double x);

// Gradient noise, roughly in [-1, 1].
double noise2(double x, double y, std::uint32_t seed);
double noise3(dvec3 p, std::uint32_t seed);

// Sums of octaves of noise2 / noise3, each of double the frequency and `gain` times the amplitude.
double fbm2(double x, double y, int octaves, double footprint, std::uint32_t seed, double gain = 0.5);
double fbm3(dvec3 p, int octaves, double footprint, std::uint32_t seed, double gain = 0.5);

// Ridged fbm in [0, ~1]: sharp crests, for mountain silhouettes.
double ridged2(double x, double y, int octaves, double footprint, std::uint32_t seed);

}  // namespace envmap::textures

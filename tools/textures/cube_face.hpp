// Cube-map faces in the GL convention ("Selection of cube map images"), stored top row first.
// Face index order: posx, negx, posy, negy, posz, negz.
#pragma once

#include <array>

#include "maths.hpp"

namespace envmap::textures {

inline const std::array<const char*, 6> kFaceNames = {"posx", "negx", "posy", "negy", "posz", "negz"};
inline const std::array<const char*, 6> kFaceLabels = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

// The (unnormalised) direction through face coordinates sc, tc in [-1, 1] of a face; tc grows
// downwards, along the stored rows.
dvec3 face_direction(int face, double sc, double tc);

// The face a direction falls on (largest component; ties do not matter here).
int face_of(dvec3 d);

}  // namespace envmap::textures

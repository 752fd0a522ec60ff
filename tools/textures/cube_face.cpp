// Directions of cube-map texels, and the face of a direction (cube_face.hpp).
#include "cube_face.hpp"

#include <cmath>

namespace envmap::textures {

dvec3 face_direction(int face, double sc, double tc) {
    switch (face) {
        case 0: return {1.0, -tc, -sc};
        case 1: return {-1.0, -tc, sc};
        case 2: return {sc, 1.0, tc};
        case 3: return {sc, -1.0, -tc};
        case 4: return {sc, -tc, 1.0};
        default: return {-sc, -tc, -1.0};
    }
}

int face_of(dvec3 d) {
    const double ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
    if (ax >= ay && ax >= az) return d.x > 0 ? 0 : 1;
    if (ay >= az) return d.y > 0 ? 2 : 3;
    return d.z > 0 ? 4 : 5;
}

}  // namespace envmap::textures

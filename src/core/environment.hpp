// One image file as the whole environment: an equirectangular panorama, a cross or a strip, told
// apart by the image's aspect and converted once, at load, into the six faces of a cube map.
//
// Conventions (the faces are GL face images, as the posx/negx layout stores them: top row first,
// seen from inside the cube):
//   - panorama, 2:1: three.js's. The direction d has u = atan2(d.z, d.x) / (2 pi) + 0.5 and
//     v = asin(d.y) / pi + 0.5; the top row is v = 1 (+Y), the centre column looks along +X.
//     The faces are sampled bilinearly (u wraps, v is clamped) at each face texel's centre.
//   - horizontal cross, 4:3: the middle row is -X, +Z, +X, -Z; +Y above +Z, -Y below it.
//   - vertical cross, 3:4: +Y on top, then -X, +Z, +X, then -Y, then -Z rotated by 180 degrees.
//   - strips, 6:1 and 1:6: the faces in GL order +X, -X, +Y, -Y, +Z, -Z.
// Crosses and strips are copied texel for texel; nothing is resampled.
#pragma once

#include <string>

#include "cubemap.hpp"
#include "image.hpp"
#include "limits.hpp"
#include "result.hpp"

namespace envmap {

enum class EnvironmentKind : int { Panorama, HorizontalCross, VerticalCross, HorizontalStrip, VerticalStrip };

// "equirectangular panorama", "horizontal cross", "vertical cross", "horizontal strip", "vertical strip".
const char* environment_kind_name(EnvironmentKind kind);

// The kind of a single file of this size, by its aspect (exactly 2:1, 4:3, 3:4, 6:1 or 1:6, the
// cells of a cross or strip whole squares), or why none: "FILE: 1000x600 is not the shape of an
// environment: a panorama is 2:1, a cross 4:3 or 3:4, a strip 6:1 or 1:6".
Result<EnvironmentKind> environment_kind(const ImageInfo& size, const std::string& name);

// The side of the faces that the conversion makes: the cell of a cross or strip, and for a panorama
// width / 4 (the texel density of its equator), at most the limits' (and device's) cube-face side.
int environment_face_size(EnvironmentKind kind, const ImageInfo& size, const TextureLimits& limits = {});

// Everything that can be checked from the header before any pixel is decoded: the kind, the file's
// own size (kMaxImageSide), the converted faces' side against the limits, and the texture budget of
// the source and the converted cube map (bytes_per_texel: 4 for 8-bit sources, 8 for HDR).
Result<EnvironmentKind> check_environment(const ImageInfo& size, int bytes_per_texel, const std::string& name,
                                          const TextureLimits& limits = {});

// Converts a decoded image of that kind into a cube map (8-bit or half-float faces, as the image).
Result<CubeMap> unwrap_environment(const Image& image, EnvironmentKind kind, const std::string& name,
                                   const TextureLimits& limits = {});

}  // namespace envmap

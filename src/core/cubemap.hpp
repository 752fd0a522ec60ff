// Cube maps: which file is which face, and whether six images make a valid cube map.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "image.hpp"
#include "limits.hpp"
#include "result.hpp"

namespace envmap {

// GL's face order: TEXTURE_CUBE_MAP_POSITIVE_X + i.
enum class Face : int { PositiveX, NegativeX, PositiveY, NegativeY, PositiveZ, NegativeZ };
constexpr int kFaceCount = 6;
const char* face_label(Face face);  // "+X" ... "-Z"

// A folder layout: the file stems of the six faces in GL order, and whether the files are stored
// upside down relative to the GL spec (the course's own files are, and it uploads them with
// UNPACK_FLIP_Y_WEBGL = true).
struct CubeMapLayout {
    const char* name;
    std::array<const char*, kFaceCount> stems;
    bool flip_rows;
};

// The four layouts we recognise, in the order they are looked for.
extern const std::array<CubeMapLayout, 4> kCubeMapLayouts;
// The file extensions tried for every stem, in order (.hdr: Radiance, decoded to half floats).
extern const std::array<const char*, 4> kImageExtensions;

// The direction through face coordinates (s, t), 0..1, of GL cube-map face `face`: the GL spec's
// major-axis table (sc, tc, ma per face) solved for the direction, with sc = 2s - 1, tc = 2t - 1:
//   +X: sc = -z, tc = -y    -X: sc = +z, tc = -y    +Y: sc = +x, tc = +z
//   -Y: sc = +x, tc = -z    +Z: sc = +x, tc = -y    -Z: sc = -x, tc = -y
// Row t = 0 is a face image's top row (the posx/negx files as stored, CubeMap::faces). Not unit length.
std::array<double, 3> face_direction(int face, double s, double t);

struct CubeMap {
    std::array<Image, kFaceCount> faces;  // GL order, rows already in GL orientation (t = 0 first)
    int size() const { return faces[0].width; }
};

// Checks that six faces of these sizes make a cube map: all square, all the same size. `names` are
// the file names for messages. Used by every target, whoever decodes the images (the course page
// gives the sizes of the images the browser decoded).
Status validate_faces(const std::array<ImageInfo, kFaceCount>& sizes,
                      const std::array<std::string, kFaceCount>& names);

// Decodes six face files (bytes in GL order) into a cube map. Every header is read and checked
// first (sizes, square, all alike, all HDR or all 8-bit, the memory budget at 8 bytes a texel for
// HDR faces), so nothing is decoded for a bad set.
Result<CubeMap> decode_cube_map(const std::array<std::string_view, kFaceCount>& bytes,
                                const std::array<std::string, kFaceCount>& names, bool flip_rows,
                                const TextureLimits& limits = {});

// Decodes a normal map, its header checked against the limits first; `taken` bytes of the budget
// are the cube map's.
Result<Image> decode_normal_map(std::string_view bytes, const std::string& name, const TextureLimits& limits = {},
                                std::uint64_t taken = 0);

// The six face files of a folder, found by their names in any of the layouts.
struct CubeMapFiles {
    const CubeMapLayout* layout = nullptr;
    std::array<std::string, kFaceCount> paths;  // "FOLDER/posx.png"
};

// Picks the layout from the names of the files in `folder` (the shell lists them; the core reads
// nothing): the first layout with all six faces, each with the first of kImageExtensions there.
// Otherwise names what the likeliest layout lacks, or that no faces are there at all.
Result<CubeMapFiles> match_cube_map_files(const std::string& folder, const std::vector<std::string>& file_names);

}  // namespace envmap

// Cube maps: which file is which face, and whether six images make a valid cube map.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "image.hpp"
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
// The file extensions tried for every stem, in order.
extern const std::array<const char*, 3> kImageExtensions;

struct CubeMap {
    std::array<Image, kFaceCount> faces;  // GL order, rows already in GL orientation (t = 0 first)
    int size() const { return faces[0].width; }
};

// Checks that six decoded faces make a cube map: all square, all the same size. `names` are the
// file names for messages. Used by every target, whoever decoded the images.
Status validate_faces(const std::array<Image, kFaceCount>& faces,
                      const std::array<std::string, kFaceCount>& names);

// The six face files of a folder, found by their names in any of the layouts.
struct CubeMapFiles {
    const CubeMapLayout* layout = nullptr;
    std::array<std::string, kFaceCount> paths;
};
Result<CubeMapFiles> find_cube_map_files(const std::string& folder);

// Finds, reads, decodes, orients and validates a cube-map folder.
Result<CubeMap> load_cube_map(const std::string& folder);

}  // namespace envmap

// Cube maps: which file is which face, and whether six images make a valid cube map.
#pragma once

#include <array>
#include <cstddef>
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

// Checks that six faces of these sizes make a cube map: all square, all the same size. `names` are
// the file names for messages. Used by every target, whoever decodes the images (the course page
// gives the sizes of the images the browser decoded).
Status validate_faces(const std::array<ImageInfo, kFaceCount>& sizes,
                      const std::array<std::string, kFaceCount>& names);

// How large textures may be. Checked from the file headers, before any pixel memory is allocated.
constexpr int kMaxCubeMapFace = 8192;   // pixels a side of a cube-map face
constexpr int kMaxNormalMapSide = 8192;  // pixels a side of a normal map
constexpr std::size_t kMaxTextureBytes = std::size_t(512) << 20;  // all textures together, RGBA8

struct TextureLimits {
    int max_cube_face = kMaxCubeMapFace;
    int max_normal_map = kMaxNormalMapSide;
    std::size_t max_bytes = kMaxTextureBytes;
    // What the GL device takes (GL_MAX_CUBE_MAP_TEXTURE_SIZE, GL_MAX_TEXTURE_SIZE); 0 when not known.
    // The smaller of the fixed cap and the device's limit holds.
    int device_max_cube_face = 0;
    int device_max_texture = 0;
};

// Refuses a cube-map face or a normal map larger than the fixed cap or the device's limit, with a
// message that gives both sizes: "FILE: 8192x8192 is larger than this device's limit of 4096 ...".
Status check_cube_face_size(const std::string& name, int width, int height, const TextureLimits& limits);
Status check_normal_map_size(const std::string& name, int width, int height, const TextureLimits& limits);

// Bytes of RGBA8 texture memory a cube map with faces of `size` pixels a side takes.
std::size_t cube_map_bytes(int size);

// Decodes six face files (bytes in GL order) into a cube map. Every header is read and checked
// first (sizes, square, all alike, the memory budget), so nothing is decoded for a bad set.
Result<CubeMap> decode_cube_map(const std::array<std::string_view, kFaceCount>& bytes,
                                const std::array<std::string, kFaceCount>& names, bool flip_rows,
                                const TextureLimits& limits = {});

// Decodes a normal map, its header checked against the limits first.
Result<Image> decode_normal_map(std::string_view bytes, const std::string& name, const TextureLimits& limits = {});

// The six face files of a folder, found by their names in any of the layouts.
struct CubeMapFiles {
    const CubeMapLayout* layout = nullptr;
    std::array<std::string, kFaceCount> paths;
};
Result<CubeMapFiles> find_cube_map_files(const std::string& folder);

// Finds, reads, decodes, orients and validates a cube-map folder.
Result<CubeMap> load_cube_map(const std::string& folder, const TextureLimits& limits = {});

// Reads and decodes a normal-map file within the limits.
Result<Image> load_normal_map(const std::string& path, const TextureLimits& limits = {});

}  // namespace envmap

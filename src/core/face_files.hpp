// A cube map as six files of one layout (envmap-render --export-faces, and the page's "Download
// these faces"), for a student's own program: PNG for 8-bit faces, Radiance .hdr for HDR ones.
// Platform-free: names and bytes; writing them is the shell's business.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "cubemap.hpp"
#include "result.hpp"

namespace envmap {

struct FaceFile {
    std::string name;   // "cm_left.png", "posx.hdr", ...
    std::string bytes;  // the whole file
};

// The layout a --layout value names: course (cm_left ... cm_front, upside down as the course's
// files are), posx, px or right; null for anything else.
const CubeMapLayout* layout_named(std::string_view name);
constexpr const char* kLayoutNames = "course, posx, px or right";

// The six faces (GL order) as files named by `layout`'s stems, each turned upside down where the
// layout's files are (the course's: its own code uploads them with UNPACK_FLIP_Y), so that the files
// loaded back as that layout, or by the course's code, are this cube map.
Result<std::array<FaceFile, kFaceCount>> face_files(const CubeMap& cube_map, const CubeMapLayout& layout);

}  // namespace envmap

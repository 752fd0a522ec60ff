// Files and folders on disk, for the native programs, tools and tests: the core takes bytes and
// names, and this is where the native side gets them. (The web page fetches the same files over http.)
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/cubemap.hpp"
#include "core/environment.hpp"
#include "core/image.hpp"

namespace envmap {

// A whole file; writing one replaces it.
Result<std::string> read_file(const std::string& path);
Status write_file(const std::string& path, std::string_view bytes);

// Reads and decodes an image file (PNG, JPEG, or Radiance .hdr into half floats); encodes and
// writes an RGBA image as PNG.
Result<Image> load_image(const std::string& path);
Status write_png(const std::string& path, const Image& image);

// The names of the regular files in a folder (following links), or why it cannot be listed.
Result<std::vector<std::string>> list_files(const std::string& folder);

// The six face files of a cube-map folder, found by their names in any of the layouts. For a
// single file (a panorama, cross or strip: environment.hpp) there is no layout (nullptr) and all
// six paths are that file's.
Result<CubeMapFiles> find_cube_map_files(const std::string& folder);

// Finds, reads, decodes, orients and validates a cube-map folder within the limits; or, given a
// file, loads it as one-file environment (load_environment).
Result<CubeMap> load_cube_map(const std::string& folder_or_file, const TextureLimits& limits = {});

// One image file as the whole environment: read, its header checked (the kind from its aspect, the
// faces' side and the texture budget: check_environment) before it is decoded, then converted into
// the six faces. Every message names the file.
Result<CubeMap> load_environment(const std::string& path, const TextureLimits& limits = {});

// Reads and decodes a normal-map file within the limits, beside `taken` bytes of other textures.
Result<Image> load_normal_map(const std::string& path, const TextureLimits& limits = {}, std::uint64_t taken = 0);

}  // namespace envmap

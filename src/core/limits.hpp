// Every size limit of the project, and the texture memory budget: one place, for every target.
// Textures are checked against these from the file headers, before any pixel memory is allocated.
#pragma once

#include <cstdint>
#include <string>

#include "result.hpp"

namespace envmap {

constexpr int kMaxImageSide = 16384;      // any image file the decoder takes, a side
constexpr int kMaxCubeMapFace = 8192;     // a cube-map face, a side
constexpr int kMaxNormalMapSide = 8192;   // a normal map, a side
constexpr int kMaxFramebufferSide = 8192;  // a rendered picture or window (--size, size=), a side
constexpr std::uint64_t kMaxTextureBytes = std::uint64_t(512) << 20;  // all textures together, RGBA8

struct TextureLimits {
    int max_cube_face = kMaxCubeMapFace;
    int max_normal_map = kMaxNormalMapSide;
    std::uint64_t max_bytes = kMaxTextureBytes;
    // What the GL device takes (GL_MAX_CUBE_MAP_TEXTURE_SIZE, GL_MAX_TEXTURE_SIZE); 0 when not known.
    // The smaller of the fixed cap and the device's limit holds.
    int device_max_cube_face = 0;
    int device_max_texture = 0;
};

// Refuses a cube-map face or a normal map larger than the fixed cap or the device's limit, with a
// message that gives both sizes: "FILE: 8192x8192 is larger than this device's limit of 4096 ...".
Status check_cube_face_size(const std::string& name, int width, int height, const TextureLimits& limits);
Status check_normal_map_size(const std::string& name, int width, int height, const TextureLimits& limits);

// Bytes of texture memory: a cube map with faces of `side` pixels, and a 2-D texture; 4 bytes a
// texel for RGBA8, 8 for the half floats of HDR images (Image::bytes_per_texel).
std::uint64_t cube_map_bytes(int side, int bytes_per_texel = 4);
std::uint64_t texture_bytes(int width, int height, int bytes_per_texel = 4);

// Whether a texture of `bytes` fits in the budget beside the `taken` bytes of the scene's other
// textures. `what` says what needs the memory, with its verb ("six faces of 256x256 need", "1024x512
// needs"): "NAME: WHAT 1.5 MiB of texture memory, more than the limit of 1 MiB", or,
// with something taken, "... more than the 3 MiB left (all textures together may take 512 MiB)".
Status check_texture_budget(const std::string& name, const std::string& what, std::uint64_t bytes,
                            std::uint64_t taken, const TextureLimits& limits);
// Whether `bytes` more fit beside `taken` (check_texture_budget's test, for a caller that would
// rather not build its WHAT before it is needed).
bool texture_budget_fits(std::uint64_t bytes, std::uint64_t taken, const TextureLimits& limits);

// "1536 MiB", "1.5 MiB": whole mebibytes, or rounded to a tenth.
std::string mebibytes(std::uint64_t bytes);

// "640x480".
std::string size_text(int width, int height);

}  // namespace envmap

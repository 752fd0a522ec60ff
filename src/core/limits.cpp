#include "limits.hpp"

#include <algorithm>

namespace envmap {
namespace {

// The messages, out of line and cold (see parse.hpp's expected): the checks run on every load.
// (The words are chosen here, not by the callers: the text stays out of the page's first module.)
[[gnu::noinline, gnu::cold]] Error too_large(const std::string& name, int width, int height, bool device, int limit,
                                             bool normal_map) {
    return Error{name + ": " + size_text(width, height) + " is larger than " +
                 (device ? "this device's limit of " : "the limit of ") + std::to_string(limit) +
                 " pixels a side for " + (normal_map ? "a normal map" : "a cube-map face")};
}
[[gnu::noinline, gnu::cold]] Error over_budget(const std::string& name, const std::string& what, std::uint64_t bytes,
                                               std::uint64_t taken, std::uint64_t left, const TextureLimits& limits) {
    const std::string needs = name + ": " + what + " " + mebibytes(bytes) + " of texture memory, more than ";
    if (taken == 0) return Error{needs + "the limit of " + mebibytes(limits.max_bytes)};
    return Error{needs + "the " + mebibytes(left) + " left (all textures together may take " +
                 mebibytes(limits.max_bytes) + ")"};
}

Status check_side(const std::string& name, int width, int height, int cap, int device, bool normal_map) {
    const int side = std::max(width, height);
    if (device > 0 && device <= cap && side > device) return too_large(name, width, height, true, device, normal_map);
    if (side > cap) return too_large(name, width, height, false, cap, normal_map);
    return Ok{};
}

}  // namespace

Status check_cube_face_size(const std::string& name, int width, int height, const TextureLimits& limits) {
    return check_side(name, width, height, limits.max_cube_face, limits.device_max_cube_face, false);
}

Status check_normal_map_size(const std::string& name, int width, int height, const TextureLimits& limits) {
    return check_side(name, width, height, limits.max_normal_map, limits.device_max_texture, true);
}

std::uint64_t cube_map_bytes(int side, int bytes_per_texel) { return 6 * texture_bytes(side, side, bytes_per_texel); }
std::uint64_t texture_bytes(int width, int height, int bytes_per_texel) {
    return std::uint64_t(width) * std::uint64_t(height) * std::uint64_t(bytes_per_texel);
}

Status check_texture_budget(const std::string& name, const std::string& what, std::uint64_t bytes,
                            std::uint64_t taken, const TextureLimits& limits) {
    if (texture_budget_fits(bytes, taken, limits)) return Ok{};
    return over_budget(name, what, bytes, taken, limits.max_bytes - std::min(taken, limits.max_bytes), limits);
}

bool texture_budget_fits(std::uint64_t bytes, std::uint64_t taken, const TextureLimits& limits) {
    return bytes <= limits.max_bytes - std::min(taken, limits.max_bytes);
}

std::string mebibytes(std::uint64_t bytes) {
    const std::uint64_t tenths = (bytes * 10 + (std::uint64_t(1) << 19)) >> 20;
    return std::to_string(tenths / 10) + (tenths % 10 ? "." + std::to_string(tenths % 10) : "") + " MiB";
}

std::string size_text(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

}  // namespace envmap

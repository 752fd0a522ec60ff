#include "cubemap.hpp"

#include <algorithm>

namespace envmap {

const std::array<CubeMapLayout, 4> kCubeMapLayouts = {{
    {"posx/negx", {"posx", "negx", "posy", "negy", "posz", "negz"}, false},
    {"px/nx", {"px", "nx", "py", "ny", "pz", "nz"}, false},
    {"right/left", {"right", "left", "top", "bottom", "front", "back"}, false},
    // The course names its faces from inside the cube looking down -Z: +X is cm_left.
    {"course cm_*", {"cm_left", "cm_right", "cm_top", "cm_bottom", "cm_back", "cm_front"}, true},
}};

const std::array<const char*, 3> kImageExtensions = {".png", ".jpg", ".jpeg"};

const char* face_label(Face face) {
    static const char* const labels[kFaceCount] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    return labels[int(face)];
}

namespace {

std::string size_text(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

Status check_side(const std::string& name, int width, int height, int cap, int device, const char* what) {
    const int side = std::max(width, height);
    if (device > 0 && device <= cap && side > device)
        return Error{name + ": " + size_text(width, height) + " is larger than this device's limit of " +
                     std::to_string(device) + " pixels a side for " + what};
    if (side > cap)
        return Error{name + ": " + size_text(width, height) + " is larger than the limit of " + std::to_string(cap) +
                     " pixels a side for " + what};
    return Ok{};
}

// "1536 MiB", "1.5 MiB".
std::string mebibytes(std::size_t bytes) {
    const std::size_t mib = std::size_t(1) << 20;
    if (bytes % mib == 0) return std::to_string(bytes / mib) + " MiB";
    const std::size_t tenths = (bytes * 10 + mib / 2) / mib;
    return std::to_string(tenths / 10) + "." + std::to_string(tenths % 10) + " MiB";
}

}  // namespace

Status validate_faces(const std::array<ImageInfo, kFaceCount>& sizes,
                      const std::array<std::string, kFaceCount>& names) {
    for (int i = 0; i < kFaceCount; ++i) {
        const ImageInfo& face = sizes[i];
        if (face.width != face.height)
            return Error{names[i] + ": " + size_text(face.width, face.height) +
                         ", but cube map faces must be square"};
        if (face.width != sizes[0].width)
            return Error{names[i] + ": " + size_text(face.width, face.height) + ", but " + names[0] + " is " +
                         size_text(sizes[0].width, sizes[0].height) + "; all six faces must be the same size"};
    }
    return Ok{};
}

Status check_cube_face_size(const std::string& name, int width, int height, const TextureLimits& limits) {
    return check_side(name, width, height, limits.max_cube_face, limits.device_max_cube_face, "a cube-map face");
}

Status check_normal_map_size(const std::string& name, int width, int height, const TextureLimits& limits) {
    return check_side(name, width, height, limits.max_normal_map, limits.device_max_texture, "a normal map");
}

std::size_t cube_map_bytes(int size) { return std::size_t(kFaceCount) * std::size_t(size) * std::size_t(size) * 4; }

Result<CubeMap> decode_cube_map(const std::array<std::string_view, kFaceCount>& bytes,
                                const std::array<std::string, kFaceCount>& names, bool flip,
                                const TextureLimits& limits) {
    // Headers first: a bad set of faces is refused before a single face is decoded.
    std::array<ImageInfo, kFaceCount> sizes;
    for (int i = 0; i < kFaceCount; ++i) {
        Result<ImageInfo> info = read_image_info(bytes[i], names[i]);
        if (!info) return Error{info.error()};
        if (Status fits = check_cube_face_size(names[i], info->width, info->height, limits); !fits)
            return Error{fits.error()};
        sizes[i] = *info;
    }
    if (Status shapes = validate_faces(sizes, names); !shapes) return Error{shapes.error()};
    const int size = sizes[0].width;
    if (cube_map_bytes(size) > limits.max_bytes)
        return Error{names[0] + ": six faces of " + size_text(size, size) + " need " + mebibytes(cube_map_bytes(size)) +
                     " of texture memory, more than the limit of " + mebibytes(limits.max_bytes)};

    CubeMap cube;
    for (int i = 0; i < kFaceCount; ++i) {
        Result<Image> face = decode_image(bytes[i], names[i]);
        if (!face) return Error{face.error()};
        cube.faces[i] = std::move(face).value();
        if (flip) flip_rows(cube.faces[i]);
        sizes[i] = {cube.faces[i].width, cube.faces[i].height};  // as decoded, which should be as declared
    }
    if (Status valid = validate_faces(sizes, names); !valid) return Error{valid.error()};
    return cube;
}

Result<Image> decode_normal_map(std::string_view bytes, const std::string& name, const TextureLimits& limits) {
    Result<ImageInfo> info = read_image_info(bytes, name);
    if (!info) return Error{info.error()};
    if (Status fits = check_normal_map_size(name, info->width, info->height, limits); !fits) return Error{fits.error()};
    const std::size_t needed = std::size_t(info->width) * std::size_t(info->height) * 4;
    if (needed > limits.max_bytes)
        return Error{name + ": " + size_text(info->width, info->height) + " needs " + mebibytes(needed) +
                     " of texture memory, more than the " + mebibytes(limits.max_bytes) +
                     " left (all textures together may take " + mebibytes(kMaxTextureBytes) + ")"};
    return decode_image(bytes, name);
}

}  // namespace envmap

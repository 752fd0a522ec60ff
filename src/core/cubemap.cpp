#include "cubemap.hpp"

#include <algorithm>

#include "hdr.hpp"

namespace envmap {

const std::array<CubeMapLayout, 4> kCubeMapLayouts = {{
    {"posx/negx", {"posx", "negx", "posy", "negy", "posz", "negz"}, false},
    {"px/nx", {"px", "nx", "py", "ny", "pz", "nz"}, false},
    {"right/left", {"right", "left", "top", "bottom", "front", "back"}, false},
    // The course names its faces from inside the cube looking down -Z: +X is cm_left.
    {"course cm_*", {"cm_left", "cm_right", "cm_top", "cm_bottom", "cm_back", "cm_front"}, true},
}};

const std::array<const char*, 4> kImageExtensions = {".png", ".jpg", ".jpeg", ".hdr"};

const char* face_label(Face face) {
    static const char* const labels[kFaceCount] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    return labels[int(face)];
}

namespace {

// What is wrong with face i, in words: out of line and cold (see parse.hpp's expected).
[[gnu::noinline, gnu::cold]] Error face_mismatch(const std::array<ImageInfo, kFaceCount>& sizes,
                                                 const std::array<std::string, kFaceCount>& names, int i) {
    const ImageInfo& face = sizes[i];
    if (face.width != face.height)
        return Error{names[i] + ": " + size_text(face.width, face.height) + ", but cube map faces must be square"};
    return Error{names[i] + ": " + size_text(face.width, face.height) + ", but " + names[0] + " is " +
                 size_text(sizes[0].width, sizes[0].height) + "; all six faces must be the same size"};
}

}  // namespace

std::array<double, 3> face_direction(int face, double s, double t) {
    const double sc = 2.0 * s - 1.0, tc = 2.0 * t - 1.0;
    switch (Face(face)) {
        case Face::PositiveX: return {1.0, -tc, -sc};
        case Face::NegativeX: return {-1.0, -tc, sc};
        case Face::PositiveY: return {sc, 1.0, tc};
        case Face::NegativeY: return {sc, -1.0, -tc};
        case Face::PositiveZ: return {sc, -tc, 1.0};
        case Face::NegativeZ: return {-sc, -tc, -1.0};
    }
    return {0.0, 0.0, 1.0};
}

Status validate_faces(const std::array<ImageInfo, kFaceCount>& sizes,
                      const std::array<std::string, kFaceCount>& names) {
    for (int i = 0; i < kFaceCount; ++i)
        if (sizes[i].width != sizes[i].height || sizes[i].width != sizes[0].width) return face_mismatch(sizes, names, i);
    return Ok{};
}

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
    // One texture holds all six, so they share one format: half floats or 8 bits.
    const bool hdr = is_radiance(bytes[0]);
    for (int i = 1; i < kFaceCount; ++i)
        if (is_radiance(bytes[i]) != hdr)
            return Error{names[i] + ": " + (hdr ? "an 8-bit image, but " : "a Radiance HDR image, but ") + names[0] +
                         " is " + (hdr ? "HDR" : "8-bit") + "; all six faces must be HDR or all 8-bit"};
    const int size = sizes[0].width;
    if (Status fits = check_texture_budget(names[0], "six faces of " + size_text(size, size) + " need",
                                           cube_map_bytes(size, hdr ? 8 : 4), 0, limits);
        !fits)
        return Error{fits.error()};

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

Result<Image> decode_normal_map(std::string_view bytes, const std::string& name, const TextureLimits& limits,
                                std::uint64_t taken) {
    // A normal map holds unit vectors in 8 bits per channel; an HDR file is no normal map.
    if (is_radiance(bytes)) return Error{name + ": a Radiance .hdr image, but a normal map must be a PNG or JPEG"};
    Result<ImageInfo> info = read_image_info(bytes, name);
    if (!info) return Error{info.error()};
    if (Status fits = check_normal_map_size(name, info->width, info->height, limits); !fits) return Error{fits.error()};
    if (Status fits = check_texture_budget(name, size_text(info->width, info->height) + " needs",
                                           texture_bytes(info->width, info->height), taken, limits);
        !fits)
        return Error{fits.error()};
    return decode_image(bytes, name);
}

Result<CubeMapFiles> match_cube_map_files(const std::string& folder, const std::vector<std::string>& file_names) {
    auto present = [&](const std::string& name) {
        return std::find(file_names.begin(), file_names.end(), name) != file_names.end();
    };
    // The file of `stem` with the first image extension there is, or "".
    auto face_file = [&](const char* stem) -> std::string {
        for (const char* extension : kImageExtensions)
            if (present(std::string(stem) + extension)) return folder + "/" + stem + extension;
        return {};
    };

    // The layout with the most faces present is what the user meant; name what it lacks.
    const CubeMapLayout* best = nullptr;
    int best_found = 0;
    std::string best_missing;
    for (const CubeMapLayout& layout : kCubeMapLayouts) {
        CubeMapFiles files{&layout, {}};
        int found = 0;
        std::string missing;
        for (int i = 0; i < kFaceCount; ++i) {
            files.paths[i] = face_file(layout.stems[i]);
            if (!files.paths[i].empty()) ++found;
            else if (missing.empty())
                missing = std::string(layout.stems[i]) + " (" + face_label(Face(i)) + ")";
        }
        if (found == kFaceCount) return files;
        if (found > best_found) best = &layout, best_found = found, best_missing = missing;
    }

    std::string looked_for;
    for (const CubeMapLayout& layout : kCubeMapLayouts) {
        looked_for += looked_for.empty() ? "" : "; ";
        for (int i = 0; i < kFaceCount; ++i) looked_for += std::string(i ? " " : "") + layout.stems[i];
    }
    if (best)
        return Error{folder + ": face " + best_missing + " is missing (found " + std::to_string(best_found) +
                     " of 6 faces of the " + best->name + " layout; layouts looked for: " + looked_for +
                     "; .png, .jpg, .jpeg or .hdr)"};
    return Error{folder + ": no cube map faces found (layouts looked for: " + looked_for + "; .png, .jpg, .jpeg or .hdr)"};
}

}  // namespace envmap

// Cube-map folders on disk (native targets; the web page probes the same names over http).
#include <filesystem>
#include <system_error>

#include "cubemap.hpp"

namespace envmap {
namespace fs = std::filesystem;

namespace {

// The path of `stem` with one of the image extensions, or "" if there is none.
std::string find_face(const fs::path& folder, const char* stem) {
    for (const char* extension : kImageExtensions) {
        std::error_code error;
        const fs::path candidate = folder / (std::string(stem) + extension);
        if (fs::is_regular_file(candidate, error)) return candidate.string();
    }
    return {};
}

}  // namespace

Result<CubeMapFiles> find_cube_map_files(const std::string& folder) {
    std::error_code error;
    if (!fs::exists(folder, error)) return Error{folder + ": no such folder"};
    if (!fs::is_directory(folder, error)) return Error{folder + ": not a folder (a cube map is a folder of six faces)"};

    // The layout with the most faces present is what the user meant; name what it lacks.
    const CubeMapLayout* best = nullptr;
    int best_found = 0;
    std::string best_missing;
    for (const CubeMapLayout& layout : kCubeMapLayouts) {
        CubeMapFiles files{&layout, {}};
        int found = 0;
        std::string missing;
        for (int i = 0; i < kFaceCount; ++i) {
            files.paths[i] = find_face(folder, layout.stems[i]);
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
        return Error{folder + ": face " + best_missing + " is missing (found " +
                     std::to_string(best_found) + " of 6 faces of the " + best->name +
                     " layout; layouts looked for: " + looked_for + "; .png, .jpg or .jpeg)"};
    return Error{folder + ": no cube map faces found (layouts looked for: " + looked_for +
                 "; .png, .jpg or .jpeg)"};
}

namespace {

// Reads a texture file, refusing one too large to hold an image within the memory limit (a PNG of
// 16-bit RGBA, stored uncompressed, takes 8 bytes a pixel) before reading it.
Result<std::string> read_texture_file(const std::string& path, const TextureLimits& limits) {
    std::error_code error;
    const std::uintmax_t size = fs::file_size(path, error);
    if (!error && size / 2 > limits.max_bytes + (std::uintmax_t(1) << 20))
        return Error{path + ": the file takes " + std::to_string(size >> 20) +
                     " MiB, too large for the texture memory limit of " + std::to_string(limits.max_bytes >> 20) +
                     " MiB"};
    return read_file(path);
}

}  // namespace

Result<CubeMap> load_cube_map(const std::string& folder, const TextureLimits& limits) {
    Result<CubeMapFiles> files = find_cube_map_files(folder);
    if (!files) return Error{files.error()};
    std::array<std::string, kFaceCount> bytes;
    for (int i = 0; i < kFaceCount; ++i) {
        Result<std::string> read = read_texture_file(files->paths[i], limits);
        if (!read) return Error{read.error()};
        bytes[i] = std::move(read).value();
    }
    std::array<std::string_view, kFaceCount> views;
    for (int i = 0; i < kFaceCount; ++i) views[i] = bytes[i];
    return decode_cube_map(views, files->paths, files->layout->flip_rows, limits);
}

Result<Image> load_normal_map(const std::string& path, const TextureLimits& limits) {
    Result<std::string> bytes = read_texture_file(path, limits);
    if (!bytes) return Error{bytes.error()};
    return decode_normal_map(*bytes, path, limits);
}

}  // namespace envmap

#include "files.hpp"

#include "core/hdr.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <system_error>

namespace envmap {
namespace fs = std::filesystem;

namespace {

std::string why(int error) { return std::string(" (") + std::strerror(error) + ")"; }

// Reads a texture file, refusing one too large to hold an image within the memory limit (a PNG of
// 16-bit RGBA, stored uncompressed, takes 8 bytes a pixel) before reading it.
Result<std::string> read_texture_file(const std::string& path, const TextureLimits& limits) {
    std::error_code error;
    const std::uintmax_t size = fs::file_size(path, error);
    if (!error && size / 2 > limits.max_bytes + (std::uintmax_t(1) << 20))
        return Error{path + ": the file takes " + mebibytes(size) + ", too large for the texture memory limit of " +
                     mebibytes(limits.max_bytes)};
    return read_file(path);
}

}  // namespace

Result<std::string> read_file(const std::string& path) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!file) return Error{path + ": cannot open" + why(errno)};
    std::string bytes;
    char buffer[65536];
    std::size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) bytes.append(buffer, got);
    if (std::ferror(file.get())) return Error{path + ": read error" + why(errno)};
    return bytes;
}

Status write_file(const std::string& path, std::string_view bytes) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "wb"), std::fclose);
    if (!file) return Error{path + ": cannot write" + why(errno)};
    if (std::fwrite(bytes.data(), 1, bytes.size(), file.get()) != bytes.size() || std::fflush(file.get()) != 0)
        return Error{path + ": cannot write" + why(errno)};
    return Ok{};
}

Result<Image> load_image(const std::string& path) {
    Result<std::string> bytes = read_file(path);
    if (!bytes) return Error{bytes.error()};
    return decode_image(*bytes, path);
}

Status write_png(const std::string& path, const Image& image) {
    Result<std::string> png = encode_png(image);
    if (!png) return Error{path + ": cannot write PNG: " + png.error()};
    return write_file(path, *png);
}

Result<std::vector<std::string>> list_files(const std::string& folder) {
    std::error_code error;
    if (!fs::exists(folder, error)) return Error{folder + ": no such folder"};
    if (!fs::is_directory(folder, error)) return Error{folder + ": not a folder"};
    std::vector<std::string> names;
    for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error))
        if (it->is_regular_file(error)) names.push_back(it->path().filename().string());
    if (error) return Error{folder + ": cannot be listed (" + error.message() + ")"};
    return names;
}

Result<CubeMapFiles> find_cube_map_files(const std::string& folder) {
    std::error_code error;
    if (fs::is_regular_file(folder, error)) {
        CubeMapFiles files;
        files.paths.fill(folder);
        return files;
    }
    Result<std::vector<std::string>> names = list_files(folder);
    if (!names) {
        if (fs::exists(folder, error) && !fs::is_directory(folder, error))
            return Error{folder + ": not a folder or an image file (a cube map is a folder of six faces, or one "
                                  "panorama, cross or strip)"};
        return Error{names.error()};
    }
    return match_cube_map_files(folder, *names);
}

Result<CubeMap> load_environment(const std::string& path, const TextureLimits& limits) {
    Result<std::string> bytes = read_texture_file(path, limits);
    if (!bytes) return Error{bytes.error()};
    Result<ImageInfo> info = read_image_info(*bytes, path);
    if (!info) return Error{info.error()};
    const int bytes_per_texel = is_radiance(*bytes) ? 8 : 4;
    Result<EnvironmentKind> kind = check_environment(*info, bytes_per_texel, path, limits);
    if (!kind) return Error{kind.error()};
    Result<Image> image = decode_image(*bytes, path);
    if (!image) return Error{image.error()};
    return unwrap_environment(*image, *kind, path, limits);
}

Result<CubeMap> load_cube_map(const std::string& folder, const TextureLimits& limits) {
    std::error_code error;
    if (fs::is_regular_file(folder, error)) return load_environment(folder, limits);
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

Result<Image> load_normal_map(const std::string& path, const TextureLimits& limits, std::uint64_t taken) {
    Result<std::string> bytes = read_texture_file(path, limits);
    if (!bytes) return Error{bytes.error()};
    return decode_normal_map(*bytes, path, limits, taken);
}

}  // namespace envmap

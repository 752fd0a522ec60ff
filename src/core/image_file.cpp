// Image files on disk (native targets; the web page gets its bytes from fetch).
#include "image.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace envmap {

Result<std::string> read_file(const std::string& path) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!file) return Error{path + ": cannot open (" + std::strerror(errno) + ")"};
    std::string bytes;
    char buffer[65536];
    std::size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) bytes.append(buffer, got);
    if (std::ferror(file.get())) return Error{path + ": read error (" + std::strerror(errno) + ")"};
    return bytes;
}

Result<Image> load_image(const std::string& path) {
    Result<std::string> bytes = read_file(path);
    if (!bytes) return Error{bytes.error()};
    return decode_image(*bytes, path);
}

Status write_png(const std::string& path, const Image& image) {
    errno = 0;
    if (!stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4))
        return Error{path + ": cannot write PNG" +
                     (errno ? std::string(" (") + std::strerror(errno) + ")" : std::string())};
    return Ok{};
}

}  // namespace envmap

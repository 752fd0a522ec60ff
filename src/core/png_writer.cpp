// PNG and JPEG encoding into memory (stb_image_write, its file functions left out: the core does no
// I/O). A file of its own, so that the web page, which never encodes, does not link it.
#include "image.hpp"

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#define STBI_WRITE_NO_STDIO
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace envmap {
namespace {

void append(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
}

// The first `channels` of every RGBA pixel, for the encoders that take fewer than four.
std::vector<std::uint8_t> first_channels(const Image& image, int channels) {
    if (channels == 4) return image.rgba;
    std::vector<std::uint8_t> out;
    out.reserve(std::size_t(image.width) * image.height * channels);
    for (std::size_t i = 0; i < image.rgba.size(); i += 4)
        out.insert(out.end(), image.rgba.begin() + i, image.rgba.begin() + i + channels);
    return out;
}

Status check_encodable(const Image& image, int channels) {
    if (image.width <= 0 || image.height <= 0 || image.rgba.size() != std::size_t(image.width) * image.height * 4)
        return Error{"cannot encode an image of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                     " pixels with " + std::to_string(image.rgba.size()) + " bytes"};
    if (channels < 1 || channels > 4) return Error{"cannot encode " + std::to_string(channels) + " channels"};
    return Ok{};
}

}  // namespace

Result<std::string> encode_png(const Image& image, int channels) {
    if (Status valid = check_encodable(image, channels); !valid) return Error{valid.error()};
    const std::vector<std::uint8_t> pixels = first_channels(image, channels);
    std::string bytes;
    if (!stbi_write_png_to_func(append, &bytes, image.width, image.height, channels, pixels.data(),
                                image.width * channels))
        return Error{"PNG encoding failed"};
    return bytes;
}

Result<std::string> encode_jpeg(const Image& image, int channels, int quality) {
    if (Status valid = check_encodable(image, channels); !valid) return Error{valid.error()};
    const std::vector<std::uint8_t> pixels = first_channels(image, channels);
    std::string bytes;
    if (!stbi_write_jpg_to_func(append, &bytes, image.width, image.height, channels, pixels.data(), quality))
        return Error{"JPEG encoding failed"};
    return bytes;
}

}  // namespace envmap

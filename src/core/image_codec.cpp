// Decoding PNG and JPEG bytes. Dimensions and file structure are checked before any pixel memory
// is allocated, so a hostile header cannot make us allocate gigabytes.
#include "image.hpp"


#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#endif
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_NO_STDIO
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace envmap {
namespace {

bool starts_with(std::string_view bytes, std::string_view magic) {
    return bytes.size() >= magic.size() && bytes.substr(0, magic.size()) == magic;
}

const std::string_view kPngMagic("\x89PNG\r\n\x1a\n", 8);
const std::string_view kJpegMagic("\xff\xd8\xff", 3);

// A PNG is complete when its IEND chunk is there.
bool png_complete(std::string_view bytes) { return bytes.find("IEND", 8) != std::string_view::npos; }

// A JPEG is complete when an end-of-image marker follows the start of scan. Inside entropy-coded
// data 0xFF is always escaped as FF 00, so an FF D9 after the SOS can only be the real marker.
bool jpeg_complete(std::string_view bytes) {
    const std::size_t scan = bytes.find("\xff\xda", 2);
    return scan != std::string_view::npos && bytes.find("\xff\xd9", scan) != std::string_view::npos;
}

}  // namespace

Result<Image> decode_image(std::string_view bytes, const std::string& name) {
    const bool png = starts_with(bytes, kPngMagic), jpeg = starts_with(bytes, kJpegMagic);
    if (bytes.empty()) return Error{name + ": empty file, expected a PNG or JPEG image"};
    if (!png && !jpeg) return Error{name + ": not a PNG or JPEG image"};
    if (bytes.size() > std::size_t(1) << 31) return Error{name + ": file too large"};
    if (png ? !png_complete(bytes) : !jpeg_complete(bytes))
        return Error{name + ": truncated " + (png ? "PNG" : "JPEG") + " (the file ends early)"};

    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int size = int(bytes.size());
    int width = 0, height = 0, channels = 0;
    // stbi_info reads only the header: the size is checked before decoding allocates.
    if (!stbi_info_from_memory(data, size, &width, &height, &channels)) {
        const char* why = stbi_failure_reason();
        return Error{name + ": cannot decode (" + (why ? why : "unknown reason") + ")"};
    }
    if (width <= 0 || height <= 0 || width > kMaxImageSide || height > kMaxImageSide)
        return Error{name + ": " + std::to_string(width) + "x" + std::to_string(height) +
                     " is larger than the limit of " + std::to_string(kMaxImageSide) + " pixels a side"};

    stbi_uc* pixels = stbi_load_from_memory(data, size, &width, &height, &channels, 4);
    if (!pixels) {
        const char* why = stbi_failure_reason();
        return Error{name + ": cannot decode (" + (why ? why : "unknown reason") + ")"};
    }
    Image image;
    image.width = width;
    image.height = height;
    image.rgba.assign(pixels, pixels + std::size_t(width) * height * 4);
    stbi_image_free(pixels);
    return image;
}

}  // namespace envmap

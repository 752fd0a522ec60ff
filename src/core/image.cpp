// Pixel operations with no I/O: shared by every target, the web included.
#include "image.hpp"

#include <algorithm>

namespace envmap {

namespace {

template <class Texels>
void flip(Texels& texels, int width, int height) {
    const std::size_t row = std::size_t(width) * 4;
    for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom)
        std::swap_ranges(texels.begin() + top * row, texels.begin() + (top + 1) * row, texels.begin() + bottom * row);
}

}  // namespace

void flip_rows(Image& image) {
    if (image.hdr()) flip(image.half, image.width, image.height);
    else flip(image.rgba, image.width, image.height);
}

Image solid_image(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    Image image{width, height, {}, {}};
    image.rgba.reserve(std::size_t(width) * height * 4);
    for (int i = 0; i < width * height; ++i) image.rgba.insert(image.rgba.end(), {r, g, b, 255});
    return image;
}

}  // namespace envmap

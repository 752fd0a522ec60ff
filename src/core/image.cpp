// Pixel operations with no I/O: shared by every target, the web included.
#include "image.hpp"

#include <algorithm>

namespace envmap {

void flip_rows(Image& image) {
    const std::size_t row = std::size_t(image.width) * 4;
    for (int top = 0, bottom = image.height - 1; top < bottom; ++top, --bottom)
        std::swap_ranges(image.rgba.begin() + top * row, image.rgba.begin() + (top + 1) * row,
                         image.rgba.begin() + bottom * row);
}

Image solid_image(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    Image image{width, height, {}};
    image.rgba.reserve(std::size_t(width) * height * 4);
    for (int i = 0; i < width * height; ++i) image.rgba.insert(image.rgba.end(), {r, g, b, 255});
    return image;
}

}  // namespace envmap

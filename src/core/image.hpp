// Images as the renderer takes them: 8-bit RGBA (PNG, JPEG) or half-float RGBA (Radiance .hdr, linear
// radiance), top row first, whatever the file held.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "limits.hpp"
#include "result.hpp"

namespace envmap {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, top row first (8-bit sources)
    // HDR sources instead: width * height * 4 half floats (IEEE binary16 bits, linear radiance,
    // alpha 1), top row first; then `rgba` is empty. GL takes them as RGBA16F / HALF_FLOAT.
    std::vector<std::uint16_t> half{};  // {}: Image{w, h, rgba} stays a complete initialisation
    bool hdr() const { return !half.empty(); }
    int bytes_per_texel() const { return hdr() ? 8 : 4; }
};

// What an image file's header says. Reading it allocates nothing for pixels.
struct ImageInfo {
    int width = 0;
    int height = 0;
};

// Checks PNG, JPEG or Radiance .hdr bytes as far as can be done without decoding (signature,
// completeness, header, kMaxImageSide, and for a PNG whether its compressed data can hold that many
// pixels; an .hdr's scanlines are walked, storing nothing) and returns the size from the header. The
// same messages as decode_image.
Result<ImageInfo> read_image_info(std::string_view bytes, const std::string& name);

// Decodes a PNG or JPEG (8-bit gray, gray+alpha, RGB or RGBA; 16-bit PNGs are reduced to 8 bits)
// into RGBA, or a Radiance .hdr into half floats (hdr.hpp). `name` is the file name used in error messages. Refuses other formats, truncated files
// and absurd dimensions with a message naming the file.
Result<Image> decode_image(std::string_view bytes, const std::string& name);

// Encodes the first `channels` (1 gray, 2 gray+alpha, 3 RGB, 4 RGBA) of every pixel as a PNG, or
// as a JPEG of that quality (1-100). The bytes, in memory: writing them is the shells' business.
Result<std::string> encode_png(const Image& image, int channels = 4);
Result<std::string> encode_jpeg(const Image& image, int channels, int quality);

// Mirrors the rows, top to bottom (the course uploads with UNPACK_FLIP_Y_WEBGL); 8-bit or HDR.
void flip_rows(Image& image);

// A uniformly coloured image, e.g. the flat normal map (128, 128, 255).
Image solid_image(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b);

}  // namespace envmap

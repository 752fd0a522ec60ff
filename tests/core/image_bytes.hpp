// Image files built byte by byte for the tests, so that every format and every kind of damage is
// under the test's control: PNGs written by hand (signature, chunks with their CRC, a zlib stream
// of stored blocks), JPEGs from stb_image_write. Header-only: the core and cli suites both use it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#endif
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include "core/image.hpp"

namespace envmap::test {

inline std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t crc = 0xffffffffu;
    for (unsigned char byte : bytes) {
        crc ^= byte;
        for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return crc ^ 0xffffffffu;
}

inline std::string big_endian32(std::uint32_t value) {
    return {char(value >> 24), char(value >> 16), char(value >> 8), char(value)};
}

inline const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);

inline std::string png_chunk(const std::string& type, const std::string& data) {
    return big_endian32(std::uint32_t(data.size())) + type + data + big_endian32(crc32(type + data));
}

inline std::string png_ihdr(std::uint32_t width, std::uint32_t height, int bit_depth, int colour_type) {
    return png_chunk("IHDR", big_endian32(width) + big_endian32(height) +
                                 std::string{char(bit_depth), char(colour_type), 0, 0, 0});
}

// A zlib stream of uncompressed (stored) deflate blocks.
inline std::string zlib_stored(const std::string& data) {
    std::string out = "\x78\x01";
    std::size_t at = 0;
    do {
        const std::size_t length = std::min<std::size_t>(65535, data.size() - at);
        const bool last = at + length == data.size();
        out += char(last ? 1 : 0);
        out += {char(length & 0xff), char(length >> 8), char(~length & 0xff), char((~length >> 8) & 0xff)};
        out += data.substr(at, length);
        at += length;
    } while (at < data.size());
    std::uint32_t a = 1, b = 0;
    for (unsigned char byte : data) a = (a + byte) % 65521, b = (b + a) % 65521;
    return out + big_endian32((b << 16) | a);
}

// A complete PNG from raw samples (rows of `row_bytes` each, top row first, no filter bytes).
// `extra` chunks (e.g. PLTE) go between IHDR and IDAT.
inline std::string png_file(int width, int height, int bit_depth, int colour_type, const std::string& samples,
                            const std::string& extra = {}) {
    const std::size_t row_bytes = samples.size() / std::size_t(height);
    std::string filtered;
    for (int y = 0; y < height; ++y) filtered += '\0' + samples.substr(y * row_bytes, row_bytes);
    return kPngSignature + png_ihdr(width, height, bit_depth, colour_type) + extra +
           png_chunk("IDAT", zlib_stored(filtered)) + png_chunk("IEND", "");
}

// A well-formed PNG whose header claims width x height but whose data is a single byte: a decoder
// that trusts the header before checking it would allocate width * height * 4 bytes.
inline std::string png_claiming(std::uint32_t width, std::uint32_t height) {
    return kPngSignature + png_ihdr(width, height, 8, 6) + png_chunk("IDAT", zlib_stored(std::string(1, '\0'))) +
           png_chunk("IEND", "");
}

inline void append_bytes(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
}

// A baseline JPEG of an RGBA image (alpha dropped), as a camera or an editor would write one.
inline std::string jpeg_file(const Image& image, int quality = 95) {
    std::vector<std::uint8_t> rgb;
    for (std::size_t i = 0; i < image.rgba.size(); ++i)
        if (i % 4 != 3) rgb.push_back(image.rgba[i]);
    std::string out;
    stbi_write_jpg_to_func(append_bytes, &out, image.width, image.height, 3, rgb.data(), quality);
    return out;
}

// The PNG that envmap would write for `image`, as bytes.
inline std::string png_of(const Image& image) {
    std::string samples(reinterpret_cast<const char*>(image.rgba.data()), image.rgba.size());
    return png_file(image.width, image.height, 8, 6, samples);
}

}  // namespace envmap::test

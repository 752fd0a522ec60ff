// Decoding PNG and JPEG bytes (and dispatching Radiance .hdr bytes to hdr.cpp). Dimensions and file
// structure are checked before any pixel memory is allocated, so a hostile header cannot make us
// allocate gigabytes.
#include "image.hpp"

#include <cstdint>

#include <stb/stb_image.h>  // its implementation: stb_image.cpp

#include "hdr.hpp"

namespace envmap {
namespace {

bool starts_with(std::string_view bytes, std::string_view magic) {
    return bytes.size() >= magic.size() && bytes.substr(0, magic.size()) == magic;
}

const std::string_view kPngMagic("\x89PNG\r\n\x1a\n", 8);
const std::string_view kJpegMagic("\xff\xd8\xff", 3);

std::uint32_t big_endian32(std::string_view bytes, std::size_t at) {
    auto byte = [&](std::size_t i) { return std::uint32_t(static_cast<unsigned char>(bytes[at + i])); };
    return byte(0) << 24 | byte(1) << 16 | byte(2) << 8 | byte(3);
}

// What a walk over a PNG's chunks finds: whether every chunk up to IEND is there, how many bytes
// of compressed pixel data (IDAT) it holds, where the IHDR's data starts, and whether the first
// IDAT chunk is empty (stb_image 2.27 then copies its 0 bytes to a null buffer: undefined
// behaviour that UBSan reports; found by fuzz_images).
struct PngChunks {
    bool complete = false;
    std::uint64_t idat_bytes = 0;
    std::size_t ihdr = 0;
    int idat_chunks = 0;
    bool empty_first_idat = false;
};

PngChunks walk_png(std::string_view bytes) {
    PngChunks chunks;
    for (std::size_t at = 8; at + 8 <= bytes.size();) {
        const std::uint32_t length = big_endian32(bytes, at);
        const std::string_view type = bytes.substr(at + 4, 4);
        if (type == "IEND") return chunks.complete = true, chunks;
        if (length > bytes.size() - at - 8 || bytes.size() - at - 8 - length < 4) break;  // runs past the end
        if (type == "IHDR" && length >= 13 && !chunks.ihdr) chunks.ihdr = at + 8;
        if (type == "IDAT") {
            if (chunks.idat_chunks++ == 0 && length == 0) chunks.empty_first_idat = true;
            chunks.idat_bytes += length;
        }
        at += 12 + std::size_t(length);
    }
    return chunks;
}

// Deflate turns one input byte into at most 1032 output bytes (a 258-byte match coded in 2 bits).
constexpr std::uint64_t kMaxDeflateRatio = 1032;

// Whether the compressed data of a PNG can hold its pixels: the filtered rows take at least
// width * height * bits-per-pixel / 8 bytes. stb_image allocates the whole image before it finds
// out, so a 100-byte file claiming 16384x16384 would cost a gigabyte of address space.
bool png_data_can_hold(std::string_view bytes, const PngChunks& chunks, int width, int height) {
    if (!chunks.ihdr) return true;  // stb_image refuses it itself
    const int depth = static_cast<unsigned char>(bytes[chunks.ihdr + 8]);
    const int colour_type = static_cast<unsigned char>(bytes[chunks.ihdr + 9]);
    const int samples = colour_type == 2 ? 3 : colour_type == 4 ? 2 : colour_type == 6 ? 4 : 1;
    const std::uint64_t raw_bytes = std::uint64_t(width) * std::uint64_t(height) * std::uint64_t(depth * samples) / 8;
    return raw_bytes <= (chunks.idat_bytes + 1) * kMaxDeflateRatio;
}

// A JPEG is complete when an end-of-image marker follows the start of scan. Inside entropy-coded
// data 0xFF is always escaped as FF 00, so an FF D9 after the SOS can only be the real marker.
bool jpeg_complete(std::string_view bytes) {
    const std::size_t scan = bytes.find("\xff\xda", 2);
    return scan != std::string_view::npos && bytes.find("\xff\xd9", scan) != std::string_view::npos;
}

// What stb_image (2.27, as Debian ships it) gets wrong with hostile JPEGs, checked before it runs:
//  - a DHT table of more than 256 codes overflows its Huffman arrays (stb_image 2.28 refuses it);
//  - a scan that uses a quantization or Huffman table the file never defines is decoded from
//    memory stb_image never cleared (a Motion-JPEG frame, a damaged file).
// Walks the markers the way stb_image reads them (fill bytes and padding skipped, each DHT table by
// table, entropy-coded data to the first marker) and names the first problem ("" if none). The walk
// sees every segment stb_image would parse, and more: where the two part ways (padding after the
// frame header, a marker stb_image does not know), stb_image refuses the file.
std::string jpeg_table_problem(std::string_view bytes) {
    auto byte = [&](std::size_t at) { return at < bytes.size() ? static_cast<unsigned char>(bytes[at]) : 0u; };
    unsigned quantization = 0, dc = 0, ac = 0;  // bit i: table i defined
    int component_table[256];
    for (int& table : component_table) table = -1;
    bool progressive = false;
    for (std::size_t at = 2; at + 4 <= bytes.size();) {
        if (byte(at) != 0xff) { ++at; continue; }  // padding between segments
        const unsigned marker = byte(at + 1);
        if (marker == 0xff) { ++at; continue; }  // fill byte
        if (marker == 0xd9) return {};
        if (marker == 0x01 || (marker >= 0xd0 && marker <= 0xd7)) { at += 2; continue; }
        const std::size_t length = std::size_t(byte(at + 2)) << 8 | byte(at + 3);
        const std::size_t begin = at + 4, end = at + 2 + length;
        if (length < 2) return {};
        if (marker == 0xc4) {  // DHT, read as stb_image reads it: (class, table), 16 counts, symbols
            std::size_t p = begin;
            long left = long(length) - 2;
            while (left > 0) {
                const unsigned kind = byte(p) >> 4, table = byte(p) & 15;
                if (kind > 1 || table > 3) return {};  // stb_image refuses it
                unsigned codes = 0;
                for (int i = 1; i <= 16; ++i) codes += byte(p + i);
                if (codes > 256) return "Huffman table of " + std::to_string(codes) + " codes (at most 256)";
                (kind ? ac : dc) |= 1u << table;
                p += 17 + codes;
                left -= 17 + long(codes);
            }
            if (left != 0) return {};  // stb_image refuses it
        } else if (end > bytes.size()) {
            return {};
        } else if (marker == 0xdb) {  // DQT: (precision, table), then 64 entries of 1 or 2 bytes
            for (std::size_t p = begin; p < end;) {
                const unsigned table = byte(p) & 15, size = (byte(p) >> 4) ? 128 : 64;
                if (p + 1 + size > end) break;
                if (table < 4) quantization |= 1u << table;
                p += 1 + size;
            }
        } else if (marker >= 0xc0 && marker <= 0xc2 && length >= 8) {  // SOF0-2: the components' tables
            progressive = marker == 0xc2;
            for (std::size_t p = begin + 6, n = 0; n < byte(begin + 5) && p + 3 <= end; ++n, p += 3)
                component_table[byte(p)] = int(byte(p + 2));
        } else if (marker == 0xda && length >= 3) {  // SOS: check, then skip the entropy-coded data
            const std::size_t count = byte(begin);
            if (begin + 1 + 2 * count + 3 > end) return {};
            const unsigned start = byte(begin + 1 + 2 * count), high = byte(begin + 3 + 2 * count) >> 4;
            for (std::size_t n = 0; n < count; ++n) {
                const int table = component_table[byte(begin + 1 + 2 * n)];
                const unsigned huffman = byte(begin + 2 + 2 * n), dc_table = huffman >> 4, ac_table = huffman & 15;
                if (table >= 0 && table < 4 && !(quantization >> table & 1))
                    return "scan that uses a quantization table the file does not define";
                const bool uses_dc = !progressive || (start == 0 && high == 0), uses_ac = !progressive || start > 0;
                if ((uses_dc && dc_table < 4 && !(dc >> dc_table & 1)) || (uses_ac && ac_table < 4 && !(ac >> ac_table & 1)))
                    return "scan that uses a Huffman table the file does not define";
            }
            // Entropy-coded data ends at the first marker other than a restart. As stb_image reads
            // it, FF (FF...) 00 is a data byte and FF (FF...) followed by anything else a marker.
            std::size_t p = end;
            while (p < bytes.size()) {
                if (byte(p) != 0xff) { ++p; continue; }
                std::size_t q = p + 1;
                while (q < bytes.size() && byte(q) == 0xff) ++q;
                if (q >= bytes.size()) return {};
                if (byte(q) == 0 || (byte(q) >= 0xd0 && byte(q) <= 0xd7)) { p = q + 1; continue; }
                break;
            }
            at = p;
            continue;
        }
        at = end;
    }
    return {};
}

// stb_image's reason for refusing a file, fit for a one-line message: it quotes the type of an
// unknown PNG chunk byte for byte, and those four bytes can be anything.
std::string stb_reason() {
    const char* why = stbi_failure_reason();
    std::string text = why ? why : "unknown reason";
    for (char& c : text)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    return text;
}

}  // namespace

Result<ImageInfo> read_image_info(std::string_view bytes, const std::string& name) {
    if (is_radiance(bytes)) return read_hdr_info(bytes, name);
    const bool png = starts_with(bytes, kPngMagic), jpeg = starts_with(bytes, kJpegMagic);
    if (bytes.empty()) return Error{name + ": empty file, expected a PNG or JPEG image"};
    if (!png && !jpeg) return Error{name + ": not a PNG, JPEG or Radiance .hdr image"};
    if (bytes.size() > std::size_t(1) << 31) return Error{name + ": file too large"};
    const PngChunks chunks = png ? walk_png(bytes) : PngChunks{};
    if (png ? !chunks.complete : !jpeg_complete(bytes))
        return Error{name + ": truncated " + (png ? "PNG" : "JPEG") + " (the file ends early)"};
    if (chunks.empty_first_idat) return Error{name + ": cannot decode (corrupt PNG: its first IDAT chunk is empty)"};

    auto too_large = [&](std::uint64_t width, std::uint64_t height) {
        return Error{name + ": " + std::to_string(width) + "x" + std::to_string(height) +
                     " is larger than the limit of " + std::to_string(kMaxImageSide) + " pixels a side"};
    };
    // stb_image refuses a PNG over 2^30 bytes as an "unknown image type": name the size first.
    if (png && chunks.ihdr) {
        const std::uint32_t width = big_endian32(bytes, chunks.ihdr), height = big_endian32(bytes, chunks.ihdr + 4);
        if (width > std::uint32_t(kMaxImageSide) || height > std::uint32_t(kMaxImageSide))
            return too_large(width, height);
    }

    // Before stb_image reads a byte of it (its header reader processes the DHT segments too).
    if (jpeg) {
        if (const std::string problem = jpeg_table_problem(bytes); !problem.empty())
            return Error{name + ": cannot decode (corrupt JPEG: a " + problem + ")"};
    }

    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    int width = 0, height = 0, channels = 0;
    // stbi_info reads only the header: the size is checked before decoding allocates.
    if (!stbi_info_from_memory(data, int(bytes.size()), &width, &height, &channels)) {
        return Error{name + ": cannot decode (" + stb_reason() + ")"};
    }
    if (width <= 0 || height <= 0)
        return Error{name + ": " + std::to_string(width) + "x" + std::to_string(height) + " has no pixels"};
    if (width > kMaxImageSide || height > kMaxImageSide) return too_large(width, height);
    if (png && !png_data_can_hold(bytes, chunks, width, height))
        return Error{name + ": truncated or corrupt PNG (its compressed data is too short for " + std::to_string(width) +
                     "x" + std::to_string(height) + " pixels)"};
    return ImageInfo{width, height};
}

Result<Image> decode_image(std::string_view bytes, const std::string& name) {
    if (is_radiance(bytes)) return decode_hdr(bytes, name);  // checks as it goes: one walk, not two
    Result<ImageInfo> info = read_image_info(bytes, name);
    if (!info) return Error{info.error()};

    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    int width = 0, height = 0, channels = 0;
    stbi_uc* pixels = stbi_load_from_memory(data, int(bytes.size()), &width, &height, &channels, 4);
    if (!pixels) {
        return Error{name + ": cannot decode (" + stb_reason() + ")"};
    }
    Image image;
    image.width = width;
    image.height = height;
    image.rgba.assign(pixels, pixels + std::size_t(width) * height * 4);
    stbi_image_free(pixels);
    return image;
}

}  // namespace envmap

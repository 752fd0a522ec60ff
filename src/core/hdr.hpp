// Radiance .hdr (RGBE) files: decoded here, not by stb_image (Debian's 2.27 loops forever on a
// run-length file cut short, and takes some truncated files without an error).
//
// The header: "#?RADIANCE" or "#?RGBE", then lines (FORMAT=32-bit_rle_rgbe, EXPOSURE=, GAMMA=,
// PRIMARIES=, SOFTWARE=, comments) up to an empty line, then the resolution line "-Y H +X W". Then
// H scanlines, each flat (4 bytes a pixel, including the old run-length form) or new-style
// run-length (2, 2, W >> 8, W & 255, then the four channels one after another in runs).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "image.hpp"
#include "result.hpp"

namespace envmap {

// Whether the bytes start like a Radiance file ("#?RADIANCE" or "#?RGBE").
bool is_radiance(std::string_view bytes);

// Reads the header and checks the size (kMaxImageSide) without allocating pixel memory; the same
// messages as decode_hdr, which names the file: "FILE: not a Radiance file", "FILE: cut short in
// scanline 37 of 512", "FILE: unsupported resolution line '+Y 512 +X 1024' (only -Y H +X W)".
Result<ImageInfo> read_hdr_info(std::string_view bytes, const std::string& name);

// Decodes into half-float RGBA (Image::half), linear radiance, alpha 1. Every scanline is walked and
// bounded: a file cut short or corrupt is refused with a message naming the file and the scanline.
Result<Image> decode_hdr(std::string_view bytes, const std::string& name);

// Encodes width * height linear RGB floats (top row first, 3 a pixel) as a Radiance file: the
// header, "-Y H +X W", and flat scanlines or, with `run_length` (and 8 <= width <= 32767, where
// the format allows it), new-style run-length ones. Negative and NaN values are written as 0. The
// bytes, in memory; tools and tests make their inputs with it.
std::string encode_hdr(int width, int height, const std::vector<float>& rgb, bool run_length);

}  // namespace envmap

// The Radiance RGBE reader and writer (hdr.hpp). Every byte is read through a bounds check, every
// run is checked against what is left of the scanline and of the file, and the size is checked
// against kMaxImageSide and against what the file's bytes can hold before any pixel memory is
// allocated: a hostile or truncated file costs a message, never a loop or a gigabyte.
#include "hdr.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/gtc/packing.hpp>

namespace envmap {
namespace {

constexpr std::string_view kRadianceMagic = "#?RADIANCE";
constexpr std::string_view kRgbeMagic = "#?RGBE";
constexpr std::uint16_t kHalfOne = 0x3c00;

// A header line fit for a one-line message: control and non-ASCII bytes as '?', at most 60 characters.
std::string quoted(std::string_view line) {
    std::string text(line.substr(0, 60));
    for (char& c : text)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    return "'" + text + (line.size() > 60 ? "...'" : "'");
}

// A strictly decimal side of at most 9 digits (no sign, no spaces), or -1.
long parse_side(std::string_view text) {
    if (text.empty() || text.size() > 9) return -1;
    long value = 0;
    for (char c : text) {
        if (c < '0' || c > '9') return -1;
        value = value * 10 + (c - '0');
    }
    return value;
}

struct Header {
    int width = 0;
    int height = 0;
    std::size_t data = 0;  // where the first scanline starts
};

// The header and the resolution line, checked; nothing about the scanlines.
Result<Header> read_header(std::string_view bytes, const std::string& name) {
    if (!is_radiance(bytes)) return Error{name + ": not a Radiance file"};
    if (bytes.size() > std::size_t(1) << 31) return Error{name + ": file too large"};
    std::size_t at = 0;
    // The next line without its '\n' (and a '\r' before it, as some Windows tools write), or false
    // when the bytes end first.
    auto next_line = [&](std::string_view& line) {
        const std::size_t end = bytes.find('\n', at);
        if (end == std::string_view::npos) return false;
        line = bytes.substr(at, end - at);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        at = end + 1;
        return true;
    };
    std::string_view line;
    if (!next_line(line)) return Error{name + ": cut short in the header"};  // the magic line
    for (;;) {
        if (!next_line(line)) return Error{name + ": cut short in the header"};
        if (line.empty()) break;
        if (line.substr(0, 7) == "FORMAT=") {
            const std::string_view format = line.substr(7);
            if (format == "32-bit_rle_xyze")
                return Error{name + ": XYZE Radiance files (FORMAT=32-bit_rle_xyze) are not supported, only 32-bit_rle_rgbe"};
            if (format != "32-bit_rle_rgbe")
                return Error{name + ": unsupported format " + quoted(line) + " (only FORMAT=32-bit_rle_rgbe)"};
        }
        // EXPOSURE=, GAMMA=, PRIMARIES=, SOFTWARE=, VIEW=, comments: nothing that changes the pixels
        // we hand on (EXPOSURE only records what was done to them).
    }
    if (!next_line(line)) return Error{name + ": cut short in the resolution line"};
    // "-Y H +X W": rows top to bottom, pixels left to right; the other seven orientations are rare
    // enough to refuse by name rather than get wrong.
    long height = -1, width = -1;
    if (line.substr(0, 3) == "-Y ") {
        const std::size_t x = line.find(" +X ", 3);
        if (x != std::string_view::npos) {
            height = parse_side(line.substr(3, x - 3));
            width = parse_side(line.substr(x + 4));
        }
    }
    if (height < 0 || width < 0)
        return Error{name + ": unsupported resolution line " + quoted(line) + " (only -Y H +X W)"};
    if (width == 0 || height == 0) return Error{name + ": " + std::to_string(width) + "x" + std::to_string(height) + " has no pixels"};
    if (width > kMaxImageSide || height > kMaxImageSide)
        return Error{name + ": " + std::to_string(width) + "x" + std::to_string(height) + " is larger than the limit of " +
                     std::to_string(kMaxImageSide) + " pixels a side"};
    // Every scanline takes at least 4 bytes (one pixel, a repeat or a run-length header), so a file
    // shorter than that is refused before anything is allocated for it.
    if (bytes.size() - at < std::size_t(height) * 4)
        return Error{name + ": cut short in scanline " + std::to_string((bytes.size() - at) / 4 + 1) + " of " +
                     std::to_string(height)};
    return Header{int(width), int(height), at};
}

// Walks every scanline, bounded, and writes each one's RGBE bytes to `row` (width * 4) when given,
// then calls `done_row(y)`. Returns the first problem.
template <class RowDone>
Status walk_scanlines(std::string_view bytes, const Header& header, const std::string& name, std::uint8_t* row,
                      RowDone done_row) {
    const int width = header.width, height = header.height;
    std::size_t at = header.data;
    auto byte = [&](std::size_t i) { return static_cast<std::uint8_t>(bytes[i]); };
    // The previous pixel, for the old-style repeat (it may be the last of the scanline above).
    std::uint8_t previous[4] = {0, 0, 0, 0};
    bool have_previous = false;
    for (int y = 0; y < height; ++y) {
        // Scanlines are counted from 1 in messages, the top one first.
        auto where = [&] { return " scanline " + std::to_string(y + 1) + " of " + std::to_string(height); };
        auto cut_short = [&] { return Status{Error{name + ": cut short in" + where()}}; };
        auto corrupt = [&](const std::string& what) {
            return Status{Error{name + ": corrupt" + where() + " (" + what + ")"}};
        };
        if (bytes.size() - at < 4) return cut_short();
        const bool new_style = width >= 8 && width <= 0x7fff && byte(at) == 2 && byte(at + 1) == 2 && !(byte(at + 2) & 0x80);
        if (new_style) {
            const int declared = byte(at + 2) << 8 | byte(at + 3);
            if (declared != width)
                return corrupt("a run-length line of " + std::to_string(declared) + " pixels in a " +
                               std::to_string(width) + "-pixel image");
            at += 4;
            // The four channels one after another, each in runs (count - 128 copies of one byte)
            // and literals (count bytes).
            for (int channel = 0; channel < 4; ++channel) {
                for (int x = 0; x < width;) {
                    if (at >= bytes.size()) return cut_short();
                    const int code = byte(at++);
                    const int count = code > 128 ? code - 128 : code;
                    if (count > width - x)
                        return corrupt("a " + std::string(code > 128 ? "run" : "literal") + " of " +
                                       std::to_string(count) + " at pixel " + std::to_string(x) + " of " +
                                       std::to_string(width));
                    if (code > 128) {
                        if (at >= bytes.size()) return cut_short();
                        const std::uint8_t value = byte(at++);
                        if (row)
                            for (int i = 0; i < count; ++i) row[(x + i) * 4 + channel] = value;
                    } else {
                        if (bytes.size() - at < std::size_t(count)) return cut_short();
                        if (row)
                            for (int i = 0; i < count; ++i) row[(x + i) * 4 + channel] = byte(at + i);
                        at += std::size_t(count);
                    }
                    x += count;
                }
            }
            if (row) std::copy(row + (width - 1) * 4, row + width * 4, previous);
            else std::fill(previous, previous + 4, std::uint8_t(0));  // only its existence matters here
            have_previous = true;
        } else {
            // Flat pixels, with the old run-length form: a pixel 1, 1, 1, n repeats the previous
            // pixel n times, and each repeat right after another counts 256 times as much.
            int shift = 0;
            for (int x = 0; x < width;) {
                if (bytes.size() - at < 4) return cut_short();
                const std::uint8_t* pixel = reinterpret_cast<const std::uint8_t*>(bytes.data() + at);
                at += 4;
                if (pixel[0] == 1 && pixel[1] == 1 && pixel[2] == 1) {
                    if (shift > 16) return corrupt("an old-style repeat count past any scanline's length");
                    const std::uint64_t count = std::uint64_t(pixel[3]) << shift;
                    if (!have_previous) return corrupt("an old-style repeat before the first pixel");
                    if (count > std::uint64_t(width - x))
                        return corrupt("an old-style repeat of " + std::to_string(count) + " at pixel " +
                                       std::to_string(x) + " of " + std::to_string(width));
                    if (row)
                        for (std::uint64_t i = 0; i < count; ++i) std::copy(previous, previous + 4, row + (x + i) * 4);
                    x += int(count);
                    shift += 8;
                } else {
                    std::copy(pixel, pixel + 4, previous);
                    have_previous = true;
                    if (row) std::copy(pixel, pixel + 4, row + x * 4);
                    ++x;
                    shift = 0;
                }
            }
        }
        done_row(y);
    }
    return Ok{};
}

// RGBE to linear radiance, Greg Ward's convention (color.c, colr_color): the mantissa names the
// middle of its interval, v = (m + 0.5) * 2^(e - 136), and e = 0 is black. (stb_image leaves the
// 0.5 out: the two differ by under half a step of the mantissa.) Halves top out at 65504.
std::uint16_t to_half(std::uint8_t mantissa, std::uint8_t exponent) {
    if (exponent == 0) return 0;
    const float value = std::ldexp(float(mantissa) + 0.5f, int(exponent) - 136);
    return glm::packHalf1x16(std::min(value, 65504.0f));
}

// One RGBE pixel from linear RGB, as Ward's setcolr: the largest channel's frexp gives the shared
// exponent, each mantissa is floor(v * 256 / 2^e).
void to_rgbe(float r, float g, float b, std::uint8_t out[4]) {
    auto clean = [](float v) { return std::isfinite(v) && v > 0.0f ? v : (std::isinf(v) && v > 0 ? 1e38f : 0.0f); };
    r = clean(r), g = clean(g), b = clean(b);
    const float largest = std::max({r, g, b});
    if (largest < 1e-32f) {
        out[0] = out[1] = out[2] = out[3] = 0;
        return;
    }
    int exponent = 0;
    const float scale = std::frexp(largest, &exponent) * 256.0f / largest;
    out[0] = std::uint8_t(std::min(255.0f, r * scale));
    out[1] = std::uint8_t(std::min(255.0f, g * scale));
    out[2] = std::uint8_t(std::min(255.0f, b * scale));
    out[3] = std::uint8_t(std::clamp(exponent + 128, 0, 255));
}

// One channel of a scanline in new-style runs: runs of 4 or more equal bytes (at most 127), the
// rest as literals (at most 128 at a time).
void encode_channel(const std::vector<std::uint8_t>& values, std::string& out) {
    const std::size_t n = values.size();
    std::size_t x = 0;
    while (x < n) {
        std::size_t run = 1;
        while (x + run < n && run < 127 && values[x + run] == values[x]) ++run;
        if (run >= 4) {
            out += char(128 + run);
            out += char(values[x]);
            x += run;
            continue;
        }
        // Literals up to the next run of 4 (or 128 of them).
        std::size_t end = x;
        while (end < n && end - x < 128) {
            std::size_t ahead = 1;
            while (end + ahead < n && ahead < 4 && values[end + ahead] == values[end]) ++ahead;
            if (ahead >= 4) break;
            ++end;
        }
        out += char(end - x);
        for (std::size_t i = x; i < end; ++i) out += char(values[i]);
        x = end;
    }
}

}  // namespace

bool is_radiance(std::string_view bytes) {
    return bytes.substr(0, kRadianceMagic.size()) == kRadianceMagic || bytes.substr(0, kRgbeMagic.size()) == kRgbeMagic;
}

Result<ImageInfo> read_hdr_info(std::string_view bytes, const std::string& name) {
    Result<Header> header = read_header(bytes, name);
    if (!header) return Error{header.error()};
    // The scanlines are walked, storing nothing, so that a file cut short or corrupt is refused here
    // as a PNG's missing chunks are, before a caller budgets and allocates for it.
    if (Status walked = walk_scanlines(bytes, *header, name, nullptr, [](int) {}); !walked) return Error{walked.error()};
    return ImageInfo{header->width, header->height};
}

Result<Image> decode_hdr(std::string_view bytes, const std::string& name) {
    Result<Header> header = read_header(bytes, name);
    if (!header) return Error{header.error()};
    const int width = header->width;
    // Run-length files hold a photograph in about its RGBE size, a few bytes a pixel. A header that
    // claims far more pixels than its bytes would usually hold is walked first, storing nothing, so
    // that a truncated or hostile one is refused before its gigabytes are allocated (a flat colour
    // in old-style runs may still take 8 bytes a line: such a file walks through and decodes).
    const std::uint64_t half_bytes = std::uint64_t(width) * std::uint64_t(header->height) * 8;
    if (half_bytes > 16 * std::uint64_t(bytes.size()) + (std::uint64_t(1) << 20)) {
        if (Status walked = walk_scanlines(bytes, *header, name, nullptr, [](int) {}); !walked)
            return Error{walked.error()};
    }
    Image image;
    image.width = width;
    image.height = header->height;
    image.half.resize(std::size_t(width) * std::size_t(header->height) * 4);
    std::vector<std::uint8_t> row(std::size_t(width) * 4);
    auto convert_row = [&](int y) {
        std::uint16_t* out = image.half.data() + std::size_t(y) * width * 4;
        for (int x = 0; x < width; ++x) {
            const std::uint8_t* rgbe = row.data() + x * 4;
            out[x * 4 + 0] = to_half(rgbe[0], rgbe[3]);
            out[x * 4 + 1] = to_half(rgbe[1], rgbe[3]);
            out[x * 4 + 2] = to_half(rgbe[2], rgbe[3]);
            out[x * 4 + 3] = kHalfOne;
        }
    };
    if (Status walked = walk_scanlines(bytes, *header, name, row.data(), convert_row); !walked)
        return Error{walked.error()};
    return image;
}

std::string encode_hdr(int width, int height, const std::vector<float>& rgb, bool run_length) {
    std::string out = "#?RADIANCE\n# envmap encode_hdr\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(height) +
                      " +X " + std::to_string(width) + "\n";
    const bool runs = run_length && width >= 8 && width <= 0x7fff;
    std::vector<std::uint8_t> channels[4];
    for (auto& channel : channels) channel.resize(std::size_t(std::max(width, 0)));
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t at = (std::size_t(y) * width + x) * 3;
            std::uint8_t rgbe[4];
            to_rgbe(at + 2 < rgb.size() ? rgb[at] : 0.0f, at + 2 < rgb.size() ? rgb[at + 1] : 0.0f,
                    at + 2 < rgb.size() ? rgb[at + 2] : 0.0f, rgbe);
            if (runs)
                for (int c = 0; c < 4; ++c) channels[c][x] = rgbe[c];
            else
                out.append(reinterpret_cast<const char*>(rgbe), 4);
        }
        if (runs) {
            out += {char(2), char(2), char(width >> 8), char(width & 255)};
            for (const auto& channel : channels) encode_channel(channel, out);
        }
    }
    return out;
}

}  // namespace envmap

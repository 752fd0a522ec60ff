// envmap-compare-textures: checks that freshly generated textures match the committed ones.
//
//   envmap-compare-textures GENERATED_DIR COMMITTED_DIR
//
// For every file under GENERATED_DIR (recursively) ending in .png, .jpg, .jpeg, .hdr or .txt, the file of
// the same relative path under COMMITTED_DIR must exist and decode to the same size and pixels. A
// PNG must be the same file byte for byte (so that its colour type and encoding are checked too); a
// JPEG need only decode to channels within 2 of the committed ones (so that small libm differences
// between machines, which move a few JPEG coefficients, are tolerated). A Radiance .hdr is compared
// by its decoded radiance, the analogue: every channel within 2/128 of the brighter of the two
// pixels' brightest channels, i.e. two steps of the mantissa that RGBE shares among a pixel's
// channels (a last-bit libm difference that crosses a rounding boundary moves one step, or the
// exponent with a mantissa from 255 to 128, which is the same value). Where the two files are the
// same byte for byte, as they are where they were made, the line says so. A .txt (a room's options)
// must be the same byte for byte.
// Exit status 0 when everything matches, 1 on any mismatch, 2 on bad usage.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "core/image.hpp"
#include "native/files.hpp"

namespace {

namespace fs = std::filesystem;

// A file's bytes and what they decode to, or why either failed.
struct Decoded {
    std::string bytes;
    envmap::Image image;
    std::string error;
};

Decoded decode(const fs::path& p) {
    Decoded d;
    envmap::Result<std::string> bytes = envmap::read_file(p.string());
    if (!bytes) {
        d.error = bytes.error();
        return d;
    }
    envmap::Result<envmap::Image> image = envmap::decode_image(*bytes, p.string());
    if (!image) {
        d.error = image.error();
        return d;
    }
    d.bytes = std::move(*bytes);
    d.image = std::move(*image);
    return d;
}

// An IEEE binary16 value (Image::half) as a float.
float half_to_float(std::uint16_t h) {
    const int exponent = (h >> 10) & 0x1f, mantissa = h & 0x3ff;
    const float sign = (h & 0x8000) ? -1.0f : 1.0f;
    if (exponent == 0) return sign * std::ldexp(static_cast<float>(mantissa), -24);
    if (exponent == 31) return mantissa ? NAN : sign * INFINITY;
    return sign * std::ldexp(static_cast<float>(mantissa + 1024), exponent - 25);
}

// Two decoded .hdr images of the same size: the largest difference of a channel relative to the
// brighter pixel's brightest channel, and how many channels are over `limit` of it.
struct HdrDifference {
    double max_relative = 0.0;
    std::size_t over = 0;
};

HdrDifference compare_hdr(const envmap::Image& a, const envmap::Image& b, double limit) {
    HdrDifference d;
    for (std::size_t p = 0; p + 3 < a.half.size(); p += 4) {
        float peak = 0.0f;
        for (int c = 0; c < 3; ++c)
            peak = std::max({peak, half_to_float(a.half[p + c]), half_to_float(b.half[p + c])});
        for (int c = 0; c < 3; ++c) {
            const double diff =
                std::fabs(double(half_to_float(a.half[p + c])) - double(half_to_float(b.half[p + c])));
            const double relative = peak > 0.0f ? diff / peak : (diff > 0.0 ? 1.0 : 0.0);
            if (!(relative <= limit)) ++d.over;  // NaN counts as over
            d.max_relative = std::max(d.max_relative, std::isnan(relative) ? 1.0 : relative);
        }
    }
    return d;
}

std::string lower_extension(const fs::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: envmap-compare-textures GENERATED_DIR COMMITTED_DIR\n");
        return 2;
    }
    const fs::path generated = argv[1], committed = argv[2];
    std::error_code ec;
    if (!fs::is_directory(generated, ec) || !fs::is_directory(committed, ec)) {
        std::fprintf(stderr, "envmap-compare-textures: both arguments must be directories\n");
        return 2;
    }

    std::vector<fs::path> files;
    for (fs::recursive_directory_iterator it(generated, ec), end; !ec && it != end; it.increment(ec)) {
        if (!it->is_regular_file()) continue;
        const std::string e = lower_extension(it->path());
        if (e == ".png" || e == ".jpg" || e == ".jpeg" || e == ".hdr" || e == ".txt")
            files.push_back(fs::relative(it->path(), generated));
    }
    if (ec) {
        std::fprintf(stderr, "envmap-compare-textures: cannot list %s: %s\n", generated.string().c_str(),
                     ec.message().c_str());
        return 1;
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) {
        std::fprintf(stderr, "envmap-compare-textures: no images found under %s\n", generated.string().c_str());
        return 1;
    }

    int failures = 0;
    for (const fs::path& rel : files) {
        const std::string extension = lower_extension(rel);
        const bool hdr = extension == ".hdr";
        const bool jpeg = extension == ".jpg" || extension == ".jpeg";
        const int limit = jpeg ? 2 : 0;
        const std::string name = rel.generic_string();
        if (extension == ".txt") {  // a room's options (room/room.txt): byte for byte
            const envmap::Result<std::string> ta = envmap::read_file((generated / rel).string()),
                                              tb = envmap::read_file((committed / rel).string());
            if (!ta || !tb || *ta != *tb) {
                std::printf("FAIL %-16s %s\n", name.c_str(), !ta ? ta.error().c_str() : !tb ? tb.error().c_str() : "differs");
                ++failures;
            }
            continue;
        }
        const Decoded a = decode(generated / rel);
        const Decoded b = decode(committed / rel);
        if (!a.error.empty() || !b.error.empty()) {
            std::printf("FAIL %-16s cannot read or decode: %s%s\n", name.c_str(),
                        !a.error.empty() ? ("generated: " + a.error + " ").c_str() : "",
                        !b.error.empty() ? ("committed: " + b.error).c_str() : "");
            ++failures;
            continue;
        }
        const envmap::Image &ia = a.image, &ib = b.image;
        if (ia.width != ib.width || ia.height != ib.height) {
            std::printf("FAIL %-16s generated %dx%d, committed %dx%d\n", name.c_str(), ia.width, ia.height,
                        ib.width, ib.height);
            ++failures;
            continue;
        }
        if (hdr || ia.hdr() || ib.hdr()) {
            constexpr double kHdrLimit = 2.0 / 128.0;
            const bool sameBytes = a.bytes == b.bytes;
            if (!ia.hdr() || !ib.hdr()) {
                std::printf("FAIL %-16s not both HDR\n", name.c_str());
                ++failures;
                continue;
            }
            const HdrDifference d = compare_hdr(ia, ib, kHdrLimit);
            const bool ok = d.over == 0;
            std::printf("%s %-16s %dx%d  max difference %.5f of the pixel's brightest channel (limit %.5f)%s",
                        ok ? "ok  " : "FAIL", name.c_str(), ia.width, ia.height, d.max_relative, kHdrLimit,
                        sameBytes ? ", same bytes" : "");
            if (d.over) std::printf(", %zu values over the limit", d.over);
            std::printf("\n");
            if (!ok) ++failures;
            continue;
        }
        int maxDiff = 0;
        size_t over = 0;
        for (size_t i = 0; i < ia.rgba.size(); ++i) {
            const int diff = std::abs(static_cast<int>(ia.rgba[i]) - static_cast<int>(ib.rgba[i]));
            maxDiff = std::max(maxDiff, diff);
            if (diff > limit) ++over;
        }
        const bool sameBytes = a.bytes == b.bytes;
        const bool ok = maxDiff <= limit && (jpeg || sameBytes);
        std::printf("%s %-16s %dx%d  max channel difference %d (limit %d)%s", ok ? "ok  " : "FAIL", name.c_str(),
                    ia.width, ia.height, maxDiff, limit, sameBytes ? ", same bytes" : "");
        if (over) std::printf(", %zu values over the limit", over);
        if (!jpeg && !sameBytes) std::printf(", the files differ");
        std::printf("\n");
        if (!ok) ++failures;
    }
    std::printf("%zu files compared, %d mismatched\n", files.size(), failures);
    return failures == 0 ? 0 : 1;
}

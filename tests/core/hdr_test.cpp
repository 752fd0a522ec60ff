// The Radiance .hdr reader: files made byte by byte here (flat, new-style and old-style run-length
// scanlines, every kind of header line), each value checked against Ward's RGBE formula computed
// independently, and every broken file refused promptly with a message naming the file and what is
// wrong. Also the writer, read back.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/packing.hpp>
#include <gtest/gtest.h>

#include "core/hdr.hpp"
#include "core/image.hpp"
#include "core/text_matchers.hpp"

namespace envmap {
namespace {

std::string bytes(std::initializer_list<int> values) {
    std::string out;
    for (int v : values) out += char(v);
    return out;
}

// A header with these extra lines and this resolution line, then `data`.
std::string hdr_file(const std::string& resolution, const std::string& data,
                     const std::string& lines = "FORMAT=32-bit_rle_rgbe\n", const std::string& magic = "#?RADIANCE") {
    return magic + "\n" + lines + "\n" + resolution + "\n" + data;
}

// Ward's colr_color, written out: (m + 0.5) / 256 * 2^(e - 128), and e = 0 is black.
float rgbe_value(int mantissa, int exponent) {
    if (exponent == 0) return 0.0f;
    double value = (mantissa + 0.5) / 256.0;
    for (int i = 128; i < exponent; ++i) value *= 2.0;
    for (int i = exponent; i < 128; ++i) value /= 2.0;
    return float(value);
}

// Channel c of pixel (x, y) as a float.
float value(const Image& image, int x, int y, int c) {
    return glm::unpackHalf1x16(image.half[(std::size_t(y) * image.width + x) * 4 + c]);
}

// The pixel must be the RGBE (r, g, b, e) to half precision, alpha exactly 1.
void expect_pixel(const Image& image, int x, int y, std::array<int, 4> rgbe) {
    SCOPED_TRACE("pixel " + std::to_string(x) + "," + std::to_string(y));
    for (int c = 0; c < 3; ++c) {
        const float expected = rgbe_value(rgbe[c], rgbe[3]);
        EXPECT_NEAR(value(image, x, y, c), expected, expected / 1024.0f + 1e-9f) << "channel " << c;
    }
    EXPECT_EQ(image.half[(std::size_t(y) * image.width + x) * 4 + 3], 0x3c00) << "alpha is not 1";
}

Image decoded(const std::string& file, const std::string& name = "sky.hdr") {
    Result<Image> image = decode_image(file, name);  // through the generic entry point, as callers do
    EXPECT_TRUE(image) << image.error();
    if (!image) return {};
    EXPECT_TRUE(image->hdr());
    EXPECT_TRUE(image->rgba.empty());
    EXPECT_EQ(image->bytes_per_texel(), 8);
    Result<ImageInfo> info = read_image_info(file, name);
    EXPECT_TRUE(info) << info.error();
    if (info) {
        EXPECT_EQ(info->width, image->width);
        EXPECT_EQ(info->height, image->height);
    }
    return std::move(image).value();
}

// Refused by both entry points with the same message, containing every part.
void expect_refused(const std::string& file, std::initializer_list<std::string> parts, const std::string& name = "bad.hdr") {
    Result<ImageInfo> info = read_image_info(file, name);
    Result<Image> image = decode_image(file, name);
    ASSERT_FALSE(info) << "read_image_info took it: " << info->width << "x" << info->height;
    ASSERT_FALSE(image) << "decode_image took it";
    EXPECT_EQ(info.error(), image.error());
    EXPECT_EQ(image.error().rfind(name + ": ", 0), 0u) << image.error();
    EXPECT_EQ(image.error().find('\n'), std::string::npos) << image.error();
    for (const std::string& part : parts) EXPECT_CONTAINS(image.error(), part);
}

TEST(Radiance, Recognised) {
    EXPECT_TRUE(is_radiance("#?RADIANCE\n"));
    EXPECT_TRUE(is_radiance("#?RGBE\n"));
    EXPECT_FALSE(is_radiance("#?RADIANC"));
    EXPECT_FALSE(is_radiance(""));
    EXPECT_FALSE(is_radiance("\x89PNG\r\n\x1a\n"));
}

TEST(DecodeHdr, FlatPixels) {
    const Image image = decoded(hdr_file("-Y 2 +X 3", bytes({128, 64, 0, 129, 255, 255, 255, 128, 0, 0, 0, 0,  //
                                                             10, 20, 30, 140, 1, 2, 3, 100, 200, 100, 50, 120})));
    ASSERT_EQ(image.width, 3);
    ASSERT_EQ(image.height, 2);
    ASSERT_EQ(image.half.size(), 24u);
    expect_pixel(image, 0, 0, {128, 64, 0, 129});  // 1.0039, 0.5039, and 0.5 / 128 (m = 0, e != 0)
    expect_pixel(image, 1, 0, {255, 255, 255, 128});
    expect_pixel(image, 2, 0, {0, 0, 0, 0});
    expect_pixel(image, 0, 1, {10, 20, 30, 140});
    expect_pixel(image, 1, 1, {1, 2, 3, 100});
    expect_pixel(image, 2, 1, {200, 100, 50, 120});
    EXPECT_NEAR(value(image, 0, 0, 0), 1.00390625f, 1e-6f);
}

TEST(DecodeHdr, ValuesAboveHalfRangeClampTo65504) {
    const Image image = decoded(hdr_file("-Y 1 +X 1", bytes({200, 1, 0, 200})));
    EXPECT_EQ(value(image, 0, 0, 0), 65504.0f);
    EXPECT_EQ(value(image, 0, 0, 1), 65504.0f);
    EXPECT_EQ(value(image, 0, 0, 2), 65504.0f);  // m = 0 but e = 200: still huge
}

TEST(DecodeHdr, NewStyleRunLength) {
    // 10 pixels, 2 scanlines: each channel in runs (count + 128, value) and literals (count, values).
    std::string line = bytes({2, 2, 0, 10});
    line += bytes({128 + 10, 200});                           // R: one run of 10
    line += bytes({10, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9});        // G: ten literals
    line += bytes({128 + 5, 7, 5, 11, 12, 13, 14, 15});       // B: a run of 5, five literals
    line += bytes({128 + 3, 130, 2, 131, 132, 128 + 5, 133});  // E: run, literals, run
    std::string second = bytes({2, 2, 0, 10, 128 + 10, 1, 128 + 10, 2, 128 + 10, 3, 128 + 10, 129});
    const Image image = decoded(hdr_file("-Y 2 +X 10", line + second));
    ASSERT_EQ(image.width, 10);
    ASSERT_EQ(image.height, 2);
    const int exponents[10] = {130, 130, 130, 131, 132, 133, 133, 133, 133, 133};
    for (int x = 0; x < 10; ++x) {
        expect_pixel(image, x, 0, {200, x, x < 5 ? 7 : 11 + (x - 5), exponents[x]});
        expect_pixel(image, x, 1, {1, 2, 3, 129});
    }
}

TEST(DecodeHdr, OldStyleRunLength) {
    // 1, 1, 1, n repeats the previous pixel n times.
    const Image image = decoded(hdr_file("-Y 1 +X 5", bytes({50, 60, 70, 130, 1, 1, 1, 3, 90, 80, 70, 128})));
    for (int x = 0; x < 4; ++x) expect_pixel(image, x, 0, {50, 60, 70, 130});
    expect_pixel(image, 4, 0, {90, 80, 70, 128});
}

TEST(DecodeHdr, OldStyleRunLengthShiftsConsecutiveCounts) {
    // 1 + 43 + (1 << 8) = 300 pixels: a repeat right after a repeat counts 256 times as much. The
    // second line starts with a repeat of the last pixel above.
    std::string data = bytes({9, 8, 7, 135, 1, 1, 1, 43, 1, 1, 1, 1});
    data += bytes({1, 1, 1, 44, 1, 1, 1, 1});
    const Image image = decoded(hdr_file("-Y 2 +X 300", data));
    ASSERT_EQ(image.width, 300);
    for (int y = 0; y < 2; ++y)
        for (int x : {0, 1, 43, 44, 45, 299}) expect_pixel(image, x, y, {9, 8, 7, 135});
}

TEST(DecodeHdr, HeaderLinesAndTheRgbeMagic) {
    const std::string lines =
        "# a comment\nSOFTWARE=some tool 1.0\nEXPOSURE=0.5\nGAMMA=1.0\nPRIMARIES=0.64 0.33 0.29 0.6 0.15 0.06 0.3127 "
        "0.329\nFORMAT=32-bit_rle_rgbe\nVIEW= -vtv -vp 0 0 0\n";
    const Image image = decoded(hdr_file("-Y 1 +X 1", bytes({128, 128, 128, 129}), lines, "#?RGBE"));
    expect_pixel(image, 0, 0, {128, 128, 128, 129});
    // No FORMAT line at all is RGBE too, and CR LF line ends are taken.
    decoded("#?RADIANCE\r\n\r\n-Y 1 +X 1\r\n" + bytes({128, 0, 0, 129}));
    decoded(hdr_file("-Y 1 +X 1", bytes({1, 2, 3, 4}), ""));
}

TEST(DecodeHdrErrors, HeaderRefusals) {
    expect_refused("P6\n1 1\n255\nabc", {"not a PNG, JPEG or Radiance .hdr image"});  // not Radiance either
    expect_refused(hdr_file("-Y 1 +X 1", bytes({1, 2, 3, 4}), "FORMAT=32-bit_rle_xyze\n"),
                   {"XYZE", "32-bit_rle_xyze", "not supported"});
    expect_refused(hdr_file("-Y 1 +X 1", bytes({1, 2, 3, 4}), "FORMAT=weird\n"), {"unsupported format 'FORMAT=weird'"});
    expect_refused("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n", {"cut short in the header"});
    expect_refused("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 1", {"cut short in the resolution line"});
    for (const char* line : {"+Y 2 +X 2", "-Y 2 -X 2", "+X 2 -Y 2", "-Y 2 +X", "-Y two +X 2", "-Y -2 +X 2",
                             "-Y 2  +X 2", "-Y 1234567890 +X 2"})
        expect_refused(hdr_file(line, std::string(64, 'x')),
                       {std::string("unsupported resolution line '") + line + "' (only -Y H +X W)"});
    expect_refused(hdr_file("-Y 0 +X 5", ""), {"5x0 has no pixels"});
    // A control character in the quoted line does not reach the message.
    expect_refused(hdr_file("-Y 1\x1b[2J +X 1", "abcd"), {"'-Y 1?[2J +X 1'"});
}

TEST(DecodeHdrErrors, SidesOverTheLimitAreRefused) {
    expect_refused(hdr_file("-Y 16385 +X 4", ""), {"4x16385", "limit of 16384"});
    expect_refused(hdr_file("-Y 8 +X 999999999", ""), {"999999999x8", "limit of 16384"});
}

TEST(DecodeHdrErrors, CutShortNamesTheScanline) {
    // Flat: 3 of 4 scanlines there, 2 pixels each.
    const std::string flat = hdr_file("-Y 4 +X 2", std::string(3 * 8 + 5, char(100)));
    expect_refused(flat, {"cut short in scanline 4 of 4"});
    // Run-length: the second scanline ends inside its green channel.
    const std::string line = bytes({2, 2, 0, 8, 128 + 8, 1, 128 + 8, 2, 128 + 8, 3, 128 + 8, 130});
    expect_refused(hdr_file("-Y 2 +X 8", line + line.substr(0, 7)), {"cut short in scanline 2 of 2"});
    // Literals of no bytes are taken (they move nothing), up to where the file ends.
    expect_refused(hdr_file("-Y 2 +X 8", line + line.substr(0, 7) + std::string(8, char(0))),
                   {"cut short in scanline 2 of 2"});
}

TEST(DecodeHdrErrors, CorruptRunLengthData) {
    const std::string header = bytes({2, 2, 0, 8});
    // A run past the end of the line.
    expect_refused(hdr_file("-Y 1 +X 8", header + bytes({128 + 9, 1}) + std::string(20, char(1))),
                   {"corrupt scanline 1 of 1", "a run of 9 at pixel 0 of 8"});
    // A literal past the end of the line.
    expect_refused(hdr_file("-Y 1 +X 8", header + bytes({128 + 4, 1, 5}) + std::string(20, char(1))),
                   {"corrupt scanline 1 of 1", "a literal of 5 at pixel 4 of 8"});
    // A run-length line that declares another width.
    expect_refused(hdr_file("-Y 1 +X 8", bytes({2, 2, 0, 9}) + std::string(40, char(1))),
                   {"a run-length line of 9 pixels in a 8-pixel image"});
    // Old style: a repeat before any pixel, and a repeat past the line.
    expect_refused(hdr_file("-Y 1 +X 4", bytes({1, 1, 1, 2, 5, 5, 5, 5, 5, 5, 5, 5})),
                   {"an old-style repeat before the first pixel"});
    expect_refused(hdr_file("-Y 1 +X 4", bytes({9, 9, 9, 9, 1, 1, 1, 4})), {"an old-style repeat of 4 at pixel 1 of 4"});
    expect_refused(hdr_file("-Y 1 +X 4", bytes({9, 9, 9, 9, 1, 1, 1, 0, 1, 1, 1, 0, 1, 1, 1, 0, 1, 1, 1, 1})),
                   {"past any scanline's length"});
}

std::vector<float> noise_rgb(int width, int height, std::uint32_t seed, float scale) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> uniform(0.0f, scale);
    std::vector<float> rgb(std::size_t(width) * height * 3);
    // Runs of equal pixels beside noise, so that the writer uses both runs and literals.
    for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = (i / 3 / 17) % 2 ? 0.25f * (i % 3 + 1) : uniform(random);
    return rgb;
}

TEST(EncodeHdr, ReadsBackFlatAndRunLength) {
    for (bool run_length : {false, true}) {
        SCOPED_TRACE(run_length ? "run-length" : "flat");
        const int width = 67, height = 5;
        const std::vector<float> rgb = noise_rgb(width, height, 3, 40.0f);
        const std::string file = encode_hdr(width, height, rgb, run_length);
        if (run_length) {
            EXPECT_LT(file.size(), std::size_t(width) * height * 4);  // the runs take fewer bytes
        }
        const Image image = decoded(file);
        ASSERT_EQ(image.width, width);
        ASSERT_EQ(image.height, height);
        for (std::size_t i = 0; i < rgb.size(); ++i) {
            const float largest = std::max({rgb[i / 3 * 3], rgb[i / 3 * 3 + 1], rgb[i / 3 * 3 + 2]});
            // RGBE keeps 8 bits relative to the pixel's largest channel; half floats 11.
            EXPECT_NEAR(value(image, int(i / 3 % width), int(i / 3 / width), int(i % 3)), rgb[i],
                        largest / 256.0f + rgb[i] / 1024.0f)
                << "value " << i;
        }
    }
}

TEST(EncodeHdr, NegativeAndNanAreBlack) {
    const Image image = decoded(encode_hdr(2, 1, {-1.0f, NAN, 0.0f, 0.5f, 0.25f, -3.0f}, false));
    EXPECT_EQ(value(image, 0, 0, 0), 0.0f);
    EXPECT_EQ(value(image, 0, 0, 1), 0.0f);
    EXPECT_NEAR(value(image, 1, 0, 0), 0.5f, 0.003f);
    EXPECT_NEAR(value(image, 1, 0, 1), 0.25f, 0.003f);
    // A mantissa of 0 beside a larger channel reads as half a step, as in Ward's code.
    EXPECT_NEAR(value(image, 1, 0, 2), 0.0f, 0.5f / 256.0f + 1e-6f);
}

TEST(DecodeHdrErrors, EveryTruncationOfARunLengthFileIsRefused) {
    const std::string file = encode_hdr(24, 6, noise_rgb(24, 6, 5, 2.0f), true);
    const std::size_t header = file.find("+X 24\n") + 6;
    for (std::size_t length = header; length < file.size(); ++length) {
        const std::string cut = file.substr(0, length);
        Result<Image> image = decode_image(cut, "cut.hdr");
        ASSERT_FALSE(image) << "decoded " << length << " of " << file.size() << " bytes";
        EXPECT_CONTAINS(image.error(), "cut.hdr: cut short in scanline ");
    }
}

TEST(DecodeHdrErrors, RunLengthFileCutAtNinetyPercentIsRefusedPromptly) {
    // Debian's stb_image 2.27 never returns on this one.
    const std::string file = encode_hdr(1024, 512, noise_rgb(1024, 512, 7, 8.0f), true);
    const std::string cut = file.substr(0, file.size() * 9 / 10);
    const auto started = std::chrono::steady_clock::now();
    expect_refused(cut, {"cut short in scanline ", " of 512"}, "sky.hdr");
    EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(2));
}

// The address space this process uses now, from /proc/self/status (0 if unknown).
std::uint64_t address_space_bytes() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmSize:", 0) == 0) return std::stoull(line.substr(7)) * 1024;  // in kB
    return 0;
}

// With 256 MiB of address space left, a header claiming 16384x16384 (2 GiB of halves) with a few
// kilobytes of scanlines must be refused for its missing bytes, not fail to allocate.
[[noreturn]] void decode_claim_with_little_memory(std::uint64_t in_use, std::uint64_t spare) {
    // Too few bytes for 16384 scanlines at all; and enough for that, but only for 2 lines of black pixels.
    const std::string file = hdr_file("-Y 16384 +X 16384", std::string(4096, char(0)));
    const std::string longer = hdr_file("-Y 16384 +X 16384", std::string(16384 * 9, char(0)));
    const rlimit limit{in_use + spare, in_use + spare};
    if (setrlimit(RLIMIT_AS, &limit) != 0) std::_Exit(3);
    void* probe = std::malloc(std::size_t(1) << 30);  // the limit must bite, or this proves nothing
    if (probe) std::_Exit(4);
    Result<Image> image = decode_image(file, "huge.hdr");
    Result<ImageInfo> info = read_image_info(file, "huge.hdr");
    Result<Image> walked = decode_image(longer, "longer.hdr");
    const bool named = !image && image.error().find("huge.hdr: cut short in scanline") == 0 && !info && !walked &&
                       walked.error() == "longer.hdr: cut short in scanline 3 of 16384";
    if (!named)
        std::fprintf(stderr, "%s\n%s\n", image ? "decoded" : image.error().c_str(),
                     walked ? "decoded" : walked.error().c_str());
    std::_Exit(named ? 0 : 1);
}

TEST(DecodeHdrErrors, HugeDeclaredSizeIsRefusedBeforeAllocating) {
    const std::uint64_t in_use = address_space_bytes();
    if (in_use == 0) GTEST_SKIP() << "no /proc/self/status";
    EXPECT_EXIT(decode_claim_with_little_memory(in_use, std::uint64_t(256) << 20), ::testing::ExitedWithCode(0), "");
}

TEST(FlipRows, HalfImages) {
    Image image = decoded(hdr_file("-Y 3 +X 1", bytes({128, 0, 0, 129, 0, 128, 0, 129, 0, 0, 128, 129})));
    const std::vector<std::uint16_t> before = image.half;
    flip_rows(image);
    for (int c = 0; c < 4; ++c) {
        EXPECT_EQ(image.half[c], before[8 + c]);
        EXPECT_EQ(image.half[4 + c], before[4 + c]);
        EXPECT_EQ(image.half[8 + c], before[c]);
    }
}

}  // namespace
}  // namespace envmap

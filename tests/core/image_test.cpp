// Image decoding: every PNG colour type and JPEG reach the renderer as RGBA with the right values,
// and every broken file is refused with a one-line message that names it.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "native/files.hpp"
#include "core/image.hpp"
#include "core/image_bytes.hpp"
#include "core/text_matchers.hpp"
#include "support/test_support.hpp"

namespace envmap {
namespace {

using test::png_file;

std::string bytes(std::initializer_list<int> values) {
    std::string out;
    for (int v : values) out += char(v);
    return out;
}

// The RGBA of pixel (x, y).
std::array<int, 4> pixel(const Image& image, int x, int y) {
    const std::size_t at = (std::size_t(y) * image.width + x) * 4;
    return {image.rgba[at], image.rgba[at + 1], image.rgba[at + 2], image.rgba[at + 3]};
}

using Rgba = std::array<int, 4>;

Image decoded(const std::string& file_bytes) {
    Result<Image> image = decode_image(file_bytes, "test.png");
    EXPECT_TRUE(image) << image.error();
    return image ? image.value() : Image{};
}

TEST(DecodeImage, GrayPng) {
    // 2x2, 8-bit gray (colour type 0): rows top first.
    const Image image = decoded(png_file(2, 2, 8, 0, bytes({0, 100, 200, 255})));
    ASSERT_EQ(image.width, 2);
    ASSERT_EQ(image.height, 2);
    ASSERT_EQ(image.rgba.size(), 16u);
    EXPECT_EQ(pixel(image, 0, 0), (Rgba{0, 0, 0, 255}));
    EXPECT_EQ(pixel(image, 1, 0), (Rgba{100, 100, 100, 255}));
    EXPECT_EQ(pixel(image, 0, 1), (Rgba{200, 200, 200, 255}));
    EXPECT_EQ(pixel(image, 1, 1), (Rgba{255, 255, 255, 255}));
}

TEST(DecodeImage, GrayAlphaPng) {
    const Image image = decoded(png_file(2, 1, 8, 4, bytes({30, 40, 250, 0})));
    ASSERT_EQ(image.width, 2);
    ASSERT_EQ(image.height, 1);
    EXPECT_EQ(pixel(image, 0, 0), (Rgba{30, 30, 30, 40}));
    EXPECT_EQ(pixel(image, 1, 0), (Rgba{250, 250, 250, 0}));
}

TEST(DecodeImage, RgbPng) {
    const Image image = decoded(png_file(1, 2, 8, 2, bytes({1, 2, 3, 250, 128, 7})));
    ASSERT_EQ(image.width, 1);
    ASSERT_EQ(image.height, 2);
    EXPECT_EQ(pixel(image, 0, 0), (Rgba{1, 2, 3, 255}));
    EXPECT_EQ(pixel(image, 0, 1), (Rgba{250, 128, 7, 255}));
}

TEST(DecodeImage, RgbaPng) {
    const Image image = decoded(png_file(2, 1, 8, 6, bytes({10, 20, 30, 40, 200, 210, 220, 230})));
    ASSERT_EQ(image.width, 2);
    EXPECT_EQ(pixel(image, 0, 0), (Rgba{10, 20, 30, 40}));
    EXPECT_EQ(pixel(image, 1, 0), (Rgba{200, 210, 220, 230}));
}

TEST(DecodeImage, PalettePng) {
    const std::string palette = test::png_chunk("PLTE", bytes({255, 0, 0, 0, 255, 0, 0, 0, 255}));
    const Image image = decoded(png_file(3, 1, 8, 3, bytes({2, 0, 1}), palette));
    ASSERT_EQ(image.width, 3);
    EXPECT_EQ(pixel(image, 0, 0), (Rgba{0, 0, 255, 255}));
    EXPECT_EQ(pixel(image, 1, 0), (Rgba{255, 0, 0, 255}));
    EXPECT_EQ(pixel(image, 2, 0), (Rgba{0, 255, 0, 255}));
}

TEST(DecodeImage, SixteenBitPngIsReducedToEightBits) {
    const Image image = decoded(png_file(1, 1, 16, 2, bytes({0xff, 0xff, 0x80, 0x00, 0x00, 0x00})));
    ASSERT_EQ(image.width, 1);
    const Rgba p = pixel(image, 0, 0);
    EXPECT_EQ(p[0], 255);
    EXPECT_NEAR(p[1], 128, 1);
    EXPECT_EQ(p[2], 0);
    EXPECT_EQ(p[3], 255);
}

TEST(DecodeImage, LargerRgbaPngKeepsEveryPixelAndTheRowOrder) {
    const Image original = test::random_image(37, 23, 7);
    const Image image = decoded(test::png_of(original));
    ASSERT_EQ(image.width, 37);
    ASSERT_EQ(image.height, 23);
    EXPECT_EQ(image.rgba, original.rgba);
}

TEST(DecodeImage, PngWrittenByWritePngRoundTrips) {
    test::TempDir dir;
    const Image original = test::random_image(19, 11, 3);
    ASSERT_TRUE(write_png(dir.file("out.png"), original));
    Result<Image> loaded = load_image(dir.file("out.png"));
    ASSERT_TRUE(loaded) << loaded.error();
    EXPECT_EQ(loaded->width, 19);
    EXPECT_EQ(loaded->height, 11);
    EXPECT_EQ(loaded->rgba, original.rgba);
}

TEST(DecodeImage, Jpeg) {
    // Four flat 8x8 blocks (JPEG's own block size), so that compression keeps each colour.
    Image original{16, 16, std::vector<std::uint8_t>(16 * 16 * 4), {}};
    const Rgba colours[4] = {{200, 30, 40, 255}, {20, 180, 60, 255}, {50, 60, 220, 255}, {128, 128, 128, 255}};
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            for (int c = 0; c < 4; ++c)
                original.rgba[(y * 16 + x) * 4 + c] = std::uint8_t(colours[(y / 8) * 2 + x / 8][c]);
    const Image image = decoded(test::jpeg_file(original, 100));
    ASSERT_EQ(image.width, 16);
    ASSERT_EQ(image.height, 16);
    // Away from the block edges, where chroma subsampling blurs.
    const int centres[4][2] = {{3, 3}, {12, 3}, {3, 12}, {12, 12}};
    for (int b = 0; b < 4; ++b) {
        const Rgba p = pixel(image, centres[b][0], centres[b][1]);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], colours[b][c], 6) << "block " << b << " channel " << c;
        EXPECT_EQ(p[3], 255);
    }
}

// --- Bad files ---

void expect_refused(const std::string& file_bytes, std::initializer_list<std::string> needles) {
    const std::string name = "/some/folder/face name.png";
    Result<Image> image = decode_image(file_bytes, name);
    ASSERT_FALSE(image) << "decoded a " << image->width << "x" << image->height << " image";
    EXPECT_EQ(image.error().rfind(name + ": ", 0), 0u) << "starts with the file name: " << image.error();
    for (const std::string& needle : needles) EXPECT_CONTAINS(image.error(), needle);
    EXPECT_EQ(image.error().find('\n'), std::string::npos) << "one line";
}

TEST(DecodeImageErrors, EmptyFile) { expect_refused("", {"empty file"}); }

TEST(DecodeImageErrors, NotAnImage) {
    expect_refused("hello, world: this is a text file\n", {"not a PNG, JPEG or Radiance .hdr"});
    expect_refused("GIF89a\x01\x00\x01\x00", {"not a PNG, JPEG or Radiance .hdr"});
    expect_refused("BM", {"not a PNG, JPEG or Radiance .hdr"});
    expect_refused(test::kPngSignature.substr(0, 5), {"not a PNG, JPEG or Radiance .hdr"});
}

// An empty first IDAT chunk (then the real one): stb_image 2.27 would copy its 0 bytes to a null
// buffer, which UBSan reports (fuzz_images found it); refused before stb_image sees the file. An
// empty IDAT after a real one is harmless and decodes.
TEST(DecodeImageErrors, PngWhoseFirstIdatChunkIsEmpty) {
    const std::string samples(2 * 2 * 4, '\x7f');
    std::string filtered;
    for (int y = 0; y < 2; ++y) filtered += '\0' + samples.substr(y * 8, 8);
    const std::string head = test::kPngSignature + test::png_ihdr(2, 2, 8, 6);
    const std::string data = test::png_chunk("IDAT", test::zlib_stored(filtered)), empty = test::png_chunk("IDAT", "");
    expect_refused(head + empty + data + test::png_chunk("IEND", ""), {"corrupt PNG", "first IDAT chunk is empty"});
    Result<Image> later = decode_image(head + data + empty + test::png_chunk("IEND", ""), "later.png");
    ASSERT_TRUE(later) << later.error();
    EXPECT_EQ(later->rgba, std::vector<std::uint8_t>(samples.begin(), samples.end()));
}

TEST(DecodeImageErrors, TruncatedPng) {
    const std::string png = test::png_of(test::random_image(32, 32, 1));
    expect_refused(png.substr(0, png.size() / 2), {"truncated PNG"});
    expect_refused(png.substr(0, 8), {"truncated PNG"});
    expect_refused(png.substr(0, 20), {"truncated PNG"});
}

TEST(DecodeImageErrors, TruncatedJpeg) {
    const std::string jpeg = test::jpeg_file(test::random_image(32, 32, 1));
    expect_refused(jpeg.substr(0, jpeg.size() / 2), {"truncated JPEG"});
    expect_refused(jpeg.substr(0, 3), {"truncated JPEG"});
    expect_refused(jpeg.substr(0, jpeg.size() - 2), {"truncated JPEG"});  // no end-of-image marker
}

TEST(DecodeImageErrors, UndecodablePng) {
    // Chunks in order with good CRCs, but the IDAT is not a zlib stream.
    const std::string png = test::kPngSignature + test::png_ihdr(4, 4, 8, 6) +
                            test::png_chunk("IDAT", std::string(30, '\x5a')) + test::png_chunk("IEND", "");
    expect_refused(png, {"cannot decode"});
}

TEST(DecodeImageErrors, PngWithABadHeader) {
    // Colour type 5 does not exist, and bit depth 7 is not allowed.
    const std::string idat = test::png_chunk("IDAT", test::zlib_stored(std::string(5, '\0')));
    expect_refused(test::kPngSignature + test::png_ihdr(1, 1, 8, 5) + idat + test::png_chunk("IEND", ""),
                   {"cannot decode"});
    expect_refused(test::kPngSignature + test::png_ihdr(1, 1, 7, 2) + idat + test::png_chunk("IEND", ""),
                   {"cannot decode"});
}

TEST(DecodeImageErrors, UndecodableJpeg) {
    // A JPEG's start and end markers around nonsense.
    expect_refused(std::string("\xff\xd8\xff\xe0", 4) + std::string(20, '\x11') + std::string("\xff\xda\x00\x02", 4) +
                       std::string(10, '\x22') + std::string("\xff\xd9", 2),
                   {"cannot decode"});
}

TEST(DecodeImageErrors, AbsurdDimensionsAreRefusedBeforeAllocating) {
    // 100000 x 100000 RGBA would be 40 GB. The header's CRC is right, so only the size is wrong.
    const auto started = std::chrono::steady_clock::now();
    expect_refused(test::png_claiming(100000, 100000),
                   {"100000x100000", "larger than the limit", std::to_string(kMaxImageSide)});
    // Just over the cap on one side only (a 1 GB allocation if it were trusted).
    expect_refused(test::png_claiming(16385, 16384), {"16385x16384", "limit"});
    expect_refused(test::png_claiming(1, 100000), {"1x100000", "limit"});
    // The largest a PNG can claim.
    expect_refused(test::png_claiming(0x7fffffff, 0x7fffffff), {"limit"});
    EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(1)) << "nothing was decoded";
}

// The address space this process uses now, from /proc/self/status (0 if unknown).
std::uint64_t address_space_bytes() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmSize:", 0) == 0) return std::stoull(line.substr(7)) * 1024;  // in kB
    return 0;
}

// In a process with only `spare` bytes of address space left, decodes two PNGs whose headers claim
// 40 GB (over the cap) and 1 GB (under it, with a dozen bytes of data). Exits 0 if both got their
// own messages; had the decoder allocated first, it would have failed with "outofmem" instead.
[[noreturn]] void decode_claims_with_little_memory(std::uint64_t in_use, std::uint64_t spare) {
    const rlimit limit{in_use + spare, in_use + spare};
    if (setrlimit(RLIMIT_AS, &limit) != 0) std::_Exit(3);
    void* probe = std::malloc(std::size_t(1) << 30);  // the limit must bite, or this proves nothing
    if (probe) std::_Exit(4);
    Result<Image> huge = decode_image(test::png_claiming(100000, 100000), "huge.png");
    Result<Image> large = decode_image(test::png_claiming(16000, 16000), "large.png");
    const bool named = !huge && huge.error().find("100000x100000") != std::string::npos && !large &&
                       large.error().find("16000x16000") != std::string::npos;
    if (!named)
        std::fprintf(stderr, "%s\n%s\n", huge ? "decoded" : huge.error().c_str(),
                     large ? "decoded" : large.error().c_str());
    std::_Exit(named ? 0 : 1);
}

TEST(DecodeImageErrors, AbsurdHeadersAreRefusedWithoutTheMemoryTheyClaim) {
    const std::uint64_t in_use = address_space_bytes();
    if (in_use == 0) GTEST_SKIP() << "no /proc/self/status";
    EXPECT_EXIT(decode_claims_with_little_memory(in_use, std::uint64_t(256) << 20), ::testing::ExitedWithCode(0), "");
}

TEST(DecodeImageErrors, AbsurdJpegDimensionsAreRefused) {
    // Patch the SOF0 height and width of a valid JPEG to 60000 x 60000.
    std::string jpeg = test::jpeg_file(test::random_image(8, 8, 1));
    const std::size_t sof = jpeg.find("\xff\xc0");
    ASSERT_NE(sof, std::string::npos);
    jpeg[sof + 5] = char(0xea), jpeg[sof + 6] = char(0x60);  // height
    jpeg[sof + 7] = char(0xea), jpeg[sof + 8] = char(0x60);  // width
    expect_refused(jpeg, {"60000x60000", "limit"});
}

TEST(DecodeImageErrors, ZeroSizedPng) {
    expect_refused(test::png_claiming(0, 16), {});
}

TEST(LoadImage, MissingFileNamesTheFile) {
    test::TempDir dir;
    Result<Image> image = load_image(dir.file("normalmap.png"));
    ASSERT_FALSE(image);
    EXPECT_CONTAINS(image.error(), dir.file("normalmap.png"));
    EXPECT_CONTAINS(image.error(), "cannot open");
    EXPECT_CONTAINS(image.error(), "No such file");
}

TEST(LoadImage, FolderInsteadOfFile) {
    test::TempDir dir;
    Result<Image> image = load_image(dir.path());
    ASSERT_FALSE(image);
    EXPECT_CONTAINS(image.error(), dir.path());
}

TEST(LoadImage, BadFileNamesTheFile) {
    test::TempDir dir;
    test::write_file(dir.file("empty.png"), "");
    Result<Image> image = load_image(dir.file("empty.png"));
    ASSERT_FALSE(image);
    EXPECT_CONTAINS(image.error(), dir.file("empty.png") + ": empty file");
}

TEST(ImageHelpers, FlipRowsAndSolidImage) {
    Image image = test::random_image(3, 5, 2);
    const Image original = image;
    flip_rows(image);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 3; ++x) EXPECT_EQ(pixel(image, x, y), pixel(original, x, 4 - y));
    flip_rows(image);
    EXPECT_EQ(image.rgba, original.rgba);

    const Image flat = solid_image(4, 2, 128, 128, 255);
    ASSERT_EQ(flat.rgba.size(), 32u);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) EXPECT_EQ(pixel(flat, x, y), (Rgba{128, 128, 255, 255}));
}

TEST(WritePng, UnwritablePathNamesTheFile) {
    test::TempDir dir;
    const std::string path = dir.file("no-such-folder/out.png");
    Status written = write_png(path, test::random_image(2, 2, 1));
    ASSERT_FALSE(written);
    EXPECT_CONTAINS(written.error(), path);
}

}  // namespace
}  // namespace envmap

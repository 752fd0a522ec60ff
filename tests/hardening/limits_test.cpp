// Texture limits: a face or normal map too large for the fixed caps, the device or the memory
// budget is refused from its header, with a message that gives the sizes, before any pixel memory
// is allocated. Where it matters, the call runs in a child process whose address space is capped
// at 128 MiB above what it already uses: had the decoder allocated the picture first (256 MiB and
// more here), the message would be stb_image's "out of memory", or the child would die.
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/cubemap.hpp"
#include "core/image.hpp"
#include "native/assets.hpp"
#include "support/process.hpp"
#include "support/test_support.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define ENVMAP_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ENVMAP_ASAN 1
#endif
#endif

namespace envmap {
namespace {

using test::TempDir;

std::string big_endian16(int value) { return {char(value >> 8), char(value & 0xff)}; }

// A JPEG that is all header: a frame of width x height, one gray component, a quantization table,
// a DC and an AC Huffman table of one 1-bit code each, and a scan with no data. stb_image decodes it
// as all-zero bits (every block flat gray), so read_image_info takes its size, and decoding it would
// really give width * height * 4 bytes.
std::string jpeg_claiming(int width, int height) {
    const std::string quantization = std::string("\xff\xdb\x00\x43\x00", 5) + std::string(64, '\x01');
    const std::string counts = std::string(1, '\x01') + std::string(15, '\0');  // one code of 1 bit
    const std::string huffman = std::string("\xff\xc4\x00\x26", 4) + '\x00' + counts + '\x00' +  // DC: category 0
                                '\x10' + counts + '\x00';                                            // AC: EOB
    const std::string frame = std::string("\xff\xc0\x00\x0b\x08", 5) + big_endian16(height) + big_endian16(width) +
                              std::string("\x01\x01\x11\x00", 4);
    const std::string scan("\xff\xda\x00\x08\x01\x01\x00\x00\x3f\x00", 10);
    return std::string("\xff\xd8", 2) + quantization + huffman + frame + scan + std::string("\xff\xd9", 2);
}

std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t crc = 0xffffffffu;
    for (unsigned char byte : bytes) {
        crc ^= byte;
        for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

std::string big_endian32(std::uint32_t v) { return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; }

std::string png_chunk(const std::string& type, const std::string& data) {
    return big_endian32(std::uint32_t(data.size())) + type + data + big_endian32(crc32(type + data));
}

// A PNG whose header claims width x height RGBA but whose pixel data is `idat_bytes` bytes long.
std::string png_claiming(std::uint32_t width, std::uint32_t height, std::size_t idat_bytes) {
    const std::string ihdr = big_endian32(width) + big_endian32(height) + std::string("\x08\x06\x00\x00\x00", 5);
    return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) +
           png_chunk("IDAT", std::string("\x78\x01") + std::string(idat_bytes, '\0')) + png_chunk("IEND", "");
}

std::string png_bytes(const Image& image) {
    TempDir dir;
    const Status written = write_png(dir.file("image.png"), image);
    EXPECT_TRUE(written) << written.error();
    return test::read_file_or_die(dir.file("image.png"));
}

const std::array<std::string, kFaceCount> kNames = {"px.jpg", "nx.jpg", "py.jpg", "ny.jpg", "pz.jpg", "nz.jpg"};

std::array<std::string_view, kFaceCount> views(const std::array<std::string, kFaceCount>& bytes) {
    std::array<std::string_view, kFaceCount> out;
    for (int i = 0; i < kFaceCount; ++i) out[i] = bytes[i];
    return out;
}

std::array<std::string, kFaceCount> six(const std::string& face) {
    std::array<std::string, kFaceCount> out;
    out.fill(face);
    return out;
}

// Runs `call` in a child process with little address space to spare and returns the message it
// produced ("" for success). Sanitizer builds reserve terabytes of shadow memory, so there the
// call runs in-process, uncapped (the message is still checked).
std::string message_with_capped_memory(const std::function<std::string()>& call) {
#if defined(ENVMAP_ASAN)
    return call();
#else
    TempDir dir;
    test::Process::Options options;
    options.stdout_path = dir.file("message");
    options.stderr_path = dir.file("stderr");
    options.address_space_headroom = std::size_t(128) << 20;
    test::Process child(
        [&] {
            const std::string message = call();
            return write(1, message.data(), message.size()) == ssize_t(message.size()) ? 0 : 3;
        },
        options);
    const test::Completed run = child.finish(test::Seconds(60));
    EXPECT_EQ(run.status, 0) << "the child died (status " << run.status << ")\n" << run.err;
    return run.out;
#endif
}

std::string cube_message(const std::array<std::string, kFaceCount>& bytes, const TextureLimits& limits = {}) {
    Result<CubeMap> cube = decode_cube_map(views(bytes), kNames, false, limits);
    return cube ? std::string() : cube.error();
}

std::string normal_map_message(const std::string& bytes, const TextureLimits& limits = {}, std::uint64_t taken = 0) {
    Result<Image> image = decode_normal_map(bytes, "normalmap.jpg", limits, taken);
    return image ? std::string() : image.error();
}

TEST(CappedMemory, AnAllocationOfAFaceDoesFailInTheChild) {
#if defined(ENVMAP_ASAN)
    GTEST_SKIP() << "no address-space cap under AddressSanitizer";
#endif
    // What the other tests rely on: 256 MiB (one 8192² face) cannot be had in the capped child.
    EXPECT_EQ(message_with_capped_memory([] {
                  void* block = std::malloc(std::size_t(256) << 20);
                  std::free(block);
                  return std::string(block ? "allocated" : "refused");
              }),
              "refused");
}

TEST(HeaderOnlyImages, AreWhatTheTestsThinkTheyAre) {
    Result<ImageInfo> info = read_image_info(jpeg_claiming(8192, 4096), "claim.jpg");
    ASSERT_TRUE(info) << info.error();
    EXPECT_EQ(info->width, 8192);
    EXPECT_EQ(info->height, 4096);
    // ...and a small one really decodes (to mid gray), so a large one would really allocate.
    Result<Image> small = decode_image(jpeg_claiming(16, 8), "small.jpg");
    ASSERT_TRUE(small) << small.error();
    EXPECT_EQ(small->width, 16);
    ASSERT_EQ(small->rgba.size(), 16u * 8u * 4u);
    for (std::size_t i = 0; i < small->rgba.size(); ++i) EXPECT_EQ(small->rgba[i], i % 4 == 3 ? 255 : 128) << i;
}

TEST(JpegTables, AHuffmanTableOfMoreThan256CodesIsRefused) {
    // Found by fuzz_images: stb_image 2.27 writes such a table past the end of its arrays.
    std::string jpeg = jpeg_claiming(16, 16);
    const std::size_t dht = jpeg.find("\xff\xc4");
    // The DC table (counts at dht + 5 ... dht + 20 for code lengths 1 ... 16): 1 + 1 + 255 codes.
    jpeg[dht + 19] = char(1);
    jpeg[dht + 20] = char(255);
    jpeg.insert(dht + 21, std::string(256, '\0'));
    const int length = 0x26 + 256;
    jpeg[dht + 2] = char(length >> 8), jpeg[dht + 3] = char(length & 0xff);
    EXPECT_EQ(decode_image(jpeg, "huffman.jpg").error(),
              "huffman.jpg: cannot decode (corrupt JPEG: a Huffman table of 257 codes (at most 256))");
    // 256 codes are a full table, and fine.
    jpeg[dht + 20] = char(254);
    jpeg.erase(dht + 21, 1);
    jpeg[dht + 3] = char((length - 1) & 0xff);
    Result<ImageInfo> info = read_image_info(jpeg, "huffman.jpg");
    EXPECT_TRUE(info) << info.error();
}

TEST(JpegTables, AScanWithATableTheFileDoesNotDefineIsRefused) {
    // stb_image would decode it from memory it never cleared (different pictures from run to run).
    std::string no_huffman = jpeg_claiming(16, 16);
    no_huffman.erase(no_huffman.find("\xff\xc4"), 2 + 0x26);
    EXPECT_EQ(decode_image(no_huffman, "mjpeg.jpg").error(),
              "mjpeg.jpg: cannot decode (corrupt JPEG: a scan that uses a Huffman table the file does not define)");
    std::string no_quantization = jpeg_claiming(16, 16);
    no_quantization.erase(no_quantization.find("\xff\xdb"), 2 + 0x43);
    EXPECT_EQ(decode_image(no_quantization, "q.jpg").error(),
              "q.jpg: cannot decode (corrupt JPEG: a scan that uses a quantization table the file does not define)");
}

TEST(CubeMapLimits, FaceAboveTheFixedCapIsRefusedFromItsHeader) {
    const std::string message = message_with_capped_memory([] { return cube_message(six(jpeg_claiming(9000, 9000))); });
    EXPECT_EQ(message, "px.jpg: 9000x9000 is larger than the limit of 8192 pixels a side for a cube-map face");
}

TEST(CubeMapLimits, FaceAboveTheDeviceLimitGivesBothSizes) {
    TextureLimits limits;
    limits.device_max_cube_face = 4096;
    const std::string message =
        message_with_capped_memory([&] { return cube_message(six(jpeg_claiming(8192, 8192)), limits); });
    EXPECT_EQ(message, "px.jpg: 8192x8192 is larger than this device's limit of 4096 pixels a side for a cube-map face");
}

TEST(CubeMapLimits, TheSmallerOfCapAndDeviceHolds) {
    TextureLimits limits;
    limits.device_max_cube_face = 16384;  // a device that takes more than the cap: the cap holds
    EXPECT_EQ(cube_message(six(jpeg_claiming(9000, 9000)), limits),
              "px.jpg: 9000x9000 is larger than the limit of 8192 pixels a side for a cube-map face");
    limits.device_max_cube_face = 8;  // the device's limit holds, and a face within it passes the size check
    EXPECT_TRUE(check_cube_face_size("f.png", 8, 8, limits));
    EXPECT_EQ(check_cube_face_size("f.png", 9, 9, limits).error(),
              "f.png: 9x9 is larger than this device's limit of 8 pixels a side for a cube-map face");
}

TEST(CubeMapLimits, OnlyTheOversizedFaceIsNamed) {
    std::array<std::string, kFaceCount> bytes = six(jpeg_claiming(64, 64));
    bytes[4] = jpeg_claiming(8200, 8200);
    EXPECT_EQ(message_with_capped_memory([&] { return cube_message(bytes); }),
              "pz.jpg: 8200x8200 is larger than the limit of 8192 pixels a side for a cube-map face");
}

TEST(CubeMapLimits, SixFacesBeyondTheMemoryBudgetAreRefusedBeforeDecoding) {
    // 6 * 8192² * 4 bytes = 1.5 GiB: every face is within the cap, all together are not.
    const std::string message = message_with_capped_memory([] { return cube_message(six(jpeg_claiming(8192, 8192))); });
    EXPECT_EQ(message, "px.jpg: six faces of 8192x8192 need 1536 MiB of texture memory, more than the limit of 512 MiB");
    EXPECT_EQ(cube_map_bytes(8192), std::size_t(1536) << 20);
    EXPECT_LE(cube_map_bytes(4096), kMaxTextureBytes);  // a 4096² cube map fits
}

TEST(CubeMapLimits, ShapesAreCheckedFromTheHeaders) {
    std::array<std::string, kFaceCount> bytes = six(jpeg_claiming(64, 64));
    bytes[2] = jpeg_claiming(8192, 4096);
    EXPECT_EQ(message_with_capped_memory([&] { return cube_message(bytes); }),
              "py.jpg: 8192x4096, but cube map faces must be square");
    bytes[2] = jpeg_claiming(8192, 8192);
    EXPECT_EQ(message_with_capped_memory([&] { return cube_message(bytes); }),
              "py.jpg: 8192x8192, but px.jpg is 64x64; all six faces must be the same size");
}

TEST(CubeMapLimits, ABudgetOfTheCallersOwn) {
    TextureLimits limits;
    limits.max_bytes = std::size_t(1) << 20;  // 1 MiB: 6 * 128² * 4 = 384 KiB fits, 6 * 256² * 4 does not
    const CubeMap small = test::random_cube_map(128, 3);
    std::array<std::string, kFaceCount> bytes;
    for (int i = 0; i < kFaceCount; ++i) bytes[i] = png_bytes(small.faces[i]);
    Result<CubeMap> decoded = decode_cube_map(views(bytes), kNames, false, limits);
    ASSERT_TRUE(decoded) << decoded.error();
    for (int i = 0; i < kFaceCount; ++i) EXPECT_EQ(decoded->faces[i].rgba, small.faces[i].rgba) << "face " << i;
    EXPECT_EQ(cube_message(six(jpeg_claiming(256, 256)), limits),
              "px.jpg: six faces of 256x256 need 1.5 MiB of texture memory, more than the limit of 1 MiB");
}

TEST(CubeMapLimits, DecodedFacesAreFlippedWhenTheLayoutSaysSo) {
    const CubeMap cube = test::random_cube_map(8, 5);
    std::array<std::string, kFaceCount> bytes;
    for (int i = 0; i < kFaceCount; ++i) bytes[i] = png_bytes(cube.faces[i]);
    Result<CubeMap> flipped = decode_cube_map(views(bytes), kNames, true);
    ASSERT_TRUE(flipped) << flipped.error();
    Image expected = cube.faces[3];
    flip_rows(expected);
    EXPECT_EQ(flipped->faces[3].rgba, expected.rgba);
}

TEST(NormalMapLimits, AboveTheFixedCap) {
    EXPECT_EQ(message_with_capped_memory([] { return normal_map_message(jpeg_claiming(9000, 100)); }),
              "normalmap.jpg: 9000x100 is larger than the limit of 8192 pixels a side for a normal map");
}

TEST(NormalMapLimits, AboveTheDeviceLimitGivesBothSizes) {
    TextureLimits limits;
    limits.device_max_texture = 2048;
    EXPECT_EQ(message_with_capped_memory([&] { return normal_map_message(jpeg_claiming(4096, 4096), limits); }),
              "normalmap.jpg: 4096x4096 is larger than this device's limit of 2048 pixels a side for a normal map");
}

TEST(NormalMapLimits, BeyondWhatIsLeftOfTheBudget) {
    const std::uint64_t cube_map = kMaxTextureBytes - (std::uint64_t(3) << 20);  // 3 MiB left
    EXPECT_EQ(normal_map_message(jpeg_claiming(1024, 1024), {}, cube_map),
              "normalmap.jpg: 1024x1024 needs 4 MiB of texture memory, more than the 3 MiB left (all textures "
              "together may take 512 MiB)");
    EXPECT_EQ(normal_map_message(jpeg_claiming(512, 512), {}, cube_map), "");
    TextureLimits limits;
    limits.max_bytes = std::uint64_t(3) << 20;
    EXPECT_EQ(normal_map_message(jpeg_claiming(1024, 1024), limits),
              "normalmap.jpg: 1024x1024 needs 4 MiB of texture memory, more than the limit of 3 MiB");
}

TEST(PngLimits, CompressedDataTooShortForTheHeaderIsRefusedBeforeAllocating) {
    // stb_image would allocate 16000 * 16000 * 4 bytes (about 1 GiB) before noticing.
    const std::string message = message_with_capped_memory([] {
        Result<Image> image = decode_image(png_claiming(16000, 16000, 1), "claim.png");
        return image ? std::string() : image.error();
    });
    EXPECT_EQ(message, "claim.png: truncated or corrupt PNG (its compressed data is too short for 16000x16000 pixels)");
    // Deflate packs at most 1032 bytes into one: 16000x16000 RGBA needs at least 992 KB of data.
    EXPECT_TRUE(read_image_info(png_claiming(16000, 16000, 1000000), "claim.png"));
}

TEST(PngLimits, PngsThatAreSmallAndCompressWellStillDecode) {
    const Image flat = solid_image(2048, 2048, 128, 128, 255);  // compresses about 1000:1
    const std::string bytes = png_bytes(flat);
    Result<Image> decoded = decode_image(bytes, "flat.png");
    ASSERT_TRUE(decoded) << decoded.error() << " (" << bytes.size() << " bytes)";
    EXPECT_EQ(decoded->rgba, flat.rgba);
}

TEST(FileLimits, AFileTooLargeForTheBudgetIsNotRead) {
    TempDir dir;
    const CubeMap cube = test::random_cube_map(8, 1);
    test::write_cube_map(dir.path(), kCubeMapLayouts[0], cube);
    std::filesystem::resize_file(dir.file("negy.png"), std::uintmax_t(8) << 20);  // sparse: no disk used
    TextureLimits limits;
    limits.max_bytes = std::size_t(1) << 20;
    Result<CubeMap> loaded = load_cube_map(dir.path(), limits);
    ASSERT_FALSE(loaded);
    EXPECT_EQ(loaded.error(), dir.file("negy.png") + ": the file takes 8 MiB, too large for the texture memory limit "
                                                    "of 1 MiB");
    Result<Image> normal = load_normal_map(dir.file("negy.png"), limits);
    ASSERT_FALSE(normal);
    EXPECT_EQ(normal.error(), loaded.error());
}

TEST(SceneTextures, TheNormalMapGetsWhatTheCubeMapLeaves) {
    TempDir dir;
    test::write_cube_map(dir.path() + "/cube", kCubeMapLayouts[1], test::random_cube_map(256, 2));  // 1.5 MiB
    test::write_file(dir.file("normal.png"), png_bytes(solid_image(1024, 512, 128, 128, 255)));        // 2 MiB
    SceneOptions options;
    options.cubemap = dir.path() + "/cube";
    options.normalmap = dir.file("normal.png");
    TextureLimits limits;
    limits.max_bytes = std::size_t(4) << 20;
    Result<SceneTextures> fits = load_scene_textures(options, limits);
    ASSERT_TRUE(fits) << fits.error();
    EXPECT_EQ(fits->cube_map.size(), 256);
    EXPECT_EQ(fits->cube_map_face, dir.path() + "/cube/px.png");
    EXPECT_EQ(fits->normal_map_path, dir.file("normal.png"));
    limits.max_bytes = std::size_t(3) << 20;
    Result<SceneTextures> refused = load_scene_textures(options, limits);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error(), dir.file("normal.png") + ": 1024x512 needs 2 MiB of texture memory, more than the "
                                                        "1.5 MiB left (all textures together may take 3 MiB)");
}

// envmap-render as a user meets the limits: exit status 3 (bad input) and the message, at once.
struct RenderRun {
    int status;
    std::string output;
};

RenderRun run_render(std::vector<std::string> arguments) {
    TempDir dir;
    arguments.insert(arguments.begin(), ENVMAP_RENDER_EXE);
    arguments.insert(arguments.end(), {"--output", dir.file("out.png")});
    test::Process::Options options;
    options.stdout_path = options.stderr_path = dir.file("output");  // one stream, as a terminal shows it
    const test::Completed run = test::Process(arguments, options).finish(test::Seconds(60));
    return {run.status, run.out};
}

TEST(RenderLimits, GiantFacesAreRefusedWithExitStatus3) {
    TempDir dir;
    for (const char* stem : kCubeMapLayouts[0].stems) test::write_file(dir.file(std::string(stem) + ".jpg"), jpeg_claiming(12000, 12000));
    const RenderRun run = run_render({"--part", "3", "--size", "64x64", "--cubemap", dir.path()});
    EXPECT_EQ(run.status, 3) << run.output;
    EXPECT_EQ(run.output, "envmap-render: " + dir.file("posx.jpg") +
                              ": 12000x12000 is larger than the limit of 8192 pixels a side for a cube-map face\n");
}

TEST(RenderLimits, AGiantNormalMapClaimIsRefused) {
    TempDir dir;
    test::write_file(dir.file("normal.png"), png_claiming(16000, 16000, 100));
    const RenderRun run = run_render({"--part", "4", "--size", "64x64", "--normalmap", dir.file("normal.png")});
    EXPECT_EQ(run.status, 3) << run.output;
    EXPECT_NE(run.output.find("normal.png: truncated or corrupt PNG (its compressed data is too short for 16000x16000"),
              std::string::npos)
        << run.output;
}

}  // namespace
}  // namespace envmap

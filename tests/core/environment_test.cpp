// One-file environments: the kind from the aspect, the checks from the header, and the conversion
// into GL cube-map faces, each checked against an expectation built here from the header's
// conventions: crosses and strips assembled from six labelled faces come apart texel for texel, a
// panorama made from a function of the direction gives that function at every face texel (looked
// up with the GL spec's major-axis table, written out here as the spec states it).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/packing.hpp>
#include <gtest/gtest.h>

#include "core/environment.hpp"
#include "core/hdr.hpp"
#include "core/image_bytes.hpp"
#include "core/text_matchers.hpp"
#include "native/files.hpp"
#include "support/test_support.hpp"

namespace envmap {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Direction = std::array<double, 3>;
using Colour = std::array<double, 3>;

// --- Kinds and checks ----------------------------------------------------------------------------

EnvironmentKind kind_of(int width, int height) {
    Result<EnvironmentKind> kind = environment_kind({width, height}, "env.png");
    EXPECT_TRUE(kind) << kind.error();
    return kind ? *kind : EnvironmentKind::Panorama;
}

TEST(EnvironmentKind, ByExactAspect) {
    EXPECT_EQ(kind_of(2048, 1024), EnvironmentKind::Panorama);
    EXPECT_EQ(kind_of(2, 1), EnvironmentKind::Panorama);
    EXPECT_EQ(kind_of(4, 3), EnvironmentKind::HorizontalCross);
    EXPECT_EQ(kind_of(4096, 3072), EnvironmentKind::HorizontalCross);
    EXPECT_EQ(kind_of(3, 4), EnvironmentKind::VerticalCross);
    EXPECT_EQ(kind_of(768, 1024), EnvironmentKind::VerticalCross);
    EXPECT_EQ(kind_of(6, 1), EnvironmentKind::HorizontalStrip);
    EXPECT_EQ(kind_of(1536, 256), EnvironmentKind::HorizontalStrip);
    EXPECT_EQ(kind_of(1, 6), EnvironmentKind::VerticalStrip);
    EXPECT_EQ(kind_of(256, 1536), EnvironmentKind::VerticalStrip);
}

TEST(EnvironmentKind, Names) {
    EXPECT_STREQ(environment_kind_name(EnvironmentKind::Panorama), "equirectangular panorama");
    EXPECT_STREQ(environment_kind_name(EnvironmentKind::HorizontalCross), "horizontal cross");
    EXPECT_STREQ(environment_kind_name(EnvironmentKind::VerticalCross), "vertical cross");
    EXPECT_STREQ(environment_kind_name(EnvironmentKind::HorizontalStrip), "horizontal strip");
    EXPECT_STREQ(environment_kind_name(EnvironmentKind::VerticalStrip), "vertical strip");
}

TEST(EnvironmentKind, OtherShapesAreRefused) {
    Result<EnvironmentKind> kind = environment_kind({1000, 600}, "sky.png");
    ASSERT_FALSE(kind);
    EXPECT_EQ(kind.error(),
              "sky.png: 1000x600 is not the shape of an environment: a panorama is 2:1, a cross 4:3 or 3:4, a strip "
              "6:1 or 1:6");
    // Nearly the aspect is not the aspect; squares are folders' faces, not environments.
    for (const ImageInfo size : {ImageInfo{2049, 1024}, ImageInfo{2048, 1025}, ImageInfo{401, 300}, ImageInfo{300, 401},
                                 ImageInfo{601, 100}, ImageInfo{100, 599}, ImageInfo{512, 512}, ImageInfo{1, 1},
                                 ImageInfo{0, 0}, ImageInfo{-2, -1}, ImageInfo{16384, 8191}})
        EXPECT_FALSE(environment_kind(size, "x.png")) << size.width << "x" << size.height;
}

TEST(EnvironmentFaceSize, CellOrQuarterOfThePanorama) {
    EXPECT_EQ(environment_face_size(EnvironmentKind::Panorama, {4096, 2048}), 1024);
    EXPECT_EQ(environment_face_size(EnvironmentKind::Panorama, {2, 1}), 1);
    EXPECT_EQ(environment_face_size(EnvironmentKind::HorizontalCross, {400, 300}), 100);
    EXPECT_EQ(environment_face_size(EnvironmentKind::VerticalCross, {300, 400}), 100);
    EXPECT_EQ(environment_face_size(EnvironmentKind::HorizontalStrip, {600, 100}), 100);
    EXPECT_EQ(environment_face_size(EnvironmentKind::VerticalStrip, {100, 600}), 100);
    // A panorama's faces are made to fit the limits; a cell is what it is.
    TextureLimits limits;
    limits.max_cube_face = 256;
    EXPECT_EQ(environment_face_size(EnvironmentKind::Panorama, {4096, 2048}, limits), 256);
    limits.device_max_cube_face = 128;
    EXPECT_EQ(environment_face_size(EnvironmentKind::Panorama, {4096, 2048}, limits), 128);
    EXPECT_EQ(environment_face_size(EnvironmentKind::HorizontalCross, {4096, 3072}, limits), 1024);
}

TEST(CheckEnvironment, Refusals) {
    TextureLimits limits;
    limits.max_cube_face = 64;
    Result<EnvironmentKind> big_cell = check_environment({400, 300}, 4, "cross.png", limits);
    ASSERT_FALSE(big_cell);
    EXPECT_EQ(big_cell.error(), "cross.png: 100x100 is larger than the limit of 64 pixels a side for a cube-map face");
    limits.device_max_cube_face = 32;
    Result<EnvironmentKind> device = check_environment({600, 100}, 4, "strip.png", limits);
    ASSERT_FALSE(device);
    EXPECT_CONTAINS(device.error(), "strip.png: 100x100 is larger than this device's limit of 32 pixels a side");
    // A panorama is converted to faces that fit.
    EXPECT_TRUE(check_environment({4096, 2048}, 4, "pano.png", limits));

    Result<EnvironmentKind> huge = check_environment({32768, 16384}, 4, "pano.png");
    ASSERT_FALSE(huge);
    EXPECT_EQ(huge.error(), "pano.png: 32768x16384 is larger than the limit of 16384 pixels a side");
    EXPECT_FALSE(check_environment({1000, 600}, 4, "odd.png"));
}

TEST(CheckEnvironment, BudgetCountsTheSourceAndTheFacesAtTheirTexelSize) {
    // 256x128 and six 64² faces: 224 KiB in 8 bits, 448 KiB in halves.
    TextureLimits limits;
    limits.max_bytes = 300 << 10;
    EXPECT_TRUE(check_environment({256, 128}, 4, "pano.png", limits));
    Result<EnvironmentKind> hdr = check_environment({256, 128}, 8, "pano.hdr", limits);
    ASSERT_FALSE(hdr);
    EXPECT_EQ(hdr.error(),
              "pano.hdr: the equirectangular panorama of 256x128 and its six faces of 64x64 need 0.4 MiB of texture "
              "memory, more than the limit of 0.3 MiB");
    limits.max_bytes = 1 << 20;
    EXPECT_TRUE(check_environment({256, 128}, 8, "pano.hdr", limits));
}

// --- Crosses and strips --------------------------------------------------------------------------

// Where the header puts each face (GL order), in cells, and whether it is turned by 180 degrees.
struct Placement {
    int column, row;
    bool rotated = false;
};
std::array<Placement, kFaceCount> placements(EnvironmentKind kind) {
    // +X, -X, +Y, -Y, +Z, -Z
    switch (kind) {
        case EnvironmentKind::HorizontalCross:  // middle row -X +Z +X -Z, +Y above +Z, -Y below it
            return {{{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}}};
        case EnvironmentKind::VerticalCross:  // +Y; -X +Z +X; -Y; -Z rotated by 180 degrees
            return {{{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {1, 3, true}}};
        case EnvironmentKind::HorizontalStrip:
            return {{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}}};
        default:
            return {{{0, 0}, {0, 1}, {0, 2}, {0, 3}, {0, 4}, {0, 5}}};
    }
}

// Six faces of `side` laid out as `kind` (4 values a texel, bytes or halves); unused cells stay 0.
template <class T>
std::vector<T> assemble(const std::array<std::vector<T>, kFaceCount>& faces, int side, EnvironmentKind kind,
                        int& width, int& height) {
    const int columns = kind == EnvironmentKind::HorizontalCross ? 4 : kind == EnvironmentKind::VerticalCross ? 3
                        : kind == EnvironmentKind::HorizontalStrip ? 6 : 1;
    const int rows = kind == EnvironmentKind::HorizontalCross ? 3 : kind == EnvironmentKind::VerticalCross ? 4
                     : kind == EnvironmentKind::HorizontalStrip ? 1 : 6;
    width = columns * side, height = rows * side;
    std::vector<T> out(std::size_t(width) * height * 4, T(0));
    const std::array<Placement, kFaceCount> where = placements(kind);
    for (int f = 0; f < kFaceCount; ++f)
        for (int y = 0; y < side; ++y)
            for (int x = 0; x < side; ++x) {
                const int fx = where[f].rotated ? side - 1 - x : x, fy = where[f].rotated ? side - 1 - y : y;
                const std::size_t to = (std::size_t(where[f].row * side + y) * width + where[f].column * side + x) * 4;
                for (int c = 0; c < 4; ++c) out[to + c] = faces[f][(std::size_t(fy) * side + fx) * 4 + c];
            }
    return out;
}

const EnvironmentKind kCellKinds[] = {EnvironmentKind::HorizontalCross, EnvironmentKind::VerticalCross,
                                      EnvironmentKind::HorizontalStrip, EnvironmentKind::VerticalStrip};

TEST(UnwrapEnvironment, CrossesAndStripsComeApartTexelForTexel) {
    const int side = 7;
    const CubeMap cube = test::random_cube_map(side, 42);
    std::array<std::vector<std::uint8_t>, kFaceCount> faces;
    for (int f = 0; f < kFaceCount; ++f) faces[f] = cube.faces[f].rgba;
    for (EnvironmentKind kind : kCellKinds) {
        SCOPED_TRACE(environment_kind_name(kind));
        Image image;
        image.rgba = assemble(faces, side, kind, image.width, image.height);
        ASSERT_EQ(kind_of(image.width, image.height), kind);
        Result<CubeMap> unwrapped = unwrap_environment(image, kind, "env.png");
        ASSERT_TRUE(unwrapped) << unwrapped.error();
        ASSERT_EQ(unwrapped->size(), side);
        for (int f = 0; f < kFaceCount; ++f) {
            EXPECT_FALSE(unwrapped->faces[f].hdr());
            EXPECT_EQ(unwrapped->faces[f].rgba, faces[f]) << "face " << face_label(Face(f));
        }
    }
}

TEST(UnwrapEnvironment, VerticalCrossMinusZIsTurnedByHalfATurn) {
    // 3x4 cells of 2x2: -Z's cell (bottom) holds 1 2 / 3 4; the face must read 4 3 / 2 1.
    Image image;
    image.width = 6, image.height = 8;
    image.rgba.assign(6 * 8 * 4, 0);
    const int values[2][2] = {{1, 2}, {3, 4}};
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) image.rgba[((6 + y) * 6 + 2 + x) * 4] = std::uint8_t(values[y][x]);
    Result<CubeMap> unwrapped = unwrap_environment(image, EnvironmentKind::VerticalCross, "v.png");
    ASSERT_TRUE(unwrapped) << unwrapped.error();
    const std::vector<std::uint8_t>& minus_z = unwrapped->faces[int(Face::NegativeZ)].rgba;
    EXPECT_EQ(minus_z[0], 4);
    EXPECT_EQ(minus_z[4], 3);
    EXPECT_EQ(minus_z[8], 2);
    EXPECT_EQ(minus_z[12], 1);
}

TEST(UnwrapEnvironment, HdrCrossesAndStripsKeepTheirHalves) {
    const int side = 5;
    std::mt19937 random(9);
    std::uniform_int_distribution<int> finite(0, 0x7bff);
    std::array<std::vector<std::uint16_t>, kFaceCount> faces;
    for (auto& face : faces) {
        face.resize(side * side * 4);
        for (auto& value : face) value = std::uint16_t(finite(random));
    }
    for (EnvironmentKind kind : kCellKinds) {
        SCOPED_TRACE(environment_kind_name(kind));
        Image image;
        image.half = assemble(faces, side, kind, image.width, image.height);
        Result<CubeMap> unwrapped = unwrap_environment(image, kind, "env.hdr");
        ASSERT_TRUE(unwrapped) << unwrapped.error();
        for (int f = 0; f < kFaceCount; ++f) {
            EXPECT_TRUE(unwrapped->faces[f].hdr());
            EXPECT_TRUE(unwrapped->faces[f].rgba.empty());
            EXPECT_EQ(unwrapped->faces[f].half, faces[f]) << "face " << face_label(Face(f));
        }
    }
}

TEST(UnwrapEnvironment, Refusals) {
    Image image = test::random_image(8, 6, 1);
    Result<CubeMap> wrong_kind = unwrap_environment(image, EnvironmentKind::Panorama, "cross.png");
    ASSERT_FALSE(wrong_kind);
    EXPECT_EQ(wrong_kind.error(), "cross.png: 8x6 is the shape of a horizontal cross, not of the equirectangular panorama asked for");
    image.rgba.resize(10);
    EXPECT_FALSE(unwrap_environment(image, EnvironmentKind::HorizontalCross, "cross.png"));
    TextureLimits limits;
    limits.max_cube_face = 1;
    Result<CubeMap> big = unwrap_environment(test::random_image(8, 6, 1), EnvironmentKind::HorizontalCross, "c.png", limits);
    ASSERT_FALSE(big);
    EXPECT_CONTAINS(big.error(), "c.png: 2x2 is larger than the limit of 1 pixels a side for a cube-map face");
}

// --- Panoramas -----------------------------------------------------------------------------------

// The GL spec's major-axis table (OpenGL 4.6, table 8.19), forwards: the face a direction picks and
// its (s, t) in 0..1; t = 0 is a face image's top row.
void gl_face(const Direction& d, int& face, double& s, double& t) {
    const double ax = std::abs(d[0]), ay = std::abs(d[1]), az = std::abs(d[2]);
    double sc, tc, ma;
    if (ax >= ay && ax >= az) {
        face = d[0] > 0 ? 0 : 1, ma = ax, tc = -d[1], sc = d[0] > 0 ? -d[2] : d[2];
    } else if (ay >= az) {
        face = d[1] > 0 ? 2 : 3, ma = ay, sc = d[0], tc = d[1] > 0 ? d[2] : -d[2];
    } else {
        face = d[2] > 0 ? 4 : 5, ma = az, tc = -d[1], sc = d[2] > 0 ? d[0] : -d[0];
    }
    s = (sc / ma + 1) / 2, t = (tc / ma + 1) / 2;
}

// A panorama from a function of the direction, three.js's way: the pixel centre (u, v), v = 1 at the
// top row, looks along longitude (u - 0.5) 2 pi from +X towards +Z and latitude (v - 0.5) pi.
Direction panorama_direction(double u, double v) {
    const double longitude = (u - 0.5) * 2 * kPi, latitude = (v - 0.5) * kPi;
    return {std::cos(latitude) * std::cos(longitude), std::sin(latitude), std::cos(latitude) * std::sin(longitude)};
}

Image panorama_of(int width, int height, const std::function<Colour(const Direction&)>& f, bool hdr) {
    Image image;
    image.width = width, image.height = height;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const Colour c = f(panorama_direction((x + 0.5) / width, 1.0 - (y + 0.5) / height));
            for (int i = 0; i < 3; ++i) {
                if (hdr) image.half.push_back(glm::packHalf1x16(float(c[i])));
                else image.rgba.push_back(std::uint8_t(std::lround(std::clamp(c[i], 0.0, 1.0) * 255)));
            }
            if (hdr) image.half.push_back(0x3c00);
            else image.rgba.push_back(255);
        }
    return image;
}

// A face's value c at (s, t), bilinearly between texel centres, or false near an edge.
bool face_value(const Image& face, double s, double t, int c, double& out) {
    const double x = s * face.width - 0.5, y = t * face.height - 0.5;
    if (x < 0 || y < 0 || x > face.width - 1 || y > face.height - 1) return false;
    const int x0 = std::min(int(x), face.width - 2), y0 = std::min(int(y), face.height - 2);
    const double ax = x - x0, ay = y - y0;
    auto at = [&](int i, int j) {
        const std::size_t k = (std::size_t(j) * face.width + i) * 4 + c;
        return face.hdr() ? double(glm::unpackHalf1x16(face.half[k])) : face.rgba[k] / 255.0;
    };
    out = (at(x0, y0) * (1 - ax) + at(x0 + 1, y0) * ax) * (1 - ay) + (at(x0, y0 + 1) * (1 - ax) + at(x0 + 1, y0 + 1) * ax) * ay;
    return true;
}

// The cube map must give f in every direction (a few thousand random ones): within `absolute` plus
// `relative` times the value. Returns the largest error seen.
double check_against(const CubeMap& cube, const std::function<Colour(const Direction&)>& f, double absolute,
                     double relative) {
    std::mt19937 random(17);
    std::normal_distribution<double> normal;
    double worst = 0;
    int checked = 0;
    for (int n = 0; n < 4000; ++n) {
        Direction d = {normal(random), normal(random), normal(random)};
        const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        for (double& v : d) v /= length;
        int face;
        double s, t;
        gl_face(d, face, s, t);
        const Colour expected = f(d);
        for (int c = 0; c < 3; ++c) {
            double got;
            if (!face_value(cube.faces[face], s, t, c, got)) continue;
            ++checked;
            const double error = std::abs(got - expected[c]);
            worst = std::max(worst, error);
            if (error > absolute + relative * std::abs(expected[c])) {
                ADD_FAILURE() << "face " << face_label(Face(face)) << " (s, t) = (" << s << ", " << t << ") channel " << c
                              << ": " << got << ", expected " << expected[c];
                return worst;
            }
        }
    }
    EXPECT_GT(checked, 10000);
    return worst;
}

// Every axis in its own channel, signed: a mirrored, swapped or turned face shows.
Colour linear(const Direction& d) { return {0.5 + 0.45 * d[0], 0.5 + 0.45 * d[1], 0.5 + 0.45 * d[2]}; }
// Far above 1 towards +X, +Y and +Z, far below towards the opposite sides.
Colour radiance(const Direction& d) { return {std::exp2(4 * d[0]), std::exp2(3 * d[1]), std::exp2(-5 * d[2])}; }

TEST(UnwrapEnvironment, PanoramaGivesTheFunctionAtEveryFaceTexel) {
    const Image panorama = panorama_of(512, 256, linear, false);
    Result<CubeMap> cube = unwrap_environment(panorama, EnvironmentKind::Panorama, "pano.png");
    ASSERT_TRUE(cube) << cube.error();
    ASSERT_EQ(cube->size(), 128);
    for (const Image& face : cube->faces) {
        EXPECT_FALSE(face.hdr());
        for (std::size_t i = 3; i < face.rgba.size(); i += 4) ASSERT_EQ(face.rgba[i], 255);
    }
    // 8-bit rounding twice (the panorama, the face) and the clamped rows at the poles: two levels.
    const double worst = check_against(*cube, linear, 2.0 / 255, 0);
    std::printf("8-bit panorama 512x256 -> 128x128 faces: largest error %.2f levels\n", worst * 255);
}

TEST(UnwrapEnvironment, HdrPanoramaGivesTheRadianceAtEveryFaceTexel) {
    const Image panorama = panorama_of(512, 256, radiance, true);
    Result<CubeMap> cube = unwrap_environment(panorama, EnvironmentKind::Panorama, "pano.hdr");
    ASSERT_TRUE(cube) << cube.error();
    for (const Image& face : cube->faces) {
        ASSERT_TRUE(face.hdr());
        for (std::size_t i = 3; i < face.half.size(); i += 4) ASSERT_EQ(face.half[i], 0x3c00);
    }
    // Halves keep 11 bits; bilinear filtering of the exponentials and the clamped poles add ~0.5%.
    const double worst = check_against(*cube, radiance, 1e-3, 0.01);
    std::printf("HDR panorama 512x256 -> 128x128 faces: largest error %.4f\n", worst);
}

TEST(UnwrapEnvironment, PanoramaThroughTheRadianceFileFormat) {
    // The whole way as a file takes it: encode_hdr, decode_image, unwrap.
    const int width = 256, height = 128;
    std::vector<float> rgb;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const Colour c = linear(panorama_direction((x + 0.5) / width, 1.0 - (y + 0.5) / height));
            rgb.insert(rgb.end(), {float(c[0]), float(c[1]), float(c[2])});
        }
    Result<Image> image = decode_image(encode_hdr(width, height, rgb, true), "pano.hdr");
    ASSERT_TRUE(image) << image.error();
    Result<CubeMap> cube = unwrap_environment(*image, EnvironmentKind::Panorama, "pano.hdr");
    ASSERT_TRUE(cube) << cube.error();
    check_against(*cube, linear, 0.01, 0.0);  // RGBE: 8 bits of the largest channel
}

TEST(UnwrapEnvironment, PanoramaFacesFollowTheLimits) {
    TextureLimits limits;
    limits.max_cube_face = 16;
    Result<CubeMap> cube = unwrap_environment(panorama_of(256, 128, linear, false), EnvironmentKind::Panorama, "p.png", limits);
    ASSERT_TRUE(cube) << cube.error();
    EXPECT_EQ(cube->size(), 16);
    check_against(*cube, linear, 4.0 / 255, 0);  // the panorama is minified 4 times: coarser
}

// The conversion of a 4K panorama, timed (a log line; nothing is asserted about the speed).
TEST(UnwrapEnvironment, ConversionTimeOf4096x2048) {
    for (bool hdr : {false, true}) {
        Image panorama;
        panorama.width = 4096, panorama.height = 2048;
        // Any texels will do; a multiplicative hash is quicker to make than random numbers.
        const std::size_t count = std::size_t(4096) * 2048 * 4;
        if (hdr) {
            panorama.half.resize(count);
            for (std::size_t i = 0; i < count; ++i) panorama.half[i] = std::uint16_t((i * 2654435761u >> 16) % 0x7bff);
        } else {
            panorama.rgba.resize(count);
            for (std::size_t i = 0; i < count; ++i) panorama.rgba[i] = std::uint8_t(i * 2654435761u >> 24);
        }
        const auto started = std::chrono::steady_clock::now();
        Result<CubeMap> cube = unwrap_environment(panorama, EnvironmentKind::Panorama, "big");
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
        ASSERT_TRUE(cube) << cube.error();
        EXPECT_EQ(cube->size(), 1024);
        std::printf("conversion of a %s 4096x2048 panorama into six 1024x1024 faces: %.0f ms\n", hdr ? "HDR" : "8-bit", ms);
        RecordProperty(hdr ? "hdr_conversion_ms" : "conversion_ms", int(ms));
    }
}

// --- Loading one file ----------------------------------------------------------------------------

TEST(LoadEnvironment, FilesOfEveryKind) {
    test::TempDir dir;
    const CubeMap cube = test::random_cube_map(4, 5);
    std::array<std::vector<std::uint8_t>, kFaceCount> faces;
    for (int f = 0; f < kFaceCount; ++f) faces[f] = cube.faces[f].rgba;
    for (EnvironmentKind kind : kCellKinds) {
        SCOPED_TRACE(environment_kind_name(kind));
        Image image;
        image.rgba = assemble(faces, 4, kind, image.width, image.height);
        const std::string path = dir.file("env" + std::to_string(int(kind)) + ".png");
        test::write_file(path, test::png_of(image));
        Result<CubeMapFiles> files = find_cube_map_files(path);
        ASSERT_TRUE(files) << files.error();
        EXPECT_EQ(files->layout, nullptr);
        EXPECT_EQ(files->paths[0], path);
        Result<CubeMap> loaded = load_cube_map(path);
        ASSERT_TRUE(loaded) << loaded.error();
        for (int f = 0; f < kFaceCount; ++f) EXPECT_EQ(loaded->faces[f].rgba, faces[f]);
    }
    // An .hdr panorama comes back in halves.
    std::vector<float> rgb(64 * 32 * 3, 0.5f);
    test::write_file(dir.file("pano.hdr"), encode_hdr(64, 32, rgb, true));
    Result<CubeMap> hdr = load_cube_map(dir.file("pano.hdr"));
    ASSERT_TRUE(hdr) << hdr.error();
    EXPECT_EQ(hdr->size(), 16);
    EXPECT_TRUE(hdr->faces[0].hdr());
    Result<Image> image = load_image(dir.file("pano.hdr"));
    ASSERT_TRUE(image) << image.error();
    EXPECT_TRUE(image->hdr());
}

TEST(LoadEnvironment, RefusalsNameTheFile) {
    test::TempDir dir;
    test::write_file(dir.file("wide.png"), test::png_of(test::random_image(10, 3, 1)));
    Result<CubeMap> wide = load_cube_map(dir.file("wide.png"));
    ASSERT_FALSE(wide);
    EXPECT_EQ(wide.error(), dir.file("wide.png") + ": 10x3 is not the shape of an environment: a panorama is 2:1, a "
                                                   "cross 4:3 or 3:4, a strip 6:1 or 1:6");
    // Checked before decoding: a panorama too large for the budget is refused from its header.
    TextureLimits limits;
    limits.max_bytes = 1000;
    test::write_file(dir.file("pano.png"), test::png_of(test::random_image(64, 32, 3)));
    Result<CubeMap> big = load_cube_map(dir.file("pano.png"), limits);
    ASSERT_FALSE(big);
    EXPECT_EQ(big.error(), dir.file("pano.png") + ": the equirectangular panorama of 64x32 and its six faces of 16x16 "
                                                  "need 0 MiB of texture memory, more than the limit of 0 MiB");
    // A truncated .hdr names its scanline.
    const std::string file = encode_hdr(64, 32, std::vector<float>(64 * 32 * 3, 2.0f), true);
    test::write_file(dir.file("cut.hdr"), file.substr(0, file.size() * 9 / 10));
    Result<CubeMap> cut = load_cube_map(dir.file("cut.hdr"));
    ASSERT_FALSE(cut);
    EXPECT_CONTAINS(cut.error(), dir.file("cut.hdr") + ": cut short in scanline ");
}

TEST(LoadEnvironment, HdrFacesInAFolder) {
    test::TempDir dir;
    const char* stems[] = {"posx", "negx", "posy", "negy", "posz", "negz"};
    for (int f = 0; f < kFaceCount; ++f)
        test::write_file(dir.file(std::string(stems[f]) + ".hdr"),
                         encode_hdr(4, 4, std::vector<float>(4 * 4 * 3, 0.25f * (f + 1)), f % 2 == 0));
    Result<CubeMap> cube = load_cube_map(dir.path());
    ASSERT_TRUE(cube) << cube.error();
    for (int f = 0; f < kFaceCount; ++f) {
        ASSERT_TRUE(cube->faces[f].hdr());
        EXPECT_NEAR(glm::unpackHalf1x16(cube->faces[f].half[0]), 0.25f * (f + 1), 0.01f);
    }
    // One 8-bit face among HDR ones is refused by name.
    test::write_file(dir.file("negy.png"), test::png_of(test::random_image(4, 4, 2)));
    std::filesystem::remove(dir.file("negy.hdr"));
    Result<CubeMap> mixed = load_cube_map(dir.path());
    ASSERT_FALSE(mixed);
    EXPECT_EQ(mixed.error(), dir.file("negy.png") + ": an 8-bit image, but " + dir.file("posx.hdr") +
                                 " is HDR; all six faces must be HDR or all 8-bit");
}

}  // namespace
}  // namespace envmap

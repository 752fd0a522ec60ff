// One-file environments rendered: a panorama (PNG, JPEG, Radiance .hdr), both crosses and both
// strips, each made here from one smooth, asymmetric function of the direction and loaded the way
// the programs load --cubemap FILE (load_cube_map), then drawn on OSMesa (parts 1, 2, 3 and 5) and
//   (a) compared with the independent CPU reference (reference.hpp) of the cube map whose texel
//       centres hold that function exactly, nothing converted: at least 38 dB on the background and
//       35 dB on the sphere;
//   (b) compared with the render of the same environment as six face files in a posx/negx folder:
//       the same picture, so the same orientation (38 dB; crosses and strips give it exactly).
// HDR inputs hold radiance within [0.25, 0.85] and are drawn with the clamp tone map, so that the
// screen shows srgb_encode(L) and nothing is compressed.
//
// Also the time the conversion takes at load for a 4096x2048 panorama, as a log line.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/cubemap.hpp"
#include "core/environment.hpp"
#include "core/frame.hpp"
#include "core/hdr.hpp"
#include "core/image.hpp"
#include "core/image_bytes.hpp"
#include "gl/renderer.hpp"
#include "native/assets.hpp"
#include "native/files.hpp"
#include "render/gl_fixture.hpp"
#include "render/reference.hpp"
#include "support/test_support.hpp"

namespace envmap {
namespace {

using test::gl;
using test::keep;
using test::psnr;

// ---------------------------------------------------------------------------------------------
// The environment: a function of the direction, and the files made from it.

constexpr double kPi = 3.14159265358979323846;
constexpr int kFace = 64;  // the faces' side: the panorama is 256x128, a cell 64x64

// Smooth, every axis in its own channel with its sign, plus waves: a mirrored, turned or swapped
// face, or a panorama read from the wrong longitude, changes the picture by tens of levels.
glm::dvec3 shape(const glm::dvec3& d) {
    return {0.75 * d.x + 0.25 * std::sin(3 * d.z), 0.75 * d.y + 0.25 * std::cos(3 * d.x),
            0.75 * d.z + 0.25 * std::sin(3 * d.y + 1)};
}
// 8-bit sources hold 0.5 + 0.4 shape (0.1 to 0.9); HDR ones radiance 0.55 + 0.3 shape.
glm::dvec3 value(const glm::dvec3& d, bool hdr) { return hdr ? 0.55 + 0.3 * shape(d) : 0.5 + 0.4 * shape(d); }

// The direction through the centre of face texel (i, j): the GL spec's major-axis table backwards.
glm::dvec3 face_texel_direction(int face, int i, int j, int size) {
    const double sc = 2.0 * (i + 0.5) / size - 1.0, tc = 2.0 * (j + 0.5) / size - 1.0;
    const glm::dvec3 directions[kFaceCount] = {{1, -tc, -sc}, {-1, -tc, sc}, {sc, 1, tc},
                                               {sc, -1, -tc}, {sc, -tc, 1},  {-sc, -tc, -1}};
    return glm::normalize(directions[face]);
}

// The pixel centre (u, v) of a three.js panorama (v = 1 the top row) looks along this direction.
glm::dvec3 panorama_direction(double u, double v) {
    const double longitude = (u - 0.5) * 2 * kPi, latitude = (v - 0.5) * kPi;
    return {std::cos(latitude) * std::cos(longitude), std::sin(latitude), std::cos(latitude) * std::sin(longitude)};
}

std::uint8_t level(double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255)); }

// The cube map of the function itself: what the reference draws.
CubeMap truth_cube_map(bool hdr) {
    CubeMap cube;
    for (int f = 0; f < kFaceCount; ++f) {
        Image& face = cube.faces[f];
        face.width = face.height = kFace;
        for (int j = 0; j < kFace; ++j)
            for (int i = 0; i < kFace; ++i) {
                const glm::dvec3 c = value(face_texel_direction(f, i, j, kFace), hdr);
                for (int k = 0; k < 3; ++k) {
                    if (hdr) face.half.push_back(reference::double_to_half(c[k]));
                    else face.rgba.push_back(level(c[k]));
                }
                if (hdr) face.half.push_back(reference::double_to_half(1.0));
                else face.rgba.push_back(255);
            }
    }
    return cube;
}

// Linear floats of an image's RGB (HDR) for encode_hdr.
std::vector<float> rgb_floats(const Image& image) {
    std::vector<float> rgb;
    for (std::size_t i = 0; i < image.half.size(); ++i)
        if (i % 4 != 3) rgb.push_back(float(reference::half_to_double(image.half[i])));
    return rgb;
}

enum class Source { PanoramaPng, PanoramaJpeg, PanoramaHdr, HorizontalCross, VerticalCross, HorizontalStrip, VerticalStrip };
const char* source_name(Source source) {
    static const char* const names[] = {"panorama_png", "panorama_jpeg", "panorama_hdr", "horizontal_cross",
                                        "vertical_cross", "horizontal_strip", "vertical_strip"};
    return names[int(source)];
}
bool is_hdr(Source source) { return source == Source::PanoramaHdr; }

// The cells of the header's layouts (environment.hpp), in GL face order, and the -Z of the vertical
// cross turned by 180 degrees; assemble lays a cube map's 8-bit faces (of any side) out in them.
struct Cell {
    int column, row;
    bool rotated = false;
};
Image assemble(const CubeMap& cube, Source source) {
    const int side = cube.size();
    std::array<Cell, kFaceCount> cells;
    int columns = 1, rows = 6;
    switch (source) {
        case Source::HorizontalCross:
            cells = {{{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}}}, columns = 4, rows = 3;
            break;
        case Source::VerticalCross:
            cells = {{{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {1, 3, true}}}, columns = 3, rows = 4;
            break;
        case Source::HorizontalStrip:
            cells = {{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}}}, columns = 6, rows = 1;
            break;
        default:
            cells = {{{0, 0}, {0, 1}, {0, 2}, {0, 3}, {0, 4}, {0, 5}}};
            break;
    }
    Image image = solid_image(columns * side, rows * side, 0, 0, 0);
    for (int f = 0; f < kFaceCount; ++f)
        for (int y = 0; y < side; ++y)
            for (int x = 0; x < side; ++x) {
                const int fx = cells[f].rotated ? side - 1 - x : x, fy = cells[f].rotated ? side - 1 - y : y;
                const std::size_t to = (std::size_t(cells[f].row * side + y) * image.width + cells[f].column * side + x) * 4;
                std::copy_n(&cube.faces[f].rgba[(std::size_t(fy) * side + fx) * 4], 4, &image.rgba[to]);
            }
    return image;
}

// The panorama of the function, sampled at its pixel centres: 8-bit, or radiance for encode_hdr.
Image panorama_image(int width, int height) {
    Image image = solid_image(width, height, 0, 0, 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::dvec3 c = value(panorama_direction((x + 0.5) / width, 1.0 - (y + 0.5) / height), false);
            for (int k = 0; k < 3; ++k) image.rgba[(std::size_t(y) * width + x) * 4 + k] = level(c[k]);
        }
    return image;
}
std::vector<float> panorama_radiance(int width, int height) {
    std::vector<float> rgb;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::dvec3 c = value(panorama_direction((x + 0.5) / width, 1.0 - (y + 0.5) / height), true);
            rgb.insert(rgb.end(), {float(c.x), float(c.y), float(c.z)});
        }
    return rgb;
}

// The file of `source`, written into `dir`; its path.
std::string write_source(const test::TempDir& dir, Source source) {
    const CubeMap truth = truth_cube_map(false);
    std::string path;
    switch (source) {
        case Source::PanoramaPng:
            path = dir.file("panorama.png");
            test::write_file(path, test::png_of(panorama_image(4 * kFace, 2 * kFace)));
            break;
        case Source::PanoramaJpeg:
            path = dir.file("panorama.jpg");
            test::write_file(path, test::jpeg_file(panorama_image(4 * kFace, 2 * kFace), 98));
            break;
        case Source::PanoramaHdr:
            path = dir.file("panorama.hdr");
            test::write_file(path, encode_hdr(4 * kFace, 2 * kFace, panorama_radiance(4 * kFace, 2 * kFace), true));
            break;
        default:
            path = dir.file(std::string(source_name(source)) + ".png");
            test::write_file(path, test::png_of(assemble(truth, source)));
            break;
    }
    return path;
}

// The same environment as six files of a posx/negx folder (PNG, or .hdr for HDR).
Result<CubeMap> six_face_version(const test::TempDir& dir, bool hdr) {
    const CubeMap truth = truth_cube_map(hdr);
    const std::string folder = dir.file(hdr ? "six-hdr" : "six");
    std::filesystem::create_directory(folder);
    for (int f = 0; f < kFaceCount; ++f) {
        const std::string stem = folder + "/" + kCubeMapLayouts[0].stems[f];
        if (hdr) test::write_file(stem + ".hdr", encode_hdr(kFace, kFace, rgb_floats(truth.faces[f]), f % 2 == 0));
        else test::write_file(stem + ".png", test::png_of(truth.faces[f]));
    }
    return load_cube_map(folder);
}

// ---------------------------------------------------------------------------------------------
// Views and masks.

struct View {
    const char* name;
    glm::vec3 eye, up;
    float fovy;
};
const View kViews[] = {
    {"front_oblique", {1.2f, 0.8f, 2.5f}, {0.0f, 1.0f, 0.0f}, 45.0f},
    {"below_behind", {-2.1f, -1.3f, -1.6f}, {0.25f, 1.0f, -0.15f}, 55.0f},
};
const Part kParts[] = {Part::Sphere, Part::Background, Part::Mirror, Part::Glass};

Frame make_frame(Part part, const View& view, bool hdr) {
    Frame frame;
    frame.part = part;
    frame.camera.eye = view.eye;
    frame.camera.target = glm::vec3(0.0f);
    frame.camera.up = view.up;
    frame.camera.fovy_degrees = view.fovy;
    frame.width = frame.height = 256;
    frame.subdivisions = 6;
    if (hdr) frame.tonemap = Tonemap::Clamp;  // radiance within [0, 1]: srgb_encode(L), nothing compressed
    return frame;
}

// Which pixel centres' rays hit the unit sphere (computed from the camera here, not by the reference).
std::vector<std::uint8_t> sphere_pixels(const Frame& frame) {
    const glm::dvec3 eye(frame.camera.eye), forward = glm::normalize(glm::dvec3(frame.camera.target) - eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(frame.camera.up)));
    const glm::dvec3 up = glm::cross(right, forward);
    const double half = std::tan(frame.camera.fovy_degrees * kPi / 360.0), aspect = double(frame.width) / frame.height;
    std::vector<std::uint8_t> hit(std::size_t(frame.width) * frame.height, 0);
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const double px = (2.0 * (x + 0.5) / frame.width - 1.0) * half * aspect;
            const double py = (1.0 - 2.0 * (y + 0.5) / frame.height) * half;
            const glm::dvec3 d = glm::normalize(forward + px * right + py * up);
            const double b = glm::dot(eye, d), c = glm::dot(eye, eye) - 1.0;
            hit[std::size_t(y) * frame.width + x] = b * b - c > 0 && b < 0;
        }
    return hit;
}

// The references, one per (HDR or not, part, view): the same for every source.
const reference::Picture& reference_of(bool hdr, Part part, int view) {
    static std::map<std::tuple<bool, int, int>, reference::Picture> pictures;
    const auto key = std::make_tuple(hdr, int(part), view);
    auto found = pictures.find(key);
    if (found == pictures.end()) {
        static const CubeMap truths[2] = {truth_cube_map(false), truth_cube_map(true)};
        const Image flat = solid_image(8, 8, 128, 128, 255);
        found = pictures.emplace(key, reference::render(make_frame(part, kViews[view], hdr), truths[hdr], flat)).first;
    }
    return found->second;
}

// ---------------------------------------------------------------------------------------------
// The tests.

constexpr double kMinBackgroundPsnr = 38.0, kMinSpherePsnr = 35.0, kMinSameAsSixFaces = 38.0;

class OneFileEnvironment : public ::testing::TestWithParam<Source> {};

TEST_P(OneFileEnvironment, MatchesTheReferenceAndTheSixFaceVersion) {
    REQUIRE_GL();
    const Source source = GetParam();
    const bool hdr = is_hdr(source);
    test::TempDir dir;
    const std::string path = write_source(dir, source);
    Result<CubeMap> loaded = load_cube_map(path);
    ASSERT_TRUE(loaded) << loaded.error();
    ASSERT_EQ(loaded->size(), kFace);
    ASSERT_EQ(loaded->faces[0].hdr(), hdr);
    Result<CubeMap> six = six_face_version(dir, hdr);
    ASSERT_TRUE(six) << six.error();

    const Image flat = solid_image(8, 8, 128, 128, 255);
    gl->renderer()->set_normal_map(flat);
    for (int v = 0; v < int(std::size(kViews)); ++v) {
        for (const Part part : kParts) {
            const Frame frame = make_frame(part, kViews[v], hdr);
            gl->renderer()->set_cube_map(*loaded);
            const Image actual = gl->draw(frame);
            gl->renderer()->set_cube_map(*six);
            const Image six_faces = gl->draw(frame);

            const reference::Picture& expected = reference_of(hdr, part, v);
            const std::vector<std::uint8_t> sphere = sphere_pixels(frame);
            std::vector<std::uint8_t> on_sphere(expected.mask.size()), off_sphere(expected.mask.size());
            for (std::size_t p = 0; p < expected.mask.size(); ++p)
                on_sphere[p] = expected.mask[p] && sphere[p], off_sphere[p] = expected.mask[p] && !sphere[p];
            const double sphere_db = psnr(actual, expected.image, on_sphere);
            const double background_db = psnr(actual, expected.image, off_sphere);
            const double same_db = psnr(actual, six_faces, expected.mask);
            const std::string name = std::string(source_name(source)) + "-part" + std::to_string(int(part)) + "-" +
                                     kViews[v].name;
            std::printf("[ psnr     ] %-40s sphere %6.2f dB, background %6.2f dB, six faces %6.2f dB\n", name.c_str(),
                        sphere_db, background_db, same_db);
            EXPECT_GE(sphere_db, kMinSpherePsnr) << name << ": render kept at " << keep(name + "-actual", actual)
                                                 << ", reference at " << keep(name + "-expected", expected.image);
            EXPECT_GE(background_db, kMinBackgroundPsnr) << name << ": render kept at " << keep(name + "-actual", actual)
                                                         << ", reference at " << keep(name + "-expected", expected.image);
            EXPECT_GE(same_db, kMinSameAsSixFaces) << name << ": render kept at " << keep(name + "-actual", actual)
                                                   << ", six-face render at " << keep(name + "-six", six_faces);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(EveryKind, OneFileEnvironment,
                         ::testing::Values(Source::PanoramaPng, Source::PanoramaJpeg, Source::PanoramaHdr,
                                           Source::HorizontalCross, Source::VerticalCross, Source::HorizontalStrip,
                                           Source::VerticalStrip),
                         [](const ::testing::TestParamInfo<Source>& info) { return source_name(info.param); });

// Crosses and strips are copied, not resampled: the loaded faces are the six files' texels.
TEST(OneFileEnvironmentFaces, CrossesAndStripsAreTheSixFacesExactly) {
    test::TempDir dir;
    Result<CubeMap> six = six_face_version(dir, false);
    ASSERT_TRUE(six) << six.error();
    for (Source source : {Source::HorizontalCross, Source::VerticalCross, Source::HorizontalStrip, Source::VerticalStrip}) {
        Result<CubeMap> loaded = load_cube_map(write_source(dir, source));
        ASSERT_TRUE(loaded) << loaded.error();
        for (int f = 0; f < kFaceCount; ++f)
            EXPECT_EQ(loaded->faces[f].rgba, six->faces[f].rgba) << source_name(source) << " face " << face_label(Face(f));
    }
}

// The cube map's bilinear value in direction d (GL major-axis table, clamped inside the face).
glm::dvec3 cube_lookup(const CubeMap& cube, const glm::dvec3& d) {
    const glm::dvec3 a = glm::abs(d);
    int face;
    double sc, tc, ma;
    if (a.x >= a.y && a.x >= a.z) face = d.x > 0 ? 0 : 1, ma = a.x, sc = d.x > 0 ? -d.z : d.z, tc = -d.y;
    else if (a.y >= a.z) face = d.y > 0 ? 2 : 3, ma = a.y, sc = d.x, tc = d.y > 0 ? d.z : -d.z;
    else face = d.z > 0 ? 4 : 5, ma = a.z, sc = d.z > 0 ? d.x : -d.x, tc = -d.y;
    const int side = cube.size();
    const double s = std::clamp((sc / ma + 1.0) / 2.0 * side - 0.5, 0.0, side - 1.0);
    const double t = std::clamp((tc / ma + 1.0) / 2.0 * side - 0.5, 0.0, side - 1.0);
    const int s0 = std::min(int(s), side - 2), t0 = std::min(int(t), side - 2);
    const double fs = s - s0, ft = t - t0;
    glm::dvec3 sum(0.0);
    for (int k = 0; k < 4; ++k) {
        const int ds = k & 1, dt = k >> 1;
        const double w = (ds ? fs : 1 - fs) * (dt ? ft : 1 - ft);
        const std::uint8_t* texel = &cube.faces[face].rgba[(std::size_t(t0 + dt) * side + s0 + ds) * 4];
        sum += w * glm::dvec3(texel[0], texel[1], texel[2]);
    }
    return sum;
}

// The labelled debug cube map (textures/debug: each face's name written on it) laid out as every
// kind of one file: crosses and strips draw exactly the pictures of the six files, and a panorama
// sampled from them (bilinear, through the GL major-axis table, at twice the faces' density) draws
// the same labels in the same places: the orientation of every kind, seen on labelled faces.
TEST(OneFileEnvironmentDebug, EveryKindOfTheLabelledFacesDrawsAsTheLabelledFolder) {
    REQUIRE_GL();
    Result<CubeMap> labelled = load_cube_map(debug_cubemap_dir());
    ASSERT_TRUE(labelled) << labelled.error();
    test::TempDir dir;
    const int side = labelled->size();
    Image panorama = solid_image(8 * side, 4 * side, 0, 0, 0);
    for (int y = 0; y < panorama.height; ++y)
        for (int x = 0; x < panorama.width; ++x) {
            const glm::dvec3 c = cube_lookup(*labelled, panorama_direction((x + 0.5) / panorama.width,
                                                                          1.0 - (y + 0.5) / panorama.height));
            for (int k = 0; k < 3; ++k) panorama.rgba[(std::size_t(y) * panorama.width + x) * 4 + k] = std::uint8_t(std::lround(c[k]));
        }
    std::vector<std::pair<Source, Image>> files{{Source::PanoramaPng, panorama}};
    for (Source source : {Source::HorizontalCross, Source::VerticalCross, Source::HorizontalStrip, Source::VerticalStrip})
        files.emplace_back(source, assemble(*labelled, source));
    for (const auto& [source, image] : files) {
        const std::string path = dir.file(std::string("debug-") + source_name(source) + ".png");
        test::write_file(path, test::png_of(image));
        Result<CubeMap> loaded = load_cube_map(path);
        ASSERT_TRUE(loaded) << loaded.error();
        for (Part part : {Part::Background, Part::Mirror}) {
            const Frame frame = make_frame(part, kViews[0], false);
            gl->renderer()->set_cube_map(*labelled);
            const Image six = gl->draw(frame);
            gl->renderer()->set_cube_map(*loaded);
            const Image one = gl->draw(frame);
            const std::string name = std::string("debug-") + source_name(source) + "-part" + std::to_string(int(part));
            if (source == Source::PanoramaPng) {  // resampled twice: the labels' edges soften, nothing moves
                std::printf("[ psnr     ] %s against the labelled folder: %.1f dB\n", name.c_str(), psnr(one, six));
                EXPECT_GE(psnr(one, six), 30.0) << name << ": kept at " << keep(name, one) << " and " << keep(name + "-six", six);
            } else {
                EXPECT_EQ(one.rgba, six.rgba) << name << ": kept at " << keep(name, one) << " and " << keep(name + "-six", six);
            }
        }
    }
}

// What loading a 4K panorama costs: the conversion alone, timed, as a log line.
TEST(OneFileEnvironmentTiming, PanoramaOf4096x2048IntoSix1024Faces) {
    const Image panorama = panorama_image(4096, 2048);
    const auto started = std::chrono::steady_clock::now();
    Result<CubeMap> cube = unwrap_environment(panorama, EnvironmentKind::Panorama, "panorama.png");
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    ASSERT_TRUE(cube) << cube.error();
    EXPECT_EQ(cube->size(), 1024);
    std::printf("[ timing   ] 4096x2048 panorama -> six 1024x1024 faces: %.0f ms\n", ms);
    RecordProperty("conversion_ms", int(ms));
}

}  // namespace
}  // namespace envmap

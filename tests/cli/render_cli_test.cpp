// envmap-render as a user runs it: the real binary, its exit status, its one line on stderr, and
// the PNG it writes (or does not write).
#include <algorithm>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/exit.hpp"
#include "core/hdr.hpp"
#include "native/files.hpp"
#include "core/image_bytes.hpp"
#include "core/text_matchers.hpp"
#include "support/process.hpp"
#include "support/test_support.hpp"

namespace envmap {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

using test::describe;
using test::run_render;

// A folder with a random cube map in the posx..negz layout, and a random normal map beside it.
struct Scene {
    TempDir dir;
    std::string cubemap = dir.file("sky");
    std::string normalmap = dir.file("bumps.png");
    std::string output = dir.file("out.png");

    explicit Scene(int face_size = 8) {
        test::write_cube_map(cubemap, kCubeMapLayouts[0], test::random_cube_map(face_size, 11));
        test::write_file(normalmap, test::png_of(test::random_image(16, 8, 12)));
    }
    std::string face(const char* stem) const { return cubemap + "/" + stem + ".png"; }
    // The options for a quick picture of this scene; `more` go after them.
    std::vector<std::string> args(std::vector<std::string> more) const {
        std::vector<std::string> all{"--cubemap", cubemap, "--normalmap", normalmap, "--size", "32x32",
                                     "--subdivisions", "3", "--output", output};
        all.insert(all.end(), more.begin(), more.end());
        return all;
    }
};

Image load_output(const std::string& path) {
    Result<Image> image = load_image(path);
    EXPECT_TRUE(image) << image.error();
    return image ? image.value() : Image{};
}

std::array<int, 4> pixel(const Image& image, int x, int y) {
    const std::size_t at = (std::size_t(y) * image.width + x) * 4;
    return {image.rgba[at], image.rgba[at + 1], image.rgba[at + 2], image.rgba[at + 3]};
}

// --- Success ---

TEST(RenderCli, DefaultTexturesPart3Writes512x512) {
    ASSERT_TRUE(fs::is_directory(ENVMAP_SOURCE_DIR "/textures/sky")) << "the default textures are part of the repo";
    TempDir dir;
    const std::string output = dir.file("mirror.png");
    const test::Completed run = run_render({"--part", "3", "--output", output});
    ASSERT_EQ(run.status, 0) << describe(run);
    const Image image = load_output(output);
    ASSERT_EQ(image.width, 512);
    ASSERT_EQ(image.height, 512);
    EXPECT_NE(pixel(image, 256, 256), pixel(image, 0, 0)) << "the sphere is drawn over the background";
    EXPECT_EQ(pixel(image, 0, 0)[3], 255);
}

TEST(RenderCli, OwnCubeMapPart3Writes512x512) {
    const Scene scene;
    const test::Completed run = run_render({"--part", "3", "--cubemap", scene.cubemap, "--output", scene.output});
    ASSERT_EQ(run.status, 0) << describe(run);
    const Image image = load_output(scene.output);
    ASSERT_EQ(image.width, 512);
    ASSERT_EQ(image.height, 512);
    EXPECT_NE(pixel(image, 256, 256), pixel(image, 0, 0));
}

TEST(RenderCli, SizeAndJoinedNegativeEye) {
    const Scene scene;
    const test::Completed run = run_render(scene.args({"--part", "2", "--size", "64x32", "--eye=-1.2,0.8,2.5"}));
    ASSERT_EQ(run.status, 0) << describe(run);
    const Image image = load_output(scene.output);
    EXPECT_EQ(image.width, 64);
    EXPECT_EQ(image.height, 32);
}

TEST(RenderCli, SeparateNegativeEyeGivesTheSamePictureAsJoined) {
    const Scene scene;
    ASSERT_EQ(run_render(scene.args({"--part", "3", "--eye", "-1.2,0.8,2.5"})).status, 0);
    const Image separate = load_output(scene.output);
    ASSERT_EQ(run_render(scene.args({"--part", "3", "--eye=-1.2,0.8,2.5"})).status, 0);
    EXPECT_EQ(load_output(scene.output).rgba, separate.rgba);
    ASSERT_EQ(run_render(scene.args({"--part", "3"})).status, 0);
    EXPECT_NE(load_output(scene.output).rgba, separate.rgba) << "--eye moved the camera";
}

// A cube-map folder with a room.txt beside its faces (as textures/room has): its --room and --probe
// are used unless given; `--room off` turns it off; a room.txt with anything else is refused.
TEST(RenderCli, AFoldersRoomFileSetsRoomAndProbeUnlessGiven) {
    const Scene scene;
    const std::vector<std::string> room{"--room=-3,-2,-4,4,3,3.5", "--probe=0.3,0.25,-0.1"};
    ASSERT_EQ(run_render(scene.args({"--part", "3", room[0], room[1]})).status, 0);
    const Image given = load_output(scene.output);
    ASSERT_EQ(run_render(scene.args({"--part", "3"})).status, 0);
    const Image none = load_output(scene.output);
    EXPECT_NE(none.rgba, given.rgba) << "box projection changes the picture";

    test::write_file(scene.cubemap + "/room.txt", room[0] + " " + room[1] + "\n");
    ASSERT_EQ(run_render(scene.args({"--part", "3"})).status, 0);
    EXPECT_EQ(load_output(scene.output).rgba, given.rgba) << "the folder's room, as if given";
    ASSERT_EQ(run_render(scene.args({"--part", "3", "--room", "off"})).status, 0);
    EXPECT_EQ(load_output(scene.output).rgba, none.rgba) << "--room off, given, wins";
    ASSERT_EQ(run_render(scene.args({"--part", "3", "--probe", "0,0,0"})).status, 0);
    EXPECT_NE(load_output(scene.output).rgba, given.rgba) << "the probe given, the folder's room";

    test::write_file(scene.cubemap + "/room.txt", "--room=-3,-2,-4,4,3,3.5 --eye=0,0,2\n");
    test::Completed run = run_render(scene.args({"--part", "3"}));
    EXPECT_EQ(run.status, 3);
    EXPECT_CONTAINS(run.err, "room.txt: only --room=X0,Y0,Z0,X1,Y1,Z1 and --probe=X,Y,Z may be given here, not \"--eye=0,0,2\"");
    test::write_file(scene.cubemap + "/room.txt", "x --room=-3,-2,-4,4,3,3.5\n");  // a word shorter than "--"
    run = run_render(scene.args({"--part", "3"}));
    EXPECT_EQ(run.status, 3);
    EXPECT_CONTAINS(run.err, "room.txt: only --room=X0,Y0,Z0,X1,Y1,Z1 and --probe=X,Y,Z may be given here, not \"x\"");
    test::write_file(scene.cubemap + "/room.txt", "--room=-1,-1,-1,1,1,1\n");
    run = run_render(scene.args({"--part", "3"}));
    EXPECT_EQ(run.status, 2);
    EXPECT_CONTAINS(run.err, "--eye and --room: the eye must be inside the room");
}

TEST(RenderCli, EveryPartRenders) {
    const Scene scene;
    // Part 1 has no background quad: the corner is the clear colour (0.09, 0.10, 0.12).
    std::vector<Image> images;
    for (const char* part : {"1", "2", "3", "4", "5"}) {
        const test::Completed run = run_render(scene.args({"--part", part}));
        ASSERT_EQ(run.status, 0) << "part " << part << ": " << describe(run);
        EXPECT_EQ(run.err, "") << "part " << part;
        images.push_back(load_output(scene.output));
        ASSERT_EQ(images.back().width, 32);
    }
    const std::array<int, 4> clear{23, 26, 31, 255};
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(pixel(images[0], 0, 0)[c], clear[c], 1) << "channel " << c;
    EXPECT_NE(pixel(images[1], 0, 0), pixel(images[0], 0, 0)) << "part 2 draws the background";
    EXPECT_EQ(pixel(images[1], 0, 0), pixel(images[2], 0, 0)) << "parts 2 and 3 share the background";
    EXPECT_NE(images[1].rgba, images[2].rgba) << "part 3's sphere is a mirror";
    EXPECT_NE(images[2].rgba, images[3].rgba) << "part 4's random normal map bends the reflection";
    EXPECT_EQ(pixel(images[1], 0, 0), pixel(images[4], 0, 0)) << "part 5 has part 2's background";
    EXPECT_NE(images[2].rgba, images[4].rgba) << "part 5's glass is no mirror";
}

TEST(RenderCli, GlassAndSurfaceOptionsChangeThePicture) {
    const Scene scene(16);
    auto render = [&](std::vector<std::string> more) {
        const test::Completed run = run_render(scene.args(more));
        EXPECT_EQ(run.status, 0) << describe(run);
        EXPECT_EQ(run.err, "");
        return load_output(scene.output).rgba;
    };
    const auto glass = render({"--part", "5"});
    EXPECT_EQ(render({"--part", "5", "--ior", "1.5", "--dispersion", "0", "--fresnel", "on"}), glass) << "the defaults";
    for (const std::vector<std::string>& changed :
         {std::vector<std::string>{"--ior", "2.2"}, {"--dispersion", "0.1"}, {"--fresnel", "off"}, {"--roughness", "0.5"}}) {
        std::vector<std::string> args{"--part", "5"};
        args.insert(args.end(), changed.begin(), changed.end());
        EXPECT_NE(render(args), glass) << changed[0] << " " << changed[1] << " changes part 5";
    }
    const auto mirror = render({"--part", "3"});
    EXPECT_EQ(render({"--part", "3", "--roughness", "0", "--mipmaps", "off"}), mirror) << "the defaults";
    EXPECT_NE(render({"--part", "3", "--roughness", "0.4"}), mirror) << "a rough mirror";
    EXPECT_EQ(render({"--part", "3", "--ior", "2", "--fresnel", "off"}), mirror) << "the glass options are part 5's";
    const test::Completed run = run_render(scene.args({"--part", "3", "--mipmaps", "on", "--size", "8x8"}));
    EXPECT_EQ(run.status, 0) << describe(run);
}

TEST(RenderCli, EglBackendMakesTheSamePictureAsOsmesa) {
    const Scene scene;
    const std::vector<std::string> picture{"--part", "4", "--size", "48x40", "--eye=0.5,1,2.5"};
    std::vector<std::string> egl = scene.args(picture), osmesa = scene.args(picture);
    egl.insert(egl.end(), {"--backend", "egl"});
    osmesa.insert(osmesa.end(), {"--backend", "osmesa"});
    const test::Completed egl_run = run_render(egl);
    ASSERT_EQ(egl_run.status, 0) << describe(egl_run);
    const Image egl_image = load_output(scene.output);
    const test::Completed osmesa_run = run_render(osmesa);
    ASSERT_EQ(osmesa_run.status, 0) << describe(osmesa_run);
    const Image osmesa_image = load_output(scene.output);
    ASSERT_EQ(egl_image.width, 48);
    ASSERT_EQ(egl_image.height, 40);
    EXPECT_GE(test::psnr(egl_image, osmesa_image), 40.0);
}

TEST(RenderCli, HelpGoesToStdout) {
    const test::Completed run = run_render({"--help"});
    EXPECT_EQ(run.status, 0) << describe(run);
    EXPECT_EQ(run.err, "");
    EXPECT_CONTAINS(run.out, "--part");
    EXPECT_CONTAINS(run.out, "--backend");
    EXPECT_CONTAINS(run.out, "--output");
    for (const char* option : {"--ior", "--dispersion", "--fresnel on|off", "--roughness", "--mipmaps on|off", "5 glass"})
        EXPECT_CONTAINS(run.out, option);
}

// --- Exposure, tone map, debug views ---

TEST(RenderCli, HelpNamesExposureToneMapAndView) {
    const test::Completed run = run_render({"--help"});
    EXPECT_EQ(run.status, 0) << describe(run);
    for (const char* option : {"--exposure EV", "--tonemap", "aces, reinhard or clamp", "--view", "direction", "face"})
        EXPECT_CONTAINS(run.out, option);
}

TEST(RenderCli, UvViewOnlyInPartFour) {
    const Scene scene;
    for (const char* part : {"1", "2", "3", "5"}) {
        const test::Completed run = run_render(scene.args({"--part", part, "--view", "uv", "--size", "16x16"}));
        EXPECT_EQ(run.status, kExitBadOption) << "part " << part << ": " << describe(run);
        EXPECT_EQ(run.err, "envmap-render: --view: uv shows the normal map's coordinates, which only part 4 has\n");
        EXPECT_FALSE(fs::exists(scene.output)) << "part " << part;
    }
    const test::Completed run = run_render(scene.args({"--part", "4", "--view", "uv", "--size", "16x16"}));
    EXPECT_EQ(run.status, 0) << describe(run);
    const Image image = load_output(scene.output);
    EXPECT_EQ(image.width, 16);
}

TEST(RenderCli, ExposureAndToneMapChangeAnEightBitPicture) {
    const Scene scene;
    const std::vector<std::string> base = scene.args({"--part", "2", "--size", "24x24"});
    ASSERT_EQ(run_render(base).status, 0);
    const Image stored = load_output(scene.output);
    std::vector<std::string> brighter = base;
    brighter.insert(brighter.end(), {"--exposure", "2", "--tonemap", "reinhard"});
    const test::Completed run = run_render(brighter);
    ASSERT_EQ(run.status, 0) << describe(run);
    EXPECT_LT(test::psnr(stored, load_output(scene.output)), 30.0) << "exposure 2 shows another picture";
}

// One file as the environment: a 6:1 strip of the scene's faces (GL order, side by side) draws
// exactly the picture of the folder it was laid out from.
std::string strip_of(const CubeMap& cube) {
    const int side = cube.size();
    Image strip{6 * side, side, std::vector<std::uint8_t>(std::size_t(6) * side * side * 4)};
    for (int face = 0; face < kFaceCount; ++face)
        for (int row = 0; row < side; ++row)
            std::copy_n(&cube.faces[face].rgba[std::size_t(row) * side * 4], side * 4,
                        &strip.rgba[(std::size_t(row) * 6 * side + face * side) * 4]);
    return test::png_of(strip);
}

TEST(RenderCli, OneFileCubeMapDrawsAsTheFolderItWasMadeFrom) {
    const Scene scene;
    const std::string strip = scene.dir.file("strip.png"), from_strip = scene.dir.file("from-strip.png");
    test::write_file(strip, strip_of(test::random_cube_map(8, 11)));
    for (const char* part : {"2", "3"}) {
        const test::Completed folder = run_render(scene.args({"--part", part}));
        ASSERT_EQ(folder.status, 0) << describe(folder);
        std::vector<std::string> args = scene.args({"--part", part, "--output", from_strip});
        args[1] = strip;  // --cubemap
        const test::Completed file = run_render(args);
        ASSERT_EQ(file.status, 0) << describe(file);
        EXPECT_EQ(load_output(from_strip).rgba, load_output(scene.output).rgba) << "part " << part;
    }
}

// --- Bad input: status 1..127, no file, one line on stderr that names the culprit ---

// Runs, and checks everything a failure must be. `needles` must all be on the line.
void expect_failure(const std::vector<std::string>& args, const std::string& output,
                    std::initializer_list<std::string> needles, const test::Environment& env = {}) {
    const test::Completed run = run_render(args, env);
    EXPECT_EQ(run.signal, 0) << "no crash: " << describe(run);
    EXPECT_GE(run.status, 1) << describe(run);
    EXPECT_LE(run.status, 127) << describe(run);
    EXPECT_FALSE(fs::exists(output)) << "no image is written on failure";
    ASSERT_FALSE(run.err.empty()) << describe(run);
    EXPECT_EQ(run.err.back(), '\n') << describe(run);
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "exactly one line on stderr:\n" << run.err;
    EXPECT_EQ(run.err.rfind("envmap-render: ", 0), 0u) << run.err;
    for (const std::string& needle : needles) EXPECT_CONTAINS(run.err, needle);
    EXPECT_EQ(run.out, "") << "nothing on stdout";
}

TEST(RenderCliErrors, MissingFolder) {
    const Scene scene;
    const std::string missing = scene.dir.file("no-such-sky");
    std::vector<std::string> args = scene.args({"--cubemap", missing});
    expect_failure(args, scene.output, {missing, "no such folder"});
}

TEST(RenderCliErrors, MissingFace) {
    const Scene scene;
    fs::remove(scene.face("negy"));
    expect_failure(scene.args({}), scene.output,
                   {scene.cubemap, "negy (-Y)", "missing", "posx negx posy negy posz negz", "px nx py ny pz nz",
                    "right left top bottom front back", "cm_left cm_right"});
}

TEST(RenderCliErrors, UndecodableFace) {
    const Scene scene;
    const std::string spoilt = test::kPngSignature + test::png_ihdr(8, 8, 8, 6) +
                               test::png_chunk("IDAT", std::string(40, 'Z')) + test::png_chunk("IEND", "");
    test::write_file(scene.face("posz"), spoilt);
    expect_failure(scene.args({}), scene.output, {scene.face("posz"), "cannot decode"});
}

TEST(RenderCliErrors, TruncatedPngFace) {
    const Scene scene;
    const std::string png = test::read_file_or_die(scene.face("posx"));
    test::write_file(scene.face("posx"), png.substr(0, png.size() / 2));
    expect_failure(scene.args({}), scene.output, {scene.face("posx"), "truncated PNG"});
}

TEST(RenderCliErrors, TruncatedJpegFace) {
    const Scene scene;
    fs::remove(scene.face("negx"));
    const std::string jpeg = test::jpeg_file(test::random_image(8, 8, 4));
    const std::string path = scene.cubemap + "/negx.jpg";
    test::write_file(path, jpeg.substr(0, jpeg.size() / 2));
    expect_failure(scene.args({}), scene.output, {path, "truncated JPEG"});
}

TEST(RenderCliErrors, NonSquareFace) {
    const Scene scene;
    test::write_file(scene.face("posy"), test::png_of(test::random_image(8, 4, 1)));
    expect_failure(scene.args({}), scene.output, {scene.face("posy"), "8x4", "square"});
}

TEST(RenderCliErrors, FacesOfDifferentSizes) {
    const Scene scene;
    test::write_file(scene.face("negz"), test::png_of(test::random_image(16, 16, 1)));
    expect_failure(scene.args({}), scene.output, {scene.face("negz"), "16x16", "8x8", "same size"});
}

TEST(RenderCliErrors, AbsurdHeader) {
    const Scene scene;
    test::write_file(scene.face("posx"), test::png_claiming(100000, 100000));
    expect_failure(scene.args({}), scene.output, {scene.face("posx"), "100000x100000", "limit"});
}

TEST(RenderCliErrors, NonImageAndEmptyFaces) {
    const Scene scene;
    test::write_file(scene.face("posx"), "<html>not found</html>\n");
    expect_failure(scene.args({}), scene.output, {scene.face("posx"), "not a PNG, JPEG or Radiance .hdr"});
    test::write_file(scene.face("posx"), "");
    expect_failure(scene.args({}), scene.output, {scene.face("posx"), "empty file"});
}

TEST(RenderCliErrors, MissingNormalMap) {
    const Scene scene;
    const std::string missing = scene.dir.file("no-such-bumps.png");
    expect_failure(scene.args({"--part", "4", "--normalmap", missing}), scene.output, {missing, "cannot open"});
}

TEST(RenderCliErrors, BadNormalMap) {
    const Scene scene;
    const std::string png = test::png_of(test::random_image(16, 16, 3));
    test::write_file(scene.normalmap, png.substr(0, png.size() / 2));
    expect_failure(scene.args({"--part", "4"}), scene.output, {scene.normalmap, "truncated PNG"});
}

TEST(RenderCliErrors, OneFileOfNoEnvironmentShapeOrCutShort) {
    const Scene scene;
    std::vector<std::string> args = scene.args({});
    args[1] = scene.dir.file("wide.png");  // --cubemap
    test::write_file(args[1], test::png_of(test::random_image(30, 20, 5)));
    expect_failure(args, scene.output, {args[1], "30x20", "not the shape of an environment"});
    args[1] = scene.dir.file("cut.hdr");
    const std::string hdr = encode_hdr(64, 32, std::vector<float>(64 * 32 * 3, 0.5f), true);
    test::write_file(args[1], hdr.substr(0, hdr.size() * 9 / 10));
    expect_failure(args, scene.output, {args[1], "cut short"});
}

TEST(RenderCliErrors, HdrNormalMap) {
    const Scene scene;
    test::write_file(scene.normalmap, encode_hdr(16, 8, std::vector<float>(16 * 8 * 3, 0.5f), false));
    expect_failure(scene.args({"--part", "4"}), scene.output, {scene.normalmap, "Radiance .hdr", "normal map must be a PNG or JPEG"});
}

TEST(RenderCliErrors, UnknownPart) {
    const Scene scene;
    expect_failure(scene.args({"--part", "7"}), scene.output, {"--part", "unknown part", "\"7\"", "6"});
    expect_failure(scene.args({"--part", "0"}), scene.output, {"--part", "unknown part", "\"0\""});
    expect_failure(scene.args({"--part", "three"}), scene.output, {"--part", "\"three\""});
}

TEST(RenderCliErrors, MalformedVector) {
    const Scene scene;
    expect_failure(scene.args({"--eye", "1,2"}), scene.output, {"--eye", "\"1,2\"", "x,y,z"});
    expect_failure(scene.args({"--target=1,2,3,4"}), scene.output, {"--target", "\"1,2,3,4\""});
    expect_failure(scene.args({"--up", "nan,1,0"}), scene.output, {"--up", "\"nan,1,0\""});
}

TEST(RenderCliErrors, OtherBadValues) {
    const Scene scene;
    expect_failure(scene.args({"--size", "0x32"}), scene.output, {"--size", "\"0x32\""});
    expect_failure(scene.args({"--size", "64"}), scene.output, {"--size", "WIDTHxHEIGHT"});
    expect_failure(scene.args({"--subdivisions", "9"}), scene.output, {"--subdivisions", "\"9\""});
    expect_failure(scene.args({"--fovy", "180"}), scene.output, {"--fovy", "180"});
    expect_failure(scene.args({"--near", "-1"}), scene.output, {"--near", "-1"});
    expect_failure(scene.args({"--near", "5", "--far", "2"}), scene.output, {"--near", "--far"});
    expect_failure(scene.args({"--eye", "0,0,0"}), scene.output, {"--eye", "--target"});
    expect_failure(scene.args({"--up", "0,0,1"}), scene.output, {"--up"});
    expect_failure(scene.args({"--up", "0,0,0"}), scene.output, {"--up", "zero"});
}

// The glass and surface options: a bad value names the option and what it takes, with status 2.
TEST(RenderCliErrors, GlassAndSurfaceOptionsNameTheirRange) {
    const Scene scene;
    const struct {
        std::vector<std::string> args;
        std::vector<std::string> needles;
    } cases[] = {
        {{"--ior", "0.5"}, {"--ior", "from 1 to 3", "\"0.5\""}},
        {{"--ior", "3.5"}, {"--ior", "from 1 to 3", "\"3.5\""}},
        {{"--ior", "glass"}, {"--ior", "from 1 to 3", "\"glass\""}},
        {{"--dispersion", "0.3"}, {"--dispersion", "from 0 to 0.2", "\"0.3\""}},
        {{"--dispersion=-0.01"}, {"--dispersion", "from 0 to 0.2", "\"-0.01\""}},
        {{"--roughness", "1.5"}, {"--roughness", "from 0 to 1", "\"1.5\""}},
        {{"--roughness", "nan"}, {"--roughness", "from 0 to 1", "\"nan\""}},
        {{"--fresnel", "maybe"}, {"--fresnel", "on or off", "\"maybe\""}},
        {{"--mipmaps", "2"}, {"--mipmaps", "on or off", "\"2\""}},
        // The pair: eta - S below 1 would reflect totally on entry; both options are named.
        {{"--part", "5", "--ior", "1.1", "--dispersion", "0.2"}, {"--ior and --dispersion", "at least 1", "1.1 - 0.2"}},
        {{"--ior", "1", "--dispersion", "0.01"}, {"--ior and --dispersion", "at least 1"}},
    };
    for (const auto& c : cases) {
        const test::Completed run = run_render(scene.args(c.args));
        EXPECT_EQ(run.status, 2) << c.args[0] << ": a bad option exits with 2; " << describe(run);
        const std::string line = run.err;
        for (const std::string& needle : c.needles) EXPECT_CONTAINS(line, needle) << c.args[0];
        EXPECT_EQ(line.find('\n'), line.size() - 1) << "one line:\n" << line;
        EXPECT_FALSE(fs::exists(scene.output));
    }
    // At the edge: eta - S exactly 1 is allowed.
    const test::Completed edge = run_render(scene.args({"--part", "5", "--ior", "1.05", "--dispersion", "0.05"}));
    EXPECT_EQ(edge.status, 0) << describe(edge);
}

// The moon's bad inputs (issue 24), each one line naming the options, exit 2, no image; a good moon
// draws a picture that differs from the one without.
TEST(RenderCliErrors, TheMoonsBadInputsNameTheirOptions) {
    const Scene scene;
    const struct {
        std::vector<std::string> args;
        std::vector<std::string> needles;
    } cases[] = {
        {{"--moon", "2,0,0,0"}, {"--moon", "four numbers x,y,z,r", "\"2,0,0,0\""}},
        {{"--moon", "2,0,0,-0.5"}, {"--moon", "radius, above 0"}},
        {{"--moon", "0,1.2,0,0.5"}, {"--moon and the mirror sphere overlap", "1 + R = 1.5", "not 1.2"}},
        {{"--moon", "0,0,3,0.5"}, {"--moon and --eye", "outside the moon"}},
        {{"--moon", "2,0,0,0.5", "--room=-4,-4,-4,4,4,4"}, {"--moon and --room"}},
        {{"--moon", "2,0,0,0.5", "--dynamic-size", "4096"}, {"--dynamic-size", "16 to 2048", "\"4096\""}},
        {{"--moon", "2,0,0,0.5", "--dynamic-faces-per-frame", "0"}, {"--dynamic-faces-per-frame", "1 to 6"}},
    };
    for (const auto& c : cases) {
        const test::Completed run = run_render(scene.args(c.args));
        EXPECT_EQ(run.status, 2) << c.args[1] << ": a bad option exits with 2; " << describe(run);
        for (const std::string& needle : c.needles) EXPECT_CONTAINS(run.err, needle) << c.args[1];
        EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "one line:\n" << run.err;
        EXPECT_FALSE(fs::exists(scene.output));
    }
    ASSERT_EQ(run_render(scene.args({"--part", "3", "--moon", "1.2,0.8,4.5,0.5"})).status, 0);
    const Image with_moon = load_output(scene.output);
    ASSERT_EQ(run_render(scene.args({"--part", "3"})).status, 0);
    EXPECT_NE(load_output(scene.output).rgba, with_moon.rgba) << "the moon behind the eye is in the mirror";
}

TEST(RenderCliErrors, UnknownOption) {
    const Scene scene;
    expect_failure(scene.args({"--colour", "red"}), scene.output, {"--colour", "unknown option"});
    // An unknown option followed by another option is still reported as itself.
    std::vector<std::string> args{"--verbose"};
    for (const std::string& arg : scene.args({})) args.push_back(arg);
    expect_failure(args, scene.output, {"--verbose", "unknown option"});
}

TEST(RenderCliErrors, MissingOutput) {
    const Scene scene;
    expect_failure({"--part", "3", "--cubemap", scene.cubemap, "--size", "32x32"}, scene.output,
                   {"--output", "required"});
    std::vector<std::string> args = scene.args({});
    args.push_back("--output");  // at the very end, with no value
    expect_failure(args, scene.output, {"--output"});
}

TEST(RenderCliErrors, MissingValue) {
    const Scene scene;
    std::vector<std::string> args = scene.args({});
    args.push_back("--eye");
    expect_failure(args, scene.output, {"--eye", "missing value"});
}

TEST(RenderCliErrors, StrayArgument) {
    const Scene scene;
    expect_failure(scene.args({"mirror.png"}), scene.output, {"\"mirror.png\"", "unexpected argument"});
}

TEST(RenderCliErrors, BogusBackend) {
    const Scene scene;
    expect_failure(scene.args({"--backend", "vulkan"}), scene.output, {"--backend", "\"vulkan\"", "osmesa", "egl"});
}

TEST(RenderCliErrors, EglThatCannotStartSaysSoAndSuggestsOsmesa) {
    // glvnd (Debian's and Ubuntu's libEGL) then finds no vendor library, so no EGL display can be
    // made. Another libEGL may ignore the variable and render: that proves nothing either way.
    const Scene scene;
    const test::Environment env{{"__EGL_VENDOR_LIBRARY_FILENAMES", scene.dir.file("no-such-vendor.json")}};
    const std::vector<std::string> args = scene.args({"--backend", "egl"});
    if (run_render(args, env).status == 0) {
        fs::remove(scene.output);
        GTEST_SKIP() << "this libEGL is not glvnd: it ignores __EGL_VENDOR_LIBRARY_FILENAMES";
    }
    expect_failure(args, scene.output, {"--backend egl", "EGL", "try --backend osmesa"}, env);
}

TEST(RenderCliErrors, UnwritableOutput) {
    const Scene scene;
    const std::string output = scene.dir.file("no-such-folder/out.png");
    std::vector<std::string> args = scene.args({"--output", output});
    expect_failure(args, output, {output});
}

TEST(RenderCliErrors, MissingShadersNameTheFile) {
    const Scene scene;
    const std::string shaders = scene.dir.file("no-shaders");
    expect_failure(scene.args({}), scene.output, {shaders + "/envmap.vert", "cannot open"},
                   {{"ENVMAP_SHADER_DIR", shaders}});
}

TEST(RenderCliErrors, AnOldOutputIsLeftAsItWas) {
    const Scene scene;
    test::write_file(scene.output, "previous picture");
    const test::Completed run = run_render(scene.args({"--part", "7"}));
    EXPECT_NE(run.status, 0);
    EXPECT_EQ(test::read_file_or_die(scene.output), "previous picture");
}

TEST(RenderCliErrors, BadToneMapAndViewValues) {
    const Scene scene;
    expect_failure(scene.args({"--tonemap", "filmic"}), scene.output, {"--tonemap: ", "aces, reinhard or clamp", "filmic"});
    expect_failure(scene.args({"--view", "normals"}), scene.output, {"--view: ", "shaded, direction, face or uv"});
    expect_failure(scene.args({"--exposure", "20"}), scene.output, {"--exposure: ", "from -16 to 16"});
}

// --- The faces for a student's own program (--export-faces) ---

// `view` rendered with `cubemap` into `output`, read back.
Image render_with(const std::vector<std::string>& view, const std::string& cubemap, const std::string& output) {
    std::vector<std::string> args = view;
    args.insert(args.end(), {"--cubemap", cubemap, "--output", output});
    const test::Completed run = run_render(args);
    EXPECT_EQ(run.status, kExitOk) << describe(run);
    return load_output(output);
}

// The faces exported in each layout, loaded back by the same program (the course's upside down, as
// the course's own code uploads them with UNPACK_FLIP_Y), draw exactly the source's picture.
TEST(ExportFaces, EveryLayoutLoadsBackToTheSamePicture) {
    const Scene scene(16);
    const std::vector<std::string> view{"--part", "3", "--size", "48x48", "--eye=1.6,0.9,2.2", "--subdivisions", "4"};
    auto render = [&](const std::string& cubemap, const std::string& output) { return render_with(view, cubemap, output); };
    const Image source = render(scene.cubemap, scene.dir.file("source.png"));
    const struct {
        const char* layout;
        std::vector<const char*> files;
    } cases[] = {
        {"course", {"cm_left.png", "cm_right.png", "cm_top.png", "cm_bottom.png", "cm_back.png", "cm_front.png"}},
        {"posx", {"posx.png", "negx.png", "posy.png", "negy.png", "posz.png", "negz.png"}},
        {"px", {"px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"}},
        {"right", {"right.png", "left.png", "top.png", "bottom.png", "front.png", "back.png"}},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.layout);
        const std::string folder = scene.dir.file(std::string("faces-") + c.layout);
        const test::Completed run = run_render({"--cubemap", scene.cubemap, "--export-faces", folder, "--layout", c.layout});
        ASSERT_EQ(run.status, kExitOk) << describe(run);
        EXPECT_CONTAINS(run.out, folder + ": " + c.files[0]);
        for (const char* file : c.files) EXPECT_TRUE(fs::exists(folder + "/" + file)) << file;
        EXPECT_EQ(render(folder, folder + ".png").rgba, source.rgba) << "the same picture, byte for byte";
    }
    // The course's files are upside down: +X (cm_left.png) is the source's +X turned over.
    Result<Image> left = load_image(scene.dir.file("faces-course") + "/cm_left.png");
    Result<Image> posx = load_image(scene.face("posx"));
    ASSERT_TRUE(left && posx);
    Image turned = *posx;
    flip_rows(turned);
    for (std::size_t i = 0; i < turned.rgba.size(); i += 4)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(left->rgba[i + c], turned.rgba[i + c]) << i;
}

// An HDR environment comes out as .hdr faces, which draw its picture again within RGBE's rounding.
TEST(ExportFaces, AnHdrEnvironmentGivesHdrFaces) {
    TempDir dir;
    const int side = 8;
    std::vector<float> rgb(std::size_t(6 * side) * side * 3);
    for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = 0.05f + float((i * 7919) % 1000) / 250.0f;  // up to 4
    const std::string strip = dir.file("strip.hdr");
    test::write_file(strip, encode_hdr(6 * side, side, rgb, false));
    const std::string folder = dir.file("faces");
    const test::Completed run = run_render({"--cubemap", strip, "--export-faces", folder, "--layout", "posx"});
    ASSERT_EQ(run.status, kExitOk) << describe(run);
    EXPECT_TRUE(fs::exists(folder + "/negz.hdr"));
    const std::vector<std::string> view{"--part", "2", "--size", "48x48", "--eye=1.6,0.9,2.2", "--exposure", "-2"};
    auto render = [&](const std::string& cubemap, const std::string& output) { return render_with(view, cubemap, output); };
    const double db = test::psnr(render(strip, dir.file("strip.png")), render(folder, dir.file("faces.png")));
    EXPECT_GE(db, 45.0);
}

TEST(ExportFaces, BadUseIsNamed) {
    const Scene scene;
    const std::string folder = scene.dir.file("faces");
    struct Case {
        std::vector<std::string> args;
        int status;
        std::vector<std::string> words;
    };
    const Case cases[] = {
        {{"--layout", "course", "--output", scene.output}, kExitBadOption, {"--layout: needs --export-faces DIR"}},
        {{"--export-faces", folder, "--layout", "cubemap"}, kExitBadOption,
         {"--layout: expected course, posx, px or right, got \"cubemap\""}},
        {{"--export-faces", folder, "--output", scene.output}, kExitBadOption, {"--export-faces: writes the faces and nothing else"}},
        {{"--export-faces", folder, "--cubemap", scene.dir.file("nowhere")}, kExitBadInput, {"nowhere"}},
        {{"--export-faces", scene.face("posx")}, kExitBadInput, {"posx.png: cannot make the folder"}},
    };
    for (const Case& c : cases) {
        const test::Completed run = run_render(c.args);
        EXPECT_EQ(run.status, c.status) << describe(run);
        for (const std::string& word : c.words) EXPECT_CONTAINS(run.err, word);
        EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << "one line: " << run.err;
    }
    EXPECT_FALSE(fs::exists(folder)) << "nothing made on a bad option";
}

}  // namespace
}  // namespace envmap

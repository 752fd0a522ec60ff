// envmap's command line, its errors (the same as envmap-render's), --help, the GL version check,
// and the core's drag/wheel/animation steps the shell uses. None of this needs a display.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "native/files.hpp"
#include "core/camera.hpp"
#include "desktop/desktop_options.hpp"
#include "desktop/gl_version.hpp"
#include "support/process.hpp"
#include "support/test_support.hpp"

namespace envmap {
namespace {

using desktop::DesktopOptions;
using desktop::parse_desktop_options;

Result<DesktopOptions> parse(std::vector<std::string> args) {
    args.insert(args.begin(), "envmap");
    std::vector<const char*> argv;
    for (const std::string& arg : args) argv.push_back(arg.c_str());
    return parse_desktop_options(int(argv.size()), argv.data());
}

TEST(DesktopOptions, DefaultsAreAWindowOfPartThreeThatAnimates) {
    Result<DesktopOptions> options = parse({});
    ASSERT_TRUE(options) << options.error();
    EXPECT_EQ(options->scene.frame.width, 1024);
    EXPECT_EQ(options->scene.frame.height, 768);
    EXPECT_EQ(options->scene.frame.part, Part::Mirror);
    EXPECT_EQ(options->frames, 0);
    EXPECT_TRUE(options->screenshot.empty());
    EXPECT_TRUE(options->animate_at_start());
}

TEST(DesktopOptions, ScriptedRunsKeepTheCameraStillUnlessAsked) {
    EXPECT_FALSE(parse({"--frames", "5"})->animate_at_start());
    EXPECT_FALSE(parse({"--screenshot", "a.png"})->animate_at_start());
    EXPECT_TRUE(parse({"--frames", "5", "--animate", "on"})->animate_at_start());
    EXPECT_FALSE(parse({"--animate=off"})->animate_at_start());
}

TEST(DesktopOptions, SceneOptionsAreEnvmapRendersOptions) {
    Result<DesktopOptions> options =
        parse({"--part", "4", "--size", "800x400", "--eye=1.2,0.8,2.5", "--fovy", "60", "--subdivisions", "3",
               "--cubemap", "cube", "--normalmap", "n.png", "--frames", "20", "--screenshot", "shot.png"});
    ASSERT_TRUE(options) << options.error();
    EXPECT_EQ(options->scene.frame.part, Part::BumpMirror);
    EXPECT_EQ(options->scene.frame.width, 800);
    EXPECT_EQ(options->scene.frame.height, 400);
    EXPECT_FLOAT_EQ(options->scene.frame.camera.eye.x, 1.2f);
    EXPECT_FLOAT_EQ(options->scene.frame.camera.fovy_degrees, 60.0f);
    EXPECT_EQ(options->scene.frame.subdivisions, 3);
    EXPECT_EQ(options->scene.cubemap, "cube");
    EXPECT_EQ(options->scene.normalmap, "n.png");
    EXPECT_EQ(options->frames, 20);
    EXPECT_EQ(options->screenshot, "shot.png");

    Result<DesktopOptions> glass = parse({"--part", "5", "--ior", "2", "--dispersion", "0.1", "--fresnel", "off",
                                          "--roughness", "0.3", "--mipmaps", "on"});
    ASSERT_TRUE(glass) << glass.error();
    EXPECT_EQ(glass->scene.frame.part, Part::Glass);
    EXPECT_EQ(glass->scene.frame.ior, 2.0f);
    EXPECT_EQ(glass->scene.frame.dispersion, 0.1f);
    EXPECT_FALSE(glass->scene.frame.fresnel);
    EXPECT_EQ(glass->scene.frame.roughness, 0.3f);
    EXPECT_TRUE(glass->scene.frame.mipmaps);
}

TEST(DesktopOptions, OwnOptionsRefuseBadValuesNamingTheOption) {
    Result<DesktopOptions> frames = parse({"--frames", "0"});
    ASSERT_FALSE(frames);
    EXPECT_EQ(frames.error().rfind("--frames: ", 0), 0u) << frames.error();
    ASSERT_FALSE(parse({"--frames", "many"}));
    for (const char* own : {"--frames", "--screenshot", "--animate"}) {
        Result<DesktopOptions> missing = parse({own, "--part", "2"});
        ASSERT_FALSE(missing) << own;
        EXPECT_EQ(missing.error(), std::string(own) + ": missing value");
        ASSERT_FALSE(parse({"--part", "2", own})) << own;
    }
    ASSERT_FALSE(parse({"--screenshot="}));
    Result<DesktopOptions> animate = parse({"--animate", "sometimes"});
    ASSERT_FALSE(animate);
    EXPECT_EQ(animate.error().rfind("--animate: ", 0), 0u) << animate.error();
}

// The same bad input gives the same one-line message and exit status from both programs, and the
// window program says it before it looks for a display.
TEST(DesktopCommandLine, BadInputGetsEnvmapRendersErrors) {
    test::TempDir scratch;
    const std::vector<std::vector<std::string>> cases = {
        {"--part", "7"},
        {"--eye", "1,2"},
        {"--size", "0x5"},
        {"--fovy", "190"},
        {"--subdivisions", "9"},
        {"--eye=0,0,0", "--target=0,0,0"},
        {"--up", "0,0,1"},
        {"--near", "5", "--far", "1"},
        {"--ior", "0.5"},
        {"--dispersion", "1"},
        {"--roughness", "2"},
        {"--fresnel", "maybe"},
        {"--mipmaps", "x"},
        {"--part", "5", "--ior", "1.1", "--dispersion", "0.2"},
        {"--moon", "2,0,0,0"},
        {"--moon", "0,1.2,0,0.5"},
        {"--moon", "0,0,3,0.5"},
        {"--moon", "2,0,0,0.5", "--dynamic-size", "8"},
        {"--moon", "2,0,0,0.5", "--dynamic-faces-per-frame", "7"},
        {"--bogus", "1"},
        {"stray"},
        {"--eye"},
        {"--cubemap", scratch.file("no-such-folder")},
        {"--cubemap", ENVMAP_TEST_DIR, "--part", "1"},
    };
    for (const std::vector<std::string>& bad : cases) {
        std::string shown;
        for (const std::string& arg : bad) shown += arg + " ";
        std::vector<std::string> desktop_argv{ENVMAP_DESKTOP_EXE};
        std::vector<std::string> render_argv{ENVMAP_RENDER_EXE, "--output", scratch.file("never.png")};
        desktop_argv.insert(desktop_argv.end(), bad.begin(), bad.end());
        render_argv.insert(render_argv.end(), bad.begin(), bad.end());
        const test::Completed desktop = test::run(desktop_argv, scratch.path(), test::Seconds(20), {{"DISPLAY", {}}});
        const test::Completed render = test::run(render_argv, scratch.path(), test::Seconds(20));

        EXPECT_EQ(desktop.status, render.status) << shown;
        EXPECT_NE(desktop.status, 0) << shown;
        ASSERT_EQ(render.err.rfind("envmap-render: ", 0), 0u) << shown << render.err;
        ASSERT_EQ(desktop.err.rfind("envmap: ", 0), 0u) << shown << desktop.err;
        const std::string render_message = render.err.substr(std::string("envmap-render: ").size());
        const std::string desktop_message = desktop.err.substr(std::string("envmap: ").size());
        EXPECT_EQ(desktop_message, render_message) << shown;
        EXPECT_EQ(std::count(desktop.err.begin(), desktop.err.end(), '\n'), 1) << shown << desktop.err;
        EXPECT_TRUE(desktop.out.empty()) << shown << desktop.out;
    }
}

TEST(DesktopCommandLine, HelpListsEveryControlAndOption) {
    test::TempDir scratch;
    const test::Completed help = test::run({ENVMAP_DESKTOP_EXE, "--help"}, scratch.path(), test::Seconds(20),
                                           {{"DISPLAY", {}}});
    EXPECT_EQ(help.status, 0);
    for (const char* word : {"1 2 3 4", "Space", "left-drag", "wheel", "  C ", "  R ", "  S ", "F or F11", "Esc",
                             "last good program", "--part", "--size WxH", "window size", "--eye", "--target",
                             "--up", "--fovy", "--near", "--far", "--cubemap", "--normalmap", "--subdivisions",
                             "--frames N", "--screenshot FILE", "--animate", "--help", "ENVMAP_SHADER_DIR",
                             "Exit status", "  5  ", "I, Shift+I", "D, Shift+D", "G, Shift+G", "  E  ",
                             "  M  ", "--ior", "--dispersion", "--fresnel", "--roughness", "--mipmaps",
                             "prefilter.frag"})
        EXPECT_NE(help.out.find(word), std::string::npos) << "--help does not mention \"" << word << "\"";
    EXPECT_EQ(help.out.find("default 512x512"), std::string::npos) << "--size is the window here";
}

TEST(DesktopCommandLine, NoDisplaySaysSoAndExitsNonZero) {
    test::TempDir scratch;
    test::write_cube_map(scratch.file("cube"), kCubeMapLayouts[0], test::random_cube_map(8, 1));
    ASSERT_TRUE(write_png(scratch.file("normal.png"), solid_image(4, 4, 128, 128, 255)));
    const test::Completed run =
        test::run({ENVMAP_DESKTOP_EXE, "--cubemap", scratch.file("cube"), "--normalmap", scratch.file("normal.png"),
                   "--frames", "1"},
                  scratch.path(), test::Seconds(20), {{"DISPLAY", {}}, {"WAYLAND_DISPLAY", {}}});
    EXPECT_EQ(run.status, 4) << run.err;
    EXPECT_NE(run.err.find("cannot open a window"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("DISPLAY"), std::string::npos) << run.err;
}

TEST(GlVersion, ReadsTheLeadingMajorMinor) {
    struct Case {
        const char* text;
        int major, minor;
    };
    for (const Case& c : {Case{"4.5 (Core Profile) Mesa 22.3.6", 4, 5}, Case{"3.3.0 NVIDIA 535.54.03", 3, 3},
                          Case{"4.1 ATI-4.14.1", 4, 1}, Case{"OpenGL ES 3.2 Mesa 23.0", 3, 2},
                          Case{"3.0 Mesa 22.3.6", 3, 0}, Case{"10.12", 10, 12}}) {
        Result<desktop::GlVersion> version = desktop::parse_gl_version(c.text);
        ASSERT_TRUE(version) << c.text;
        EXPECT_EQ(version->major, c.major) << c.text;
        EXPECT_EQ(version->minor, c.minor) << c.text;
    }
    for (const char* bad : {"", "Mesa", "4", "4.", ".5", "four.five"})
        EXPECT_FALSE(desktop::parse_gl_version(bad)) << bad;
}

TEST(GlVersion, ThreeThreeOrLaterIsEnough) {
    using desktop::at_least;
    using desktop::kRequiredGlVersion;
    EXPECT_TRUE(at_least({3, 3}, kRequiredGlVersion));
    EXPECT_TRUE(at_least({4, 0}, kRequiredGlVersion));
    EXPECT_TRUE(at_least({4, 6}, kRequiredGlVersion));
    EXPECT_FALSE(at_least({3, 2}, kRequiredGlVersion));
    EXPECT_FALSE(at_least({2, 1}, kRequiredGlVersion));
}

// The core's pointer, wheel and animation steps (src/core/camera.hpp), as the shells use them.
TEST(CameraSteps, AFullHeightDragTurnsHalfWayRound) {
    const Camera camera;  // eye 0,0,3
    const Camera turned = orbit_by_drag(camera, 256.0f, 0.0f, 256.0f);
    EXPECT_NEAR(turned.eye.x, 0.0f, 1e-5f);
    EXPECT_NEAR(turned.eye.z, -3.0f, 1e-5f);
    const Camera right = orbit_by_drag(camera, 64.0f, 0.0f, 256.0f);  // a quarter of pi
    EXPECT_NEAR(right.eye.x, -3.0f * std::sin(float(M_PI) / 4), 1e-5f) << "the world follows the pointer";
    const Camera down = orbit_by_drag(camera, 0.0f, 64.0f, 256.0f);
    EXPECT_NEAR(down.eye.y, 3.0f * std::sin(float(M_PI) / 4), 1e-5f) << "dragging down shows the top";
    EXPECT_NEAR(glm::length(down.eye), 3.0f, 1e-5f);
    EXPECT_EQ(orbit_by_drag(camera, 10.0f, 10.0f, 0.0f).eye, camera.eye);
}

TEST(CameraSteps, WheelNotchesZoomByTenPercent) {
    const Camera camera;
    EXPECT_NEAR(zoom_by_steps(camera, 1.0f).eye.z, 2.7f, 1e-5f);
    EXPECT_NEAR(zoom_by_steps(camera, 2.0f).eye.z, 2.43f, 1e-5f);
    EXPECT_NEAR(zoom_by_steps(camera, -1.0f).eye.z, 3.0f / 0.9f, 1e-5f);
    EXPECT_NEAR(zoom_by_steps(camera, 100.0f).eye.z, kMinZoomDistance, 1e-5f);
}

TEST(CameraSteps, AnimationTurnsAtItsSpeed) {
    const Camera camera;
    const Camera later = animate_orbit(camera, 2.0f);
    const Camera expected = orbit(camera, 2.0f * kOrbitAnimationSpeed, 0.0f);
    EXPECT_NEAR(later.eye.x, expected.eye.x, 1e-6f);
    EXPECT_NEAR(later.eye.z, expected.eye.z, 1e-6f);
    EXPECT_NEAR(later.eye.y, 0.0f, 1e-6f);
    EXPECT_EQ(animate_orbit(camera, 0.0f).eye, camera.eye);
}

// --- The keys of exposure, tone map and view, and files dropped on the window ---

TEST(DesktopKeys, VCyclesTheViewsWithUvInPartFourOnly) {
    Frame frame;
    frame.part = Part::Mirror;
    const View part3[] = {View::Direction, View::Face, View::Shaded, View::Direction};
    for (const View expected : part3) {
        frame.view = desktop::next_view(frame);
        EXPECT_EQ(frame.view, expected);
    }
    frame.part = Part::BumpMirror;
    frame.view = View::Shaded;
    for (const View expected : {View::Direction, View::Face, View::Uv, View::Shaded}) {
        frame.view = desktop::next_view(frame);
        EXPECT_EQ(frame.view, expected);
    }
}

TEST(DesktopKeys, TCyclesTheToneMapsAndBracketsStepTheExposure) {
    EXPECT_EQ(desktop::next_tonemap(Tonemap::Auto), Tonemap::Aces);
    EXPECT_EQ(desktop::next_tonemap(Tonemap::Aces), Tonemap::Reinhard);
    EXPECT_EQ(desktop::next_tonemap(Tonemap::Reinhard), Tonemap::Clamp);
    EXPECT_EQ(desktop::next_tonemap(Tonemap::Clamp), Tonemap::Auto);
    EXPECT_EQ(desktop::stepped_exposure(0.0f, 1), 0.5f);
    EXPECT_EQ(desktop::stepped_exposure(0.0f, -3), -1.5f);
    EXPECT_EQ(desktop::stepped_exposure(0.3f, 1), 1.0f) << "onto the grid of half stops";
    EXPECT_EQ(desktop::stepped_exposure(kMaxExposure, 1), kMaxExposure);
    EXPECT_EQ(desktop::stepped_exposure(kMinExposure, -1), kMinExposure);
}

TEST(DesktopKeys, TitleLabelNamesWhatIsNotTheDefault) {
    Frame frame;
    EXPECT_EQ(desktop::tone_and_view_label(frame), "");
    frame.view = View::Face;
    EXPECT_EQ(desktop::tone_and_view_label(frame), " \u2014 face view");
    frame.view = View::Shaded;
    frame.exposure = 1.5f;
    EXPECT_EQ(desktop::tone_and_view_label(frame), " \u2014 EV +1.5 auto");
    frame.exposure = -2.0f, frame.tonemap = Tonemap::Reinhard;
    EXPECT_EQ(desktop::tone_and_view_label(frame), " \u2014 EV -2 reinhard");
}

TEST(DesktopDrop, OnePathIsItselfSixFacesOfAFolderAreTheFolder) {
    EXPECT_EQ(desktop::dropped_environment({"/data/sky.hdr"}).value(), "/data/sky.hdr");
    EXPECT_EQ(desktop::dropped_environment({"/data/sky"}).value(), "/data/sky");
    const std::vector<std::string> faces{"/data/sky/negz.png", "/data/sky/posx.png", "/data/sky/negx.png",
                                         "/data/sky/posy.png", "/data/sky/negy.png", "/data/sky/posz.png"};
    EXPECT_EQ(desktop::dropped_environment(faces).value(), "/data/sky");
    const std::vector<std::string> course{"cm_left.png", "cm_right.png", "cm_top.png",
                                          "cm_bottom.png", "cm_back.png", "cm_front.png"};
    EXPECT_EQ(desktop::dropped_environment(course).value(), ".");
}

TEST(DesktopDrop, AnythingElseIsOneLineThatSaysWhy) {
    Result<std::string> two = desktop::dropped_environment({"/a/posx.png", "/a/negx.png"});
    ASSERT_FALSE(two);
    EXPECT_EQ(two.error(), "drop: 2 files; drop one (a panorama, cross or strip), a folder, or the six faces of a cube map");
    Result<std::string> none = desktop::dropped_environment({});
    ASSERT_FALSE(none);
    EXPECT_EQ(none.error().rfind("drop: 0 files", 0), 0u) << none.error();
    Result<std::string> apart = desktop::dropped_environment(
        {"/a/posx.png", "/a/negx.png", "/a/posy.png", "/a/negy.png", "/a/posz.png", "/b/negz.png"});
    ASSERT_FALSE(apart);
    EXPECT_EQ(apart.error(), "drop: the six faces must come from one folder (/a and /b)");
    Result<std::string> odd = desktop::dropped_environment(
        {"/a/posx.png", "/a/negx.png", "/a/posy.png", "/a/negy.png", "/a/posz.png", "/a/holiday.png"});
    ASSERT_FALSE(odd);
    EXPECT_EQ(odd.error().rfind("drop: ", 0), 0u) << odd.error();
    EXPECT_NE(odd.error().find("negz"), std::string::npos) << "names the face that is missing: " << odd.error();
    EXPECT_EQ(odd.error().find('\n'), std::string::npos) << odd.error();
}

TEST(DesktopOptions, HelpNamesTheNewKeysAndOptions) {
    const std::string help = desktop::desktop_help();
    for (const char* text : {"[ and ]", "  T  ", "  V  ", "drop files", "--exposure EV", "--tonemap", "--view"})
        EXPECT_NE(help.find(text), std::string::npos) << text;
}

}  // namespace
}  // namespace envmap

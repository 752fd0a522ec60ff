// The envmap window under X (the test command runs under xvfb-run), driven by real input from
// xdotool: keys, a drag, the wheel, window resizes. Pictures are checked against envmap-render and
// the independent CPU reference (tests/render/reference.hpp). Skipped when DISPLAY is unset.
//
// ENVMAP_DESKTOP_TEST_DUMP=DIR keeps every screenshot there, to look at.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "native/files.hpp"
#include "core/camera.hpp"
#include "core/cubemap.hpp"
#include "core/frame.hpp"
#include "core/image.hpp"
#include "render/reference.hpp"
#include "support/process.hpp"
#include "support/test_support.hpp"

namespace envmap {
namespace {

namespace fs = std::filesystem;
using test::Seconds;

constexpr Seconds kPatience{15.0};  // for anything the window is asked to do

std::string vec3_text(const glm::vec3& v) {
    char text[96];
    std::snprintf(text, sizeof text, "%.9g,%.9g,%.9g", v.x, v.y, v.z);
    return text;
}

Image load_or_fail(const std::string& path) {
    Result<Image> image = load_image(path);
    EXPECT_TRUE(image) << image.error();
    return image ? std::move(image).value() : Image{};
}

void dump(const Image& image, const std::string& name) {
    if (const char* dir = std::getenv("ENVMAP_DESKTOP_TEST_DUMP")) {
        const std::string test_name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        fs::create_directories(dir);
        (void)write_png(std::string(dir) + "/" + test_name + "-" + name + ".png", image);
    }
}

// The bounding box of the bright pixels: the white sphere of part 1 on its dark clear colour.
struct Box {
    int left = 1 << 30, top = 1 << 30, right = -1, bottom = -1;
    int width() const { return right - left + 1; }
    int height() const { return bottom - top + 1; }
};
Box bright_box(const Image& image) {
    Box box;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = &image.rgba[(std::size_t(y) * image.width + x) * 4];
            if (p[0] + p[1] + p[2] > 3 * 128)
                box.left = std::min(box.left, x), box.right = std::max(box.right, x),
                box.top = std::min(box.top, y), box.bottom = std::max(box.bottom, y);
        }
    return box;
}

class DesktopWindow : public ::testing::Test {
protected:
    void SetUp() override {
        const char* display = std::getenv("DISPLAY");
        if (!display || !*display)
            GTEST_SKIP() << "DISPLAY is not set: the window tests need an X server (the test command runs them "
                            "under xvfb-run -a)";
        ASSERT_EQ(xdotool({"version"}).status, 0) << "xdotool is missing (scripts/setup installs it)";
        test::write_cube_map(cube_dir(), kCubeMapLayouts[0], cube_);
        ASSERT_TRUE(write_png(normal_map_path(), normal_map_));
    }

    std::string cube_dir() const { return scratch_.file("cube"); }
    std::string normal_map_path() const { return scratch_.file("normal.png"); }

    test::Completed xdotool(std::vector<std::string> args) {
        args.insert(args.begin(), "xdotool");
        return test::run(args, scratch_.path(), Seconds(10));
    }

    // Starts the window with the test's textures, its camera still, and waits until it is shown.
    void start(std::vector<std::string> args, const std::map<std::string, std::optional<std::string>>& env = {}) {
        std::vector<std::string> argv{ENVMAP_DESKTOP_EXE, "--cubemap", cube_dir(), "--normalmap", normal_map_path(),
                                      "--animate", "off"};
        argv.insert(argv.end(), args.begin(), args.end());
        fs::create_directories(scratch_.file("run"));
        window_ = std::make_unique<test::Process>(
            argv, test::Process::Options{scratch_.file("run"), env, scratch_.file("envmap.out"),
                                         scratch_.file("envmap.err")});
        const bool shown = test::wait_until(
            [&] {
                if (!window_->running()) return true;
                const test::Completed found = xdotool({"search", "--onlyvisible", "--pid",
                                                       std::to_string(window_->pid())});
                std::istringstream ids(found.out);
                return bool(ids >> window_id_);
            },
            kPatience);
        ASSERT_TRUE(shown && !window_id_.empty() && window_->running())
            << "no envmap window appeared\nstdout: " << window_->out() << "\nstderr: " << window_->err();
        focus();
    }

    void focus() { ASSERT_EQ(xdotool({"windowfocus", "--sync", window_id_}).status, 0); }

    void key(const std::string& name) {
        focus();
        ASSERT_EQ(xdotool({"key", name}).status, 0) << name;
    }

    std::string title() {
        std::string name = xdotool({"getwindowname", window_id_}).out;
        while (!name.empty() && (name.back() == '\n' || name.back() == '\r')) name.pop_back();
        return name;
    }

    bool title_starts_with(const std::string& prefix) {
        return test::wait_until([&] { return title().rfind(prefix, 0) == 0; }, kPatience);
    }

    // Presses S and returns the picture it saved (the path is the last line's last word).
    Image screenshot(const std::string& name) {
        const auto count = [&] {
            const std::string out = window_->out();
            std::size_t n = 0;
            for (std::size_t at = out.find(" screenshot "); at != std::string::npos; at = out.find(" screenshot ", at + 1))
                ++n;
            return n;
        };
        const std::size_t before = count();
        key("s");
        if (!test::wait_until([&] { return count() > before; }, kPatience)) {
            ADD_FAILURE() << "S saved nothing\nstdout: " << window_->out() << "\nstderr: " << window_->err();
            return {};
        }
        const std::string out = window_->out();
        const std::size_t at = out.rfind(" screenshot ") + std::string(" screenshot ").size();
        const std::string path = out.substr(at, out.find('\n', at) - at);
        Image image = load_or_fail(path);
        dump(image, name);
        return image;
    }

    // The same view from envmap-render.
    Image headless(const Frame& frame, const std::string& cube_dir, const std::string& name) {
        const std::string output = scratch_.file("headless-" + name + ".png");
        std::vector<std::string> args{ENVMAP_RENDER_EXE, "--part", std::to_string(int(frame.part)), "--size",
                                      std::to_string(frame.width) + "x" + std::to_string(frame.height), "--eye",
                                      vec3_text(frame.camera.eye), "--target", vec3_text(frame.camera.target),
                                      "--cubemap", cube_dir, "--normalmap", normal_map_path(), "--output", output};
        if (frame.moon.on) {
            args.push_back("--moon=" + vec3_text(frame.moon.centre) + "," + std::to_string(frame.moon.radius));
        }
        const test::Completed render = test::run(args, scratch_.path(), Seconds(60));
        EXPECT_EQ(render.status, 0) << render.err;
        Image image = load_or_fail(output);
        dump(image, name + "-headless");
        return image;
    }

    // The picture matches envmap-render's of `frame` and the CPU reference, away from silhouettes.
    void expect_view(const Image& shot, const Frame& frame, const std::string& name) {
        ASSERT_EQ(shot.width, frame.width);
        ASSERT_EQ(shot.height, frame.height);
        const reference::Picture expected = reference::render(frame, cube_, normal_map_);
        EXPECT_GT(expected.compared_fraction(), 0.5);
        const double vs_headless = test::psnr(shot, headless(frame, cube_dir(), name), expected.mask);
        const double vs_reference = test::psnr(shot, expected.nearest_allowed(shot), expected.mask);
        EXPECT_GE(vs_headless, 40.0) << name << ": the window differs from envmap-render";
        EXPECT_GE(vs_reference, 40.0) << name << ": the window differs from the CPU reference";
        std::printf("  %s: %.1f dB vs envmap-render, %.1f dB vs the CPU reference (%.0f%% of pixels compared)\n",
                    name.c_str(), vs_headless, vs_reference, 100.0 * expected.compared_fraction());
    }

    // Esc closes the window with status 0.
    void quit() {
        key("Escape");
        const std::optional<int> status = window_->wait(kPatience);
        ASSERT_TRUE(status) << "Esc did not close the window";
        EXPECT_EQ(*status, 0) << window_->err();
    }

    test::TempDir scratch_;
    CubeMap cube_ = test::random_cube_map(16, 7);  // 16x16 faces: every texel covers many pixels
    Image normal_map_ = solid_image(4, 4, 128, 128, 255);
    std::unique_ptr<test::Process> window_;  // killed at the end of the test, whatever happened
    std::string window_id_;
};

Frame view(Part part, int width, int height, const glm::vec3& eye) {
    Frame frame;
    frame.part = part;
    frame.width = width, frame.height = height;
    frame.camera.eye = eye;
    return frame;
}

// (1) A scripted run: its screenshot is the headless picture of the same view.
TEST_F(DesktopWindow, ScriptedScreenshotMatchesHeadlessAndReference) {
    const std::string shot = scratch_.file("shot.png");
    const test::Completed run =
        test::run({ENVMAP_DESKTOP_EXE, "--part", "3", "--size", "256x256", "--eye=1.2,0.8,2.5", "--cubemap",
                   cube_dir(), "--normalmap", normal_map_path(), "--frames", "20", "--screenshot", shot},
                  scratch_.path(), Seconds(60));
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_NE(run.out.find("saved the final frame as a 256x256 screenshot " + shot), std::string::npos) << run.out;
    const Image image = load_or_fail(shot);
    dump(image, "shot");
    expect_view(image, view(Part::Mirror, 256, 256, {1.2f, 0.8f, 2.5f}), "part3");
}

// The moon (issue 24): a scripted run with one face of the dynamic map a frame still saves a
// screenshot with all six, the headless picture of the same view.
TEST_F(DesktopWindow, ScriptedScreenshotWithTheMoonMatchesHeadlessAndReference) {
    const std::string shot = scratch_.file("moon.png");
    const test::Completed run =
        test::run({ENVMAP_DESKTOP_EXE, "--part", "3", "--size", "256x256", "--eye=1.2,0.8,2.5", "--cubemap",
                   cube_dir(), "--normalmap", normal_map_path(), "--moon=2.2,1.6,4.4,0.8",
                   "--dynamic-faces-per-frame", "1", "--frames", "3", "--screenshot", shot},
                  scratch_.path(), Seconds(60));
    ASSERT_EQ(run.status, 0) << run.err;
    Frame frame = view(Part::Mirror, 256, 256, {1.2f, 0.8f, 2.5f});
    frame.moon = Moon{true, {2.2f, 1.6f, 4.4f}, 0.8f};
    expect_view(load_or_fail(shot), frame, "moon");
}

// (2) Keys 1-5 switch the part, as the title says at once; Esc quits.
TEST_F(DesktopWindow, KeysOneToFiveSwitchThePartInTheTitle) {
    start({"--size", "160x120"});
    EXPECT_TRUE(title_starts_with("W07P3 mirror sphere")) << title();
    const std::pair<const char*, const char*> parts[] = {{"2", "W07P2 environment background"},
                                                         {"4", "W07P4 bump-mapped mirror"},
                                                         {"1", "W07P1 cube-mapped sphere"},
                                                         {"5", "Glass sphere"},
                                                         {"3", "W07P3 mirror sphere"}};
    for (const auto& [key_name, expected] : parts) {
        key(key_name);
        EXPECT_TRUE(title_starts_with(expected)) << "after key " << key_name << " the title is " << title();
    }
    EXPECT_NE(title().find(" \u2014 envmap"), std::string::npos) << title();
    quit();
}

// (2) Key 5 shows the glass ball; I, D and E (with Shift: down) change it as envmap-render's --ior,
// --dispersion and --fresnel do, and G and M as --roughness and --mipmaps.
TEST_F(DesktopWindow, GlassAndSurfaceKeysAreTheOptions) {
    start({"--size", "128x128", "--eye=1.2,0.8,2.5"});
    key("5");
    EXPECT_TRUE(title_starts_with("Glass sphere")) << title();
    for (const char* name : {"i", "i", "shift+i", "d", "d", "e"}) key(name);
    const auto said = [&](const std::string& line) {
        return test::wait_until([&] { return window_->out().find(line) != std::string::npos; }, kPatience);
    };
    for (const char* line : {"index of refraction 1.60", "index of refraction 1.55 (dispersion 0.00)",
                             "dispersion 0.02 (index of refraction 1.55)", "Fresnel off"})
        EXPECT_TRUE(said(line)) << "no \"" << line << "\" in\n" << window_->out();
    const Image glass = screenshot("glass");

    // The same frame from envmap-render and from the CPU reference.
    Frame frame = view(Part::Glass, 128, 128, {1.2f, 0.8f, 2.5f});
    frame.ior = 1.55f, frame.dispersion = 0.02f, frame.fresnel = false;
    const auto render = [&](std::vector<std::string> options, const std::string& name) {
        const std::string output = scratch_.file(name + ".png");
        std::vector<std::string> argv{ENVMAP_RENDER_EXE, "--size", "128x128", "--eye=1.2,0.8,2.5", "--cubemap",
                                      cube_dir(), "--normalmap", normal_map_path(), "--output", output};
        argv.insert(argv.end(), options.begin(), options.end());
        const test::Completed run = test::run(argv, scratch_.path(), Seconds(60));
        EXPECT_EQ(run.status, 0) << run.err;
        return load_or_fail(output);
    };
    const reference::Picture expected = reference::render(frame, cube_, normal_map_);
    const Image headless_glass =
        render({"--part", "5", "--ior", "1.55", "--dispersion", "0.02", "--fresnel", "off"}, "glass");
    EXPECT_GE(test::psnr(glass, headless_glass, expected.mask), 40.0) << "the window differs from envmap-render";
    EXPECT_GE(test::psnr(glass, expected.image, expected.mask), 40.0) << "the window differs from the reference";

    for (const char* name : {"g", "g", "m"}) key(name);
    for (const char* line : {"roughness 0.10", "mipmaps on"})
        EXPECT_TRUE(said(line)) << "no \"" << line << "\" in\n" << window_->out();
    const Image rough = screenshot("rough");
    const Image headless_rough = render({"--part", "5", "--ior", "1.55", "--dispersion", "0.02", "--fresnel", "off",
                                         "--roughness", "0.1", "--mipmaps", "on"},
                                        "rough");
    EXPECT_GE(test::psnr(rough, headless_rough, expected.mask), 40.0) << "the window differs from envmap-render";
    EXPECT_LT(test::psnr(rough, glass), 40.0) << "G made the glass rough";
    quit();
}

// Part 6's keys: P picks a material, K steps metallic, L the lighting, H the window, W the white
// furnace; each says so, and the picture is envmap-render's of the same options.
TEST_F(DesktopWindow, PartSixKeysAreTheOptions) {
    start({"--size", "128x128", "--eye=1.2,0.8,2.5"});
    key("6");
    EXPECT_TRUE(title_starts_with("Part 6")) << title();
    const auto said = [&](const std::string& line) {
        return test::wait_until([&] { return window_->out().find(line) != std::string::npos; }, kPatience);
    };
    const auto render = [&](std::vector<std::string> options, const std::string& name) {
        const std::string output = scratch_.file(name + ".png");
        std::vector<std::string> argv{ENVMAP_RENDER_EXE, "--part", "6", "--size", "128x128", "--eye=1.2,0.8,2.5",
                                      "--cubemap", cube_dir(), "--normalmap", normal_map_path(), "--output", output};
        argv.insert(argv.end(), options.begin(), options.end());
        const test::Completed run = test::run(argv, scratch_.path(), Seconds(60));
        EXPECT_EQ(run.status, 0) << run.err;
        return load_or_fail(output);
    };
    const Image plain = screenshot("part6");
    EXPECT_GE(test::psnr(plain, render({}, "part6-headless")), 40.0) << "the window differs from envmap-render";

    for (const char* name : {"p", "shift+k", "shift+k", "l", "h"}) key(name);
    for (const char* line : {"gold (base colour 1,0.766,0.336, metallic 1, roughness 0.3)", "metallic 0.95",
                             "metallic 0.90", "lighting diffuse", "spherical-harmonic window hanning"})
        EXPECT_TRUE(said(line)) << "no \"" << line << "\" in\n" << window_->out();
    const Image gold = screenshot("gold");
    const Image headless_gold = render({"--base-color", "1,0.766,0.336", "--metallic", "0.9", "--roughness", "0.3",
                                        "--lighting", "diffuse", "--sh-window", "hanning"},
                                       "gold-headless");
    EXPECT_GE(test::psnr(gold, headless_gold), 40.0) << "the window differs from envmap-render";

    for (const char* name : {"l", "w"}) key(name);
    for (const char* line : {"lighting specular", "white furnace on"})
        EXPECT_TRUE(said(line)) << "no \"" << line << "\" in\n" << window_->out();
    const Image furnace = screenshot("furnace");
    const Image headless_furnace = render({"--base-color", "1,0.766,0.336", "--metallic", "0.9", "--roughness", "0.3",
                                           "--lighting", "specular", "--sh-window", "hanning", "--furnace", "on"},
                                          "furnace-headless");
    EXPECT_GE(test::psnr(furnace, headless_furnace), 40.0) << "the window differs from envmap-render";
    key("w");
    EXPECT_TRUE(said("white furnace off")) << window_->out();
    EXPECT_LT(test::psnr(screenshot("furnace-off"), furnace), 30.0) << "W off brought the cube map back";
    quit();
}

// V cycles the debug views, ] and [ step the exposure, T the tone map: the title says so, and the
// picture is the CPU reference's of the same settings. Leaving part 4 leaves its uv view.
TEST_F(DesktopWindow, ViewExposureAndToneMapKeys) {
    start({"--size", "128x128", "--eye=1.2,0.8,2.5"});
    const auto title_has = [&](const std::string& text) {
        return test::wait_until([&] { return title().find(text) != std::string::npos; }, kPatience);
    };
    const auto matches_reference = [&](const Image& shot, const Frame& frame, const char* name) {
        const reference::Picture expected = reference::render(frame, cube_, normal_map_);
        const double db = test::psnr(shot, expected.nearest_allowed(shot), expected.mask);
        std::printf("  %s: %.1f dB vs the CPU reference\n", name, db);
        EXPECT_GE(db, 40.0) << name << ": the window differs from the CPU reference";
    };
    Frame frame = view(Part::Mirror, 128, 128, {1.2f, 0.8f, 2.5f});
    key("v");
    key("v");
    EXPECT_TRUE(title_has("face view")) << title();
    frame.view = View::Face;
    matches_reference(screenshot("face"), frame, "face view");
    key("v");  // part 3 has no uv: shaded again
    EXPECT_TRUE(test::wait_until([&] { return title().find(" view") == std::string::npos; }, kPatience)) << title();

    for (const char* name : {"bracketright", "bracketright", "bracketright", "bracketleft", "t", "t"}) key(name);
    EXPECT_TRUE(title_has("EV +1 reinhard")) << title();
    frame.view = View::Shaded, frame.exposure = 1.0f, frame.tonemap = Tonemap::Reinhard;
    matches_reference(screenshot("exposure"), frame, "EV +1 reinhard");

    key("4");
    for (const char* name : {"v", "v", "v"}) key(name);
    EXPECT_TRUE(title_has("uv view")) << title();
    key("3");
    EXPECT_TRUE(test::wait_until([&] { return title().find("uv view") == std::string::npos; }, kPatience)) << title();
    quit();
}

// (2) A drag orbits and the wheel zooms, exactly as the core's orbit_by_drag and zoom_by_steps say.
TEST_F(DesktopWindow, DragOrbitsAndWheelZoomsLikeTheCore) {
    start({"--size", "256x256"});
    Frame frame = view(Part::Mirror, 256, 256, Camera{}.eye);
    const Image before = screenshot("before");
    expect_view(before, frame, "before");

    ASSERT_EQ(xdotool({"mousemove", "--window", window_id_, "100", "140", "mousedown", "1", "mousemove", "--window",
                       window_id_, "160", "110", "mouseup", "1"})
                  .status,
              0);
    frame.camera = orbit_by_drag(frame.camera, 60.0f, -30.0f, 256.0f);
    const Image dragged = screenshot("dragged");
    EXPECT_LT(test::psnr(before, dragged), 25.0) << "the drag did not change the view";
    expect_view(dragged, frame, "dragged");

    ASSERT_EQ(xdotool({"mousemove", "--window", window_id_, "128", "128", "click", "--repeat", "2", "4"}).status, 0);
    frame.camera = zoom_by_steps(frame.camera, 2.0f);
    const Image zoomed = screenshot("zoomed");
    EXPECT_LT(test::psnr(dragged, zoomed), 25.0) << "the wheel did not change the view";
    expect_view(zoomed, frame, "zoomed");
    quit();
}

// (2) R reloads an edited shader; a broken one prints its log and the last good program stays.
TEST_F(DesktopWindow, ReloadPicksUpShaderEditsAndKeepsTheLastGoodProgram) {
    const std::string shaders = scratch_.file("shaders");
    fs::copy(std::string(ENVMAP_SOURCE_DIR) + "/shaders", shaders);
    const std::string frag_path = shaders + "/envmap.frag";
    const std::string original = test::read_file_or_die(frag_path);
    std::smatch output;
    ASSERT_TRUE(std::regex_search(original, output, std::regex(R"(out\s+vec4\s+(\w+)\s*;)")));
    const std::size_t end_of_main = original.rfind('}');
    ASSERT_NE(end_of_main, std::string::npos);
    const auto edited = [&](const std::string& line) {
        return original.substr(0, end_of_main) + "    " + line + "\n" + original.substr(end_of_main);
    };

    start({"--size", "128x128"}, {{"ENVMAP_SHADER_DIR", shaders}});
    const Image first = screenshot("original");

    test::write_file(frag_path, edited(output[1].str() + " = vec4(1.0, 0.0, 1.0, 1.0);"));  // magenta
    key("r");
    ASSERT_TRUE(test::wait_until([&] { return window_->out().find("reloaded shaders") != std::string::npos; },
                                 kPatience))
        << window_->err();
    const Image magenta = screenshot("magenta");
    ASSERT_EQ(magenta.width, 128);
    std::size_t magenta_pixels = 0;
    for (std::size_t p = 0; p < magenta.rgba.size(); p += 4)
        magenta_pixels += magenta.rgba[p] == 255 && magenta.rgba[p + 1] == 0 && magenta.rgba[p + 2] == 255;
    EXPECT_EQ(magenta_pixels, std::size_t(128 * 128)) << "the edited shader is not in use";

    test::write_file(frag_path, edited("this_is_not_glsl;"));
    key("r");
    ASSERT_TRUE(test::wait_until([&] { return window_->err().find("last good program") != std::string::npos; },
                                 kPatience))
        << "stdout: " << window_->out() << "\nstderr: " << window_->err();
    const std::string log = window_->err();
    EXPECT_NE(log.find(frag_path), std::string::npos) << "the log does not name the file:\n" << log;
    EXPECT_NE(log.find("failed to compile"), std::string::npos) << log;
    EXPECT_NE(log.find("this_is_not_glsl"), std::string::npos) << "no compiler log:\n" << log;
    EXPECT_EQ(test::psnr(screenshot("still-magenta"), magenta), test::psnr(magenta, magenta))
        << "a broken shader replaced the last good program";

    test::write_file(frag_path, original);
    key("r");
    EXPECT_EQ(test::psnr(screenshot("restored"), first), test::psnr(first, first)) << "the restored shader differs";
    quit();
}

// (3) The sphere stays round at 800x400: from the start, and after a real resize.
TEST_F(DesktopWindow, WideWindowKeepsTheSphereRound) {
    CubeMap white;
    white.faces.fill(solid_image(4, 4, 255, 255, 255));
    test::write_cube_map(scratch_.file("white"), kCubeMapLayouts[0], white);
    // Eye at distance 3, fovy 45: the unit sphere spans tan(asin(1/3)) / tan(22.5 deg) of the height.
    const double expected_height = 400.0 * std::tan(std::asin(1.0 / 3.0)) / std::tan(22.5 * M_PI / 180.0);
    const auto expect_round = [&](const Image& image, const std::string& what) {
        ASSERT_EQ(image.width, 800) << what;
        ASSERT_EQ(image.height, 400) << what;
        const Box box = bright_box(image);
        ASSERT_GT(box.width(), 0) << what << ": no sphere";
        const double ratio = double(box.width()) / box.height();
        EXPECT_NEAR(ratio, 1.0, 0.02) << what << ": the sphere is " << box.width() << "x" << box.height();
        EXPECT_NEAR(box.height(), expected_height, 0.02 * expected_height) << what;
        EXPECT_NEAR((box.left + box.right) / 2.0, 399.5, 2.0) << what << ": not centred";
        std::printf("  %s: sphere %dx%d pixels (ratio %.4f)\n", what.c_str(), box.width(), box.height(), ratio);
    };

    const std::string shot = scratch_.file("wide.png");
    const test::Completed run =
        test::run({ENVMAP_DESKTOP_EXE, "--part", "1", "--size", "800x400", "--cubemap", scratch_.file("white"),
                   "--normalmap", normal_map_path(), "--frames", "3", "--screenshot", shot},
                  scratch_.path(), Seconds(60));
    ASSERT_EQ(run.status, 0) << run.err;
    const Image wide = load_or_fail(shot);
    dump(wide, "wide");
    expect_round(wide, "--size 800x400");

    cube_ = white;
    test::write_cube_map(cube_dir(), kCubeMapLayouts[0], white);
    start({"--part", "1", "--size", "300x300"});
    ASSERT_EQ(xdotool({"windowsize", window_id_, "800", "400"}).status, 0);
    Image resized;
    ASSERT_TRUE(test::wait_until(
        [&] {
            resized = screenshot("resized");
            return resized.width == 800 && resized.height == 400;
        },
        kPatience))
        << "the framebuffer did not follow the window: " << resized.width << "x" << resized.height;
    expect_round(resized, "resized to 800x400");
    quit();
}

// Space starts and stops the orbit animation; the title then shows the frame time.
TEST_F(DesktopWindow, SpaceTogglesTheOrbitAnimation) {
    start({"--size", "128x128"});
    const Image still = screenshot("still");
    EXPECT_EQ(test::psnr(screenshot("still-again"), still), test::psnr(still, still)) << "moving without animation";

    key("space");
    EXPECT_TRUE(test::wait_until([&] { return std::regex_search(title(), std::regex(" \u2014 [0-9]+\\.[0-9] ms$")); },
                                 kPatience))
        << "no frame time in the title: " << title();
    const Image moving = screenshot("moving");
    EXPECT_LT(test::psnr(moving, still), 30.0) << "the animation did not turn the camera";

    key("space");
    ASSERT_TRUE(test::wait_until([&] { return window_->out().find("orbit animation off") != std::string::npos; },
                                 kPatience));
    const Image stopped = screenshot("stopped");
    EXPECT_EQ(test::psnr(screenshot("stopped-again"), stopped), test::psnr(stopped, stopped))
        << "still moving after the second Space";
    quit();
}

// C cycles the default sky, the debug map and --cubemap, passing over any that does not load.
TEST_F(DesktopWindow, CCyclesTheCubeMaps) {
    const std::string sky = std::string(ENVMAP_SOURCE_DIR) + "/textures/sky";
    const std::string debug = std::string(ENVMAP_SOURCE_DIR) + "/textures/debug";
    const std::string sunsky = std::string(ENVMAP_SOURCE_DIR) + "/textures/sunsky.hdr";
    // The room: its room.txt turns box projection on (envmap-render draws it so too), and off again
    // for the next cube map, which has none.
    const std::string room = std::string(ENVMAP_SOURCE_DIR) + "/textures/room";
    start({"--size", "128x128"});
    const Frame frame = view(Part::Mirror, 128, 128, Camera{}.eye);
    const Image given = screenshot("given");

    int presses = 1;
    for (const std::string& folder : {sky, debug, sunsky, room}) {
        if (!load_cube_map(folder)) continue;
        key("c");
        ++presses;
        const Image shown = screenshot(fs::path(folder).filename().string());
        EXPECT_LT(test::psnr(shown, given), 30.0) << "C did not switch to " << folder;
        const Image expected = headless(frame, folder, fs::path(folder).filename().string());
        EXPECT_GE(test::psnr(shown, expected, reference::render(frame, cube_, normal_map_).mask), 40.0) << folder;
    }
    key("c");  // back to --cubemap
    EXPECT_EQ(test::psnr(screenshot("given-again"), given), test::psnr(given, given))
        << "after " << presses << " presses C is not back at --cubemap\nstdout: " << window_->out()
        << "\nstderr: " << window_->err();
    for (const std::string& folder : {sky, debug, sunsky, room}) {
        if (!load_cube_map(folder)) {
            EXPECT_NE(window_->err().find(folder), std::string::npos) << "C did not say why " << folder
                                                                       << " was passed over: " << window_->err();
        }
    }
    quit();
}

// F goes fullscreen (the framebuffer is the screen, the sphere still round), F11 comes back.
TEST_F(DesktopWindow, FAndF11ToggleFullscreen) {
    const test::Completed geometry = xdotool({"getdisplaygeometry"});
    int screen_width = 0, screen_height = 0;
    ASSERT_EQ(std::sscanf(geometry.out.c_str(), "%d %d", &screen_width, &screen_height), 2) << geometry.out;
    CubeMap white;
    white.faces.fill(solid_image(4, 4, 255, 255, 255));
    cube_ = white;
    test::write_cube_map(cube_dir(), kCubeMapLayouts[0], white);

    start({"--part", "1", "--size", "200x150"});
    key("f");
    Image full;
    ASSERT_TRUE(test::wait_until(
        [&] {
            full = screenshot("fullscreen");
            return full.width == screen_width && full.height == screen_height;
        },
        kPatience))
        << "fullscreen gave " << full.width << "x" << full.height << ", the screen is " << screen_width << "x"
        << screen_height;
    const Box box = bright_box(full);
    EXPECT_NEAR(double(box.width()) / box.height(), 1.0, 0.02) << box.width() << "x" << box.height();

    key("F11");
    Image windowed;
    ASSERT_TRUE(test::wait_until(
        [&] {
            windowed = screenshot("windowed");
            return windowed.width == 200 && windowed.height == 150;
        },
        kPatience))
        << "back from fullscreen: " << windowed.width << "x" << windowed.height;
    quit();
}

// Closing an interactive run with --screenshot saves the final frame.
TEST_F(DesktopWindow, EscWithScreenshotSavesTheFinalFrame) {
    const std::string shot = scratch_.file("final.png");
    start({"--part", "2", "--size", "192x144", "--eye=-1.5,0.5,2", "--screenshot", shot});
    quit();
    const Image image = load_or_fail(shot);
    dump(image, "final");
    expect_view(image, view(Part::Background, 192, 144, {-1.5f, 0.5f, 2.0f}), "final");
}

// Without a GL 3.3 core context the window says what it asked for and what the display gives, and
// exits with status 4. Mesa's MESA_GL_VERSION_OVERRIDE=3.0 makes such a display.
TEST_F(DesktopWindow, NoThreeThreeContextSaysWhatItGot) {
    const test::Completed run = test::run({ENVMAP_DESKTOP_EXE, "--cubemap", cube_dir(), "--normalmap",
                                           normal_map_path(), "--size", "64x64", "--frames", "1"},
                                          scratch_.path(), Seconds(30), {{"MESA_GL_VERSION_OVERRIDE", "3.0"}});
    if (run.status == 0) GTEST_SKIP() << "this GL driver is not Mesa: MESA_GL_VERSION_OVERRIDE changed nothing";
    EXPECT_EQ(run.status, 4) << run.err;
    EXPECT_EQ(run.err.rfind("envmap: no OpenGL 3.3 context: ", 0), 0u) << run.err;
    EXPECT_NE(run.err.find("OpenGL 3.3 core profile"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("GLFW reported: "), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("OpenGL 3.0"), std::string::npos) << "does not name what it got: " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
}

}  // namespace
}  // namespace envmap

// envmap-render --compare as a TA runs it. The pictures it is given come from the project's
// independent CPU reference (tests/render/reference.hpp), never from envmap-render itself: a match
// says that two different renderers agree on the view, and each mismatch is a real mistake in the
// picture (two faces swapped, a mirrored background, the wrong part).
//
// The figures are printed ("[ compare  ] ..."), to see how far each one is from the threshold.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/compare.hpp"
#include "core/exit.hpp"
#include "core/options.hpp"
#include "core/text_matchers.hpp"
#include "native/files.hpp"
#include "render/reference.hpp"
#include "support/process.hpp"
#include "support/test_support.hpp"

namespace envmap {
namespace {

namespace fs = std::filesystem;
using test::TempDir;
using Options = std::vector<std::string>;

using test::describe;
using test::run_render;

Options operator+(Options a, const Options& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

// The Frame that envmap-render makes of these scene options: parsed by the same core function, so
// that the reference gets the very same floats.
Frame frame_of(const Options& scene) {
    SceneOptions options;
    for (std::size_t i = 0; i + 1 < scene.size(); i += 2) {
        const Result<bool> applied = apply_scene_option({scene[i].substr(2), scene[i + 1], true}, options);  // "--part" -> part
        EXPECT_TRUE(applied && *applied) << scene[i] << " " << scene[i + 1];
    }
    return options.frame;
}

// The line of a comparison: "PSNR 41.27 dB, 0.35% of pixels more than 8 levels off (...): matches".
struct Line {
    double psnr = -1.0, off_percent = -1.0, left_out_percent = -1.0, threshold = -1.0;
    int subdivisions = 0;  // the level the reference was drawn at, when the line names one
    std::string verdict;
    // The second line's, on a picture that differs: the likely mistake's id, or "none known".
    std::string mistake;
    double mistake_psnr = -1.0;
};

// "likely mistake: ID: what (NN.N dB)" or "likely mistake: none known", after "PREFIX".
void parse_mistake(const std::string& text, Line& line) {
    static const std::regex format(R"(^likely mistake: (?:none known|([a-z0-9-]+): [^\n]+ \((inf|[\d.]+) dB\))\n$)");
    std::smatch m;
    EXPECT_TRUE(std::regex_match(text, m, format)) << "not a likely-mistake line: " << text;
    if (m.empty()) return;
    line.mistake = m[1].matched ? std::string(m[1]) : "none known";
    if (m[2].matched) line.mistake_psnr = m[2] == "inf" ? INFINITY : std::stod(m[2]);
}

Line parse_line(const std::string& all) {
    Line line;
    // A match is one line; a picture that differs has a second, its likely mistake.
    const std::size_t first_end = all.find('\n');
    const std::string out = first_end == std::string::npos ? all : all.substr(0, first_end + 1);
    const std::string rest = first_end == std::string::npos ? std::string() : all.substr(first_end + 1);
    const bool differs = out.find(": differs\n") != std::string::npos;
    EXPECT_EQ(std::count(all.begin(), all.end(), '\n'), differs ? 2 : 1) << "lines on stdout:\n" << all;
    if (differs) parse_mistake(rest, line);
    static const std::regex format(R"(^PSNR (inf|[\d.]+) dB, ([\d.]+)% of pixels more than 8 levels off \(([\d.]+)% left )"
                                   R"(out at the silhouette; threshold ([\d.]+) dB(?:; the reference's sphere at )"
                                   R"(subdivision (\d))?\): (matches|differs)\n$)");
    std::smatch m;
    EXPECT_TRUE(std::regex_match(out, m, format)) << "not a comparison line: " << out;
    if (m.empty()) return line;
    line.psnr = m[1] == "inf" ? INFINITY : std::stod(m[1]);
    line.off_percent = std::stod(m[2]);
    line.left_out_percent = std::stod(m[3]);
    line.threshold = std::stod(m[4]);
    line.subdivisions = m[5].matched ? std::stoi(m[5]) : 0;
    line.verdict = m[6];
    return line;
}

struct Textures {
    CubeMap cube_map;
    Image normal_map;
};

// textures/sky and textures/normalmap.png: what envmap-render uses without --cubemap/--normalmap.
const Textures& default_textures() {
    static const Textures textures = [] {
        Result<CubeMap> sky = load_cube_map(ENVMAP_SOURCE_DIR "/textures/sky");
        Result<Image> bumps = load_normal_map(ENVMAP_SOURCE_DIR "/textures/normalmap.png");
        EXPECT_TRUE(sky) << sky.error();
        EXPECT_TRUE(bumps) << bumps.error();
        return Textures{sky ? *sky : CubeMap{}, bumps ? *bumps : Image{}};
    }();
    return textures;
}

// A random cube map whose colour is a smooth random function of the direction, continuous across
// the face edges: three random waves per channel, 0.75 to 2 periods across the sphere. (Faces of
// random texels are no use here: the renderer filters across face edges and the reference clamps
// inside a face, so texel noise at the seams alone takes 64-texel faces below 35 dB.)
CubeMap smooth_random_cube_map(int size, std::uint32_t seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    struct Wave {
        glm::dvec3 k;
        double phase = 0, weight = 0;
    };
    std::array<std::array<Wave, 3>, 3> waves;
    for (auto& channel : waves)
        for (Wave& wave : channel) {
            glm::dvec3 k(0.0);
            while (glm::length(k) < 0.2) k = glm::dvec3(unit(random), unit(random), unit(random));
            wave.k = glm::normalize(k) * (1.5 + 1.25 * (unit(random) + 1.0)) * 3.14159;
            wave.phase = 3.14159 * unit(random);
            wave.weight = 0.5 + 0.25 * (unit(random) + 1.0);
        }
    CubeMap cube_map;
    for (int face = 0; face < kFaceCount; ++face) {
        Image image{size, size, std::vector<std::uint8_t>(std::size_t(size) * size * 4, 255)};
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                // The texel's direction: the GL spec's major-axis table backwards (row j is t).
                const double sc = 2.0 * (i + 0.5) / size - 1.0, tc = 2.0 * (j + 0.5) / size - 1.0;
                const std::array<glm::dvec3, kFaceCount> directions{
                    glm::dvec3(1, -tc, -sc), glm::dvec3(-1, -tc, sc), glm::dvec3(sc, 1, tc),
                    glm::dvec3(sc, -1, -tc), glm::dvec3(sc, -tc, 1),  glm::dvec3(-sc, -tc, -1)};
                const glm::dvec3 d = glm::normalize(directions[face]);
                for (int c = 0; c < 3; ++c) {
                    double value = 0.0, total = 0.0;
                    for (const Wave& wave : waves[c]) {
                        value += wave.weight * std::sin(glm::dot(wave.k, d) + wave.phase);
                        total += wave.weight;
                    }
                    image.rgba[(std::size_t(j) * size + i) * 4 + c] = std::uint8_t(std::lround(127.5 + 127.5 * value / total));
                }
            }
        cube_map.faces[face] = std::move(image);
    }
    return cube_map;
}

// A random smooth cube map (posx..negz) and a random normal map, in a folder.
struct RandomScene {
    TempDir dir;
    std::string cubemap = dir.file("sky");
    std::string normalmap = dir.file("bumps.png");
    Textures textures;
    explicit RandomScene(std::uint32_t seed) {
        textures.cube_map = smooth_random_cube_map(64, seed);
        textures.normal_map = test::random_normal_map(64, 32, seed + 1);
        test::write_cube_map(cubemap, kCubeMapLayouts[0], textures.cube_map);
        const Status written = write_png(normalmap, textures.normal_map);
        EXPECT_TRUE(written) << written.error();
    }
    Options options() const { return {"--cubemap", cubemap, "--normalmap", normalmap}; }
};

// The CPU reference's picture of the view, as a student's program would save it.
Image reference_picture(const Frame& frame, const Textures& textures) {
    return reference::render(frame, textures.cube_map, textures.normal_map).image;
}

std::string save(const TempDir& dir, const std::string& name, const Image& image) {
    const std::string path = dir.file(name);
    const Status written = write_png(path, image);
    EXPECT_TRUE(written) << written.error();
    return path;
}

Image mirrored_left_right(Image image) {
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width / 2; ++x)
            for (int c = 0; c < 4; ++c)
                std::swap(image.rgba[(std::size_t(y) * image.width + x) * 4 + c],
                          image.rgba[(std::size_t(y) * image.width + image.width - 1 - x) * 4 + c]);
    return image;
}

Options part(int n) { return {"--part", std::to_string(n)}; }

// The lines of a text, without their line breaks.
std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t end = text.find('\n', at);
        lines.push_back(text.substr(at, end == std::string::npos ? std::string::npos : end - at));
        at = end == std::string::npos ? text.size() : end + 1;
    }
    return lines;
}

// Runs a comparison and checks its form: one line on stdout, nothing on stderr, exit 0 with
// "matches" or 1 with "differs".
Line compare(const Options& args, int expected_status, const std::string& what) {
    const test::Completed run = run_render(args);
    EXPECT_EQ(run.status, expected_status) << what << ": " << describe(run);
    EXPECT_EQ(run.err, "") << what;
    const Line line = parse_line(run.out);
    EXPECT_EQ(line.verdict, expected_status == kExitOk ? "matches" : "differs") << what << ": " << run.out;
    std::printf("[ compare  ] %-46s %7.2f dB, %6.2f%% of pixels off: %s\n", what.c_str(), line.psnr, line.off_percent,
                line.verdict.c_str());
    return line;
}

// --- Matches: the same view from an independent renderer ---

TEST(CompareCli, CpuReferenceOfEveryPartMatchesWithTheDefaultTextures) {
    TempDir dir;
    for (int n = 1; n <= 4; ++n) {
        const Frame frame = frame_of(part(n));  // the default view: 512x512, eye 0,0,3
        const std::string picture = save(dir, "reference.png", reference_picture(frame, default_textures()));
        const Line line = compare(part(n) + Options{"--compare", picture}, kExitOk, "default view, part " + std::to_string(n));
        EXPECT_GE(line.psnr, default_min_psnr(Part(n)));
        EXPECT_EQ(line.threshold, n == 4 ? 30.0 : 35.0);
        EXPECT_LT(line.off_percent, 5.0);
        // The band: 2 px either side of a circle of radius 218.5 px, about 4 * 2 pi 218.5 pixels.
        EXPECT_NEAR(line.left_out_percent, 100.0 * 4 * 2 * 3.14159 * 218.5 / (512 * 512), 0.1);
    }
}

// The reference view that the README hands out to students (and the page's URL with the same names).
const Options kReadmeView{"--size", "512x512", "--eye", "1.9,0.45,2.0", "--target", "0,0,0", "--up", "0,1,0",
                             "--fovy", "45", "--near", "0.1", "--far", "10", "--subdivisions", "6"};

// The page's "Use the reference view" sets core/compare.hpp's kReferenceView: the README's view.
TEST(CompareCli, TheCoresReferenceViewIsTheReadmes) {
    std::string readme;
    for (std::size_t i = 0; i < kReadmeView.size(); i += 2)
        readme += (i ? " " : "") + kReadmeView[i] + "=" + kReadmeView[i + 1];
    EXPECT_EQ(std::string(envmap::kReferenceView), readme);
}

TEST(CompareCli, CpuReferenceOfEveryPartMatchesAtTheReadmesReferenceView) {
    TempDir dir;
    for (int n = 1; n <= 4; ++n) {
        const Frame frame = frame_of(part(n) + kReadmeView);
        const std::string picture = save(dir, "reference.png", reference_picture(frame, default_textures()));
        const Line line = compare(part(n) + kReadmeView + Options{"--compare", picture}, kExitOk,
                                  "reference view, part " + std::to_string(n));
        // Parts 1-3 with a wide margin; part 4's bumps turn the 8-bit filtering of the normal map
        // into differences (33 dB here), hence its own threshold.
        EXPECT_GE(line.psnr, n == 4 ? 32.0 : 45.0);
    }
    // Wrong at this view too: part 3's picture as part 4, and part 4 with its normal map upside down
    // (a student who did not flip it on upload): far below even part 4's threshold.
    const std::string part3 =
        save(dir, "part3.png", reference_picture(frame_of(part(3) + kReadmeView), default_textures()));
    const Line flat = compare(part(4) + kReadmeView + Options{"--compare", part3}, kExitDiffers,
                              "reference view, part 3 checked as part 4");
    EXPECT_LT(flat.psnr, 25.0);
    Textures upside_down = default_textures();
    flip_rows(upside_down.normal_map);
    const std::string unflipped =
        save(dir, "unflipped.png", reference_picture(frame_of(part(4) + kReadmeView), upside_down));
    const Line bumps = compare(part(4) + kReadmeView + Options{"--compare", unflipped}, kExitDiffers,
                               "reference view, part 4, normal map upside down");
    EXPECT_LT(bumps.psnr, 25.0);
}

TEST(CompareCli, CpuReferenceOfEveryPartMatchesWithARandomCubeMapOffCentre) {
    // Not square, and the sphere off the centre of the picture: its silhouette is an ellipse.
    const RandomScene scene(5);
    const Options view{"--size", "320x256", "--eye", "1.2,0.8,2.5", "--target", "0.3,0.1,0", "--fovy", "50"};
    TempDir dir;
    for (int n = 1; n <= 4; ++n) {
        const Frame frame = frame_of(part(n) + view);
        const std::string picture = save(dir, "reference.png", reference_picture(frame, scene.textures));
        const Line line = compare(part(n) + view + scene.options() + Options{"--compare", picture}, kExitOk,
                                  "random cube map, off centre, part " + std::to_string(n));
        EXPECT_GE(line.psnr, 40.0) << "smooth random faces leave more margin than the sky";
    }
}

// --- Differs: real mistakes ---

// A correct picture of a coarser sphere (the course's own mesh at subdivision 4 or 5) matches the
// reference view at 6: the reference is drawn again at those levels when the first comparison
// differs. A level-3 sphere still differs. (The wrong pictures below still differ, with it.)
TEST(CompareCli, ACoarserSphereMatchesTheReferenceViewAtSix) {
    TempDir dir;
    for (int n = 1; n <= 4; ++n) {
        for (int level : {3, 4, 5}) {
            const std::string what = "part " + std::to_string(n) + " at subdivision " + std::to_string(level);
            const std::string picture = dir.file("coarse.png");
            Options own = part(n) + kReadmeView;
            own[own.size() - 1] = std::to_string(level);  // --subdivisions, the view's last option
            ASSERT_EQ(own[own.size() - 2], "--subdivisions");
            const test::Completed drawn = run_render(own + Options{"--output", picture});
            ASSERT_EQ(drawn.status, kExitOk) << describe(drawn);
            const Line line = compare(part(n) + kReadmeView + Options{"--compare", picture}, level >= 4 ? kExitOk : kExitDiffers, what);
            if (level >= 4) {
                EXPECT_TRUE(line.subdivisions == 0 || line.subdivisions == level) << what;
            }
        }
    }
}

TEST(CompareCli, TwoFacesSwappedDiffer) {
    TempDir dir;
    const Frame frame = frame_of(part(3));
    for (const auto& [a, b] : {std::pair{0, 1}, std::pair{2, 3}, std::pair{4, 5}}) {
        Textures swapped = default_textures();
        std::swap(swapped.cube_map.faces[a], swapped.cube_map.faces[b]);
        const std::string picture = save(dir, "swapped.png", reference_picture(frame, swapped));
        const Line line = compare(part(3) + Options{"--compare", picture}, kExitDiffers,
                                  "part 3, faces " + std::to_string(a) + " and " + std::to_string(b) + " swapped");
        EXPECT_LT(line.psnr, 30.0);
    }
    // And with a random cube map, part 1: only the sphere's rims show +X and -X.
    const RandomScene scene(9);
    Textures swapped = scene.textures;
    std::swap(swapped.cube_map.faces[0], swapped.cube_map.faces[1]);
    const Options view{"--size", "256x256"};
    const std::string picture = save(dir, "swapped.png", reference_picture(frame_of(part(1) + view), swapped));
    compare(part(1) + view + scene.options() + Options{"--compare", picture}, kExitDiffers,
            "random cube map, part 1, +X and -X swapped");
}

TEST(CompareCli, MirroredBackgroundDiffers) {
    // The background mirrored left to right, the sphere as it should be (at the default view the
    // sphere is centred, so the mirrored picture's sphere pixels are just the sphere's).
    TempDir dir;
    for (int n : {2, 3}) {
        const Frame frame = frame_of(part(n));
        const Image right = reference_picture(frame, default_textures());
        const Image mirrored = mirrored_left_right(right);
        Image picture = right;
        const double radius = 256.0 * (1.0 / std::sqrt(8.0)) / std::tan(22.5 * 3.14159265358979 / 180.0);
        for (int y = 0; y < 512; ++y)
            for (int x = 0; x < 512; ++x)
                if (std::hypot(x + 0.5 - 256.0, y + 0.5 - 256.0) > radius)
                    std::copy_n(&mirrored.rgba[(std::size_t(y) * 512 + x) * 4], 4, &picture.rgba[(std::size_t(y) * 512 + x) * 4]);
        compare(part(n) + Options{"--compare", save(dir, "mirrored-background.png", picture)}, kExitDiffers,
                "part " + std::to_string(n) + ", background mirrored");
        compare(part(n) + Options{"--compare", save(dir, "mirrored.png", mirrored)}, kExitDiffers,
                "part " + std::to_string(n) + ", whole picture mirrored");
    }
}

TEST(CompareCli, WrongPartDiffers) {
    TempDir dir;
    for (const auto& [made, checked] : {std::pair{1, 3}, std::pair{2, 3}, std::pair{3, 4}, std::pair{4, 3}}) {
        const std::string picture = save(dir, "part.png", reference_picture(frame_of(part(made)), default_textures()));
        compare(part(checked) + Options{"--compare", picture}, kExitDiffers,
                "part " + std::to_string(made) + " checked as part " + std::to_string(checked));
    }
}

// --- The likely mistake: each named from a picture the CPU reference made with that mistake ---

struct MadeMistake {
    std::string id;
    int checked;  // the part checked
    Image picture;
    Options view{};  // beyond the part: the camera (a view that shows the mistake)
};

std::vector<MadeMistake> made_mistakes() {
    const Textures& right = default_textures();
    auto with = [&](int made, auto change, const reference::Mistaken& mistaken = {}) {
        Textures textures = right;
        change(textures);
        return reference::render(frame_of(part(made)), textures.cube_map, textures.normal_map, {}, mistaken).image;
    };
    auto same = [](Textures&) {};
    std::vector<MadeMistake> made;
    for (int n : {1, 3, 4}) {
        Image flipped = reference_picture(frame_of(part(n)), right);
        flip_rows(flipped);
        made.push_back({"flipped-vertically", n, flipped});
        made.push_back({"x-faces-swapped", n, with(n, [](Textures& t) { std::swap(t.cube_map.faces[0], t.cube_map.faces[1]); })});
        made.push_back({"faces-not-flipped", n, with(n, [](Textures& t) {
                            for (Image& face : t.cube_map.faces) flip_rows(face);
                        })});
    }
    // The view's rotation must not be the identity, or V and V^-1 agree: the README's reference view.
    const Options turned{"--eye", "1.9,0.45,2.0"};
    for (int n : {2, 3}) {
        Textures textures = right;
        made.push_back({"view-not-inverted", n,
                        reference::render(frame_of(part(n) + turned), textures.cube_map, textures.normal_map, {}, {true}).image,
                        turned});
    }
    made.push_back({"normal-lookup", 3, with(2, same)});  // part 2's picture, checked as part 3
    // The look-ups, each from the reference's own formula.
    auto mistaken = [](auto set) {
        reference::Mistaken m;
        set(m);
        return m;
    };
    for (int n : {3, 4}) {
        made.push_back({"eye-reversed", n, with(n, same, mistaken([](auto& m) { m.eye_reversed = true; }))});
        made.push_back({"reflect-arguments-swapped", n,
                        with(n, same, mistaken([](auto& m) { m.reflect_arguments_swapped = true; }))});
    }
    made.push_back({"normal-lookup", 4, with(4, same, mistaken([](auto& m) { m.normal_lookup = true; }))});
    made.push_back({"normal-map-not-rotated", 4, with(4, same, mistaken([](auto& m) { m.normal_map_not_rotated = true; }))});
    made.push_back({"normal-map-not-decoded", 4, with(4, same, mistaken([](auto& m) { m.normal_map_not_decoded = true; }))});
    for (const auto& [shown, checked] : {std::pair{1, 3}, std::pair{4, 3}, std::pair{5, 3}, std::pair{3, 4}, std::pair{2, 4},
                                         std::pair{3, 2}})
        made.push_back({"part-" + std::to_string(shown), checked, with(shown, same)});
    return made;
}

TEST(CompareCli, EachNamedMistakeIsNamedFromAPictureOfTheCpuReference) {
    TempDir dir;
    for (const MadeMistake& made : made_mistakes()) {
        const std::string what = made.id + ", checked as part " + std::to_string(made.checked);
        const Line line = compare(part(made.checked) + made.view + Options{"--compare", save(dir, "mistake.png", made.picture)},
                                  kExitDiffers, what);
        EXPECT_EQ(line.mistake, made.id) << what;
        EXPECT_GE(line.mistake_psnr, default_min_psnr(Part(made.checked))) << what;
        EXPECT_GT(line.mistake_psnr, line.psnr) << what << ": nearer the variant than the reference";
        std::printf("[ mistake  ] %-46s %7.2f dB from the variant\n", what.c_str(), line.mistake_psnr);
    }
}

TEST(CompareCli, APictureOfNoKnownMistakeSaysNoneKnown) {
    TempDir dir;
    for (int n : {2, 3}) {
        const Image mirrored = mirrored_left_right(reference_picture(frame_of(part(n)), default_textures()));
        const Line line = compare(part(n) + Options{"--compare", save(dir, "mirrored.png", mirrored)}, kExitDiffers,
                                  "part " + std::to_string(n) + ", mirrored left to right");
        EXPECT_EQ(line.mistake, "none known");
    }
}

TEST(CompareCli, AFolderIsCheckedPictureByPictureWithItsReport) {
    TempDir dir;
    const std::string folder = dir.file("class");
    fs::create_directories(folder);
    const Frame frame = frame_of(part(3));
    Image flipped = reference_picture(frame, default_textures());
    flip_rows(flipped);
    save(dir, "class/alice.png", reference_picture(frame, default_textures()));
    save(dir, "class/Bob.PNG", flipped);
    save(dir, "class/carol.png", solid_image(64, 64, 10, 20, 30));
    test::write_file(folder + "/dave.jpg", "not a picture");
    test::write_file(folder + "/notes.txt", "left alone");
    const std::string report = dir.file("report.csv");
    const test::Completed run = run_render(part(3) + Options{"--compare", folder, "--report", report});
    EXPECT_EQ(run.status, kExitDiffers) << describe(run);
    EXPECT_EQ(run.err, "");
    // In name order (Bob.PNG before alice.png: byte order), each line prefixed by its name.
    const std::vector<std::string> lines = lines_of(run.out);
    ASSERT_EQ(lines.size(), 5u) << run.out;
    EXPECT_EQ(lines[0].rfind("Bob.PNG: PSNR ", 0), 0u) << lines[0];
    EXPECT_CONTAINS(lines[0], ": differs");
    EXPECT_EQ(lines[1].rfind("Bob.PNG: likely mistake: flipped-vertically: ", 0), 0u) << lines[1];
    EXPECT_EQ(lines[2].rfind("alice.png: PSNR ", 0), 0u) << lines[2];
    EXPECT_CONTAINS(lines[2], ": matches");
    EXPECT_EQ(lines[3].rfind("carol.png: error: ", 0), 0u) << lines[3];
    EXPECT_CONTAINS(lines[3], "64x64");
    EXPECT_EQ(lines[4].rfind("dave.jpg: error: ", 0), 0u) << lines[4];
    const std::vector<std::string> rows = lines_of(test::read_file_or_die(report));
    ASSERT_EQ(rows.size(), 5u);
    EXPECT_EQ(rows[0], "file,psnr_db,off_percent,verdict,likely_mistake");
    EXPECT_TRUE(std::regex_match(rows[1], std::regex(R"(Bob\.PNG,\d+\.\d\d,\d+\.\d\d,differs,flipped-vertically)"))) << rows[1];
    EXPECT_TRUE(std::regex_match(rows[2], std::regex(R"(alice\.png,(inf|\d+\.\d\d),\d+\.\d\d,matches,)"))) << rows[2];
    EXPECT_EQ(rows[3], "carol.png,,,error,");
    EXPECT_EQ(rows[4], "dave.jpg,,,error,");

    // All matching: exit 0. A folder that is not there: exit 3, naming it.
    const std::string good = dir.file("good");
    fs::create_directories(good);
    save(dir, "good/one.png", reference_picture(frame, default_textures()));
    EXPECT_EQ(run_render(part(3) + Options{"--compare", good}).status, kExitOk);
    const test::Completed missing = run_render(part(3) + Options{"--compare", dir.file("nowhere") + "/"});
    EXPECT_EQ(missing.status, kExitBadInput) << describe(missing);
    EXPECT_CONTAINS(missing.err, "nowhere");
    // --diff and --output take one picture, not a folder.
    const test::Completed diff = run_render(part(3) + Options{"--compare", good, "--diff", dir.file("d.png")});
    EXPECT_EQ(diff.status, kExitBadOption);
    EXPECT_CONTAINS(diff.err, "--diff: needs --compare IMAGE.png, not a folder");
}

TEST(CompareCli, MinPsnrMovesTheThreshold) {
    TempDir dir;
    const std::string picture = save(dir, "reference.png", reference_picture(frame_of(part(2)), default_textures()));
    const Line strict = compare(part(2) + Options{"--compare", picture, "--min-psnr", "99.5"}, kExitDiffers,
                                "part 2, --min-psnr 99.5");
    EXPECT_EQ(strict.threshold, 99.5);
    EXPECT_GE(strict.psnr, kDefaultMinPsnr);
    Textures swapped = default_textures();
    std::swap(swapped.cube_map.faces[0], swapped.cube_map.faces[1]);
    const std::string wrong = save(dir, "swapped.png", reference_picture(frame_of(part(2)), swapped));
    const Line lax = compare(part(2) + Options{"--compare", wrong, "--min-psnr=10"}, kExitOk, "part 2 swapped, --min-psnr 10");
    EXPECT_LT(lax.psnr, kDefaultMinPsnr);
}

// --- The heat map ---

std::array<int, 4> pixel(const Image& image, int x, int y) {
    const std::size_t at = (std::size_t(y) * image.width + x) * 4;
    return {image.rgba[at], image.rgba[at + 1], image.rgba[at + 2], image.rgba[at + 3]};
}

TEST(CompareCli, DiffIsBlackWhereThePicturesAgreeAndBrightWhereASwappedFaceDiffers) {
    const RandomScene scene(21);
    const Options view = part(2) + Options{"--size", "256x256"};
    const Frame frame = frame_of(view);
    Textures swapped = scene.textures;
    std::swap(swapped.cube_map.faces[0], swapped.cube_map.faces[1]);  // +X and -X: the sphere's sides
    const Image right = reference_picture(frame, scene.textures), wrong = reference_picture(frame, swapped);
    TempDir dir;
    const std::string diff = dir.file("diff.png");
    compare(view + scene.options() + Options{"--compare", save(dir, "swapped.png", wrong), "--diff", diff}, kExitDiffers,
            "random cube map, part 2, +X and -X swapped");
    Result<Image> loaded = load_image(diff);
    ASSERT_TRUE(loaded) << loaded.error();
    const Image& heat = *loaded;
    ASSERT_EQ(heat.width, 256);
    ASSERT_EQ(heat.height, 256);

    // Sorted by what the swap did to each pixel (the two reference pictures, not the render).
    const std::vector<std::uint8_t> mask = comparison_mask(frame);
    int agree = 0, agree_dark = 0, differ = 0, differ_bright = 0, off = 0, off_lit = 0, band = 0, band_grey = 0;
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) {
            const std::array<int, 4> h = pixel(heat, x, y), a = pixel(right, x, y), b = pixel(wrong, x, y);
            EXPECT_EQ(h[3], 255);
            int swap_difference = 0;
            for (int c = 0; c < 3; ++c) swap_difference = std::max(swap_difference, std::abs(a[c] - b[c]));
            if (!mask[std::size_t(y) * 256 + x]) {
                ++band;
                band_grey += h[0] == h[1] && h[1] == h[2] && h[0] >= 48 && h[0] <= 112;
            } else if (swap_difference == 0) {
                ++agree;  // the render against the reference: a few levels at most, near black
                agree_dark += h[0] <= 64 && h[1] == 0 && h[2] == 0;
            } else if (swap_difference >= 100) {
                ++differ;  // white from 96 levels, and the render is within a few levels of the reference
                differ_bright += h[0] == 255 && h[1] == 255 && h[2] >= 160;
            } else if (swap_difference > 16) {
                ++off;  // at least red
                off_lit += h[0] >= 64;
            }
        }
    std::printf("[ diff     ] %d agreeing pixels (%d dark), %d far off (%d white), %d off (%d lit), %d in the band "
                "(%d grey)\n", agree, agree_dark, differ, differ_bright, off, off_lit, band, band_grey);
    EXPECT_GT(agree, 256 * 256 / 2) << "the background and the sphere's middle do not see +X or -X";
    EXPECT_GT(differ + off, 2000) << "the swap changed the sphere's sides";
    EXPECT_GT(differ, 500);
    EXPECT_GE(agree_dark, agree * 0.99);
    EXPECT_GE(differ_bright, differ * 0.99);
    EXPECT_GE(off_lit, off * 0.99);
    EXPECT_EQ(band_grey, band);
    EXPECT_EQ(pixel(heat, 2, 2), (std::array<int, 4>{pixel(heat, 2, 2)[0], 0, 0, 255})) << "the corner: background, agrees";
    EXPECT_LE(pixel(heat, 2, 2)[0], 32);
}

// --- Options and errors ---

TEST(CompareCli, OutputIsOptionalWithCompareAndBothMayBeGiven) {
    TempDir dir;
    const Options view = part(1) + Options{"--size", "96x64"};
    const std::string picture = save(dir, "reference.png", reference_picture(frame_of(view), default_textures()));
    const test::Completed alone = run_render(view + Options{"--compare", picture});
    EXPECT_EQ(alone.status, kExitOk) << describe(alone);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1) << "writes nothing";

    const std::string output = dir.file("render.png");
    const test::Completed both = run_render(view + Options{"--compare", picture, "--output", output});
    EXPECT_EQ(both.status, kExitOk) << describe(both);
    EXPECT_EQ(parse_line(both.out).verdict, "matches");
    Result<Image> written = load_image(output);
    ASSERT_TRUE(written) << written.error();
    EXPECT_EQ(written->width, 96);
    EXPECT_EQ(written->height, 64);
}

TEST(CompareCli, HelpDocumentsTheOptionsAndTheExitStatuses) {
    const test::Completed run = run_render({"--help"});
    EXPECT_EQ(run.status, 0) << describe(run);
    for (const char* needle : {"--compare IMAGE.png", "--diff DIFF.png", "--min-psnr DB", "default 35", "30 for part 4", "1 to 100",
                               "2 px", "1 differs", "0 done (with --compare: matches", "3 bad input file",
                               "--compare DIR", "--report FILE.csv", "likely mistake", "file,psnr_db,off_percent,verdict,likely_mistake"})
        EXPECT_CONTAINS(run.out, needle);
}

// A failure: the status, one line on stderr that names the culprit, nothing on stdout, no files.
void expect_failure(const Options& args, int status, std::initializer_list<std::string> needles,
                    const std::vector<std::string>& not_written = {}, const test::Environment& env = {}) {
    const test::Completed run = run_render(args, env);
    EXPECT_EQ(run.status, status) << describe(run);
    ASSERT_FALSE(run.err.empty()) << describe(run);
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "exactly one line on stderr:\n" << run.err;
    EXPECT_EQ(run.err.rfind("envmap-render: ", 0), 0u) << run.err;
    for (const std::string& needle : needles) EXPECT_CONTAINS(run.err, needle);
    EXPECT_EQ(run.out, "") << "nothing on stdout";
    for (const std::string& path : not_written) EXPECT_FALSE(fs::exists(path)) << path << " was written";
}

TEST(CompareCliErrors, SizeMismatchNamesBothSizes) {
    TempDir dir;
    const std::string picture =
        save(dir, "small.png", reference_picture(frame_of(part(3) + Options{"--size", "256x192"}), default_textures()));
    const std::string output = dir.file("out.png"), diff = dir.file("diff.png");
    expect_failure(part(3) + Options{"--compare", picture, "--output", output, "--diff", diff}, kExitBadInput,
                   {picture, "256x192", "512x512"}, {output, diff});
}

TEST(CompareCliErrors, NotAnImageIsRefusedBeforeRendering) {
    TempDir dir;
    const std::string text = dir.file("submission.png");
    test::write_file(text, "<html>404</html>\n");
    const std::string output = dir.file("out.png");
    // With no shaders to be found: the picture is refused before the renderer would need them.
    expect_failure(part(3) + Options{"--compare", text, "--output", output}, kExitBadInput, {text, "not a PNG, JPEG or Radiance .hdr"},
                   {output}, {{"ENVMAP_SHADER_DIR", dir.file("no-shaders")}});
    test::write_file(text, "");
    expect_failure(part(3) + Options{"--compare", text}, kExitBadInput, {text, "empty file"});
    expect_failure(part(3) + Options{"--compare", dir.file("missing.png")}, kExitBadInput,
                   {dir.file("missing.png"), "cannot open"});
}

TEST(CompareCliErrors, BadOptions) {
    TempDir dir;
    const std::string picture = save(dir, "p.png", reference_picture(frame_of(part(1) + Options{"--size", "32x32"}),
                                                                     default_textures()));
    const Options view = part(1) + Options{"--size", "32x32", "--compare", picture};
    for (const char* value : {"0", "0.5", "100.5", "1e9", "abc", "nan", "-40"})
        expect_failure(view + Options{"--min-psnr=" + std::string(value)}, kExitBadOption,
                       {"--min-psnr", "1 to 100", value});
    expect_failure(view + Options{"--min-psnr"}, kExitBadOption, {"--min-psnr", "missing value"});
    expect_failure(part(1) + Options{"--output", dir.file("o.png"), "--min-psnr", "40"}, kExitBadOption,
                   {"--min-psnr", "needs --compare"}, {dir.file("o.png")});
    expect_failure(part(1) + Options{"--output", dir.file("o.png"), "--diff", dir.file("d.png")}, kExitBadOption,
                   {"--diff", "needs --compare"}, {dir.file("o.png"), dir.file("d.png")});
    expect_failure(part(1), kExitBadOption, {"--output", "required", "--compare"});
    expect_failure(part(1) + Options{"--compare"}, kExitBadOption, {"--compare", "missing value"});
    expect_failure(view + Options{"--diff", picture}, kExitBadOption, {"--diff", "must not overwrite", picture});
    expect_failure(view + Options{"--diff", dir.file("no-such-folder/d.png")}, kExitBadInput,
                   {dir.file("no-such-folder/d.png")});
}

}  // namespace
}  // namespace envmap

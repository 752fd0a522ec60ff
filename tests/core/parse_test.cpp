// Parsing of command-line and URL values, splitting argv, and applying scene options.
#include <algorithm>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/options.hpp"
#include "core/parse.hpp"
#include "core/text_matchers.hpp"

namespace envmap {
namespace {

TEST(ParseFloat, AcceptsDecimalNumbers) {
    const std::pair<const char*, float> cases[] = {
        {"0", 0.0f},   {"-1", -1.0f},   {"+2.5", 2.5f}, {"1e3", 1000.0f}, {"-2.5E-2", -0.025f},
        {".5", 0.5f},  {"5.", 5.0f},    {"45", 45.0f},  {"-0", -0.0f},    {"3.0e+1", 30.0f},
    };
    for (const auto& [text, value] : cases) {
        Result<float> parsed = parse_float(text);
        ASSERT_TRUE(parsed) << text << ": " << parsed.error();
        EXPECT_FLOAT_EQ(*parsed, value) << text;
    }
}

TEST(ParseFloat, RefusesWhatIsNotAFiniteNumber) {
    for (const char* text : {"", " ", "a", "1a", "1.2.3", "--1", "1e", "e5", ".", "nan", "inf", "-inf", "1e999",
                             "-1e999", " 1", "1 ", "0x10", "1,5"}) {
        Result<float> parsed = parse_float(text);
        EXPECT_FALSE(parsed) << "\"" << text << "\" parsed as " << (parsed ? *parsed : 0.0f);
        if (!parsed) { EXPECT_CONTAINS(parsed.error(), "expected a number, got \"" + std::string(text) + "\""); }
    }
}

TEST(ParseInt, AcceptsWholeNumbersInRange) {
    EXPECT_EQ(parse_int("0", 0, 8).value(), 0);
    EXPECT_EQ(parse_int("8", 0, 8).value(), 8);
    EXPECT_EQ(parse_int("-3", -5, 5).value(), -3);
    EXPECT_EQ(parse_int("+4", 0, 8).value(), 4);
}

TEST(ParseInt, RefusesOutOfRangeAndNonIntegers) {
    for (const char* text : {"9", "-1", "2147483648", "-2147483649", "99999999999999999999999"}) {
        Result<int> parsed = parse_int(text, 0, 8);
        EXPECT_FALSE(parsed) << text;
        if (!parsed) { EXPECT_CONTAINS(parsed.error(), std::string("\"") + text + "\""); }
    }
    Result<int> out_of_range = parse_int("9", 0, 8);
    ASSERT_FALSE(out_of_range);
    EXPECT_CONTAINS(out_of_range.error(), "from 0 to 8");
    for (const char* text : {"", "1.5", "1e2", "three", " 3", "3 ", "0x3", "--3", "+", "-", "+-3", "3-"}) {
        Result<int> parsed = parse_int(text, 0, 8);
        EXPECT_FALSE(parsed) << text;
        if (!parsed) { EXPECT_CONTAINS(parsed.error(), "expected a whole number"); }
    }
    // The full int range is usable, and one past it is not.
    EXPECT_EQ(parse_int("2147483647", 0, 2147483647).value(), 2147483647);
    EXPECT_EQ(parse_int("-2147483648", -2147483647 - 1, 0).value(), -2147483647 - 1);
    EXPECT_FALSE(parse_int("2147483648", 0, 2147483647));
}

TEST(Split, PiecesBetweenSeparatorsNoneForEmptyAndNoTrailingEmptyPiece) {
    using Pieces = std::vector<std::string_view>;
    EXPECT_EQ(split("a\n\nb", '\n'), (Pieces{"a", "", "b"}));
    EXPECT_EQ(split("part=3\neye=0,0,3\n", '\n'), (Pieces{"part=3", "eye=0,0,3"}));
    EXPECT_EQ(split("\nx", '\n'), (Pieces{"", "x"}));
    EXPECT_EQ(split("--part=3 --size=8x8", ' '), (Pieces{"--part=3", "--size=8x8"}));
    EXPECT_TRUE(split("", ' ').empty());
}

TEST(ParseVec3, AcceptsNegativesAndExponents) {
    Result<glm::vec3> v = parse_vec3("-1.5,2e-3,+3E2");
    ASSERT_TRUE(v) << v.error();
    EXPECT_FLOAT_EQ(v->x, -1.5f);
    EXPECT_FLOAT_EQ(v->y, 0.002f);
    EXPECT_FLOAT_EQ(v->z, 300.0f);
    v = parse_vec3("-1.2,0.8,2.5");
    ASSERT_TRUE(v) << v.error();
    EXPECT_EQ(*v, glm::vec3(-1.2f, 0.8f, 2.5f));
    v = parse_vec3("0,-0,-1e-3");
    ASSERT_TRUE(v) << v.error();
    EXPECT_FLOAT_EQ(v->z, -0.001f);
}

TEST(ParseVec3, RefusesMalformedVectors) {
    for (const char* text : {"1,2", "1,2,3,4", "a,b,c", "1,,2", "nan,0,0", "1e999,0,0", "", ",", ",,", "1,2,",
                             ",1,2", "1;2;3", "1 2 3", "(1,2,3)", "1,2,3,", "0,inf,0", "1,2,-"}) {
        Result<glm::vec3> v = parse_vec3(text);
        EXPECT_FALSE(v) << "\"" << text << "\"";
        if (!v) { EXPECT_EQ(v.error(), "expected three numbers x,y,z, got \"" + std::string(text) + "\""); }
    }
}

TEST(ParseVec3, QuotesLongOrOddInputSafely) {
    const std::string long_text(200, '7');
    Result<glm::vec3> v = parse_vec3(long_text);
    ASSERT_FALSE(v);
    EXPECT_LT(v.error().size(), 120u) << "a long value is cut short in the message";
    EXPECT_CONTAINS(v.error(), "...\"");
    v = parse_vec3(std::string("1,\n2,\x1b[31m3", 11));
    ASSERT_FALSE(v);
    EXPECT_EQ(v.error().find('\n'), std::string::npos) << "still one line";
    EXPECT_EQ(v.error().find('\x1b'), std::string::npos) << "no terminal escapes";
}

TEST(ParseSize, AcceptsWidthByHeight) {
    Result<Size> size = parse_size("64x32");
    ASSERT_TRUE(size) << size.error();
    EXPECT_EQ(size->width, 64);
    EXPECT_EQ(size->height, 32);
    size = parse_size("1X8192");
    ASSERT_TRUE(size) << size.error();
    EXPECT_EQ(size->width, 1);
    EXPECT_EQ(size->height, 8192);
}

TEST(ParseSize, RefusesBadSizes) {
    for (const char* text : {"", "64", "x64", "64x", "0x10", "10x0", "-64x32", "8193x1", "1x8193", "64x32x1",
                             "64*32", "axb", "64.5x32", "99999999999x1"}) {
        Result<Size> size = parse_size(text);
        EXPECT_FALSE(size) << "\"" << text << "\"";
        if (!size) {
            EXPECT_CONTAINS(size.error(), "WIDTHxHEIGHT");
            EXPECT_CONTAINS(size.error(), std::string("\"") + text + "\"");
        }
    }
    Result<Size> too_big = parse_size("8193x1");
    ASSERT_FALSE(too_big);
    EXPECT_CONTAINS(too_big.error(), "8192");
}

TEST(ParsePart, AcceptsOneToSix) {
    EXPECT_EQ(parse_part("1").value(), Part::Sphere);
    EXPECT_EQ(parse_part("2").value(), Part::Background);
    EXPECT_EQ(parse_part("3").value(), Part::Mirror);
    EXPECT_EQ(parse_part("4").value(), Part::BumpMirror);
    EXPECT_EQ(parse_part("5").value(), Part::Glass);
    EXPECT_EQ(parse_part("6").value(), Part::Lit);
    for (const char* text : {"0", "7", "-1", "", "three", "3.0", "P3"}) {
        Result<Part> part = parse_part(text);
        EXPECT_FALSE(part) << text;
        if (!part) {
            EXPECT_CONTAINS(part.error(), std::string("unknown part \"") + text + "\"");
            EXPECT_CONTAINS(part.error(), "1, 2, 3 or 4");
            EXPECT_CONTAINS(part.error(), "5 (the glass sphere) or 6 (the environment as light)");
        }
    }
}

TEST(ParseFloatInRange, TakesTheRangeWithItsEndsAndNamesItOtherwise) {
    EXPECT_EQ(parse_float("1", 1.0f, 3.0f).value(), 1.0f);
    EXPECT_EQ(parse_float("3", 1.0f, 3.0f).value(), 3.0f);
    EXPECT_EQ(parse_float("2.25", 1.0f, 3.0f).value(), 2.25f);
    EXPECT_EQ(parse_float("0.2", 0.0f, 0.2f).value(), 0.2f);
    for (const char* text : {"0.999", "3.001", "-2", "", "abc", "nan", "inf", "1e39"}) {
        Result<float> value = parse_float(text, 1.0f, 3.0f);
        EXPECT_FALSE(value) << text;
        if (!value) {
            EXPECT_CONTAINS(value.error(), "from 1 to 3");
            EXPECT_CONTAINS(value.error(), std::string("\"") + text + "\"");
        }
    }
    Result<float> small = parse_float("0.3", 0.0f, 0.2f);
    ASSERT_FALSE(small);
    EXPECT_CONTAINS(small.error(), "from 0 to 0.2");
}

TEST(ParseBool, AcceptsTheUsualSpellings) {
    for (const char* text : {"1", "true", "on", "yes"}) EXPECT_TRUE(parse_bool(text).value()) << text;
    for (const char* text : {"0", "false", "off", "no"}) EXPECT_FALSE(parse_bool(text).value()) << text;
    Result<bool> bad = parse_bool("maybe");
    ASSERT_FALSE(bad);
    EXPECT_CONTAINS(bad.error(), "\"maybe\"");
    EXPECT_CONTAINS(bad.error(), "on or off");
}

TEST(PartNames, AreTheWeekSevenExercises) {
    EXPECT_STREQ(part_code(Part::Sphere), "W07P1");
    EXPECT_STREQ(part_code(Part::BumpMirror), "W07P4");
    EXPECT_STREQ(part_title(Part::Mirror), "mirror sphere");
    EXPECT_STREQ(part_code(Part::Glass), "Glass");
    EXPECT_STREQ(part_title(Part::Glass), "glass sphere");
}

// --- split_arguments ---

Result<std::vector<Argument>> split(std::vector<const char*> args) {
    args.insert(args.begin(), "envmap-render");
    return split_arguments(int(args.size()), args.data(), {"--help"});
}

TEST(SplitArguments, SeparateAndJoinedValuesWithNegativeComponents) {
    for (const auto& args : {std::vector<const char*>{"--eye", "-1,2,3"}, std::vector<const char*>{"--eye=-1,2,3"}}) {
        Result<std::vector<Argument>> split_args = split(args);
        ASSERT_TRUE(split_args) << split_args.error();
        ASSERT_EQ(split_args->size(), 1u);
        EXPECT_EQ((*split_args)[0].name, "eye");
        EXPECT_EQ((*split_args)[0].value, "-1,2,3");
        EXPECT_TRUE((*split_args)[0].has_value);
    }
}

TEST(SplitArguments, KeepsOrderFlagsAndEqualsInValues) {
    Result<std::vector<Argument>> args =
        split({"--part", "4", "--help", "--output=a=b.png", "--size", "64x32", "--eye=", "--target", "-0.5,-1e-2,0"});
    ASSERT_TRUE(args) << args.error();
    ASSERT_EQ(args->size(), 6u);
    EXPECT_EQ((*args)[0].name, "part");
    EXPECT_EQ((*args)[0].value, "4");
    EXPECT_EQ((*args)[1].name, "help");
    EXPECT_FALSE((*args)[1].has_value);
    EXPECT_EQ((*args)[2].name, "output");
    EXPECT_EQ((*args)[2].value, "a=b.png") << "only the first = splits";
    EXPECT_EQ((*args)[3].value, "64x32");
    EXPECT_EQ((*args)[4].name, "eye");
    EXPECT_TRUE((*args)[4].has_value);
    EXPECT_EQ((*args)[4].value, "");
    EXPECT_EQ((*args)[5].value, "-0.5,-1e-2,0");
}

TEST(SplitArguments, MissingValueNamesTheOption) {
    // Last, or followed by another option: no value, which apply_scene_option reports by name.
    for (const auto& argv : {std::vector<const char*>{"--part", "3", "--eye"},
                             std::vector<const char*>{"--eye", "--part", "3"}}) {
        Result<std::vector<Argument>> args = split(argv);
        ASSERT_TRUE(args) << args.error();
        const auto eye = std::find_if(args->begin(), args->end(), [](const Argument& a) { return a.name == "eye"; });
        ASSERT_NE(eye, args->end());
        EXPECT_FALSE(eye->has_value);
        SceneOptions options;
        Result<bool> applied = apply_scene_option(*eye, options);
        ASSERT_FALSE(applied);
        EXPECT_EQ(applied.error(), "--eye: missing value");
    }
}

TEST(SplitArguments, AnUnknownOptionDoesNotSwallowTheNextOption) {
    // "--verbose --part 3": --verbose is an option without a value, and --part keeps its 3, so
    // that the shell can say "--verbose: unknown option" instead of blaming "3".
    Result<std::vector<Argument>> args = split({"--verbose", "--part", "3"});
    ASSERT_TRUE(args) << args.error();
    ASSERT_EQ(args->size(), 2u);
    EXPECT_EQ((*args)[0].name, "verbose");
    EXPECT_FALSE((*args)[0].has_value);
    EXPECT_EQ((*args)[1].name, "part");
    EXPECT_EQ((*args)[1].value, "3");
}

TEST(SplitArguments, StrayPositionalArgument) {
    for (const char* stray : {"mirror.png", "-", "-e", "--", "3"}) {
        Result<std::vector<Argument>> args = split({"--part", "3", stray});
        ASSERT_FALSE(args) << stray;
        EXPECT_CONTAINS(args.error(), "unexpected argument \"" + std::string(stray) + "\"");
    }
}

TEST(SplitArguments, NothingAtAll) {
    Result<std::vector<Argument>> args = split({});
    ASSERT_TRUE(args);
    EXPECT_TRUE(args->empty());
}

// --- apply_scene_option and validate_scene ---

// `name` as the command line spells it ("--eye"); the core takes it bare.
Result<bool> apply(SceneOptions& options, const std::string& name, const std::string& value) {
    return apply_scene_option(Argument{name.substr(2), value, true}, options);
}

TEST(ApplySceneOption, SetsTheFrame) {
    SceneOptions options;
    EXPECT_TRUE(apply(options, "--part", "4").value());
    EXPECT_TRUE(apply(options, "--size", "64x32").value());
    EXPECT_TRUE(apply(options, "--eye", "-1.2,0.8,2.5").value());
    EXPECT_TRUE(apply(options, "--target", "0,0.5,0").value());
    EXPECT_TRUE(apply(options, "--up", "0,0,1").value());
    EXPECT_TRUE(apply(options, "--fovy", "60").value());
    EXPECT_TRUE(apply(options, "--near", "0.5").value());
    EXPECT_TRUE(apply(options, "--far", "50").value());
    EXPECT_TRUE(apply(options, "--subdivisions", "3").value());
    EXPECT_TRUE(apply(options, "--cubemap", "my sky").value());
    EXPECT_TRUE(apply(options, "--normalmap", "bumps.jpg").value());
    const Frame& frame = options.frame;
    EXPECT_EQ(frame.part, Part::BumpMirror);
    EXPECT_EQ(frame.width, 64);
    EXPECT_EQ(frame.height, 32);
    EXPECT_EQ(frame.camera.eye, glm::vec3(-1.2f, 0.8f, 2.5f));
    EXPECT_EQ(frame.camera.target, glm::vec3(0, 0.5f, 0));
    EXPECT_EQ(frame.camera.up, glm::vec3(0, 0, 1));
    EXPECT_EQ(frame.camera.fovy_degrees, 60.0f);
    EXPECT_EQ(frame.camera.near_plane, 0.5f);
    EXPECT_EQ(frame.camera.far_plane, 50.0f);
    EXPECT_EQ(frame.subdivisions, 3);
    EXPECT_EQ(options.cubemap, "my sky");
    EXPECT_EQ(options.normalmap, "bumps.jpg");
}

TEST(ApplySceneOption, SetsTheGlassAndTheSurface) {
    SceneOptions options;
    EXPECT_TRUE(apply(options, "--part", "5").value());
    EXPECT_TRUE(apply(options, "--ior", "2.4").value());
    EXPECT_TRUE(apply(options, "--dispersion", "0.15").value());
    EXPECT_TRUE(apply(options, "--fresnel", "off").value());
    EXPECT_TRUE(apply(options, "--roughness", "0.35").value());
    EXPECT_TRUE(apply(options, "--mipmaps", "on").value());
    const Frame& frame = options.frame;
    EXPECT_EQ(frame.part, Part::Glass);
    EXPECT_EQ(frame.ior, 2.4f);
    EXPECT_EQ(frame.dispersion, 0.15f);
    EXPECT_FALSE(frame.fresnel);
    EXPECT_EQ(frame.roughness, 0.35f);
    EXPECT_TRUE(frame.mipmaps);
    EXPECT_TRUE(validate_scene(options));
    // As the page hands them over: fresnel=1, mipmaps=0.
    EXPECT_TRUE(apply(options, "--fresnel", "1").value());
    EXPECT_TRUE(apply(options, "--mipmaps", "0").value());
    EXPECT_TRUE(options.frame.fresnel);
    EXPECT_FALSE(options.frame.mipmaps);
}

TEST(ApplySceneOption, GlassAndSurfaceValuesNameTheirRange) {
    const std::tuple<const char*, const char*, const char*> cases[] = {
        {"--ior", "0.9", "from 1 to 3"},          {"--ior", "3.1", "from 1 to 3"},
        {"--ior", "x", "from 1 to 3"},            {"--dispersion", "-0.1", "from 0 to 0.2"},
        {"--dispersion", "0.21", "from 0 to 0.2"}, {"--roughness", "1.01", "from 0 to 1"},
        {"--roughness", "-0", "from 0 to 1"},     {"--fresnel", "sometimes", "on or off"},
        {"--mipmaps", "yes please", "on or off"},
    };
    for (const auto& [name, value, range] : cases) {
        SceneOptions options;
        Result<bool> applied = apply(options, name, value);
        if (std::string(value) == "-0") {  // -0 is 0, inside the range
            EXPECT_TRUE(applied) << applied.error();
            continue;
        }
        ASSERT_FALSE(applied) << name << " " << value;
        EXPECT_EQ(applied.error().rfind(std::string(name) + ": ", 0), 0u) << applied.error();
        EXPECT_CONTAINS(applied.error(), range);
        EXPECT_CONTAINS(applied.error(), value);
    }
}

TEST(ValidateScene, IorMinusDispersionMustBeAtLeastOne) {
    SceneOptions options;
    options.frame.ior = 1.1f, options.frame.dispersion = 0.2f;
    Status status = validate_scene(options);
    ASSERT_FALSE(status);
    EXPECT_EQ(status.error().rfind("--ior and --dispersion: ", 0), 0u) << status.error();
    EXPECT_CONTAINS(status.error(), "at least 1");
    EXPECT_CONTAINS(status.error(), "1.1 - 0.2 = 0.9");
    for (const auto& [ior, dispersion] : {std::pair{1.05f, 0.05f}, std::pair{1.2f, 0.2f}, std::pair{1.0f, 0.0f},
                                          std::pair{3.0f, 0.2f}}) {
        options.frame.ior = ior, options.frame.dispersion = dispersion;
        EXPECT_TRUE(validate_scene(options)) << ior << " - " << dispersion << " is 1 or more";
    }
    options.frame.ior = 1.0f, options.frame.dispersion = 0.001f;
    EXPECT_FALSE(validate_scene(options));
}

TEST(ApplySceneOption, DefaultsAreTheIssues) {
    const SceneOptions options;
    EXPECT_EQ(options.frame.width, 512);
    EXPECT_EQ(options.frame.height, 512);
    EXPECT_EQ(options.frame.subdivisions, 6);
    EXPECT_TRUE(options.cubemap.empty());
    EXPECT_TRUE(options.normalmap.empty());
}

TEST(ApplySceneOption, LeavesOtherOptionsToTheShell) {
    SceneOptions options;
    Result<bool> applied = apply(options, "--output", "x.png");
    ASSERT_TRUE(applied);
    EXPECT_FALSE(*applied);
    applied = apply(options, "--colour", "red");
    ASSERT_TRUE(applied);
    EXPECT_FALSE(*applied);
}

TEST(ApplySceneOption, BadValuesNameTheOptionAndTheValue) {
    const std::pair<const char*, const char*> cases[] = {
        {"--part", "7"},       {"--size", "64"},        {"--eye", "1,2"},         {"--target", "a,b,c"},
        {"--up", "1,,2"},      {"--fovy", "0"},         {"--fovy", "180"},        {"--fovy", "-10"},
        {"--near", "0"},       {"--near", "-1"},        {"--far", "x"},           {"--subdivisions", "9"},
        {"--subdivisions", "-1"}, {"--subdivisions", "2.5"}, {"--eye", "nan,0,0"},
        {"--base-color", "1,1"}, {"--base-color", "1,1.5,0"}, {"--base-color", "-0.1,0,0"}, {"--metallic", "2"},
        {"--lighting", "ambient"}, {"--sh-window", "hann"}, {"--furnace", "maybe"},
        {"--room", "1,1,1,0,0,0"}, {"--room", "-1,-1,-1,1,1"}, {"--room", "-1,-1,-1,-1,1,1"}, {"--room", "a,b,c,d,e,f"},
        {"--probe", "1,2"},
    };
    for (const auto& [name, value] : cases) {
        SceneOptions options;
        Result<bool> applied = apply(options, name, value);
        ASSERT_FALSE(applied) << name << " " << value;
        EXPECT_EQ(applied.error().rfind(std::string(name) + ": ", 0), 0u) << applied.error();
        EXPECT_CONTAINS(applied.error(), value);
    }
    SceneOptions options;
    Result<bool> empty = apply(options, "--cubemap", "");
    ASSERT_FALSE(empty);
    EXPECT_EQ(empty.error(), "--cubemap: empty path");
    Result<bool> no_value = apply_scene_option(Argument{"eye", "", false}, options);
    ASSERT_FALSE(no_value);
    EXPECT_EQ(no_value.error(), "--eye: missing value");
}

TEST(ApplySceneOption, ABadValueLeavesTheFrameAsItWas) {
    SceneOptions options;
    ASSERT_FALSE(apply(options, "--eye", "1,2"));
    EXPECT_EQ(options.frame.camera.eye, glm::vec3(0, 0, 3));
    ASSERT_FALSE(apply(options, "--part", "7"));
    EXPECT_EQ(options.frame.part, Part::Mirror);
}

// --room: a box with each far corner above its near one; the probe, the eye and the unit sphere at
// the origin inside it, each refused naming the options.
TEST(ValidateScene, TheRoomHoldsTheProbeTheEyeAndTheSphere) {
    SceneOptions options;
    ASSERT_TRUE(apply(options, "--room", "-3,-2,-4,4,3,3.5"));
    EXPECT_TRUE(options.frame.room.on);
    EXPECT_EQ(options.frame.room.max, glm::vec3(4, 3, 3.5));
    EXPECT_TRUE(validate_scene(options));
    const std::pair<std::vector<std::pair<const char*, const char*>>, std::vector<const char*>> cases[] = {
        {{{"--probe", "4.5,0,0"}}, {"--probe and --room", "the probe must be inside the room"}},
        {{{"--eye", "0,0,3.75"}}, {"--eye and --room", "the eye must be inside the room"}},
        {{{"--room", "-0.5,-2,-4,4,3,3.5"}, {"--eye", "0,0,3"}}, {"--room", "the sphere (radius 1, at the origin) must be inside"}},
    };
    for (const auto& [changes, words] : cases) {
        SceneOptions changed = options;
        for (const auto& [name, value] : changes) ASSERT_TRUE(apply(changed, name, value)) << name;
        const Status status = validate_scene(changed);
        ASSERT_FALSE(status) << changes[0].first;
        for (const char* word : words) EXPECT_CONTAINS(status.error(), word);
    }
    ASSERT_TRUE(apply(options, "--room", "off"));
    EXPECT_FALSE(options.frame.room.on);
    ASSERT_TRUE(apply(options, "--probe", "9,9,9"));
    EXPECT_TRUE(validate_scene(options)) << "without a room the probe is not used";
}

TEST(ValidateScene, TheMoonNeitherTouchesTheSphereNorHoldsTheEye) {
    SceneOptions options;
    ASSERT_TRUE(apply(options, "--moon", "1.6,0.6,1.2,0.4"));
    EXPECT_TRUE(options.frame.moon.on);
    EXPECT_EQ(options.frame.moon.centre, glm::vec3(1.6f, 0.6f, 1.2f));
    EXPECT_FLOAT_EQ(options.frame.moon.radius, 0.4f);
    EXPECT_TRUE(validate_scene(options));
    EXPECT_EQ(option_value(*find_option("moon"), options), "1.6,0.6,1.2,0.4");
    for (const char* bad : {"1,2,3,0", "1,2,3,-1", "1,2,3", "1,2,3,4,5", "a,b,c,d", "1,2,3,nan"}) {
        SceneOptions refused = options;
        const Result<bool> applied = apply_scene_option({"moon", bad, true}, refused);
        ASSERT_FALSE(applied) << bad;
        EXPECT_CONTAINS(applied.error(), "--moon: expected four numbers x,y,z,r");
        EXPECT_EQ(refused.frame.moon.centre, options.frame.moon.centre) << "the last good value stays";
    }
    const std::pair<std::vector<std::pair<const char*, const char*>>, std::vector<const char*>> cases[] = {
        {{{"--moon", "0,0,1.3,0.4"}}, {"--moon and the mirror sphere overlap", "more than 1 + R = 1.4 from the origin, not 1.3"}},
        {{{"--moon", "0,0,3.2,0.5"}}, {"--moon and --eye", "the eye must be outside the moon"}},
        {{{"--room", "-4,-4,-4,4,4,4"}}, {"--moon and --room", "a cube map at infinity"}},
        {{{"--part", "6"}, {"--grid", "on"}}, {"--moon and --grid"}},
        {{{"--dynamic-size", "8"}}, {"--dynamic-size", "16 to 2048"}},
        {{{"--dynamic-faces-per-frame", "7"}}, {"--dynamic-faces-per-frame", "1 to 6"}},
    };
    for (const auto& [changes, words] : cases) {
        SceneOptions changed = options;
        Status status = Ok{};
        for (const auto& [name, value] : changes) {
            Result<bool> applied = apply(changed, name, value);
            if (!applied) status = Error{applied.error()};
        }
        if (status) status = validate_scene(changed);
        ASSERT_FALSE(status) << changes[0].first;
        for (const char* word : words) EXPECT_CONTAINS(status.error(), word);
    }
    ASSERT_TRUE(apply(options, "--moon", "off"));
    EXPECT_FALSE(options.frame.moon.on);
    EXPECT_EQ(option_value(*find_option("moon"), options), "off");
}

TEST(ValidateScene, RefusesCamerasWithoutAFrame) {
    SceneOptions options;
    EXPECT_TRUE(validate_scene(options));

    SceneOptions at_target;
    at_target.frame.camera.eye = at_target.frame.camera.target;
    Status status = validate_scene(at_target);
    ASSERT_FALSE(status);
    EXPECT_CONTAINS(status.error(), "--eye");

    SceneOptions up_along_sight;
    up_along_sight.frame.camera.up = {0, 0, -2};
    status = validate_scene(up_along_sight);
    ASSERT_FALSE(status);
    EXPECT_CONTAINS(status.error(), "--up");

    SceneOptions zero_up;  // lookAt would divide by zero: the picture would be NaN
    zero_up.frame.camera.up = {0, 0, 0};
    status = validate_scene(zero_up);
    ASSERT_FALSE(status);
    EXPECT_CONTAINS(status.error(), "--up");

    SceneOptions oblique_up;  // not perpendicular to the line of sight, but not along it: fine
    oblique_up.frame.camera.up = {0, 1, 5};
    EXPECT_TRUE(validate_scene(oblique_up));

    SceneOptions planes;
    planes.frame.camera.near_plane = 5.0f;
    planes.frame.camera.far_plane = 5.0f;
    status = validate_scene(planes);
    ASSERT_FALSE(status);
    EXPECT_CONTAINS(status.error(), "--near");
}

}  // namespace
}  // namespace envmap

// The options of exposure, tone map and debug view (--exposure, --tonemap, --view; the page's
// exposure=, tonemap=, view=), when a frame is tone mapped, and the face view's colours.
#include <set>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "core/frame.hpp"
#include "core/options.hpp"
#include "core/text_matchers.hpp"

namespace envmap {
namespace {

// `name` as the command line spells it ("--view"); the core takes it bare.
Result<bool> apply(SceneOptions& options, const std::string& name, const std::string& value) {
    return apply_scene_option(Argument{name.substr(2), value, true}, options);
}

TEST(ToneAndViewOptions, DefaultsAreNoExposureAutoAndShaded) {
    const Frame frame;
    EXPECT_EQ(frame.exposure, 0.0f);
    EXPECT_EQ(frame.tonemap, Tonemap::Auto);
    EXPECT_EQ(frame.view, View::Shaded);
}

TEST(ToneAndViewOptions, SetTheFrame) {
    SceneOptions options;
    EXPECT_TRUE(apply(options, "--exposure", "-2.5").value());
    EXPECT_TRUE(apply(options, "--tonemap", "reinhard").value());
    EXPECT_TRUE(apply(options, "--view", "face").value());
    EXPECT_EQ(options.frame.exposure, -2.5f);
    EXPECT_EQ(options.frame.tonemap, Tonemap::Reinhard);
    EXPECT_EQ(options.frame.view, View::Face);
    const std::tuple<const char*, Tonemap> tonemaps[] = {
        {"aces", Tonemap::Aces}, {"reinhard", Tonemap::Reinhard}, {"clamp", Tonemap::Clamp}};
    for (const auto& [text, tonemap] : tonemaps) {
        EXPECT_TRUE(apply(options, "--tonemap", text).value());
        EXPECT_EQ(options.frame.tonemap, tonemap) << text;
        EXPECT_EQ(std::string(tonemap_name(tonemap)), text);
    }
    const std::tuple<const char*, View> views[] = {
        {"shaded", View::Shaded}, {"direction", View::Direction}, {"face", View::Face}, {"uv", View::Uv}};
    for (const auto& [text, view] : views) {
        EXPECT_TRUE(apply(options, "--view", text).value());
        EXPECT_EQ(options.frame.view, view) << text;
        EXPECT_EQ(std::string(view_name(view)), text);
    }
    EXPECT_TRUE(apply(options, "--exposure", "16").value());
    EXPECT_TRUE(apply(options, "--exposure", "-16").value());
    EXPECT_EQ(options.frame.exposure, kMinExposure);
}

TEST(ToneAndViewOptions, BadValuesNameTheOptionAndWhatItTakes) {
    const std::tuple<const char*, const char*, const char*> cases[] = {
        {"--exposure", "16.5", "from -16 to 16"}, {"--exposure", "-17", "from -16 to 16"},
        {"--exposure", "bright", "from -16 to 16"}, {"--tonemap", "filmic", "aces, reinhard or clamp"},
        {"--tonemap", "ACES", "aces, reinhard or clamp"}, {"--tonemap", "auto", "aces, reinhard or clamp"},
        {"--view", "normals", "shaded, direction, face or uv"}, {"--view", "", "shaded, direction, face or uv"},
    };
    for (const auto& [name, value, expected] : cases) {
        SceneOptions options;
        Result<bool> applied = apply(options, name, value);
        ASSERT_FALSE(applied) << name << " " << value;
        EXPECT_EQ(applied.error().rfind(std::string(name) + ": ", 0), 0u) << applied.error();
        EXPECT_CONTAINS(applied.error(), expected);
        EXPECT_CONTAINS(applied.error(), "\"" + std::string(value) + "\"");
        EXPECT_EQ(applied.error().find('\n'), std::string::npos) << applied.error();
    }
    SceneOptions options;
    Result<bool> missing = apply_scene_option(Argument{"view", "", false}, options);
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error(), "--view: missing value");
    // A control character in the value stays out of the one-line message.
    Result<bool> odd = apply(options, "--tonemap", "ac\nes");
    ASSERT_FALSE(odd);
    EXPECT_EQ(odd.error().find('\n'), std::string::npos) << odd.error();
}

TEST(ToneAndViewOptions, UvOnlyInPartFour) {
    for (int part = 1; part <= kPartCount; ++part) {
        SceneOptions options;
        options.frame.part = Part(part);
        options.frame.view = View::Uv;
        const Status valid = validate_scene(options);
        if (part == 4) {
            EXPECT_TRUE(valid) << valid.error();
            continue;
        }
        ASSERT_FALSE(valid) << "part " << part;
        EXPECT_EQ(valid.error(), "--view: uv shows the normal map's coordinates, which only part 4 has");
        for (View other : {View::Shaded, View::Direction, View::Face}) {
            options.frame.view = other;
            EXPECT_TRUE(validate_scene(options)) << "part " << part << " " << view_name(other);
        }
    }
}

TEST(ToneAndViewOptions, HelpNamesThem) {
    const std::string help = scene_options_help();
    for (const char* text : {"--exposure EV", "--tonemap", "aces, reinhard or clamp", "--view", "direction", "face", "uv"})
        EXPECT_CONTAINS(help, text);
}

TEST(ToneMapped, HdrAlwaysEightBitOnlyWhenAsked) {
    Frame frame;
    EXPECT_TRUE(tone_mapped(frame, true));
    EXPECT_FALSE(tone_mapped(frame, false));
    EXPECT_EQ(effective_tonemap(frame), Tonemap::Aces);
    frame.exposure = 0.5f;
    EXPECT_TRUE(tone_mapped(frame, false));
    frame.exposure = 0.0f;
    frame.tonemap = Tonemap::Clamp;
    EXPECT_TRUE(tone_mapped(frame, false));
    EXPECT_EQ(effective_tonemap(frame), Tonemap::Clamp);
}

TEST(FaceViewColour, SixDistinctColoursExactInEightBits) {
    std::set<std::tuple<int, int, int>> seen;
    for (int face = 0; face < 6; ++face) {
        const glm::vec3 colour = face_view_colour(face);
        int bytes[3];
        for (int c = 0; c < 3; ++c) {
            const float scaled = colour[c] * 255.0f;
            bytes[c] = int(scaled + 0.5f);
            EXPECT_NEAR(scaled, float(bytes[c]), 1e-3f) << "face " << face << " channel " << c;
            EXPECT_EQ(bytes[c] % 51, 0) << "face " << face << " channel " << c << ": a multiple of 0.2";
        }
        seen.insert({bytes[0], bytes[1], bytes[2]});
        // Legible: no two channels-apart colours look alike; every colour has a channel of at least 0.8.
        EXPECT_GE(std::max(colour.r, std::max(colour.g, colour.b)), 0.8f) << "face " << face;
    }
    EXPECT_EQ(seen.size(), 6u);
    // Faces are far apart: every pair differs by at least 0.4 in some channel.
    for (int a = 0; a < 6; ++a)
        for (int b = a + 1; b < 6; ++b) {
            const glm::vec3 d = glm::abs(face_view_colour(a) - face_view_colour(b));
            EXPECT_GE(std::max(d.r, std::max(d.g, d.b)), 0.4f) << a << " and " << b;
        }
    EXPECT_EQ(face_view_colour(-1), glm::vec3(0.0f));
    EXPECT_EQ(face_view_colour(6), glm::vec3(0.0f));
}

}  // namespace
}  // namespace envmap

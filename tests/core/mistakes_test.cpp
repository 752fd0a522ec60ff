// The catalogue of named mistakes (core/mistakes.hpp): its ids, which part each belongs to, what
// each variant changes, and how the likely one is chosen. That each is named from a picture of the
// CPU reference is tests/cli/compare_cli_test.cpp's.
#include <algorithm>
#include <cctype>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/mistakes.hpp"
#include "support/test_support.hpp"

namespace envmap {
namespace {

TEST(Mistakes, TheCatalogueHasTheIssuesIdsOnceEach) {
    std::set<std::string> ids;
    for (const Mistake& mistake : mistake_catalogue()) {
        EXPECT_TRUE(ids.insert(mistake.id).second) << mistake.id << " twice";
        EXPECT_NE(std::string(mistake_text(mistake).what), "") << mistake.id;
        EXPECT_NE(std::string(mistake_text(mistake).hint), "") << mistake.id;
        EXPECT_EQ(find_mistake(mistake.id), &mistake);
    }
    for (const char* id : {"flipped-vertically", "x-faces-swapped", "faces-not-flipped", "view-not-inverted", "normal-lookup",
                           "eye-reversed", "reflect-arguments-swapped", "normal-map-not-rotated", "normal-map-not-decoded",
                           "part-1", "part-2", "part-3", "part-4", "part-5"})
        EXPECT_TRUE(ids.count(id)) << id;
    EXPECT_EQ(find_mistake("no-such-mistake"), nullptr);
}

TEST(Mistakes, EachPartHasItsOwnFirstAndNotItsOwnPart) {
    for (int n = 1; n <= kPartCount; ++n) {
        const std::vector<const Mistake*> list = mistakes_for(Part(n));
        for (const Mistake* mistake : list) EXPECT_NE(std::string(mistake->id), "part-" + std::to_string(n));
        bool seen_part = false;
        for (const Mistake* mistake : list) {
            const bool is_part = std::string(mistake->id).rfind("part-", 0) == 0;
            EXPECT_FALSE(seen_part && !is_part) << mistake->id << " after a part-N: it would lose a tie it should win";
            seen_part = seen_part || is_part;
        }
    }
    auto has = [](Part part, const char* id) {
        for (const Mistake* mistake : mistakes_for(part))
            if (std::string(mistake->id) == id) return true;
        return false;
    };
    EXPECT_TRUE(has(Part::Mirror, "normal-lookup"));
    EXPECT_FALSE(has(Part::Sphere, "normal-lookup")) << "part 1 is looked up with the normal";
    EXPECT_FALSE(has(Part::Sphere, "view-not-inverted")) << "part 1 has no background";
    EXPECT_TRUE(has(Part::Background, "view-not-inverted"));
}

TEST(Mistakes, EachVariantChangesWhatItSays) {
    Frame frame;
    frame.part = Part::Mirror;
    EXPECT_EQ(mistake_frame(*find_mistake("part-5"), frame).part, Part::Glass);
    EXPECT_EQ(mistake_frame(*find_mistake("x-faces-swapped"), frame).part, Part::Mirror);

    CubeMap cube_map;
    for (int face = 0; face < kFaceCount; ++face) {
        cube_map.faces[face] = solid_image(2, 2, std::uint8_t(face), 0, 0);
        cube_map.faces[face].rgba[0] = 200;  // the top-left texel marks the face's top row
    }
    const CubeMap swapped = mistake_cube_map(*find_mistake("x-faces-swapped"), cube_map);
    EXPECT_EQ(swapped.faces[0].rgba[4], 1);
    EXPECT_EQ(swapped.faces[1].rgba[4], 0);
    EXPECT_EQ(swapped.faces[2].rgba, cube_map.faces[2].rgba);
    const CubeMap upside_down = mistake_cube_map(*find_mistake("faces-not-flipped"), cube_map);
    for (int face = 0; face < kFaceCount; ++face) {
        EXPECT_EQ(upside_down.faces[face].rgba[0], face) << "the top row is the old bottom row";
        EXPECT_EQ(upside_down.faces[face].rgba[8], 200);
    }

    Image picture = solid_image(1, 2, 0, 0, 0);
    picture.rgba[0] = 7;
    change_picture(*find_mistake("flipped-vertically"), picture);
    EXPECT_EQ(picture.rgba[4], 7);

    // view-not-inverted: M_tex from V's own rotation; with a view that is a pure rotation R, the
    // mistaken M_tex is R where the right one is R^T (both times the same P^-1).
    DrawDescription description;
    const glm::mat4 rotation(glm::vec4(0, 0, -1, 0), glm::vec4(0, 1, 0, 0), glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, 0, 1));
    description.uniforms.view = rotation;
    description.uniforms.projection = glm::mat4(1.0f);
    change_description(*find_mistake("view-not-inverted"), description);
    for (int column = 0; column < 3; ++column)
        for (int row = 0; row < 3; ++row) EXPECT_EQ(description.uniforms.texture_matrix[column][row], rotation[column][row]);
    EXPECT_EQ(description.uniforms.texture_matrix[3], glm::vec4(0.0f)) << "the last column stays zero";
}

// Each look-up mistake's MISTAKE value is shaders/mistakes.frag's MISTAKE_<ID>, and mistakes.wgsl's
// (its WebGPU twin); neither file has another.
TEST(Mistakes, TheShadersOfTheLookUpMistakesDefineEachOnceWithTheCoresValue) {
    const std::string text = test::read_file_or_die(std::string(ENVMAP_SOURCE_DIR) + "/shaders/mistakes.frag");
    const std::string wgsl = test::read_file_or_die(std::string(ENVMAP_SOURCE_DIR) + "/shaders/mistakes.wgsl");
    int defined = 0, constants = 0;
    for (std::size_t at = text.find("#define MISTAKE_"); at != std::string::npos; at = text.find("#define MISTAKE_", at + 1))
        ++defined;
    for (std::size_t at = wgsl.find("const MISTAKE_"); at != std::string::npos; at = wgsl.find("const MISTAKE_", at + 1))
        ++constants;
    int shaders = 0;
    for (const Mistake& mistake : mistake_catalogue()) {
        if (mistake.kind != MistakeKind::Shader) continue;
        ++shaders;
        std::string name = std::string("MISTAKE_") + mistake.id;
        std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return c == '-' ? '_' : char(std::toupper(c)); });
        const std::string line = "#define " + name + " " + std::to_string(mistake.shader) + " ";
        EXPECT_NE(text.find(line), std::string::npos) << "mistakes.frag lacks \"" << line << "\"";
        const std::string constant = "const " + name + ": i32 = " + std::to_string(mistake.shader) + ";";
        EXPECT_NE(wgsl.find(constant), std::string::npos) << "mistakes.wgsl lacks \"" << constant << "\"";
        const std::string envmap = test::read_file_or_die(std::string(ENVMAP_SOURCE_DIR) + "/shaders/envmap.frag");
        const std::string shader = mistake_shader(mistake, envmap, text);
        const std::string seam = "#define MISTAKE " + std::to_string(mistake.shader) + "\n#line 2 1\n";
        EXPECT_EQ(shader.find(seam), envmap.find("\nvoid main()") + 1) << "envmap.frag's declarations, then the seam";
        EXPECT_EQ(shader.substr(shader.find(seam) + seam.size()), text.substr(text.find('\n') + 1)) << "then mistakes.frag";
        EXPECT_EQ(shader.find("rotate_to_normal(vec3 n"), envmap.find("rotate_to_normal(vec3 n")) << "envmap.frag's, once";
    }
    EXPECT_EQ(defined, shaders) << "a MISTAKE_ in mistakes.frag that the catalogue does not know";
    EXPECT_EQ(constants, shaders) << "a MISTAKE_ in mistakes.wgsl that the catalogue does not know";
}

TEST(Mistakes, TheNearestVariantIsNamedWhenItPassesAndBeatsTheReference) {
    const Mistake* a = find_mistake("normal-lookup");
    const Mistake* b = find_mistake("part-2");
    const std::vector<VariantScore> tie{{a, 40.00}, {b, 40.03}};
    EXPECT_EQ(likely_mistake(tie, 20.0, 35.0)->mistake, a) << "a tie goes to the earlier (the part's own)";
    const std::vector<VariantScore> clear{{a, 38.0}, {b, 44.0}};
    EXPECT_EQ(likely_mistake(clear, 20.0, 35.0)->mistake, b);
    EXPECT_EQ(likely_mistake(clear, 20.0, 45.0), nullptr) << "below the threshold";
    EXPECT_EQ(likely_mistake(clear, 44.0, 35.0), nullptr) << "no nearer than the reference";
    EXPECT_EQ(likely_mistake({}, 20.0, 35.0), nullptr);
    EXPECT_EQ(likely_mistake_line(nullptr), "likely mistake: none known");
    const VariantScore score{find_mistake("x-faces-swapped"), 41.26};
    EXPECT_EQ(likely_mistake_line(&score),
              "likely mistake: x-faces-swapped: +X and -X are exchanged (the course's cm_left and cm_right) (41.3 dB)");
}

}  // namespace
}  // namespace envmap

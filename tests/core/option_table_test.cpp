// The option table (core/options.def): every shell's options come from it, each declared once.
// - each option's value written by option_value reads back to the same scene, and view_options reads
//   back to the same frame;
// - the rules between options, once for every shell: an interactive change moves the pair's other
//   value, an explicit one that contradicts is refused and changes nothing;
// - --help has a line for every option, with its default;
// - the README's tables name every option, and nothing that is not one.
#include <algorithm>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/options.hpp"
#include "core/text_matchers.hpp"
#include "core/viewer.hpp"
#include "support/test_support.hpp"

namespace envmap {
namespace {

// A scene whose every option is away from its default.
SceneOptions unusual_scene() {
    SceneOptions scene;
    for (const auto& [name, value] :
         {std::pair{"part", "5"}, {"size", "320x200"}, {"eye", "1.5,-0.25,2"}, {"target", "0.5,0,0"}, {"up", "0,0,1"},
          {"fovy", "30"}, {"near", "0.25"}, {"far", "20"}, {"cubemap", "pictures/room"}, {"normalmap", "bumps.png"},
          {"subdivisions", "3"}, {"ior", "1.7"}, {"dispersion", "0.05"}, {"fresnel", "off"}, {"roughness", "0.4"},
          {"mipmaps", "on"}, {"exposure", "-1.5"}, {"tonemap", "reinhard"}, {"view", "face"},
          {"base-color", "0.25,0.5,1"}, {"metallic", "0.75"}, {"lighting", "specular"}, {"furnace", "on"},
          {"sh-window", "hanning"}, {"grid", "on"}, {"room", "-3,-2,-4,4,3.5,5"}, {"probe", "0.5,-0.25,0.125"},
          {"moon", "2,0.5,-1.25,0.375"}, {"dynamic-size", "128"}, {"dynamic-faces-per-frame", "2"}}) {
        Result<bool> applied = apply_scene_option(Argument{name, value, true}, scene);
        EXPECT_TRUE(applied && *applied) << name << "=" << value;
    }
    return scene;
}

TEST(OptionTable, EveryOptionsValueReadsBackToTheSameScene) {
    const SceneOptions unusual = unusual_scene();
    int options = 0;
    for (const OptionSpec& option : kSceneOptions) {
        SCOPED_TRACE(option.name);
        ++options;
        const std::string value = option_value(option, unusual);
        EXPECT_NE(value, option_value(option, SceneOptions{})) << "the test scene has every option off its default";
        SceneOptions copy;
        Result<bool> applied = apply_scene_option(Argument{option.name, value, true}, copy);
        ASSERT_TRUE(applied && *applied) << value;
        EXPECT_EQ(option_value(option, copy), value);
        EXPECT_EQ(find_option(option.name), &option);
    }
    EXPECT_EQ(options, 30);
    EXPECT_EQ(find_option("output"), nullptr) << "a shell's own option is not a scene option";
}

TEST(OptionTable, TheViewsOptionsReadBackToTheSameFrame) {
    EXPECT_EQ(view_options(SceneOptions{}),
              "--part=3 --size=512x512 --eye=0,0,3 --target=0,0,0 --up=0,1,0 --fovy=45 --near=0.1 --far=10 "
              "--subdivisions=6");
    const SceneOptions unusual = unusual_scene();
    const std::string line = view_options(unusual);
    EXPECT_CONTAINS(line, "--ior=1.7 --dispersion=0.05 --fresnel=off --roughness=0.4 --mipmaps=on --exposure=-1.5 "
                          "--tonemap=reinhard --view=face");
    EXPECT_EQ(line.find("cubemap"), std::string::npos) << "paths are the reader's own";
    SceneOptions back;
    std::istringstream words(line);
    for (std::string word; words >> word;) {
        const std::size_t equals = word.find('=');
        ASSERT_TRUE(apply_scene_option(Argument{word.substr(2, equals - 2), word.substr(equals + 1), true}, back)) << word;
    }
    back.cubemap = unusual.cubemap, back.normalmap = unusual.normalmap;
    EXPECT_EQ(view_options(back), line);
    for (const OptionSpec& option : kSceneOptions) EXPECT_EQ(option_value(option, back), option_value(option, unusual)) << option.name;
}

TEST(OptionTable, AnInteractiveChangeMovesThePairsOtherValueAnExplicitOneIsRefused) {
    SceneOptions scene;
    scene.frame.part = Part::Glass;
    ASSERT_TRUE(change_option(scene, "dispersion", "0.15", Change::Explicit));
    // Explicit (the command line, the address): refused, and nothing changes.
    SceneOptions explicit_scene = scene;
    Status refused = change_option(explicit_scene, "ior", "1.1", Change::Explicit, OptionSyntax::Address);
    ASSERT_FALSE(refused);
    EXPECT_CONTAINS(refused.error(), "ior and dispersion: ior - dispersion must be at least 1");
    EXPECT_EQ(explicit_scene.frame.ior, 1.5f);
    // Interactive (a key, a slider): the ior wins, the dispersion comes down to 0.1.
    ASSERT_TRUE(change_option(scene, "ior", "1.1", Change::Interactive));
    EXPECT_EQ(scene.frame.ior, 1.1f);
    EXPECT_NEAR(scene.frame.dispersion, 0.1f, 1e-6f);
    ASSERT_TRUE(change_option(scene, "dispersion", "0.2", Change::Interactive));
    EXPECT_NEAR(scene.frame.ior, 1.2f, 1e-6f);
    // The same rule through the viewer's call, which the page uses, and its typed setter, which the
    // desktop's keys use.
    Viewer viewer(scene.frame, false);
    ASSERT_TRUE(viewer.change("ior", "1.05", OptionSyntax::Address));
    EXPECT_NEAR(viewer.frame().dispersion, 0.05f, 1e-6f);
    ASSERT_TRUE(viewer.set_ior(1.02f));
    EXPECT_NEAR(viewer.frame().dispersion, 0.02f, 1e-6f);
    // A bad value is named in the shell's syntax and leaves the frame alone.
    Status bad = viewer.change("ior", "4", OptionSyntax::Address);
    ASSERT_FALSE(bad);
    EXPECT_CONTAINS(bad.error(), "ior: ");
    EXPECT_NEAR(viewer.frame().ior, 1.02f, 1e-6f);
    EXPECT_FALSE(viewer.change("cubemap", "textures/debug", OptionSyntax::Address)) << "not a setting of the view";
}

TEST(OptionTable, UvIsPartFoursOnlyInEveryShell) {
    SceneOptions scene;
    scene.frame.part = Part::BumpMirror;
    ASSERT_TRUE(change_option(scene, "view", "uv", Change::Explicit));
    // Explicit: part 3 with uv is refused.
    SceneOptions explicit_scene = scene;
    Status refused = change_option(explicit_scene, "part", "3", Change::Explicit);
    ASSERT_FALSE(refused);
    EXPECT_CONTAINS(refused.error(), "--view: uv shows the normal map's coordinates, which only part 4 has");
    // Interactive: the part changes, and the view goes back to shaded; asking for uv in part 3 is refused.
    ASSERT_TRUE(change_option(scene, "part", "3", Change::Interactive));
    EXPECT_EQ(scene.frame.view, View::Shaded);
    EXPECT_FALSE(change_option(scene, "view", "uv", Change::Interactive));
    Viewer viewer;
    ASSERT_TRUE(viewer.set_part(4));
    ASSERT_TRUE(viewer.change("view", "uv", OptionSyntax::Address));
    ASSERT_TRUE(viewer.set_part(2));
    EXPECT_EQ(viewer.frame().view, View::Shaded) << "the desktop's key 2 and the page's part 2 alike";
}

TEST(OptionTable, HelpHasALineForEveryOptionWithItsDefault) {
    const std::string help = scene_options_help();
    for (const OptionSpec& option : kSceneOptions) {
        SCOPED_TRACE(option.name);
        EXPECT_TRUE(std::regex_search(help, std::regex("(^|\n)  --" + std::string(option.name) + " "))) << help;
    }
    EXPECT_CONTAINS(help, "(default 0,0,3)");
    EXPECT_CONTAINS(help, "(default 1.5)");
    std::istringstream lines(help);
    for (std::string line; std::getline(lines, line);) EXPECT_LE(line.size(), 96u) << line;
}

// The names in the first column of the README's table that starts with `header`: `name` words.
std::set<std::string> readme_names(const std::string& readme, const std::string& header) {
    std::set<std::string> names;
    const std::size_t at = readme.find(header);
    EXPECT_NE(at, std::string::npos) << header;
    if (at == std::string::npos) return names;
    std::istringstream rows(readme.substr(at));
    std::string row;
    std::getline(rows, row);  // the header
    std::getline(rows, row);  // | --- |
    static const std::regex name("`(?:--)?([a-z][a-z-]*)");
    while (std::getline(rows, row) && row.rfind("|", 0) == 0) {
        const std::string first = row.substr(1, row.find('|', 1) - 1);
        for (std::sregex_iterator it(first.begin(), first.end(), name), end; it != end; ++it) names.insert((*it)[1]);
    }
    return names;
}

TEST(OptionTable, TheReadmesTablesNameEveryOptionAndNoOther) {
    const std::string readme = test::read_file_or_die(std::string(ENVMAP_SOURCE_DIR) + "/README.md");
    const std::set<std::string> address = readme_names(readme, "| parameter | example | meaning |");
    const std::set<std::string> command_line = readme_names(readme, "| option | range (default) | meaning |");
    const std::set<std::string> page_only = {"animate", "backend", "side-by-side"};  // src/web/main.cpp's apply_setting
    for (const OptionSpec& option : kSceneOptions)
        EXPECT_TRUE(address.count(option.name)) << option.name << " is not in README's table of URL parameters";
    for (const std::string& name : address)
        EXPECT_TRUE(find_option(name) || page_only.count(name)) << "README's URL parameter " << name << " is no option";
    EXPECT_FALSE(command_line.empty());
    for (const std::string& name : command_line)
        EXPECT_TRUE(find_option(name)) << "README's option --" << name << " is no option";
}

}  // namespace
}  // namespace envmap

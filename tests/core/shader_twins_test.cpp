// The shader twins kept in step: shaders/envmap.vert, envmap.frag, prefilter.frag, envmap.wgsl and
// prefilter.wgsl read as text and checked against the core's tables (core/shader_interface.hpp):
// - every MODE_*, TONEMAP_* and VIEW_* constant, in both languages, with the core's value, and none
//   that the core does not have;
// - envmap.wgsl's struct Uniforms: DrawUniforms's fields in order, with their types, at the byte
//   offsets WGSL's alignment rules give them, and the struct's size;
// - the GLSL uniforms the GL renderer sets, declared with their types, and no others;
// - envmap.wgsl's bindings, at the numbers web/webgpu.js binds;
// - the helpers both languages define, and the part markers the page's listings go by.
// Each drift is one line that names the file and the constant, field, uniform or helper; the last
// tests drift a copy of each file on purpose and check that it is named.
#include <algorithm>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/shader_interface.hpp"
#include "support/test_support.hpp"

namespace envmap {
namespace {

using Problems = std::vector<std::string>;

std::string shader(const std::string& name) {
    return test::read_file_or_die(std::string(ENVMAP_SOURCE_DIR) + "/shaders/" + name);
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::string without_comment(const std::string& line) {
    const std::size_t at = line.find("//");
    return at == std::string::npos ? line : line.substr(0, at);
}

// The constants a file defines: GLSL `#define NAME 3`, WGSL `const NAME: i32 = 3;`.
struct Defined {
    std::string name;
    int value;
};
std::vector<Defined> constants_of(const std::string& text, bool wgsl) {
    static const std::regex glsl_define(R"(^#define ((?:MODE|TONEMAP|VIEW|LIGHTING|DFG)_\w+) (-?\d+)\b)");
    static const std::regex wgsl_const(R"(^const ((?:MODE|TONEMAP|VIEW|LIGHTING|DFG)_\w+): i32 = (-?\d+);)");
    std::vector<Defined> found;
    std::smatch m;
    for (const std::string& line : lines_of(text))
        if (std::regex_search(line, m, wgsl ? wgsl_const : glsl_define)) found.push_back({m[1], std::stoi(m[2])});
    return found;
}

// Each of the core's constants that `text` does not define.
void check_every_constant(const std::string& file, const std::string& text, bool wgsl, Problems& problems) {
    const std::vector<Defined> defined = constants_of(text, wgsl);
    for (const ShaderConstant& constant : kShaderConstants)
        if (std::none_of(defined.begin(), defined.end(), [&](const Defined& d) { return d.name == constant.name; }))
            problems.push_back(file + ": constant " + constant.name + " is not defined (the core's value is " +
                               std::to_string(constant.value) + ")");
}

// The constants the file defines, each with the core's value; `every`: and each of the core's.
// (A GLSL stage defines those it uses, and the two stages between them every one.)
void check_constants(const std::string& file, const std::string& text, bool wgsl, Problems& problems, bool every = true) {
    if (every) check_every_constant(file, text, wgsl, problems);
    const std::vector<Defined> defined = constants_of(text, wgsl);
    for (const ShaderConstant& constant : kShaderConstants) {
        auto it = std::find_if(defined.begin(), defined.end(), [&](const Defined& d) { return d.name == constant.name; });
        if (it != defined.end() && it->value != constant.value)
            problems.push_back(file + ": constant " + constant.name + " is " + std::to_string(it->value) +
                               ", the core's is " + std::to_string(constant.value));
    }
    for (const Defined& d : defined)
        if (std::none_of(std::begin(kShaderConstants), std::end(kShaderConstants),
                         [&](const ShaderConstant& c) { return d.name == c.name; }))
            problems.push_back(file + ": constant " + d.name + " is not one of the core's (core/shader_interface.hpp)");
}

// WGSL's alignment and size of the types a uniform struct of ours holds.
struct Layout {
    std::size_t align, size;
};
bool wgsl_layout(const std::string& type, Layout& layout) {
    if (type == "mat4x4<f32>") return layout = {16, 64}, true;
    if (type == "vec4<f32>" || type == "vec4<i32>") return layout = {16, 16}, true;
    if (type == "vec3<f32>" || type == "vec3<i32>") return layout = {16, 12}, true;
    if (type == "vec2<f32>" || type == "vec2<i32>") return layout = {8, 8}, true;
    if (type == "f32" || type == "i32" || type == "u32") return layout = {4, 4}, true;
    // array<vec4<f32>, N>: a uniform array's stride is its element's size rounded up to 16.
    static const std::regex array(R"(array<vec4<f32>,\s*(\d+)>)");
    if (std::smatch m; std::regex_match(type, m, array)) return layout = {16, 16 * std::stoul(m[1])}, true;
    return false;
}

void check_uniform_struct(const std::string& file, const std::string& text, Problems& problems) {
    static const std::regex field(R"(^\s*(\w+)\s*:\s*(array<[\w<>]+,\s*\d+>|[\w<>]+)\s*,?\s*$)");
    std::vector<std::pair<std::string, std::string>> fields;
    bool inside = false, found = false;
    for (const std::string& raw : lines_of(text)) {
        const std::string line = without_comment(raw);
        if (!inside) {
            inside = found = line.rfind("struct Uniforms {", 0) == 0;
            continue;
        }
        if (line.find('}') != std::string::npos) break;
        std::smatch m;
        if (std::regex_match(line, m, field)) fields.emplace_back(m[1], m[2]);
    }
    if (!found) return problems.push_back(file + ": no struct Uniforms");
    const std::size_t core_fields = std::size(kUniformFields);
    std::size_t offset = 0;
    for (std::size_t i = 0; i < std::max(fields.size(), core_fields); ++i) {
        if (i >= fields.size()) {
            problems.push_back(file + ": struct Uniforms has no field " + kUniformFields[i].name + " (field " +
                               std::to_string(i + 1) + " of DrawUniforms)");
            continue;
        }
        const auto& [name, type] = fields[i];
        if (i >= core_fields) {
            problems.push_back(file + ": struct Uniforms has field " + name + ", which DrawUniforms does not have");
            continue;
        }
        Layout layout{};
        if (!wgsl_layout(type, layout)) {
            problems.push_back(file + ": struct Uniforms field " + name + " has a type this test does not know: " + type);
            return;
        }
        offset = (offset + layout.align - 1) / layout.align * layout.align;
        const UniformField& core = kUniformFields[i];
        if (name != core.name)
            problems.push_back(file + ": struct Uniforms field " + std::to_string(i + 1) + " is " + name +
                               ", DrawUniforms's is " + core.name);
        else if (type != core.wgsl_type)
            problems.push_back(file + ": struct Uniforms field " + name + " is " + type + ", DrawUniforms's is " +
                               core.wgsl_type);
        else if (offset != core.offset)
            problems.push_back(file + ": struct Uniforms field " + name + " is at byte " + std::to_string(offset) +
                               ", DrawUniforms's at byte " + std::to_string(core.offset));
        offset += layout.size;
    }
    const std::size_t size = (offset + 15) / 16 * 16;  // a uniform buffer struct rounds up to 16
    if (size != sizeof(DrawUniforms))
        problems.push_back(file + ": struct Uniforms is " + std::to_string(size) + " bytes, DrawUniforms " +
                           std::to_string(sizeof(DrawUniforms)));
}

// `uniform TYPE NAME;`, or under PLAIN `const TYPE NAME = ...;`, with any precision qualifier.
template <std::size_t N>
void check_glsl_uniforms(const std::string& file, const std::string& text, const GlslUniform (&expected)[N],
                         Problems& problems) {
    static const std::regex declaration(R"(^\s*(uniform|const)\s+(?:(?:lowp|mediump|highp)\s+)?(\w+)\s+(u_\w+)\b)");
    std::vector<std::pair<std::string, std::string>> declared;  // name, type
    std::smatch m;
    for (const std::string& line : lines_of(text))
        if (std::regex_search(line, m, declaration)) declared.emplace_back(m[3], m[2]);
    for (const GlslUniform& uniform : expected) {
        auto it = std::find_if(declared.begin(), declared.end(), [&](const auto& d) { return d.first == uniform.name; });
        if (it == declared.end())
            problems.push_back(file + ": uniform " + uniform.name + " (" + uniform.type + ") is not declared");
        else if (it->second != uniform.type)
            problems.push_back(file + ": uniform " + uniform.name + " is " + it->second + ", the renderer sets a " +
                               uniform.type);
    }
    for (const auto& [name, type] : declared)
        if (std::none_of(std::begin(expected), std::end(expected), [&](const GlslUniform& u) { return name == u.name; }))
            problems.push_back(file + ": uniform " + name + " is declared, but the renderer does not set it "
                               "(core/shader_interface.hpp)");
}

void check_bindings(const std::string& file, const std::string& text, Problems& problems) {
    static const std::regex declaration(R"(^@group\((\d+)\) @binding\((\d+)\) var(?:<\w+>)? (\w+)\s*:)");
    std::vector<std::pair<std::string, int>> declared;
    std::smatch m;
    for (const std::string& line : lines_of(text)) {
        if (!std::regex_search(line, m, declaration)) continue;
        if (m[1] != "0") problems.push_back(file + ": binding " + std::string(m[3]) + " is in group " + std::string(m[1]) + ", not 0");
        declared.emplace_back(m[3], std::stoi(m[2]));
    }
    for (const WgslBinding& binding : kWgslBindings) {
        auto it = std::find_if(declared.begin(), declared.end(), [&](const auto& d) { return d.first == binding.name; });
        if (it == declared.end())
            problems.push_back(file + ": binding " + binding.name + " is not declared (the core's is @binding(" +
                               std::to_string(binding.binding) + "))");
        else if (it->second != binding.binding)
            problems.push_back(file + ": binding " + binding.name + " is @binding(" + std::to_string(it->second) +
                               "), the core's is @binding(" + std::to_string(binding.binding) + ")");
    }
    for (const auto& [name, number] : declared)
        if (std::none_of(std::begin(kWgslBindings), std::end(kWgslBindings), [&](const WgslBinding& b) { return name == b.name; }))
            problems.push_back(file + ": binding " + name + " is not one of the core's (core/shader_interface.hpp)");
}

// The part markers the page's listings mark lines by: "// part N: what" opens part N's block,
// "// end of part N" closes it; every part 1-5 has at least one block, and blocks do not nest.
void check_part_markers(const std::string& file, const std::string& text, Problems& problems) {
    static const std::regex begin(R"(^\s*// part (\d):)"), end(R"(^\s*// end of part (\d)$)");
    int open = 0;
    int blocks[kPartCount + 1] = {};
    std::smatch m;
    for (const std::string& line : lines_of(text)) {
        if (std::regex_search(line, m, begin)) {
            if (open) problems.push_back(file + ": part " + std::string(m[1]) + "'s block opens inside part " + std::to_string(open) + "'s");
            open = std::stoi(m[1]);
        } else if (std::regex_search(line, m, end)) {
            if (std::stoi(m[1]) != open)
                problems.push_back(file + ": \"end of part " + std::string(m[1]) + "\" closes no block of part " + std::string(m[1]));
            else if (open >= 1 && open <= kPartCount)
                ++blocks[open];
            open = 0;
        }
    }
    if (open) problems.push_back(file + ": part " + std::to_string(open) + "'s last block is not closed");
    for (int part = 1; part <= kPartCount; ++part)
        if (!blocks[part]) problems.push_back(file + ": no block of part " + std::to_string(part) + " (\"// part " + std::to_string(part) + ": ...\")");
}

template <std::size_t N>
void check_helpers(const std::string& file, const std::string& text, bool wgsl, const char* const (&helpers)[N],
                   Problems& problems) {
    for (const char* helper : helpers) {
        const std::regex definition(wgsl ? "^fn " + std::string(helper) + "\\(" : "^\\w+ " + std::string(helper) + "\\(");
        const std::vector<std::string> lines = lines_of(text);
        if (std::none_of(lines.begin(), lines.end(), [&](const std::string& line) { return std::regex_search(line, definition); }))
            problems.push_back(file + ": helper " + helper + " is not defined (its twin defines it)");
    }
}

struct Sources {
    std::string vert, frag, prefilter, wgsl, prefilter_wgsl;
};
Sources the_files() {
    return {shader("envmap.vert"), shader("envmap.frag"), shader("prefilter.frag"), shader("envmap.wgsl"),
            shader("prefilter.wgsl")};
}

Problems check_shaders(const Sources& s) {
    Problems problems;
    check_constants("envmap.frag", s.frag, false, problems, false);
    check_constants("envmap.vert", s.vert, false, problems, false);
    check_every_constant("envmap.frag + envmap.vert", s.frag + s.vert, false, problems);
    check_constants("envmap.wgsl", s.wgsl, true, problems);
    check_uniform_struct("envmap.wgsl", s.wgsl, problems);
    check_glsl_uniforms("envmap.vert", s.vert, kEnvmapVertUniforms, problems);
    check_glsl_uniforms("envmap.frag", s.frag, kEnvmapFragUniforms, problems);
    check_glsl_uniforms("prefilter.frag", s.prefilter, kPrefilterUniforms, problems);
    check_bindings("envmap.wgsl", s.wgsl, problems);
    check_part_markers("envmap.frag", s.frag, problems);
    check_part_markers("envmap.wgsl", s.wgsl, problems);
    check_helpers("envmap.frag + envmap.vert", s.frag + s.vert, false, kSharedHelpers, problems);
    check_helpers("envmap.wgsl", s.wgsl, true, kSharedHelpers, problems);
    check_helpers("prefilter.frag", s.prefilter, false, kPrefilterHelpers, problems);
    check_helpers("prefilter.wgsl", s.prefilter_wgsl, true, kPrefilterHelpers, problems);
    return problems;
}

std::string joined(const Problems& problems) {
    std::string text;
    for (const std::string& p : problems) text += p + "\n";
    return text;
}

// `text` with `from` replaced by `to` (which must be there).
std::string drifted(const std::string& text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "the test no longer finds: " << from;
    return at == std::string::npos ? text : text.substr(0, at) + to + text.substr(at + from.size());
}

// Some of `problems` name every word of `words`.
bool named(const Problems& problems, const std::vector<std::string>& words) {
    return std::any_of(problems.begin(), problems.end(), [&](const std::string& p) {
        return std::all_of(words.begin(), words.end(), [&](const std::string& w) { return p.find(w) != std::string::npos; });
    });
}

// mistakes.frag and mistakes.wgsl, the look-up mistakes, hold only their entry point: they are
// compiled after envmap.frag's declarations (before its main) and after envmap.wgsl, so that the
// uniforms, bindings and helpers stay one per language. (Their MISTAKE values: tests/core/mistakes_test.cpp.)
TEST(ShaderTwins, TheLookUpMistakesDeclareNothingOfTheirOwnTwins) {
    const std::string glsl = shader("mistakes.frag"), wgsl = shader("mistakes.wgsl");
    for (const char* own : {"uniform ", "\nin ", "\nout ", "rotate_to_normal(vec3", "spherical_uv(vec3"})
        EXPECT_EQ(glsl.find(own), std::string::npos) << "mistakes.frag declares " << own;
    for (const char* own : {"struct ", "@binding", "fn rotate_to_normal", "fn spherical_uv", "fn vertex_main", "override MODE:"})
        EXPECT_EQ(wgsl.find(own), std::string::npos) << "mistakes.wgsl declares " << own;
    EXPECT_NE(wgsl.find("fn mistake_main(in: Varyings)"), std::string::npos);
}

// The lab's WGSL starting shaders (shaders/lab/partN.wgsl) hold only their entry point, as
// mistakes.wgsl: web/webgpu.js compiles each after envmap.wgsl, whose uniforms, bindings, vertex
// stage and helpers they use, so that those stay one per language.
TEST(ShaderTwins, TheLabsWgslHoldsOnlyItsEntryPoint) {
    for (int part = 1; part <= 4; ++part) {
        const std::string file = "lab/part" + std::to_string(part) + ".wgsl", text = shader(file);
        for (const char* own : {"\nstruct ", "@binding", "fn vertex_main", "\noverride ", "fn rotate_to_normal", "fn spherical_uv"})
            EXPECT_EQ(text.find(own), std::string::npos) << file << " declares " << own;
        EXPECT_NE(text.find("fn lab_main(in: Varyings) -> @location(0) vec4<f32>"), std::string::npos) << file;
        EXPECT_NE(text.find("TODO"), std::string::npos) << file << ": a starting shader leaves the student a TODO";
    }
}

TEST(ShaderTwins, TheShaderFilesMatchTheCore) {
    const Problems problems = check_shaders(the_files());
    EXPECT_TRUE(problems.empty()) << joined(problems);
}

TEST(ShaderTwins, ARenamedOrChangedConstantIsNamed) {
    Sources s = the_files();
    s.wgsl = drifted(s.wgsl, "const MODE_GLASS: i32", "const MODE_GLAS: i32");
    s.frag = drifted(s.frag, "#define MODE_MIRROR 2", "#define MODE_MIRROR 7");
    const Problems problems = check_shaders(s);
    EXPECT_TRUE(named(problems, {"envmap.wgsl", "MODE_GLASS", "not defined"})) << joined(problems);
    EXPECT_TRUE(named(problems, {"envmap.wgsl", "MODE_GLAS ", "not one of the core's"})) << joined(problems);
    EXPECT_TRUE(named(problems, {"envmap.frag", "MODE_MIRROR is 7", "core's is 2"})) << joined(problems);
    EXPECT_EQ(problems.size(), 3u) << joined(problems);
}

TEST(ShaderTwins, AReorderedOrRetypedUniformFieldIsNamed) {
    Sources s = the_files();
    s.wgsl = drifted(s.wgsl, "    tonemap: i32,", "    decode_srgb_was_here: i32,");
    s.wgsl = drifted(s.wgsl, "    decode_srgb: i32,", "    tonemap: i32,");
    s.wgsl = drifted(s.wgsl, "    decode_srgb_was_here: i32,", "    decode_srgb: i32,");
    Problems problems = check_shaders(s);
    EXPECT_TRUE(named(problems, {"envmap.wgsl", "field 8 is decode_srgb", "DrawUniforms's is tonemap"})) << joined(problems);
    EXPECT_TRUE(named(problems, {"envmap.wgsl", "field 9 is tonemap", "DrawUniforms's is decode_srgb"})) << joined(problems);

    s = the_files();
    s.wgsl = drifted(s.wgsl, "    eye: vec4<f32>,", "    eye: vec3<f32>,");
    s.frag = drifted(s.frag, "uniform vec3 u_eye;", "uniform vec4 u_eye;");
    problems = check_shaders(s);
    EXPECT_TRUE(named(problems, {"envmap.wgsl", "field eye is vec3<f32>", "vec4<f32>"})) << joined(problems);
    EXPECT_TRUE(named(problems, {"envmap.frag", "uniform u_eye is vec4", "sets a vec3"})) << joined(problems);

    // A field taken out moves every later one: the first that moved is named at its byte.
    s = the_files();
    s.wgsl = drifted(s.wgsl, "    clear_colour: vec4<f32>,\n", "");
    problems = check_shaders(s);
    EXPECT_TRUE(named(problems, {"envmap.wgsl", "field 6 is exposure", "DrawUniforms's is clear_colour"})) << joined(problems);
    EXPECT_TRUE(named(problems, {"envmap.wgsl", "no field probe"})) << joined(problems);
}

TEST(ShaderTwins, AMissingHelperOrUniformOrAMovedBindingIsNamed) {
    Sources s = the_files();
    s.wgsl = drifted(s.wgsl, "fn schlick(", "fn schlick_approximation(");
    s.prefilter = drifted(s.prefilter, "uniform int u_samples;", "uniform int u_sample_count;");
    s.wgsl = drifted(s.wgsl, "@binding(4) var normal_map", "@binding(9) var normal_map");
    s.prefilter_wgsl = drifted(s.prefilter_wgsl, "fn hammersley(", "fn hammersley_point(");
    const Problems problems = check_shaders(s);
    EXPECT_TRUE(named(problems, {"envmap.wgsl", "binding normal_map is @binding(9)", "core's is @binding(4)"})) << joined(problems);
    EXPECT_TRUE(named(problems, {"prefilter.wgsl", "helper hammersley "})) << joined(problems);
    EXPECT_TRUE(named(problems, {"envmap.wgsl", "helper schlick "})) << joined(problems);
    EXPECT_TRUE(named(problems, {"prefilter.frag", "uniform u_samples (int) is not declared"})) << joined(problems);
    EXPECT_TRUE(named(problems, {"prefilter.frag", "uniform u_sample_count is declared"})) << joined(problems);
    EXPECT_EQ(problems.size(), 5u) << joined(problems);
}

TEST(ShaderTwins, APartMarkerLostIsNamed) {
    Sources s = the_files();
    s.frag = drifted(s.frag, "    // end of part 3\n", "");
    s.wgsl = drifted(s.wgsl, "        // part 2: the background quad, looked up with M_tex p\n", "");
    const Problems problems = check_shaders(s);
    EXPECT_TRUE(named(problems, {"envmap.frag", "part 4's block opens inside part 3's"})) << joined(problems);
    EXPECT_TRUE(named(problems, {"envmap.wgsl", "\"end of part 2\" closes no block of part 2"})) << joined(problems);
    EXPECT_TRUE(named(problems, {"envmap.wgsl", "no block of part 2"})) << joined(problems);
}

}  // namespace
}  // namespace envmap

// Fuzz target 2: every textual input, as the command line and the page's URL query deliver it.
//
// The first input byte picks what the rest is fed to:
//   0  every value parser (parse_float, with and without a range, parse_int, parse_vec3,
//      parse_size, parse_part, parse_bool),
//      each checked against its promise and, where one exists, against std::from_chars (so the
//      short fuzz run checks the one float parser against the C++ library's over its whole corpus)
//   1  a command line: the rest split at NUL bytes into argv, then split_arguments,
//      apply_scene_option for each option and validate_scene
//   2  a URL query: "name=value&name=value", applied as the web page does (Argument{name,
//      value}) and validated
// A scene that validate_scene accepts must give finite view, projection and texture matrices.
#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>

#include "core/options.hpp"
#include "core/parse.hpp"
#include "fuzz_common.hpp"

using namespace envmap;
using envmap::fuzz::check;
using envmap::fuzz::check_message;
using envmap::fuzz::Reader;

namespace {

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

// How many floats lie between a and b (of the same sign; a different sign counts as far apart).
std::int64_t ulps_apart(float a, float b) {
    if (std::signbit(a) != std::signbit(b)) return a == b ? 0 : INT64_MAX;
    std::int32_t ia, ib;
    std::memcpy(&ia, &a, sizeof ia);
    std::memcpy(&ib, &b, sizeof ib);
    return std::llabs(std::int64_t(ia) - std::int64_t(ib));
}

bool all_digits(std::string_view text) {
    return !text.empty() && text.find_first_not_of("0123456789") == std::string_view::npos;
}

void value_parsers(std::string_view text) {
    const std::string shown(text.substr(0, 80));

    Result<float> number = parse_float(text);
    if (number) {
        check(std::isfinite(*number), "parse_float gave a non-finite value", shown);
        // The project's parser (core/decimal.hpp) against the C++ library's correctly rounded one:
        // the same float, or one unit in the last place apart (the halfway cases decimal.hpp names),
        // and at the edges of the float range a number one of them just takes and the other not.
        float expected = 0.0f;
        std::string_view plain = text.substr(!text.empty() && text[0] == '+');  // from_chars takes no '+'
        const auto [end, error] = std::from_chars(plain.data(), plain.data() + plain.size(), expected);
        const bool edge = std::fabs(*number) >= std::nextafter(FLT_MAX, 0.0f) || std::fabs(*number) <= FLT_MIN * 1.0001f;
        check(end == plain.data() + plain.size() &&
                  (error == std::errc() ? ulps_apart(expected, *number) <= 1
                                        : error == std::errc::result_out_of_range && edge),
              "parse_float disagrees with from_chars by more than one unit in the last place", shown);
    } else {
        check_message(number.error());
    }

    static const int kRanges[][2] = {{0, 0}, {-5, 5}, {1, 8192}, {0, 2147483647}, {-2147483647 - 1, 2147483647}};
    for (const auto& range : kRanges) {
        Result<int> whole = parse_int(text, range[0], range[1]);
        if (whole) check(*whole >= range[0] && *whole <= range[1], "parse_int out of range", shown);
        else check_message(whole.error());
        // A plain decimal within the range must be taken, with its value.
        std::string_view digits = text.substr(!text.empty() && text[0] == '-');
        if (all_digits(digits)) {
            long long expected = 0;
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), expected);
            if (error == std::errc() && end == text.data() + text.size() && expected >= range[0] && expected <= range[1])
                check(whole && *whole == expected, "parse_int refused a number in range", shown);
        }
    }

    // The glass and surface options' ranges: a number taken is inside them, and is the plain parse.
    static const float kFloatRanges[][2] = {{kMinIor, kMaxIor}, {0.0f, kMaxDispersion}, {0.0f, kMaxRoughness}};
    for (const auto& range : kFloatRanges) {
        Result<float> ranged = parse_float(text, range[0], range[1]);
        if (ranged) {
            check(*ranged >= range[0] && *ranged <= range[1], "parse_float(min, max) out of range", shown);
            check(number && *number == *ranged, "parse_float(min, max) differs from parse_float", shown);
        } else {
            check_message(ranged.error());
            check(!number || *number < range[0] || *number > range[1], "parse_float(min, max) refused a number in range",
                  shown);
        }
    }

    Result<glm::vec3> vector = parse_vec3(text);
    if (vector) {
        for (int i = 0; i < 3; ++i) check(std::isfinite((*vector)[i]), "parse_vec3 non-finite", shown);
        check(std::count(text.begin(), text.end(), ',') == 2, "parse_vec3 took other than three numbers", shown);
    } else {
        check_message(vector.error());
    }

    Result<Size> size = parse_size(text);
    if (size) {
        check(size->width >= 1 && size->width <= kMaxFramebufferSide && size->height >= 1 &&
                  size->height <= kMaxFramebufferSide,
              "parse_size out of range", shown);
    } else {
        check_message(size.error());
    }

    Result<Part> part = parse_part(text);
    if (part) check(int(*part) >= 1 && int(*part) <= kPartCount, "parse_part out of range", shown);
    else check_message(part.error());

    Result<bool> flag = parse_bool(text);
    if (!flag) check_message(flag.error());
}

// What a scene that passed every check must be: a frame the renderer can draw.
void check_scene(const SceneOptions& scene) {
    const Frame& frame = scene.frame;
    check(frame.width >= 1 && frame.width <= kMaxFramebufferSide && frame.height >= 1 &&
              frame.height <= kMaxFramebufferSide,
          "frame size out of range");
    check(frame.subdivisions >= kMinSubdivisions && frame.subdivisions <= kMaxSubdivisions, "subdivisions");
    check(int(frame.part) >= 1 && int(frame.part) <= kPartCount, "part");
    const Camera& camera = frame.camera;
    check(camera.fovy_degrees > 0.0f && camera.fovy_degrees < 180.0f, "fovy");
    check(camera.near_plane > 0.0f && camera.near_plane < camera.far_plane, "near and far");
    check(frame.ior >= kMinIor && frame.ior <= kMaxIor, "ior");
    check(frame.dispersion >= 0.0f && frame.dispersion <= kMaxDispersion, "dispersion");
    check(ior_and_dispersion_fit(frame.ior, frame.dispersion), "validated scene has ior - dispersion below 1");
    check(frame.roughness >= 0.0f && frame.roughness <= kMaxRoughness, "roughness");
    check(frame.exposure >= kMinExposure && frame.exposure <= kMaxExposure, "exposure");
    check(int(frame.tonemap) >= 0 && int(frame.tonemap) <= int(Tonemap::Clamp), "tonemap");
    check(int(frame.view) >= 0 && int(frame.view) <= int(View::Uv), "view");
    check(frame.view != View::Uv || frame.part == Part::BumpMirror, "validated scene has the uv view outside part 4");
    const glm::mat4 view = camera.view();
    const glm::mat4 projection = camera.projection(float(frame.width) / float(frame.height));
    check(finite(view), "validated scene gives a non-finite view matrix");
    check(finite(projection), "validated scene gives a non-finite projection matrix");
    check(finite(texture_matrix(view, projection)), "validated scene gives a non-finite texture matrix");
}

// Every message names the option as `syntax` spells it.
void apply_all(const std::vector<Argument>& arguments, OptionSyntax syntax) {
    SceneOptions scene;
    for (const Argument& argument : arguments) {
        Result<bool> applied = apply_scene_option(argument, scene, syntax);
        if (!applied) {
            check_message(applied.error(), option_name(argument.name, syntax) + ": ");
            return;
        }
    }
    Status valid = validate_scene(scene, syntax);
    if (!valid) return check_message(valid.error(), syntax == OptionSyntax::CommandLine ? "--" : "");
    check_scene(scene);
    // The same words again as a slider or a key would give them, one by one, to a valid scene: the
    // interactive path (keep_valid, then validate_scene) keeps it valid, or refuses and leaves it.
    for (const Argument& argument : arguments) {
        SceneOptions before = scene;
        Status changed = change_option(scene, argument.name, argument.value, Change::Interactive, syntax);
        if (!changed) {
            check_message(changed.error(), syntax == OptionSyntax::CommandLine ? "--" : "");
            check(view_options(scene) == view_options(before), "a refused change left the scene changed");
        }
        check_scene(scene);
    }
}

void command_line(std::string_view text) {
    std::vector<std::string> words = {"envmap-render"};
    for (std::size_t at = 0; at <= text.size() && words.size() < 64;) {
        const std::size_t end = std::min(text.find('\0', at), text.size());
        words.emplace_back(text.substr(at, end - at));
        at = end + 1;
    }
    std::vector<const char*> argv;
    for (const std::string& word : words) argv.push_back(word.c_str());
    Result<std::vector<Argument>> arguments = split_arguments(int(argv.size()), argv.data(), {"--help"});
    if (!arguments) return check_message(arguments.error());
    for (const Argument& argument : *arguments) {
        // The name is what stood between "--" and any "=" ("--=x" gives an empty one, an unknown option).
        check(argument.name.find('=') == std::string::npos, "split_arguments gave a name with =", argument.name);
    }
    apply_all(*arguments, OptionSyntax::CommandLine);
}

void url_query(std::string_view text) {
    std::vector<Argument> arguments;
    for (std::size_t at = 0; at <= text.size() && arguments.size() < 32;) {
        const std::size_t end = std::min(text.find('&', at), text.size());
        const std::string_view pair = text.substr(at, end - at);
        const std::size_t equals = pair.find('=');
        arguments.push_back(Argument{std::string(pair.substr(0, equals)),
                                     equals == std::string_view::npos ? std::string() : std::string(pair.substr(equals + 1)),
                                     true});
        at = end + 1;
    }
    apply_all(arguments, OptionSyntax::Address);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Reader input(data, size);
    const std::uint8_t mode = input.byte();
    const std::string_view rest = input.rest();
    switch (mode % 3) {
        case 0: value_parsers(rest); break;
        case 1: command_line(rest); break;
        case 2: url_query(rest); break;
    }
    return 0;
}

// Command-line options shared by envmap-render (headless) and envmap (desktop): the scene part of
// the command line becomes a Frame plus the texture paths. Each shell adds its own few options.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "frame.hpp"
#include "result.hpp"

namespace envmap {

struct SceneOptions {
    Frame frame;
    std::string cubemap;    // a cube-map folder; empty for the default
    std::string normalmap;  // a normal-map file; empty for the default
};

// How a shell spells an option: "--eye" on the command line, "eye" in the page's address. The core
// knows the options by their bare names and writes them in messages as the shell spells them.
enum class OptionSyntax { CommandLine, Address };
std::string option_name(std::string_view name, OptionSyntax syntax);

// "--name value" or "--name=value". Values may start with '-' ("--eye -1,0,2"), but a value that
// starts with "--" must be joined ("--output=--odd.png"): "--name --other" is --name with no value.
struct Argument {
    std::string name;  // without the shell's syntax: "eye" for --eye
    std::string value;
    bool has_value = false;
};

// Splits argv into options (their names without the "--"). `flags` are the options that take no
// value, as spelled (e.g. "--help"). Any other
// option followed by another option, or last, gets has_value = false: apply_scene_option reports a
// missing value, and the shell reports an unknown option as unknown. Fails on a stray argument.
Result<std::vector<Argument>> split_arguments(int argc, const char* const* argv,
                                              std::initializer_list<std::string_view> flags);

// Applies one scene option (--part, --size, --eye, --target, --up, --fovy, --near, --far,
// --cubemap, --normalmap, --subdivisions, --ior, --dispersion, --fresnel, --roughness, --mipmaps,
// --exposure, --tonemap, --view).
// Returns false for an option that is not a scene option, and an error naming the option and what
// it takes for a bad value.
Result<bool> apply_scene_option(const Argument& argument, SceneOptions& options,
                                OptionSyntax syntax = OptionSyntax::CommandLine);

// Whether part 5's pair is allowed: eta - S at least 1 (within float rounding: 1.05 - 0.05 is 1).
inline bool ior_and_dispersion_fit(float ior, float dispersion) {
    return double(ior) - double(dispersion) >= 1.0 - 1e-6;
}

// Checks what single options cannot: eye != target, up not along the line of sight, near < far,
// ior - dispersion at least 1, --view uv only in part 4.
Status validate_scene(const SceneOptions& options, OptionSyntax syntax = OptionSyntax::CommandLine);

// Help lines for the scene options, for --help.
const char* scene_options_help();

}  // namespace envmap

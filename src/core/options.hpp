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

// Which of --room and --probe the reader gave (the command line, the address): a cube-map folder's
// own room (parse_folder_options) sets the others.
struct GivenRoom {
    bool room = false, probe = false;
};

struct SceneOptions {
    Frame frame = kDefaultFrame;
    std::string cubemap;    // a cube-map folder; empty for the default
    std::string normalmap;  // a normal-map file; empty for the default
    GivenRoom given;        // set by apply_scene_option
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

// The scene options, declared once in options.def: how each value is read and written.
enum class OptionKind : unsigned char {
    Part,      // 1..kPartCount
    Size,      // WxH, 1..kMaxFramebufferSide each
    Vector,    // x,y,z
    Number,    // a decimal number from min to max
    Positive,  // a decimal number above 0
    Degrees,   // an angle between 0 and 180, both left out
    Level,     // an integer from min to max
    Switch,    // on|off (and 1/0, true/false, yes/no)
    Tonemap,   // aces, reinhard or clamp (auto is left out)
    View,      // shaded, direction, face or uv
    Color,     // r,g,b, each from 0 to 1 (linear)
    Lighting,  // both, diffuse, specular or dfg
    ShWindow,  // none or hanning
    Room,      // x0,y0,z0,x1,y1,z1, the box's corners (x0 < x1, y0 < y1, z0 < z1), or off
    Moon,      // x,y,z,r, the moon's centre and radius (r above 0), or off
    Path,      // a file or folder, not empty
};
struct OptionSpec {
    const char* name;  // bare: "eye" (--eye on the command line, eye= in the address)
    OptionKind kind;
    float min, max;    // Number and Level
    float step;        // a key's or a slider's step (0: none)
    bool in_view;      // always written by view_options (else only when not the default)
};
// Every scene option, in options.def's order (also --help's).
struct OptionTable {
    const OptionSpec* begin() const;
    const OptionSpec* end() const;
};
inline constexpr OptionTable kSceneOptions{};
// The scene option of that bare name, or null.
const OptionSpec* find_option(std::string_view name);

// Applies one scene option (any of options.def's) without the rules between options (those are
// validate_scene's). Returns false for an option that is not a scene option, and an error naming
// the option and what it takes for a bad value.
Result<bool> apply_scene_option(const Argument& argument, SceneOptions& options,
                                OptionSyntax syntax = OptionSyntax::CommandLine);

// An option's value as the option takes it: "1.9,0.45,2", "512x512", "on", "aces" ("auto" for the
// automatic tone map), a path.
std::string option_value(const OptionSpec& option, const SceneOptions& options);
// The view as options, for a student's own program and the picture check: "--part=3 --size=512x512
// --eye=... " (the in_view options, then every other option that is not its default; no paths).
std::string view_options(const SceneOptions& options);

// Whether part 5's pair is allowed: eta - S at least 1 (within float rounding: 1.05 - 0.05 is 1).
inline bool ior_and_dispersion_fit(float ior, float dispersion) {
    return double(ior) - double(dispersion) >= 1.0 - 1e-6;
}
// Whether a part has the view: uv, the normal map's coordinates, only part 4 has.
inline bool view_allowed(View view, Part part) { return view != View::Uv || part == Part::BumpMirror; }

// The rules between options, for a change made interactively (a key, a slider, a menu): after
// `changed` was set, the pair's other value moves to keep it valid (a lower ior lowers the
// dispersion to ior - 1, a higher dispersion raises the ior to 1 + dispersion), and a part that
// has not the view goes back to the shaded one. Explicit values (the command line, the address)
// that contradict each other are refused instead, by validate_scene.
void keep_valid(Frame& frame, std::string_view changed);

// How a change came: explicitly (refused when it contradicts another option) or interactively
// (keep_valid adjusts the other one).
enum class Change { Explicit, Interactive };
// The one path that changes a scene by an option's name and value: parsed, the rules applied as
// `how` says, then validated; on an error (naming the option) `options` is as it was.
Status change_option(SceneOptions& options, std::string_view name, std::string_view value, Change how,
                     OptionSyntax syntax = OptionSyntax::CommandLine);

// A cube-map folder's own options, in a file beside its faces (textures/room/room.txt): the room
// its faces were rendered in, "--room=X0,Y0,Z0,X1,Y1,Z1 --probe=X,Y,Z" (the view line's spelling),
// so that --cubemap textures/room sets --room and --probe. Only those two may be there.
inline constexpr const char* kFolderOptionsFile = "room.txt";
// The room the folder's file `text` says (`file` names it in messages: "textures/room/room.txt:
// ..."), for a frame whose own --room and --probe were not given.
struct FolderRoom {
    Room room{};  // off
    glm::vec3 probe{0.0f};
};
Result<FolderRoom> parse_folder_options(std::string_view text, const std::string& file);
// `frame` in the environment of a folder: its room and probe from the folder's options (none: off
// and the origin), each unless the reader gave it (options.given), then checked with the rest of
// `options` (validate_scene). On an error, which names the options, `frame` is as it was.
Status use_folder_room(Frame& frame, const FolderRoom& folder, const SceneOptions& options,
                       OptionSyntax syntax = OptionSyntax::CommandLine);

// Checks what single options cannot: eye != target, up not along the line of sight, near < far,
// ior - dispersion at least 1, --view uv only in part 4, a room that holds the probe, the eye
// and the sphere, and a moon that neither touches the sphere nor holds the eye (and comes without a
// room or part 6's grid).
Status validate_scene(const SceneOptions& options, OptionSyntax syntax = OptionSyntax::CommandLine);

// Help lines for the scene options, for --help, from options.def (options_help.cpp: not linked into
// the page, which has no --help).
std::string scene_options_help();

}  // namespace envmap

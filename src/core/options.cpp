#include "options.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "limits.hpp"
#include "parse.hpp"

namespace envmap {
namespace {

// A word of the command line as a message may show it: control characters (a newline, an escape
// sequence) become '?', so that every message stays one line of plain text.
std::string printable(std::string_view text) {
    std::string out(text.substr(0, 200));
    for (char& c : out)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    return out + (text.size() > 200 ? "..." : "");
}

}  // namespace

Result<std::vector<Argument>> split_arguments(int argc, const char* const* argv,
                                              std::initializer_list<std::string_view> flags) {
    std::vector<Argument> arguments;
    for (int i = 1; i < argc; ++i) {
        const std::string_view text = argv[i];
        if (text.size() < 3 || text.substr(0, 2) != "--")
            return Error{"unexpected argument \"" + printable(text) + "\" (options start with --; see --help)"};
        Argument argument;
        const std::size_t equals = text.find('=');
        argument.name = std::string(text.substr(2, equals == std::string_view::npos ? std::string_view::npos : equals - 2));
        if (equals != std::string_view::npos) {
            argument.value = std::string(text.substr(equals + 1));
            argument.has_value = true;
        } else if (std::find(flags.begin(), flags.end(), text) == flags.end() && i + 1 < argc &&
                   std::string_view(argv[i + 1]).substr(0, 2) != "--") {
            // The next argument is the value, unless it is an option itself: then this one has
            // none, and the shell says so by name ("--eye: missing value", or "--verbose: unknown
            // option" rather than a complaint about whatever argument came after it).
            argument.value = argv[++i];
            argument.has_value = true;
        }
        arguments.push_back(std::move(argument));
    }
    return arguments;
}

std::string option_name(std::string_view name, OptionSyntax syntax) {
    return (syntax == OptionSyntax::CommandLine ? "--" : "") + std::string(name);
}

namespace {

// One of a few words: the value whose name (`name_of`) it is, among `values`.
template <class T, std::size_t N>
Result<T> parse_word(std::string_view text, const T (&values)[N], const char* (*name_of)(T), const char* expected) {
    for (const T value : values)
        if (text == name_of(value)) return value;
    return envmap::expected(expected, text);
}

// Auto is the default, not a value to give: leaving --tonemap out is how to ask for it.
Result<Tonemap> parse_tonemap(std::string_view text) {
    static const Tonemap kValues[] = {Tonemap::Aces, Tonemap::Reinhard, Tonemap::Clamp};
    return parse_word(text, kValues, tonemap_name, "aces, reinhard or clamp");
}

Result<View> parse_view(std::string_view text) {
    static const View kValues[] = {View::Shaded, View::Direction, View::Face, View::Uv};
    return parse_word(text, kValues, view_name, "shaded, direction, face or uv");
}

Result<Lighting> parse_lighting(std::string_view text) {
    static const Lighting kValues[] = {Lighting::Both, Lighting::Diffuse, Lighting::Specular, Lighting::Dfg};
    return parse_word(text, kValues, lighting_name, "both, diffuse, specular or dfg");
}

Result<ShWindow> parse_sh_window(std::string_view text) {
    static const ShWindow kValues[] = {ShWindow::None, ShWindow::Hanning};
    return parse_word(text, kValues, sh_window_name, "none or hanning");
}

Result<glm::vec3> parse_color(std::string_view text) {
    Result<glm::vec3> value = parse_vec3(text);
    if (value && (glm::any(glm::lessThan(*value, glm::vec3(0.0f))) || glm::any(glm::greaterThan(*value, glm::vec3(1.0f)))))
        return expected("three numbers from 0 to 1 (r,g,b, linear)", text);
    return value;
}

// "x0,y0,z0,x1,y1,z1" (or off): the room's corners, each of the second three above its first.
Result<Room> parse_room(std::string_view text) {
    if (Result<bool> off = parse_bool(text); off && !*off) return Room{};
    constexpr const char* kWanted = "six numbers x0,y0,z0,x1,y1,z1 with x0 < x1, y0 < y1 and z0 < z1 (the box's "
                                    "corners), or off";
    const std::size_t comma = [&] {
        std::size_t at = text.npos;
        for (int i = 0; i < 3; ++i) at = text.find(',', at + 1);
        return at;
    }();
    if (comma == text.npos) return expected(kWanted, text);
    Result<glm::vec3> low = parse_vec3(text.substr(0, comma)), high = parse_vec3(text.substr(comma + 1));
    if (!low || !high || !glm::all(glm::lessThan(*low, *high))) return expected(kWanted, text);
    return Room{true, *low, *high};
}

// "x,y,z,r" (or off): the moon's centre and radius, r above 0.
Result<Moon> parse_moon(std::string_view text) {
    if (Result<bool> off = parse_bool(text); off && !*off) return Moon{};
    constexpr const char* kWanted = "four numbers x,y,z,r (centre and radius, above 0), or off";
    const std::size_t comma = text.rfind(',');
    if (comma == text.npos) return expected(kWanted, text);
    Result<glm::vec3> centre = parse_vec3(text.substr(0, comma));
    Result<float> radius = parse_float(text.substr(comma + 1));
    if (!centre || !radius || !(*radius > 0.0f)) return expected(kWanted, text);
    return Moon{true, *centre, *radius};
}

Result<float> parse_positive(std::string_view text) {
    Result<float> value = parse_float(text);
    if (value && *value <= 0.0f) return expected("a number above 0", text);
    return value;
}

}  // namespace

namespace {

constexpr OptionSpec kOptions[] = {
#define ENVMAP_OPTION(name, kind, min, max, step, in_view, field, value, help) \
    {#name, OptionKind::kind, float(min), float(max), float(step), in_view != 0},
#include "options.def"
#undef ENVMAP_OPTION
};

// Where each option lives in `options`: the field's byte offset, its type the option's kind's.
// (SceneOptions holds strings, so offsetof is conditionally supported; GCC and Clang support it.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Winvalid-offsetof"
constexpr std::size_t kFields[] = {
#define ENVMAP_OPTION(name, kind, min, max, step, in_view, field, value, help) offsetof(SceneOptions, field),
#include "options.def"
#undef ENVMAP_OPTION
};
#pragma GCC diagnostic pop
void* field_of(const OptionSpec& option, SceneOptions& options) {
    return reinterpret_cast<unsigned char*>(&options) + kFields[&option - kOptions];
}

template <class T, class Parsed>
Status put(void* field, Parsed parsed) {
    if (!parsed) return Error{parsed.error()};
    *static_cast<T*>(field) = *parsed;
    return Ok{};
}

// `text` into the field of `option` (its kind's type), or what is wrong with it (without the name):
// one function per kind, called through kParsers. Each stays out of line, so that the page's
// first module holds only the kinds its first frame reads (web/split.mjs moves the others).
using Parser = Status (*)(const OptionSpec& option, std::string_view text, void* field);
Status parse_part_into(const OptionSpec&, std::string_view text, void* field) { return put<Part>(field, parse_part(text)); }
Status parse_size_into(const OptionSpec&, std::string_view text, void* field) {
    Result<Size> size = parse_size(text);
    if (!size) return Error{size.error()};
    Frame& frame = *static_cast<Frame*>(field);
    frame.width = size->width, frame.height = size->height;
    return Ok{};
}
Status parse_vector_into(const OptionSpec&, std::string_view text, void* field) {
    return put<glm::vec3>(field, parse_vec3(text));
}
Status parse_number_into(const OptionSpec& option, std::string_view text, void* field) {
    return put<float>(field, parse_float(text, option.min, option.max));
}
Status parse_positive_into(const OptionSpec&, std::string_view text, void* field) {
    return put<float>(field, parse_positive(text));
}
Status parse_degrees_into(const OptionSpec&, std::string_view text, void* field) {
    Result<float> value = parse_float(text);
    if (value && (*value <= 0.0f || *value >= 180.0f)) return expected("degrees between 0 and 180", text);
    return put<float>(field, value);
}
Status parse_level_into(const OptionSpec& option, std::string_view text, void* field) {
    return put<int>(field, parse_int(text, int(option.min), int(option.max)));
}
Status parse_switch_into(const OptionSpec&, std::string_view text, void* field) { return put<bool>(field, parse_bool(text)); }
Status parse_tonemap_into(const OptionSpec&, std::string_view text, void* field) {
    return put<Tonemap>(field, parse_tonemap(text));
}
Status parse_view_into(const OptionSpec&, std::string_view text, void* field) { return put<View>(field, parse_view(text)); }
Status parse_color_into(const OptionSpec&, std::string_view text, void* field) {
    return put<glm::vec3>(field, parse_color(text));
}
Status parse_lighting_into(const OptionSpec&, std::string_view text, void* field) {
    return put<Lighting>(field, parse_lighting(text));
}
Status parse_sh_window_into(const OptionSpec&, std::string_view text, void* field) {
    return put<ShWindow>(field, parse_sh_window(text));
}
Status parse_room_into(const OptionSpec&, std::string_view text, void* field) { return put<Room>(field, parse_room(text)); }
Status parse_moon_into(const OptionSpec&, std::string_view text, void* field) { return put<Moon>(field, parse_moon(text)); }
Status parse_path_into(const OptionSpec&, std::string_view text, void* field) {
    if (text.empty()) return Error{"empty path"};
    *static_cast<std::string*>(field) = std::string(text);
    return Ok{};
}
// In OptionKind's order.
constexpr Parser kParsers[] = {parse_part_into,    parse_size_into,   parse_vector_into, parse_number_into,
                               parse_positive_into, parse_degrees_into, parse_level_into, parse_switch_into,
                               parse_tonemap_into, parse_view_into,   parse_color_into,  parse_lighting_into,
                               parse_sh_window_into, parse_room_into, parse_moon_into, parse_path_into};
static_assert(std::size(kParsers) == std::size_t(OptionKind::Path) + 1, "one parser per OptionKind");

// "--name: what" (or "name: what" in the address; no `what`: the value is missing): out of line and
// cold, as parse.hpp's expected, with its words.
[[gnu::noinline, gnu::cold]] Error named(std::string_view name, OptionSyntax syntax, const std::string* what) {
    return Error{option_name(name, syntax) + ": " + (what ? *what : "missing value")};
}

std::string vector_text(const glm::vec3& v) {
    return format_number(v.x) + "," + format_number(v.y) + "," + format_number(v.z);
}

}  // namespace

const OptionSpec* OptionTable::begin() const { return kOptions; }
const OptionSpec* OptionTable::end() const { return kOptions + std::size(kOptions); }

const OptionSpec* find_option(std::string_view name) {
    for (const OptionSpec& option : kOptions)
        if (name == option.name) return &option;
    return nullptr;
}

Result<bool> apply_scene_option(const Argument& argument, SceneOptions& options, OptionSyntax syntax) {
    const OptionSpec* option = find_option(argument.name);
    if (!option) return false;
    if (!argument.has_value) return named(argument.name, syntax, nullptr);
    void* field = field_of(*option, options);
    if (Status parsed = kParsers[int(option->kind)](*option, argument.value, field); !parsed)
        return named(argument.name, syntax, &parsed.error());
    if (field == &options.frame.room) options.given.room = true;
    if (field == &options.frame.probe) options.given.probe = true;
    return true;
}

std::string option_value(const OptionSpec& option, const SceneOptions& options) {
    const void* field = field_of(option, const_cast<SceneOptions&>(options));
    switch (option.kind) {
        case OptionKind::Part: return std::to_string(int(*static_cast<const Part*>(field)));
        case OptionKind::Size: {
            const Frame& frame = *static_cast<const Frame*>(field);
            return size_text(frame.width, frame.height);
        }
        case OptionKind::Vector: return vector_text(*static_cast<const glm::vec3*>(field));
        case OptionKind::Number: case OptionKind::Positive: case OptionKind::Degrees:
            return format_number(*static_cast<const float*>(field));
        case OptionKind::Level: return std::to_string(*static_cast<const int*>(field));
        case OptionKind::Switch: return *static_cast<const bool*>(field) ? "on" : "off";
        case OptionKind::Tonemap: return tonemap_name(*static_cast<const Tonemap*>(field));
        case OptionKind::View: return view_name(*static_cast<const View*>(field));
        case OptionKind::Color: return vector_text(*static_cast<const glm::vec3*>(field));
        case OptionKind::Lighting: return lighting_name(*static_cast<const Lighting*>(field));
        case OptionKind::ShWindow: return sh_window_name(*static_cast<const ShWindow*>(field));
        case OptionKind::Room: {
            const Room& room = *static_cast<const Room*>(field);
            return room.on ? vector_text(room.min) + "," + vector_text(room.max) : "off";
        }
        case OptionKind::Moon: {
            const Moon& moon = *static_cast<const Moon*>(field);
            return moon.on ? vector_text(moon.centre) + "," + format_number(moon.radius) : "off";
        }
        case OptionKind::Path: return *static_cast<const std::string*>(field);
    }
    return {};
}

std::string view_options(const SceneOptions& options) {
    static const SceneOptions defaults;
    std::string text;
    for (const OptionSpec& option : kOptions) {
        if (option.kind == OptionKind::Path) continue;
        const std::string value = option_value(option, options);
        if (option.in_view || value != option_value(option, defaults))
            text += (text.empty() ? "--" : " --") + std::string(option.name) + "=" + value;
    }
    return text;
}

void keep_valid(Frame& frame, std::string_view changed) {
    if (!ior_and_dispersion_fit(frame.ior, frame.dispersion)) {
        if (changed == "dispersion") frame.ior = std::min(kMaxIor, 1.0f + frame.dispersion);
        else frame.dispersion = std::max(0.0f, frame.ior - 1.0f);
    }
    if (!view_allowed(frame.view, frame.part) && changed != "view") frame.view = View::Shaded;
}

Result<FolderRoom> parse_folder_options(std::string_view text, const std::string& file) {
    SceneOptions scene;
    constexpr std::string_view kSpace = " \t\r\n";
    for (std::size_t at = text.find_first_not_of(kSpace); at != text.npos; at = text.find_first_not_of(kSpace, at)) {
        const std::size_t end = std::min(text.find_first_of(kSpace, at), text.size());
        const std::string_view word = text.substr(at, end - at);
        at = end;
        const std::size_t equals = std::min(word.find('='), word.size());
        const std::string_view option = word.substr(0, equals);  // "--room"
        if (equals == word.size() || (option != "--room" && option != "--probe"))
            return Error{file + ": only --room=X0,Y0,Z0,X1,Y1,Z1 and --probe=X,Y,Z may be given here, not \"" +
                         std::string(word.substr(0, 80)) + "\""};
        const Argument argument{std::string(option.substr(2)), std::string(word.substr(equals + 1)), true};
        Result<bool> applied = apply_scene_option(argument, scene);
        if (!applied) return Error{file + ": " + applied.error()};
    }
    return FolderRoom{scene.frame.room, scene.frame.probe};
}

Status use_folder_room(Frame& frame, const FolderRoom& folder, const SceneOptions& options, OptionSyntax syntax) {
    SceneOptions scene = options;
    scene.frame = frame;
    if (!options.given.room) scene.frame.room = folder.room;
    if (!options.given.probe) scene.frame.probe = folder.probe;
    if (Status valid = validate_scene(scene, syntax); !valid) return valid;
    frame = scene.frame;
    return Ok{};
}

Status change_option(SceneOptions& options, std::string_view name, std::string_view value, Change how,
                     OptionSyntax syntax) {
    SceneOptions changed = options;
    Result<bool> applied = apply_scene_option(Argument{std::string(name), std::string(value), true}, changed, syntax);
    if (!applied) return Error{applied.error()};
    if (!*applied) return Error{option_name(printable(name), syntax) + ": not a setting of the view"};
    if (how == Change::Interactive) keep_valid(changed.frame, name);
    if (Status valid = validate_scene(changed, syntax); !valid) return valid;
    options = std::move(changed);
    return Ok{};
}

namespace {

// What validate_scene found wrong, in words: out of line and cold (see parse.hpp's expected), so
// that the checks themselves, which run on every load, stay small.
enum class Invalid { EyeAtTarget, Up, NearFar, IorDispersion, ViewUv, CameraOverflow, ProjectionOverflow,
                     ProbeOutside, EyeOutside, SphereOutside, MoonTouchesSphere, MoonHoldsEye, MoonInRoom,
                     MoonOnGrid };
[[gnu::noinline, gnu::cold]] Error invalid(Invalid what, const SceneOptions& options, OptionSyntax syntax) {
    const auto o = [syntax](std::string_view name) { return option_name(name, syntax); };
    switch (what) {
        case Invalid::EyeAtTarget: return Error{o("eye") + " and " + o("target") + ": the eye must not be at the target"};
        case Invalid::Up:
            return Error{o("up") + ": must not be zero or along the line of sight from " + o("eye") + " to " + o("target")};
        case Invalid::NearFar: return Error{o("near") + " and " + o("far") + ": near must be less than far"};
        case Invalid::IorDispersion: {
            const double ior = options.frame.ior, dispersion = options.frame.dispersion;
            return Error{o("ior") + " and " + o("dispersion") + ": ior - dispersion must be at least 1 (below 1, light "
                         "entering the glass would reflect totally); got " + format_number(ior) + " - " +
                         format_number(dispersion) + " = " + format_number(ior - dispersion)};
        }
        case Invalid::ViewUv: return Error{o("view") + ": uv shows the normal map's coordinates, which only part 4 has"};
        case Invalid::CameraOverflow:
            return Error{o("eye") + ", " + o("target") + " and " + o("up") + ": the numbers are too large to compute the camera with"};
        case Invalid::ProjectionOverflow:
            return Error{o("fovy") + ", " + o("near") + " and " + o("far") + ": the numbers are too extreme to compute the projection with"};
        case Invalid::ProbeOutside:
            return Error{o("probe") + " and " + o("room") + ": the probe must be inside the room (its cube map is captured there)"};
        case Invalid::EyeOutside: return Error{o("eye") + " and " + o("room") + ": the eye must be inside the room"};
        case Invalid::SphereOutside:
            return Error{o("room") + ": the sphere (radius 1, at the origin) must be inside the room"};
        case Invalid::MoonTouchesSphere: {
            const Moon& moon = options.frame.moon;
            return Error{o("moon") + " and the mirror sphere overlap: the moon's centre must be more than 1 + R = " +
                         format_number(1.0 + moon.radius) + " from the origin, not " + format_number(glm::length(moon.centre))};
        }
        case Invalid::MoonHoldsEye: return Error{o("moon") + " and " + o("eye") + ": the eye must be outside the moon"};
        case Invalid::MoonInRoom:
            return Error{o("moon") + " and " + o("room") + ": the moon needs a cube map at infinity, not a room"};
        case Invalid::MoonOnGrid: return Error{o("moon") + " and " + o("grid") + ": the material grid has no moon"};
    }
    return Error{"invalid"};
}

// The room holds the probe, the eye and the unit sphere at the origin.
Status validate_room(const SceneOptions& options, OptionSyntax syntax) {
    const Room& room = options.frame.room;
    if (!inside(room, options.frame.probe)) return invalid(Invalid::ProbeOutside, options, syntax);
    if (!inside(room, options.frame.camera.eye)) return invalid(Invalid::EyeOutside, options, syntax);
    if (!inside(room, glm::vec3(0.0f), 1.0f)) return invalid(Invalid::SphereOutside, options, syntax);
    return Ok{};
}

// Near things: the room's checks, then the moon's: it neither touches the mirror sphere nor holds
// the eye (out of line: only a frame with a room or a moon runs it).
[[gnu::noinline]] Status validate_near(const SceneOptions& options, OptionSyntax syntax) {
    if (options.frame.room.on)
        if (Status valid = validate_room(options, syntax); !valid) return valid;
    const Frame& frame = options.frame;
    const Moon& moon = frame.moon;
    if (!moon.on) return Ok{};
    if (!(glm::length(moon.centre) > 1.0f + moon.radius)) return invalid(Invalid::MoonTouchesSphere, options, syntax);
    if (!(glm::length(frame.camera.eye - moon.centre) > moon.radius)) return invalid(Invalid::MoonHoldsEye, options, syntax);
    if (frame.room.on) return invalid(Invalid::MoonInRoom, options, syntax);
    if (frame.grid && frame.part == Part::Lit) return invalid(Invalid::MoonOnGrid, options, syntax);
    return Ok{};
}

}  // namespace

Status validate_scene(const SceneOptions& options, OptionSyntax syntax) {
    const Camera& camera = options.frame.camera;
    const glm::vec3 sight = camera.target - camera.eye;
    if (glm::length(sight) < 1e-6f) return invalid(Invalid::EyeAtTarget, options, syntax);
    // <=, not <: a zero up vector makes both sides 0 and must be refused too.
    if (glm::length(glm::cross(sight, camera.up)) <= 1e-6f * glm::length(sight) * glm::length(camera.up))
        return invalid(Invalid::Up, options, syntax);
    if (camera.near_plane >= camera.far_plane) return invalid(Invalid::NearFar, options, syntax);
    if (!ior_and_dispersion_fit(options.frame.ior, options.frame.dispersion))
        return invalid(Invalid::IorDispersion, options, syntax);
    if (!view_allowed(options.frame.view, options.frame.part)) return invalid(Invalid::ViewUv, options, syntax);
    // Numbers that are finite one by one can still overflow together (a target at 3e38, a far plane
    // of 3e38 with a near plane of 1e10, a field of view of 1e-38 degrees): the renderer needs
    // finite matrices, or it draws nothing and says nothing.
    auto finite = [](const glm::mat4& m) {
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(m[c][r])) return false;
        return true;
    };
    if (options.frame.room.on || options.frame.moon.on)
        if (Status valid = validate_near(options, syntax); !valid) return valid;
    const glm::mat4 view = camera.view();
    if (!finite(view)) return invalid(Invalid::CameraOverflow, options, syntax);
    const Frame& frame = options.frame;
    const glm::mat4 projection = camera.projection(float(frame.width) / float(frame.height));
    if (!finite(projection) || !finite(texture_matrix(view, projection)))
        return invalid(Invalid::ProjectionOverflow, options, syntax);
    return Ok{};
}

}  // namespace envmap

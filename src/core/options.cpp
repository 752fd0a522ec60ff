#include "options.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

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

// Stores a parsed value, or turns the parser's message into "--option: message" (in `syntax`).
template <class T, class Parse>
Result<bool> store(const Argument& argument, OptionSyntax syntax, T& target, Parse parse) {
    auto parsed = parse(argument.value);
    if (!parsed) return Error{option_name(argument.name, syntax) + ": " + parsed.error()};
    target = *parsed;
    return true;
}

// One of a few words: the value whose name (`name_of`) it is, among `values`.
template <class T, std::size_t N>
Result<T> parse_word(std::string_view text, const T (&values)[N], const char* (*name_of)(T), const char* expected) {
    for (const T value : values)
        if (text == name_of(value)) return value;
    return Error{std::string("expected ") + expected + ", got \"" + printable(text.substr(0, 64)) + "\""};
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

Result<float> parse_positive(std::string_view text) {
    Result<float> value = parse_float(text);
    if (value && *value <= 0.0f) return Error{"expected a number above 0, got " + std::string(text)};
    return value;
}

}  // namespace

Result<bool> apply_scene_option(const Argument& argument, SceneOptions& options, OptionSyntax syntax) {
    Frame& frame = options.frame;
    Camera& camera = frame.camera;
    const std::string& name = argument.name;
    const bool takes_value = name == "part" || name == "size" || name == "eye" || name == "target" ||
                             name == "up" || name == "fovy" || name == "near" || name == "far" ||
                             name == "cubemap" || name == "normalmap" || name == "subdivisions" ||
                             name == "ior" || name == "dispersion" || name == "fresnel" ||
                             name == "roughness" || name == "mipmaps" || name == "exposure" ||
                             name == "tonemap" || name == "view";
    if (!takes_value) return false;
    if (!argument.has_value) return Error{option_name(name, syntax) + ": missing value"};

    auto number_from = [](float min, float max) {
        return [min, max](std::string_view text) { return parse_float(text, min, max); };
    };
    if (name == "ior") return store(argument, syntax, frame.ior, number_from(kMinIor, kMaxIor));
    if (name == "dispersion") return store(argument, syntax, frame.dispersion, number_from(0.0f, kMaxDispersion));
    if (name == "roughness") return store(argument, syntax, frame.roughness, number_from(0.0f, kMaxRoughness));
    if (name == "fresnel") return store(argument, syntax, frame.fresnel, parse_bool);
    if (name == "mipmaps") return store(argument, syntax, frame.mipmaps, parse_bool);
    if (name == "exposure") return store(argument, syntax, frame.exposure, number_from(kMinExposure, kMaxExposure));
    if (name == "tonemap") return store(argument, syntax, frame.tonemap, parse_tonemap);
    if (name == "view") return store(argument, syntax, frame.view, parse_view);

    if (name == "part") return store(argument, syntax, frame.part, parse_part);
    if (name == "eye") return store(argument, syntax, camera.eye, parse_vec3);
    if (name == "target") return store(argument, syntax, camera.target, parse_vec3);
    if (name == "up") return store(argument, syntax, camera.up, parse_vec3);
    if (name == "near") return store(argument, syntax, camera.near_plane, parse_positive);
    if (name == "far") return store(argument, syntax, camera.far_plane, parse_positive);
    if (name == "fovy")
        return store(argument, syntax, camera.fovy_degrees, [](std::string_view text) -> Result<float> {
            Result<float> value = parse_float(text);
            if (value && (*value <= 0.0f || *value >= 180.0f))
                return Error{"expected degrees between 0 and 180, got " + std::string(text)};
            return value;
        });
    if (name == "subdivisions")
        return store(argument, syntax, frame.subdivisions,
                     [](std::string_view text) { return parse_int(text, kMinSubdivisions, kMaxSubdivisions); });
    if (name == "size") {
        Size size;
        Result<bool> stored = store(argument, syntax, size, parse_size);
        frame.width = size.width, frame.height = size.height;
        return stored;
    }
    if (argument.value.empty()) return Error{option_name(name, syntax) + ": empty path"};
    (name == "cubemap" ? options.cubemap : options.normalmap) = argument.value;
    return true;
}

Status validate_scene(const SceneOptions& options, OptionSyntax syntax) {
    const auto o = [syntax](std::string_view name) { return option_name(name, syntax); };
    const Camera& camera = options.frame.camera;
    const glm::vec3 sight = camera.target - camera.eye;
    if (glm::length(sight) < 1e-6f) return Error{o("eye") + " and " + o("target") + ": the eye must not be at the target"};
    // <=, not <: a zero up vector makes both sides 0 and must be refused too.
    if (glm::length(glm::cross(sight, camera.up)) <= 1e-6f * glm::length(sight) * glm::length(camera.up))
        return Error{o("up") + ": must not be zero or along the line of sight from " + o("eye") + " to " + o("target")};
    if (camera.near_plane >= camera.far_plane) return Error{o("near") + " and " + o("far") + ": near must be less than far"};
    if (!ior_and_dispersion_fit(options.frame.ior, options.frame.dispersion)) {
        const double ior = options.frame.ior, dispersion = options.frame.dispersion;
        return Error{o("ior") + " and " + o("dispersion") + ": ior - dispersion must be at least 1 (below 1, light "
                     "entering the glass would reflect totally); got " + format_number(ior) + " - " +
                     format_number(dispersion) + " = " + format_number(ior - dispersion)};
    }
    if (options.frame.view == View::Uv && options.frame.part != Part::BumpMirror)
        return Error{o("view") + ": uv shows the normal map's coordinates, which only part 4 has"};
    // Numbers that are finite one by one can still overflow together (a target at 3e38, a far plane
    // of 3e38 with a near plane of 1e10, a field of view of 1e-38 degrees): the renderer needs
    // finite matrices, or it draws nothing and says nothing.
    auto finite = [](const glm::mat4& m) {
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(m[c][r])) return false;
        return true;
    };
    const glm::mat4 view = camera.view();
    if (!finite(view))
        return Error{o("eye") + ", " + o("target") + " and " + o("up") + ": the numbers are too large to compute the camera with"};
    const Frame& frame = options.frame;
    const glm::mat4 projection = camera.projection(float(frame.width) / float(frame.height));
    if (!finite(projection) || !finite(texture_matrix(view, projection)))
        return Error{o("fovy") + ", " + o("near") + " and " + o("far") + ": the numbers are too extreme to compute the projection with"};
    return Ok{};
}

const char* scene_options_help() {
    return "  --part N             exercise: 1 cube-mapped sphere, 2 background, 3 mirror,\n"
           "                       4 bump-mapped mirror, 5 glass sphere (beyond week 7) (default 3)\n"
           "  --size WxH           image size in pixels (default 512x512)\n"
           "  --eye x,y,z          camera position (default 0,0,3)\n"
           "  --target x,y,z       point looked at (default 0,0,0)\n"
           "  --up x,y,z           up direction (default 0,1,0)\n"
           "  --fovy DEG           vertical field of view (default 45)\n"
           "  --near N, --far F    clip planes (default 0.1 and 10)\n"
           "  --cubemap PATH       a cube-map folder: posx..negz, px..nz, right..back or the\n"
           "                       course's cm_left..cm_front, as PNG, JPEG or .hdr; or one file:\n"
           "                       a 2:1 panorama, a 4:3 or 3:4 cross, a 6:1 or 1:6 strip\n"
           "                       (default: textures/sky)\n"
           "  --normalmap FILE     normal map for part 4 (default: textures/normalmap.png)\n"
           "  --subdivisions L     sphere subdivision level 0-8 (default 6)\n"
           "  --ior X              part 5: index of refraction of the glass, 1-3 (default 1.5)\n"
           "  --dispersion S       part 5: red, green and blue see ior-S, ior and ior+S; 0-0.2,\n"
           "                       and ior - S at least 1 (default 0)\n"
           "  --fresnel on|off     part 5: Schlick's Fresnel reflection on the glass (default on;\n"
           "                       off shows the light through the ball alone)\n"
           "  --roughness R        parts 3-5: GGX roughness 0-1; 0 is the exact mirror (default 0)\n"
           "  --mipmaps on|off     trilinear filtering (mipmaps) of the cube map (default off,\n"
           "                       as in the course)\n"
           "  --exposure EV        exposure in stops, -16 to 16: the environment's linear values\n"
           "                       times 2^EV before the tone map (default 0)\n"
           "  --tonemap T          aces, reinhard or clamp: how linear values become the screen's\n"
           "                       (sRGB-encoded); default aces for HDR environments; 8-bit ones are\n"
           "                       shown as stored unless --exposure or --tonemap is given\n"
           "  --view V             shaded, or a debug view of every lookup: direction (0.5 + 0.5 d),\n"
           "                       face (one colour per cube face), uv (part 4: the normal map's\n"
           "                       u, v) (default shaded)\n";
}

}  // namespace envmap

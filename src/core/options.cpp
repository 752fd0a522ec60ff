#include "options.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

#include "parse.hpp"

namespace envmap {

Result<std::vector<Argument>> split_arguments(int argc, const char* const* argv,
                                              std::initializer_list<std::string_view> flags) {
    std::vector<Argument> arguments;
    for (int i = 1; i < argc; ++i) {
        const std::string_view text = argv[i];
        if (text.size() < 3 || text.substr(0, 2) != "--")
            return Error{"unexpected argument \"" + std::string(text) + "\" (options start with --; see --help)"};
        Argument argument;
        const std::size_t equals = text.find('=');
        argument.name = std::string(text.substr(0, equals));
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

namespace {

// Stores a parsed value, or turns the parser's message into "--option: message".
template <class T, class Parse>
Result<bool> store(const Argument& argument, T& target, Parse parse) {
    auto parsed = parse(argument.value);
    if (!parsed) return Error{argument.name + ": " + parsed.error()};
    target = *parsed;
    return true;
}

Result<float> parse_positive(std::string_view text) {
    Result<float> value = parse_float(text);
    if (value && *value <= 0.0f) return Error{"expected a number above 0, got " + std::string(text)};
    return value;
}

}  // namespace

Result<bool> apply_scene_option(const Argument& argument, SceneOptions& options) {
    Frame& frame = options.frame;
    Camera& camera = frame.camera;
    const std::string& name = argument.name;
    const bool takes_value = name == "--part" || name == "--size" || name == "--eye" || name == "--target" ||
                             name == "--up" || name == "--fovy" || name == "--near" || name == "--far" ||
                             name == "--cubemap" || name == "--normalmap" || name == "--subdivisions";
    if (!takes_value) return false;
    if (!argument.has_value) return Error{name + ": missing value"};

    if (name == "--part") return store(argument, frame.part, parse_part);
    if (name == "--eye") return store(argument, camera.eye, parse_vec3);
    if (name == "--target") return store(argument, camera.target, parse_vec3);
    if (name == "--up") return store(argument, camera.up, parse_vec3);
    if (name == "--near") return store(argument, camera.near_plane, parse_positive);
    if (name == "--far") return store(argument, camera.far_plane, parse_positive);
    if (name == "--fovy")
        return store(argument, camera.fovy_degrees, [](std::string_view text) -> Result<float> {
            Result<float> value = parse_float(text);
            if (value && (*value <= 0.0f || *value >= 180.0f))
                return Error{"expected degrees between 0 and 180, got " + std::string(text)};
            return value;
        });
    if (name == "--subdivisions")
        return store(argument, frame.subdivisions,
                     [](std::string_view text) { return parse_int(text, kMinSubdivisions, kMaxSubdivisions); });
    if (name == "--size") {
        Size size;
        Result<bool> stored = store(argument, size, parse_size);
        frame.width = size.width, frame.height = size.height;
        return stored;
    }
    if (argument.value.empty()) return Error{name + ": empty path"};
    (name == "--cubemap" ? options.cubemap : options.normalmap) = argument.value;
    return true;
}

Status validate_scene(const SceneOptions& options) {
    const Camera& camera = options.frame.camera;
    const glm::vec3 sight = camera.target - camera.eye;
    if (glm::length(sight) < 1e-6f) return Error{"--eye and --target: the eye must not be at the target"};
    // <=, not <: a zero up vector makes both sides 0 and must be refused too.
    if (glm::length(glm::cross(sight, camera.up)) <= 1e-6f * glm::length(sight) * glm::length(camera.up))
        return Error{"--up: must not be zero or along the line of sight from --eye to --target"};
    if (camera.near_plane >= camera.far_plane) return Error{"--near and --far: near must be less than far"};
    return Ok{};
}

const char* scene_options_help() {
    return "  --part N             exercise: 1 cube-mapped sphere, 2 background, 3 mirror,\n"
           "                       4 bump-mapped mirror (default 3)\n"
           "  --size WxH           image size in pixels (default 512x512)\n"
           "  --eye x,y,z          camera position (default 0,0,3)\n"
           "  --target x,y,z       point looked at (default 0,0,0)\n"
           "  --up x,y,z           up direction (default 0,1,0)\n"
           "  --fovy DEG           vertical field of view (default 45)\n"
           "  --near N, --far F    clip planes (default 0.1 and 10)\n"
           "  --cubemap DIR        cube-map folder: posx..negz, px..nz, right..back or the\n"
           "                       course's cm_left..cm_front, as PNG or JPEG (default: textures/sky)\n"
           "  --normalmap FILE     normal map for part 4 (default: textures/normalmap.png)\n"
           "  --subdivisions L     sphere subdivision level 0-8 (default 6)\n";
}

}  // namespace envmap

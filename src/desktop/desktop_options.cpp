#include "desktop_options.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/cubemap.hpp"
#include "core/parse.hpp"

namespace envmap::desktop {

Result<DesktopOptions> parse_desktop_options(int argc, const char* const* argv) {
    Result<std::vector<Argument>> arguments = split_arguments(argc, argv, {"--help"});
    if (!arguments) return Error{arguments.error()};

    DesktopOptions options;
    options.scene.frame.width = kDefaultWindowWidth;
    options.scene.frame.height = kDefaultWindowHeight;
    for (const Argument& argument : *arguments) {
        if (argument.name == "help") {
            options.help = true;
            return options;
        }
        Result<bool> applied = apply_scene_option(argument, options.scene);
        if (!applied) return Error{applied.error()};
        if (*applied) continue;
        const bool own = argument.name == "frames" || argument.name == "screenshot" || argument.name == "animate";
        if (own && !argument.has_value) return Error{"--" + argument.name + ": missing value"};
        if (argument.name == "frames") {
            Result<int> frames = parse_int(argument.value, 1, 1000000000);
            if (!frames) return Error{"--frames: " + frames.error()};
            options.frames = *frames;
        } else if (argument.name == "screenshot") {
            if (argument.value.empty()) return Error{"--screenshot: empty path"};
            options.screenshot = argument.value;
        } else if (argument.name == "animate") {
            Result<bool> animate = parse_bool(argument.value);
            if (!animate) return Error{"--animate: " + animate.error()};
            options.animate = *animate;
        } else {
            return Error{"--" + argument.name + ": unknown option (see --help)"};
        }
    }
    if (Status valid = validate_scene(options.scene); !valid) return Error{valid.error()};
    return options;
}

std::string desktop_help() {
    // The scene options are envmap-render's; only --size means the window here.
    std::istringstream scene_lines(scene_options_help());
    std::string scene_help, line;
    while (std::getline(scene_lines, line)) {
        if (line.rfind("  --size", 0) == 0)
            line = "  --size WxH           window size in screen coordinates (default 1024x768)";
        scene_help += line + "\n";
    }
    return "Usage: envmap [options]\n"
           "Opens a window with one exercise of week 7 (environment and normal mapping) on OpenGL 3.3.\n"
           "\n"
           "Controls:\n"
           "  1 2 3 4              switch part (W07P1 .. W07P4)\n"
           "  5                    the glass sphere (beyond week 7)\n"
           "  6                    the environment as light (beyond week 7)\n"
           "  Space                orbit animation on/off\n"
           "  left-drag            orbit the camera about the target\n"
           "  wheel                zoom\n"
           "  arrow keys           orbit a step (a 24th of the window's height dragged)\n"
           "  + and -              zoom a wheel notch in and out\n"
           "  C                    cycle cube maps: textures/sky, textures/debug, textures/sunsky.hdr, textures/room (a box\n"
           "                       room: box projection), and --cubemap if given\n"
           "  R                    reload shaders and textures from disk (a shader that fails to\n"
           "                       compile prints its log; the last good program stays in use)\n"
           "  S                    save a screenshot PNG in the current folder and print its path\n"
           "  F or F11             toggle fullscreen\n"
           "  I, Shift+I           index of refraction up, down (steps of 0.05, 1-3; part 5)\n"
           "  D, Shift+D           dispersion up, down (steps of 0.01, 0-0.2; part 5)\n"
           "  G, Shift+G           roughness up, down (steps of 0.05, 0-1; parts 3-6)\n"
           "  E                    Fresnel reflection on/off (part 5)\n"
           "  M                    mipmaps (trilinear filtering of the cube map) on/off\n"
           "  K, Shift+K           metallic up, down (steps of 0.05, 0-1; part 6)\n"
           "  P                    the next material: gold, copper, plastic, chalk (part 6)\n"
           "  L                    cycle the lighting: both, diffuse, specular, dfg (part 6)\n"
           "  H                    spherical-harmonic window none/hanning (part 6)\n"
           "  W                    white furnace on/off (part 6)\n"
           "  B                    the material grid on/off (part 6)\n"
           "  [ and ]              exposure down, up (steps of 0.5 EV, -16 to 16)\n"
           "  T                    cycle tone maps: auto (aces for HDR), aces, reinhard, clamp\n"
           "  V                    cycle views: shaded, direction, face, uv (part 4)\n"
           "  drop files           a file (panorama, cross, strip), a folder, or six face files\n"
           "                       dropped on the window become the environment\n"
           "  Esc                  quit\n"
           "\n"
           "Options:\n" +
           scene_help +
           "  --frames N           quit after N frames\n"
           "  --screenshot FILE    save the last frame as a PNG before quitting\n"
           "  --animate on|off     orbit animation at start (default on; off with --frames or\n"
           "                       --screenshot, so that scripted runs are repeatable)\n"
           "  --help               this text\n"
           "\n"
           "Environment: ENVMAP_SHADER_DIR=DIR reads the shaders (envmap.vert, envmap.frag and\n"
           "prefilter.frag) from DIR.\n"
           "Exit status: 0 done, 2 bad option, 3 bad input file, 4 no window or GL 3.3 context,\n"
           "5 render failed.\n";
}

View next_view(const Frame& frame) {
    switch (frame.view) {
        case View::Shaded: return View::Direction;
        case View::Direction: return View::Face;
        case View::Face: return view_allowed(View::Uv, frame.part) ? View::Uv : View::Shaded;
        case View::Uv: return View::Shaded;
    }
    return View::Shaded;
}

Tonemap next_tonemap(Tonemap tonemap) {
    switch (tonemap) {
        case Tonemap::Auto: return Tonemap::Aces;
        case Tonemap::Aces: return Tonemap::Reinhard;
        case Tonemap::Reinhard: return Tonemap::Clamp;
        case Tonemap::Clamp: return Tonemap::Auto;
    }
    return Tonemap::Auto;
}

float stepped_exposure(float exposure, int steps) {
    const float on_grid = std::round(exposure / kExposureStep) * kExposureStep;
    return std::clamp(on_grid + float(steps) * kExposureStep, kMinExposure, kMaxExposure);
}

std::string tone_and_view_label(const Frame& frame) {
    std::string label;
    if (frame.view != View::Shaded) label += std::string(" \u2014 ") + view_name(frame.view) + " view";
    if (frame.exposure != 0.0f || frame.tonemap != Tonemap::Auto) {
        label += " \u2014 EV " + std::string(frame.exposure > 0.0f ? "+" : "") + format_number(frame.exposure);
        label += std::string(" ") + tonemap_name(frame.tonemap);
    }
    return label;
}

Result<std::string> dropped_environment(const std::vector<std::string>& paths) {
    if (paths.size() == 1) return paths[0];
    if (paths.size() != std::size_t(kFaceCount))
        return Error{"drop: " + std::to_string(paths.size()) +
                     " files; drop one (a panorama, cross or strip), a folder, or the six faces of a cube map"};
    // The six faces: one folder, and names that make a cube map there.
    auto folder_of = [](const std::string& path) {
        const std::size_t slash = path.find_last_of('/');
        return slash == std::string::npos ? std::string(".") : path.substr(0, slash == 0 ? 1 : slash);
    };
    const std::string folder = folder_of(paths[0]);
    std::vector<std::string> names;
    for (const std::string& path : paths) {
        if (folder_of(path) != folder)
            return Error{"drop: the six faces must come from one folder (" + folder + " and " + folder_of(path) + ")"};
        names.push_back(path.substr(path.find_last_of('/') + 1));
    }
    Result<CubeMapFiles> faces = match_cube_map_files(folder, names);
    if (!faces) return Error{"drop: " + faces.error()};
    return folder;
}

}  // namespace envmap::desktop

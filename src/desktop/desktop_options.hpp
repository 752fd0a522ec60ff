// The command line of `envmap`, the desktop window: the scene options of envmap-render (same names,
// same one-line errors) plus the few that make the window scriptable.
#pragma once

#include <optional>
#include <string>

#include "core/exit.hpp"
#include "core/options.hpp"

namespace envmap::desktop {

constexpr int kDefaultWindowWidth = 1024;
constexpr int kDefaultWindowHeight = 768;

struct DesktopOptions {
    SceneOptions scene;       // scene.frame.width/height: the window size (--size), 1024x768 by default
    int frames = 0;           // --frames N: quit after N frames; 0 runs until the window closes
    std::string screenshot;   // --screenshot FILE: the last frame is saved there before quitting
    std::optional<bool> animate;  // --animate on|off; unset: on, unless --frames or --screenshot is given
    bool help = false;

    // The orbit animation at start. Scripted runs (--frames, --screenshot) are deterministic: they
    // keep the camera still unless --animate on asks otherwise.
    bool animate_at_start() const { return animate.value_or(frames == 0 && screenshot.empty()); }
};

// Parses and validates the command line. Errors read like envmap-render's: "--eye: ...".
Result<DesktopOptions> parse_desktop_options(int argc, const char* const* argv);

// The whole --help text: usage, controls, options, exit statuses.
std::string desktop_help();

}  // namespace envmap::desktop

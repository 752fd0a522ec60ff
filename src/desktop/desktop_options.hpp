// The command line of `envmap`, the desktop window: the scene options of envmap-render (same names,
// same one-line errors) plus the few that make the window scriptable.
#pragma once

#include <optional>
#include <string>
#include <vector>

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

// The keys of exposure, tone map and debug view, as changes of the frame (no window needed).
// V: shaded, direction, face, and uv in part 4 only, then shaded again.
View next_view(const Frame& frame);
// T: auto (aces for HDR, 8-bit as stored), aces, reinhard, clamp, then auto again.
Tonemap next_tonemap(Tonemap tonemap);
// [ and ]: `steps` steps of kExposureStep down (< 0) or up, onto that grid, within
// kMinExposure..kMaxExposure.
float stepped_exposure(float exposure, int steps);
// What the window's title says of them: "" for the defaults, else e.g. " — face view",
// " — EV +1.5 reinhard" (each part leading with " — ").
std::string tone_and_view_label(const Frame& frame);

// Paths dropped on the window, as the environment to load: one path (a folder, or a panorama,
// cross or strip file) is itself; six files of one folder whose names make a cube map in one of the
// layouts (match_cube_map_files) are that folder. Anything else: why not, in one line.
Result<std::string> dropped_environment(const std::vector<std::string>& paths);

}  // namespace envmap::desktop

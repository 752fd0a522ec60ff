// The desktop shell: the app loop. The window's events (window.hpp) become the core's Viewer
// events (core/viewer.hpp), the shared renderer draws the viewer's Frame, and the keys that only
// the desktop has (cube maps, reload, screenshots, fullscreen, quit) are handled here.
#pragma once

#include "desktop_options.hpp"

namespace envmap::desktop {

// Opens the window and runs until it closes (or --frames are done). Returns an exit status.
int run(const DesktopOptions& options);

}  // namespace envmap::desktop

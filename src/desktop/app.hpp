// The desktop shell: a GLFW window with a GL 3.3 core context, whose inputs become a Frame that the
// shared renderer draws. Everything but the window and its events comes from the core.
#pragma once

#include "desktop_options.hpp"

namespace envmap::desktop {

// Opens the window and runs until it closes (or --frames are done). Returns an exit status.
int run(const DesktopOptions& options);

}  // namespace envmap::desktop

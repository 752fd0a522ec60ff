// envmap: the week-7 exercises in a desktop window (GLFW, OpenGL 3.3 core).
#include <cstdio>

#include "app.hpp"
#include "desktop_options.hpp"

using namespace envmap;
using namespace envmap::desktop;

int main(int argc, char** argv) {
    envmap::Result<DesktopOptions> options = parse_desktop_options(argc, argv);
    if (!options) {
        std::fprintf(stderr, "envmap: %s\n", options.error().c_str());
        return kExitBadOption;
    }
    if (options->help) {
        std::fputs(desktop_help().c_str(), stdout);
        return kExitOk;
    }
    return run(*options);
}

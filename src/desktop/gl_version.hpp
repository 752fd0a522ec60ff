// The GL version a context reports, and whether it is the 3.3 the desktop shell asked for.
#pragma once

#include <string_view>

#include "core/result.hpp"

namespace envmap::desktop {

struct GlVersion {
    int major = 0;
    int minor = 0;
};
constexpr GlVersion kRequiredGlVersion{3, 3};

// Reads the leading "major.minor" of glGetString(GL_VERSION): "4.5 (Core Profile) Mesa 22.3.6",
// "3.3.0 NVIDIA 535.54", "OpenGL ES 3.2 Mesa" (the "OpenGL ES " prefix is skipped).
Result<GlVersion> parse_gl_version(std::string_view text);

bool at_least(GlVersion version, GlVersion required);

}  // namespace envmap::desktop

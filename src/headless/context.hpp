// A GL 3.3 core context with no window and no display: OSMesa (software) or EGL surfaceless
// (Mesa's successor to OSMesa, and real GPUs). Draw into a RenderTarget; there is no default
// framebuffer to speak of.
#pragma once

#include <memory>
#include <string>

#include "core/result.hpp"
#include "gl/gl.hpp"

namespace envmap {

enum class Backend { OSMesa, Egl };
const char* backend_name(Backend backend);

class HeadlessContext {
public:
    virtual ~HeadlessContext() = default;
    virtual GlProcAddress proc_address() const = 0;

    // Creates the context, makes it current and loads the GL functions.
    static Result<std::unique_ptr<HeadlessContext>> create(Backend backend);
};

}  // namespace envmap

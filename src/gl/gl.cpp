#include "gl.hpp"

namespace envmap {

#if !defined(__EMSCRIPTEN__)
#define ENVMAP_GL_DEFINE(type, name) type name = nullptr;
ENVMAP_GL_FUNCTIONS(ENVMAP_GL_DEFINE)
#undef ENVMAP_GL_DEFINE
#endif

Status load_gl([[maybe_unused]] GlProcAddress get_proc_address) {
#if !defined(__EMSCRIPTEN__)
    std::string missing;
#define ENVMAP_GL_LOAD(type, name)                                      \
    name = reinterpret_cast<type>(get_proc_address(#name));            \
    if (!name) missing += missing.empty() ? #name : ", " #name;
    ENVMAP_GL_FUNCTIONS(ENVMAP_GL_LOAD)
#undef ENVMAP_GL_LOAD
    if (!missing.empty()) return Error{"the GL context lacks " + missing};
#endif
    return Ok{};
}

std::string gl_description() {
    auto text = [](GLenum name) {
        const GLubyte* value = glGetString(name);
        return value ? std::string(reinterpret_cast<const char*>(value)) : std::string("?");
    };
    return text(GL_VERSION) + ", " + text(GL_RENDERER);
}

}  // namespace envmap

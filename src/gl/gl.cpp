#include "gl.hpp"

#include <algorithm>

#if defined(__EMSCRIPTEN__)
// Two calls of the course page's own WebGL glue (web/main.js), beside the GL functions it forwards:
// the framebuffer bound now, by the id the glue gave it, and an extension enabled (WebGL enables
// one by getExtension), 1 if the context has it.
#define ENVMAP_PAGE_IMPORT(name) __attribute__((import_module("env"), import_name(#name)))
extern "C" ENVMAP_PAGE_IMPORT(envmap_bound_framebuffer) GLuint envmap_bound_framebuffer();
extern "C" ENVMAP_PAGE_IMPORT(envmap_enable_extension) int envmap_enable_extension(const char* name);
#endif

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

bool enable_float_render_targets() {
#if defined(__EMSCRIPTEN__)
    return envmap_enable_extension("EXT_color_buffer_float") != 0;
#else
    return true;
#endif
}

GLuint bound_framebuffer() {
#if defined(__EMSCRIPTEN__)
    return envmap_bound_framebuffer();
#else
    GLint framebuffer = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &framebuffer);
    return GLuint(framebuffer);
#endif
}

void allocate_levels(GLenum target, bool half_float, int width, int height, int levels) {
#if defined(__EMSCRIPTEN__)
    glTexStorage2D(target, levels, half_float ? GL_RGBA16F : GL_RGBA8, width, height);
#else
    const bool cube = target == GL_TEXTURE_CUBE_MAP;
    for (int level = 0; level < levels; ++level)
        for (int face = 0; face < (cube ? 6 : 1); ++face)
            glTexImage2D(cube ? GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face) : target, level,
                         half_float ? GL_RGBA16F : GL_RGBA8, std::max(1, width >> level), std::max(1, height >> level), 0,
                         GL_RGBA, half_float ? GL_HALF_FLOAT : GL_UNSIGNED_BYTE, nullptr);
#endif
}

int full_levels(int width, int height) {
    int levels = 1;
    while ((std::max(width, height) >> levels) > 0) ++levels;
    return levels;
}

}  // namespace envmap

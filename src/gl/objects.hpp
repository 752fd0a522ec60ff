// Owning handles for GL objects: each is deleted exactly once, by whoever holds it last.
#pragma once

#include <utility>

#include "gl.hpp"

namespace envmap {

template <class Kind>
class GlObject {
public:
    GlObject() = default;
    explicit GlObject(GLuint id) : id_(id) {}
    ~GlObject() { reset(); }
    GlObject(GlObject&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    GlObject& operator=(GlObject&& other) noexcept {
        if (this != &other) reset(), id_ = std::exchange(other.id_, 0);
        return *this;
    }
    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;

    static GlObject create() { return GlObject(Kind::create()); }
    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_) Kind::destroy(id_);
        id_ = 0;
    }

private:
    GLuint id_ = 0;
};

#define ENVMAP_GL_GEN_KIND(Kind, gen, del)                                  \
    struct Kind {                                                           \
        static GLuint create() { GLuint id = 0; gen(1, &id); return id; }   \
        static void destroy(GLuint id) { del(1, &id); }                     \
    };
ENVMAP_GL_GEN_KIND(BufferKind, glGenBuffers, glDeleteBuffers)
ENVMAP_GL_GEN_KIND(VertexArrayKind, glGenVertexArrays, glDeleteVertexArrays)
ENVMAP_GL_GEN_KIND(TextureKind, glGenTextures, glDeleteTextures)
ENVMAP_GL_GEN_KIND(FramebufferKind, glGenFramebuffers, glDeleteFramebuffers)
ENVMAP_GL_GEN_KIND(RenderbufferKind, glGenRenderbuffers, glDeleteRenderbuffers)
#undef ENVMAP_GL_GEN_KIND

struct ProgramKind {
    static GLuint create() { return glCreateProgram(); }
    static void destroy(GLuint id) { glDeleteProgram(id); }
};
struct ShaderKind {
    static void destroy(GLuint id) { glDeleteShader(id); }
};

using Buffer = GlObject<BufferKind>;
using VertexArray = GlObject<VertexArrayKind>;
using Texture = GlObject<TextureKind>;
using Framebuffer = GlObject<FramebufferKind>;
using Renderbuffer = GlObject<RenderbufferKind>;
using Program = GlObject<ProgramKind>;
using Shader = GlObject<ShaderKind>;

}  // namespace envmap

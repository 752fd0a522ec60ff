// The one place that knows which GL the target has. WebGL2 (Emscripten) links the GLES 3.0
// functions directly; native targets load the same functions at run time from whichever context
// the shell made (GLFW, OSMesa or EGL), so that no GL library has to be linked.
#pragma once

#if defined(__EMSCRIPTEN__)
#include <GLES3/gl3.h>
#else
#include <GL/glcorearb.h>  // types and PFN typedefs only: GL_GLEXT_PROTOTYPES is not defined

// Every GL entry point the renderer uses, as (pointer type, name).
#define ENVMAP_GL_FUNCTIONS(X)                                          \
    X(PFNGLACTIVETEXTUREPROC, glActiveTexture)                          \
    X(PFNGLATTACHSHADERPROC, glAttachShader)                            \
    X(PFNGLBINDBUFFERPROC, glBindBuffer)                                \
    X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer)                      \
    X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer)                    \
    X(PFNGLBINDTEXTUREPROC, glBindTexture)                              \
    X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray)                      \
    X(PFNGLBUFFERDATAPROC, glBufferData)                                \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, glCheckFramebufferStatus)        \
    X(PFNGLCLEARPROC, glClear)                                          \
    X(PFNGLCLEARCOLORPROC, glClearColor)                                \
    X(PFNGLCOMPILESHADERPROC, glCompileShader)                          \
    X(PFNGLCREATEPROGRAMPROC, glCreateProgram)                          \
    X(PFNGLCREATESHADERPROC, glCreateShader)                            \
    X(PFNGLCULLFACEPROC, glCullFace)                                    \
    X(PFNGLDELETEBUFFERSPROC, glDeleteBuffers)                          \
    X(PFNGLDELETEFRAMEBUFFERSPROC, glDeleteFramebuffers)                \
    X(PFNGLDELETEPROGRAMPROC, glDeleteProgram)                          \
    X(PFNGLDELETERENDERBUFFERSPROC, glDeleteRenderbuffers)              \
    X(PFNGLDELETESHADERPROC, glDeleteShader)                            \
    X(PFNGLDELETETEXTURESPROC, glDeleteTextures)                        \
    X(PFNGLDELETEVERTEXARRAYSPROC, glDeleteVertexArrays)                \
    X(PFNGLDEPTHFUNCPROC, glDepthFunc)                                  \
    X(PFNGLDISABLEPROC, glDisable)                                      \
    X(PFNGLDRAWARRAYSPROC, glDrawArrays)                                \
    X(PFNGLDRAWELEMENTSPROC, glDrawElements)                            \
    X(PFNGLENABLEPROC, glEnable)                                        \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray)      \
    X(PFNGLFINISHPROC, glFinish)                                        \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer)      \
    X(PFNGLFRAMEBUFFERTEXTURE2DPROC, glFramebufferTexture2D)            \
    X(PFNGLGENBUFFERSPROC, glGenBuffers)                                \
    X(PFNGLGENERATEMIPMAPPROC, glGenerateMipmap)                        \
    X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers)                      \
    X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers)                    \
    X(PFNGLGENTEXTURESPROC, glGenTextures)                              \
    X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays)                      \
    X(PFNGLGETERRORPROC, glGetError)                                    \
    X(PFNGLGETINTEGERVPROC, glGetIntegerv)                              \
    X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog)                  \
    X(PFNGLGETPROGRAMIVPROC, glGetProgramiv)                            \
    X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog)                    \
    X(PFNGLGETSHADERIVPROC, glGetShaderiv)                              \
    X(PFNGLGETSTRINGPROC, glGetString)                                  \
    X(PFNGLGETSTRINGIPROC, glGetStringi)                                \
    X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation)                \
    X(PFNGLLINKPROGRAMPROC, glLinkProgram)                              \
    X(PFNGLPIXELSTOREIPROC, glPixelStorei)                              \
    X(PFNGLREADPIXELSPROC, glReadPixels)                                \
    X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage)              \
    X(PFNGLSCISSORPROC, glScissor)                                      \
    X(PFNGLSHADERSOURCEPROC, glShaderSource)                            \
    X(PFNGLTEXIMAGE2DPROC, glTexImage2D)                                \
    X(PFNGLTEXSUBIMAGE2DPROC, glTexSubImage2D)                          \
    X(PFNGLTEXPARAMETERIPROC, glTexParameteri)                          \
    X(PFNGLUNIFORM1FPROC, glUniform1f)                                  \
    X(PFNGLUNIFORM1IPROC, glUniform1i)                                  \
    X(PFNGLUNIFORM3FVPROC, glUniform3fv)                                \
    X(PFNGLUNIFORM4FVPROC, glUniform4fv)                                \
    X(PFNGLUNIFORMMATRIX4FVPROC, glUniformMatrix4fv)                    \
    X(PFNGLUSEPROGRAMPROC, glUseProgram)                                \
    X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer)              \
    X(PFNGLVIEWPORTPROC, glViewport)

// The pointers live in namespace envmap, so code inside it calls them by their usual names and no
// symbol clashes with a GL library that may also be loaded.
namespace envmap {
#define ENVMAP_GL_DECLARE(type, name) extern type name;
ENVMAP_GL_FUNCTIONS(ENVMAP_GL_DECLARE)
#undef ENVMAP_GL_DECLARE
}  // namespace envmap
#endif

#include <string>

#include "core/result.hpp"

namespace envmap {

using GlProcAddress = void* (*)(const char* name);

// Loads the entry points through the context's own loader (glfwGetProcAddress,
// OSMesaGetProcAddress, eglGetProcAddress). On the web it has nothing to do.
Status load_gl(GlProcAddress get_proc_address);

// "4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)"
std::string gl_description();

// Whether the current context can render into half-float (RGBA16F) textures. Desktop GL 3.0 and
// later always can. WebGL2 can with EXT_color_buffer_float, which this enables on the current
// context (the page's build turns the automatic enabling of extensions off).
bool enable_float_render_targets();

// The framebuffer bound for drawing, to bind again after drawing elsewhere.
GLuint bound_framebuffer();

// Gives the texture bound to `target` (GL_TEXTURE_2D or GL_TEXTURE_CUBE_MAP: every face) `levels`
// mipmap levels without pixels, width x height at level 0, in RGBA16F (half_float) or RGBA8; the
// pixels come by glTexSubImage2D. WebGL2 with glTexStorage2D, once (emscripten's glTexImage2D brings
// its pixel-format tables into the page, and immutable storage uploads faster); desktop GL 3.3,
// which may lack it, level by level.
void allocate_levels(GLenum target, bool half_float, int width, int height, int levels);
// The levels of a full mipmap chain down to 1x1.
int full_levels(int width, int height);

}  // namespace envmap

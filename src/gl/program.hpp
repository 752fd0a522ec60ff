// Shader programs from the files in shaders/. The files are GLSL ES 3.00; the loader changes only
// the #version line where a context needs another one, may add #define lines after it, and keeps
// the file's own line numbers.
#pragma once

#include <string>
#include <utility>

#include "core/result.hpp"
#include "objects.hpp"

namespace envmap {

struct ShaderSource {
    std::string path;  // for messages: "shaders/envmap.frag"
    std::string text;
};

// The shader files: envmap.vert and envmap.frag, and prefilter.frag (glossy reflections; it may be
// left empty, and then a roughness above 0 draws the exact mirror and Renderer::prepare says why).
struct ShaderSources {
    ShaderSources() = default;
    ShaderSources(ShaderSource vertex, ShaderSource fragment, ShaderSource prefilter = {})
        : vertex(std::move(vertex)), fragment(std::move(fragment)), prefilter(std::move(prefilter)) {}
    ShaderSource vertex;
    ShaderSource fragment;
    ShaderSource prefilter;
    // The project's own files (natively, from the data folder): every uniform the renderer sets for a
    // program variant must be in it, or its build fails naming the uniform. Off for shaders a person
    // edits (ENVMAP_SHADER_DIR, the page's editor), whose variants may leave one out on purpose.
    bool own_files = false;
};

// Which #version the current context takes: "300 es" on WebGL2 and on desktop contexts with
// GL_ARB_ES3_compatibility (Mesa, NVIDIA, AMD), "330 core" elsewhere (macOS).
enum class GlslDialect { Es300, Core330 };
GlslDialect detect_glsl_dialect();

// Compiling one stage, with `defines` ("#define MODE 2\n" lines) before the file's second line, and
// linking a vertex and a fragment shader (one vertex shader may serve several programs), each in two
// steps: start_* issues the work and asks the driver nothing; check_* asks for the status, which
// waits until the driver is done (WebGL compiles beside the page until then). A renderer starts
// every program it needs, then checks them. A failure names the stage and the file (the program's
// files, `sources`) and carries the driver's log.
Shader start_compile(GLenum stage, const ShaderSource& source, GlslDialect dialect, const std::string& defines = {});
Status check_compiled(const Shader& shader, GLenum stage, const std::string& path);
Program start_link(const Shader& vertex, const Shader& fragment);
Status check_linked(const Program& program, const ShaderSources& sources);

}  // namespace envmap

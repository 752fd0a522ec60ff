#include "program.hpp"

#include <cstring>
#include <vector>

namespace envmap {

GlslDialect detect_glsl_dialect() {
#if defined(GL_ES_VERSION_3_0)
    return GlslDialect::Es300;
#else
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const GLubyte* name = glGetStringi(GL_EXTENSIONS, GLuint(i));
        if (name && std::strcmp(reinterpret_cast<const char*>(name), "GL_ARB_ES3_compatibility") == 0)
            return GlslDialect::Es300;
    }
    return GlslDialect::Core330;
#endif
}

namespace {

template <class Get, class GetLog>
std::string info_log(GLuint id, Get get, GetLog get_log) {
    GLint length = 0;
    get(id, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::size_t(length > 1 ? length : 1), '\0');
    get_log(id, GLsizei(log.size()), nullptr, log.data());
    std::string text(log.data());
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text.empty() ? "(the driver gave no log)" : text;
}

}  // namespace

Shader start_compile(GLenum stage, const ShaderSource& source, GlslDialect dialect, const std::string& defines) {
    // Swap the file's #version line for the context's, add the defines, then "#line 2" so that the
    // driver counts the rest of the file from its own second line.
    std::string body = source.text;
    if (body.compare(0, 8, "#version") == 0) {
        const std::size_t end = body.find('\n');
        body = end == std::string::npos ? std::string() : body.substr(end + 1);
    }
    const char* version = dialect == GlslDialect::Es300 ? "#version 300 es\n" : "#version 330 core\n";
    body = "#line 2\n" + body;
    const char* strings[] = {version, defines.c_str(), body.c_str()};

    Shader shader(glCreateShader(stage));
    glShaderSource(shader.id(), 3, strings, nullptr);
    glCompileShader(shader.id());
    return shader;
}

Status check_compiled(const Shader& shader, GLenum stage, const std::string& path) {
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (ok) return Ok{};
    return Error{path + ": " + (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader failed to compile:\n" +
                 info_log(shader.id(), glGetShaderiv, glGetShaderInfoLog)};
}

Program start_link(const Shader& vertex, const Shader& fragment) {
    Program program = Program::create();
    glAttachShader(program.id(), vertex.id());
    glAttachShader(program.id(), fragment.id());
    glLinkProgram(program.id());
    return program;  // the shaders are deleted with their Shader objects, once detached or unused
}

Status check_linked(const Program& program, const ShaderSources& sources) {
    GLint ok = GL_FALSE;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    if (ok) return Ok{};
    return Error{sources.vertex.path + " + " + sources.fragment.path + ": program failed to link:\n" +
                 info_log(program.id(), glGetProgramiv, glGetProgramInfoLog)};
}

}  // namespace envmap

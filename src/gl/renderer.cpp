#include "renderer.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "core/sphere.hpp"

namespace envmap {
namespace {

constexpr GLuint kPositionAttribute = 0;  // layout(location = 0) in shaders/envmap.vert

// The background quad of the slides: the whole NDC square, just in front of the far plane.
constexpr float kBackgroundQuad[] = {-1, -1, 0.999f, 1, -1, 0.999f, -1, 1, 0.999f, 1, 1, 0.999f};

void set_sampling(GLenum target, GLint wrap_s, GLint wrap_t) {
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, wrap_s);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, wrap_t);
}

void upload_rgba(GLenum target, const Image& image) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(target, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 image.rgba.data());
}

// Binds a texture, has `upload(target, i)` give it its pixels, and sets its sampling.
template <typename Upload>
void fill_cube_map(const Texture& texture, Upload&& upload) {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_CUBE_MAP, texture.id());
    for (int i = 0; i < kFaceCount; ++i) upload(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, i);
    set_sampling(GL_TEXTURE_CUBE_MAP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
}
template <typename Upload>
void fill_normal_map(const Texture& texture, Upload&& upload) {
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, texture.id());
    upload(GL_TEXTURE_2D, 0);
    // u wraps around the sphere; v runs pole to pole.
    set_sampling(GL_TEXTURE_2D, GL_REPEAT, GL_CLAMP_TO_EDGE);
    glActiveTexture(GL_TEXTURE0);
}

}  // namespace

Result<Renderer::Programs> Renderer::build_programs(const ShaderSources& shaders, GlslDialect dialect) {
    Result<Shader> vertex = compile_shader(GL_VERTEX_SHADER, shaders.vertex, dialect);
    if (!vertex) return Error{vertex.error()};
    Programs programs;
    for (int mode = 0; mode < kModeCount; ++mode) {
        const std::string define = std::string("#define MODE ") + char('0' + mode) + '\n';
        Result<Shader> fragment = compile_shader(GL_FRAGMENT_SHADER, shaders.fragment, dialect, define);
        if (!fragment) return Error{fragment.error()};
        Result<Program> program = link_program(*vertex, *fragment, shaders);
        if (!program) return Error{program.error()};
        ModeProgram& p = programs[mode];
        p.program = std::move(program).value();
        const GLuint id = p.program.id();
        p.model = glGetUniformLocation(id, "u_model");
        p.view = glGetUniformLocation(id, "u_view");
        p.projection = glGetUniformLocation(id, "u_projection");
        p.texture_matrix = glGetUniformLocation(id, "u_texture_matrix");
        p.eye = glGetUniformLocation(id, "u_eye");
        glUseProgram(id);
        glUniform1i(glGetUniformLocation(id, "u_cube_map"), 0);
        glUniform1i(glGetUniformLocation(id, "u_normal_map"), 1);
    }
    return programs;
}

Result<Renderer> Renderer::create(const ShaderSources& shaders) {
    Renderer renderer;
    renderer.dialect_ = detect_glsl_dialect();
    Result<Programs> programs = build_programs(shaders, renderer.dialect_);
    if (!programs) return Error{programs.error()};
    renderer.programs_ = std::move(programs).value();

    renderer.quad_vao_ = VertexArray::create();
    renderer.quad_positions_ = Buffer::create();
    glBindVertexArray(renderer.quad_vao_.id());
    glBindBuffer(GL_ARRAY_BUFFER, renderer.quad_positions_.id());
    glBufferData(GL_ARRAY_BUFFER, sizeof kBackgroundQuad, kBackgroundQuad, GL_STATIC_DRAW);
    glEnableVertexAttribArray(kPositionAttribute);
    glVertexAttribPointer(kPositionAttribute, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindVertexArray(0);

    // Until the shell gives it images, a texture samples as black (GL's rule for a texture with no
    // image), and part 4 is drawn as part 3 (a flat normal map).
    renderer.cube_map_ = Texture::create();
    renderer.normal_map_ = Texture::create();
#if defined(GL_TEXTURE_CUBE_MAP_SEAMLESS)
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);  // desktop GL; GLES3 and WebGL2 filter across faces anyway
#endif
    return renderer;
}

Status Renderer::reload_shaders(const ShaderSources& shaders) {
    Result<Programs> programs = build_programs(shaders, dialect_);
    if (!programs) return Error{programs.error()};
    programs_ = std::move(programs).value();
    return Ok{};
}

void Renderer::set_cube_map(const CubeMap& cube_map) {
    fill_cube_map(cube_map_, [&](GLenum target, int i) { upload_rgba(target, cube_map.faces[i]); });
}
void Renderer::set_cube_map(ImageUpload upload) { fill_cube_map(cube_map_, upload); }

void Renderer::set_normal_map(const Image& normal_map) {
    // The course uploads with UNPACK_FLIP_Y_WEBGL: t = 0 is the image's bottom row.
    Image flipped = normal_map;
    flip_rows(flipped);
    fill_normal_map(normal_map_, [&](GLenum target, int) { upload_rgba(target, flipped); });
    has_normal_map_ = true;
}
void Renderer::set_normal_map(ImageUpload upload) {
    fill_normal_map(normal_map_, upload);
    has_normal_map_ = true;
}

void Renderer::build_sphere(int level) {
    const SphereMesh mesh = make_sphere(level);
    if (!sphere_vao_) {
        sphere_vao_ = VertexArray::create();
        sphere_positions_ = Buffer::create();
        sphere_indices_ = Buffer::create();
    }
    glBindVertexArray(sphere_vao_.id());
    glBindBuffer(GL_ARRAY_BUFFER, sphere_positions_.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.positions.size() * sizeof(glm::vec3)), mesh.positions.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(kPositionAttribute);
    glVertexAttribPointer(kPositionAttribute, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, sphere_indices_.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    sphere_index_count_ = GLsizei(mesh.indices.size());
    sphere_level_ = level;
}

void Renderer::draw(const Frame& frame) {
    if (frame.subdivisions != sphere_level_) build_sphere(frame.subdivisions);

    glViewport(0, 0, frame.width, frame.height);
    glClearColor(frame.clear_colour.r, frame.clear_colour.g, frame.clear_colour.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);

    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_map_.id());
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, normal_map_.id());

    const glm::mat4 identity(1.0f);
    const glm::mat4 view = frame.camera.view();
    const glm::mat4 projection = frame.camera.projection(float(frame.width) / float(frame.height));
    auto use = [&](Mode mode, const glm::mat4& v, const glm::mat4& p, const glm::mat4& tex) {
        const ModeProgram& program = programs_[mode];
        glUseProgram(program.program.id());
        glUniformMatrix4fv(program.model, 1, GL_FALSE, glm::value_ptr(identity));
        glUniformMatrix4fv(program.view, 1, GL_FALSE, glm::value_ptr(v));
        glUniformMatrix4fv(program.projection, 1, GL_FALSE, glm::value_ptr(p));
        glUniformMatrix4fv(program.texture_matrix, 1, GL_FALSE, glm::value_ptr(tex));
        glUniform3fv(program.eye, 1, glm::value_ptr(frame.camera.eye));
    };

    // The sphere first, so that depth testing spares the background's hidden pixels.
    const bool mirror = frame.part == Part::Mirror || frame.part == Part::BumpMirror;
    const bool bumps = frame.part == Part::BumpMirror && has_normal_map_;
    use(bumps ? kModeBumpMirror : mirror ? kModeMirror : kModeNormal, view, projection, identity);
    glBindVertexArray(sphere_vao_.id());
    glDrawElements(GL_TRIANGLES, sphere_index_count_, GL_UNSIGNED_INT, nullptr);

    if (frame.part != Part::Sphere) {
        use(kModeBackground, identity, identity, texture_matrix(view, projection));
        glBindVertexArray(quad_vao_.id());
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    glBindVertexArray(0);
}

Image read_pixels(int width, int height) {
    Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4)};
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    flip_rows(image);  // GL's rows start at the bottom
    return image;
}

Result<RenderTarget> RenderTarget::create(int width, int height) {
    RenderTarget target;
    target.framebuffer_ = Framebuffer::create();
    target.colour_ = Renderbuffer::create();
    target.depth_ = Renderbuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer_.id());
    glBindRenderbuffer(GL_RENDERBUFFER, target.colour_.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, target.colour_.id());
    glBindRenderbuffer(GL_RENDERBUFFER, target.depth_.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, target.depth_.id());
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        return Error{"offscreen framebuffer " + std::to_string(width) + "x" + std::to_string(height) +
                     " is incomplete (status 0x" + std::to_string(status) + ")"};
    return target;
}

void RenderTarget::bind() const { glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id()); }

}  // namespace envmap

#include "renderer.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/packing.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/sphere.hpp"

namespace envmap {
namespace {

constexpr GLuint kPositionAttribute = 0;  // layout(location = 0) in shaders/envmap.vert

// Why glossy reflections cannot be drawn, in words: out of line and cold (see core/parse.hpp's
// expected), so that the text stays out of the page's first module.
[[gnu::noinline, gnu::cold]] std::string no_prefilter_source() {
    return "the prefilter shader (shaders/prefilter.frag) was not given: glossy reflections need it, and a "
           "roughness above 0 draws the exact mirror";
}
[[gnu::noinline, gnu::cold]] std::string no_environment_readback() {
    return "part 6: the environment's faces cannot be read back from this context (for its diffuse light)";
}
[[gnu::noinline, gnu::cold]] std::string no_cube_map_target() {
    return "glossy reflections: the context cannot render into a cube-map texture";
}

void set_sampling(GLenum target, GLint wrap_s, GLint wrap_t) {
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, wrap_s);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, wrap_t);
}

// Into the storage allocate_levels made: level 0 of `target`.
void upload_rgba(GLenum target, const Image& image) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (image.hdr())  // linear radiance, kept in half floats: filterable, and renderable for mipmaps
        glTexSubImage2D(target, 0, 0, 0, image.width, image.height, GL_RGBA, GL_HALF_FLOAT, image.half.data());
    else
        glTexSubImage2D(target, 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
}

// A new texture (storage is immutable) with every level a mipmap or the prefilter may need, bound
// to unit 0; its faces come by upload_cube_face.
void allocate_cube_map(Texture& texture, int size, bool hdr) {
    texture = Texture::create();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_CUBE_MAP, texture.id());
    allocate_levels(GL_TEXTURE_CUBE_MAP, hdr, size, size, full_levels(size, size));
    set_sampling(GL_TEXTURE_CUBE_MAP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
}
template <typename Upload>
void fill_normal_map(Texture& texture, int width, int height, Upload&& upload) {
    texture = Texture::create();
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, texture.id());
    allocate_levels(GL_TEXTURE_2D, false, width, height, 1);
    upload(GL_TEXTURE_2D, 0);
    // u wraps around the sphere; v runs pole to pole.
    set_sampling(GL_TEXTURE_2D, GL_REPEAT, GL_CLAMP_TO_EDGE);
    glActiveTexture(GL_TEXTURE0);
}

// The prefilter's draws: per face, M_tex turning the quad's NDC corner (x, y, 0.999, 1) into the
// face's direction for (sc, tc) = (x, y) (core's cube_face_axes: window row j of a face's
// framebuffer is its t row j): columns for x, y, z (unused) and w.
glm::mat4 face_matrix(int face) {
    const CubeFaceAxes a = cube_face_axes(face);
    return glm::mat4(glm::vec4(a.s, 0.0f), glm::vec4(a.t, 0.0f), glm::vec4(0.0f), glm::vec4(a.major, 0.0f));
}


std::string mode_label(int mode, bool glossy, bool room = false) {
    return std::string(" (MODE ") + char('0' + mode) + (glossy ? ", GLOSSY 1" : "") + (room ? ", ROOM 1)" : ")");
}

#if defined(__EMSCRIPTEN__)
constexpr bool kCheckUniforms = false;  // see UniformLookup
#else
constexpr bool kCheckUniforms = true;
#endif

// "shaders/envmap.frag (MODE 2): the program has no uniform u_eye, ...".
std::string missing_uniform(const std::string& label, const char* name) {
    return label + ": the program has no uniform " + name + ", which the renderer sets for it "
           "(declared and used in this variant? core/shader_interface.hpp lists them)";
}

}  // namespace

void Renderer::start_mode(Programs& programs, GlslDialect dialect, Mode mode, bool glossy, bool plain, bool room) {
    const int index = program_index(mode, glossy, plain, room);
    PendingProgram& pending = programs.pending[index];
    if (programs.modes[index].program || !programs.failures[index].empty() || pending.program) return;
    std::string defines = std::string("#define MODE ") + char('0' + mode) + '\n';
    if (glossy) defines += "#define GLOSSY 1\n";
    if (plain) defines += "#define PLAIN 1\n";
    if (room) defines += "#define ROOM 1\n";
    // The file's path in messages says which program it was: "shaders/envmap.frag (MODE 4): ...".
    pending.path = programs.sources.fragment.path + mode_label(mode, glossy, room);
    pending.fragment = start_compile(GL_FRAGMENT_SHADER, {pending.path, programs.sources.fragment.text}, dialect, defines);
    pending.program = start_link(mode == kModeLit ? lit_vertex(programs, dialect) : programs.vertex, pending.fragment);
}

// Part 6's vertex stage: envmap.vert with MODE_LIT, which works out the terms that vary slowly over
// the ball (E(n) / pi and the DFG table's (A, B)). Compiled once, the first time part 6 is built.
[[gnu::noinline]] const Shader& Renderer::lit_vertex(Programs& programs, GlslDialect dialect) {
    if (!programs.lit_vertex)  // its status is asked for by build_mode, once the fragment is issued too
        programs.lit_vertex = start_compile(GL_VERTEX_SHADER, programs.sources.vertex, dialect,
                                            std::string("#define MODE ") + char('0' + kModeLit) + '\n');
    return programs.lit_vertex;
}

[[gnu::noinline]] Status Renderer::check_lit_vertex(const Programs& programs) {
    return check_compiled(programs.lit_vertex, GL_VERTEX_SHADER, programs.sources.vertex.path + mode_label(kModeLit, false));
}

Status Renderer::build_mode(Programs& programs, GlslDialect dialect, Mode mode, bool glossy, bool plain, bool room) {
    const int index = program_index(mode, glossy, plain, room);
    if (programs.modes[index].program) return Ok{};
    if (!programs.failures[index].empty()) return Error{programs.failures[index]};
    start_mode(programs, dialect, mode, glossy, plain, room);
    PendingProgram pending = std::move(programs.pending[index]);
    programs.pending[index] = {};
    Status built = check_compiled(pending.fragment, GL_FRAGMENT_SHADER, pending.path);
    if (built && mode == kModeLit) built = check_lit_vertex(programs);
    if (built) built = check_linked(pending.program, programs.sources);
    if (!built) {
        programs.failures[index] = built.error();
        return built;
    }
    // Each variant's own uniforms (PLAIN has the tone map's as constants, MODE_NORMAL no u_eye, the
    // DFG table neither the environment nor the tone map).
    const bool quad = is_quad(mode), glass = mode == kModeGlass, lit = mode == kModeLit, dfg = mode == kModeDfg;
    const bool shown = !plain && !dfg;
    ModeProgram& p = programs.modes[index];
    p.program = std::move(pending.program);
    const GLuint id = p.program.id();
    UniformLookup find{id, kCheckUniforms && programs.sources.own_files};
    p.matrices.locate(find, mode == kModeBackground);
    p.eye = find("u_eye", (!quad || room) && mode != kModeNormal && mode != kModeDfg);
    p.glossy_lod = find("u_glossy_lod", glossy);
    p.ior = find("u_ior", glass);
    p.fresnel = find("u_fresnel", glass);
    p.tonemap = find("u_tonemap", shown);
    p.exposure = find("u_exposure", shown);
    p.decode_srgb = find("u_decode_srgb", shown);
    p.view = find("u_debug_view", shown);
    if (lit) locate_lighting(p, find);
    if (room) locate_room(p, find);
    glUseProgram(id);
    glUniform1i(find("u_cube_map", !glossy && !dfg), 0);
    glUniform1i(find("u_normal_map", mode == kModeBumpMirror), 1);
    glUniform1i(find("u_glossy", glossy), 2);
    glUniform1i(find("u_dfg", lit || dfg), 3);
    if (kCheckUniforms && find.missing) {
        p = {};
        programs.failures[index] = missing_uniform(pending.path, find.missing);
        return Error{programs.failures[index]};
    }
    return Ok{};
}

[[gnu::noinline]] void Renderer::locate_lighting(ModeProgram& p, UniformLookup& find) {
    p.irradiance = find("u_irradiance");
    p.base_color = find("u_base_color");
    p.metallic = find("u_metallic");
    p.roughness = find("u_roughness");
    p.lighting = find("u_lighting");
}

[[gnu::noinline]] void Renderer::locate_room(ModeProgram& p, UniformLookup& find) {
    p.room_min = find("u_room_min");
    p.room_max = find("u_room_max");
    p.probe = find("u_probe");
}

[[gnu::noinline]] void Renderer::set_room_uniforms(const ModeProgram& program, const DrawUniforms& u) {
    glUniform3fv(program.room_min, 1, glm::value_ptr(u.room_min));  // xyz
    glUniform3fv(program.room_max, 1, glm::value_ptr(u.room_max));
    glUniform3fv(program.probe, 1, glm::value_ptr(u.probe));
}

[[gnu::noinline]] void Renderer::set_lighting_uniforms(const ModeProgram& program, const DrawUniforms& u) {
    glm::vec3 irradiance[kShCount];
    for (int k = 0; k < kShCount; ++k) irradiance[k] = glm::vec3(u.irradiance[k]);
    glUniform3fv(program.irradiance, kShCount, glm::value_ptr(irradiance[0]));
    glUniform3fv(program.base_color, 1, glm::value_ptr(u.material));  // rgb
    glUniform1f(program.metallic, u.material.a);
    glUniform1f(program.roughness, u.roughness);
    glUniform1i(program.lighting, u.lighting);
}

GLint Renderer::UniformLookup::operator()(const char* name, bool used) {
    const GLint location = glGetUniformLocation(program, name);
    if (kCheckUniforms && strict && used && location < 0 && !missing) missing = name;
    return location;
}

void Renderer::VertexUniforms::locate(UniformLookup& find, bool texture_matrix_used) {
    model = find("u_model");
    view = find("u_view");
    projection = find("u_projection");
    texture_matrix = find("u_texture_matrix", texture_matrix_used);
}

void Renderer::VertexUniforms::set(const glm::mat4& model_matrix, const glm::mat4& view_matrix,
                                   const glm::mat4& projection_matrix, const glm::mat4& tex_matrix) const {
    glUniformMatrix4fv(model, 1, GL_FALSE, glm::value_ptr(model_matrix));
    glUniformMatrix4fv(view, 1, GL_FALSE, glm::value_ptr(view_matrix));
    glUniformMatrix4fv(projection, 1, GL_FALSE, glm::value_ptr(projection_matrix));
    glUniformMatrix4fv(texture_matrix, 1, GL_FALSE, glm::value_ptr(tex_matrix));
}

Status Renderer::build_prefilter(Programs& programs, GlslDialect dialect) {
    if (programs.prefilter.program) return Ok{};
    if (!programs.prefilter_failure.empty()) return Error{programs.prefilter_failure};
    const ShaderSource& source = programs.sources.prefilter;
    if (source.text.empty()) {
        programs.prefilter_failure = no_prefilter_source();
        return Error{programs.prefilter_failure};
    }
    const Shader fragment = start_compile(GL_FRAGMENT_SHADER, source, dialect);
    Program program = start_link(programs.vertex, fragment);
    Status built = check_compiled(fragment, GL_FRAGMENT_SHADER, source.path);
    if (built) built = check_linked(program, ShaderSources{programs.sources.vertex, source});
    if (!built) {
        programs.prefilter_failure = built.error();
        return built;
    }
    PrefilterProgram& p = programs.prefilter;
    p.program = std::move(program);
    const GLuint id = p.program.id();
    UniformLookup find{id, kCheckUniforms && programs.sources.own_files};
    p.matrices.locate(find, true);
    p.roughness = find("u_roughness");
    p.source_size = find("u_source_size");
    p.min_lod = find("u_min_lod");
    p.samples = find("u_samples");
    glUseProgram(id);
    glUniform1i(find("u_cube_map"), 0);
    if (kCheckUniforms && find.missing) {
        p = {};
        programs.prefilter_failure = missing_uniform(source.path, find.missing);
        return Error{programs.prefilter_failure};
    }
    return Ok{};
}

void Renderer::start_for(Programs& programs, const DrawDescription& description) const {
    for (int i = 0; i < description.draw_count; ++i) {
        const DrawCall& call = description.draws[i];
        for (int glossy = 0; glossy <= call.glossy; ++glossy)
            start_mode(programs, dialect_, static_cast<Mode>(call.mode), glossy, call.plain, call.room);
    }
}

Status Renderer::build_for(Programs& programs, const DrawDescription& description) const {
    // Every compile and link is issued before the first status is asked for; every program is
    // built before an error is reported: the first failure is the one told.
    start_for(programs, description);
    Status first = Ok{};
    for (int i = 0; i < description.draw_count; ++i) {
        const DrawCall& call = description.draws[i];
        for (int glossy = 0; glossy <= call.glossy; ++glossy) {
            Status built = build_mode(programs, dialect_, static_cast<Mode>(call.mode), glossy, call.plain, call.room);
            if (glossy && built) built = build_prefilter(programs, dialect_);
            if (first && !built) first = built;
        }
    }
    return first;
}

Result<Renderer> Renderer::create(const ShaderSources& shaders, const Frame& first) {
    Status built = Ok{};
    Renderer renderer(shaders, first, built);
    if (!built) return Error{built.error()};
    return renderer;
}

Renderer::Renderer(const ShaderSources& shaders, const Frame& first, Status& built) {
    dialect_ = detect_glsl_dialect();
    programs_.sources = shaders;
    // The vertex shader's status is asked for once the first frame's fragment shaders are issued too.
    programs_.vertex = start_compile(GL_VERTEX_SHADER, shaders.vertex, dialect_);
    const DrawDescription description = describe(first);
    start_for(programs_, description);
    built = check_compiled(programs_.vertex, GL_VERTEX_SHADER, shaders.vertex.path);
    if (built) built = build_for(programs_, description);
    if (!built) return;

    quad_vao_ = VertexArray::create();
    quad_positions_ = Buffer::create();
    glBindVertexArray(quad_vao_.id());
    glBindBuffer(GL_ARRAY_BUFFER, quad_positions_.id());
    glBufferData(GL_ARRAY_BUFFER, sizeof kBackgroundQuad, kBackgroundQuad, GL_STATIC_DRAW);
    glEnableVertexAttribArray(kPositionAttribute);
    glVertexAttribPointer(kPositionAttribute, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindVertexArray(0);

    // Until the shell gives it images, a texture samples as black (GL's rule for a texture with no
    // image), and part 4 is drawn as part 3 (a flat normal map).
    cube_map_ = Texture::create();
    normal_map_ = Texture::create();
#if defined(GL_TEXTURE_CUBE_MAP_SEAMLESS)
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);  // desktop GL; GLES3 and WebGL2 filter across faces anyway
#endif
}

Status Renderer::reload_shaders(const ShaderSources& shaders) {
    Programs programs;
    programs.sources = shaders;
    programs.vertex = start_compile(GL_VERTEX_SHADER, shaders.vertex, dialect_);
    if (Status compiled = check_compiled(programs.vertex, GL_VERTEX_SHADER, shaders.vertex.path); !compiled)
        return compiled;
    for (int mode = 0; mode < kModeCount; ++mode) {
        for (bool glossy : {false, true}) {
            if (glossy && !has_glossy_variant(Mode(mode))) continue;
            if (Status built = build_mode(programs, dialect_, Mode(mode), glossy); !built) return built;
        }
    }
    // An empty prefilter source is no error here: the shell gave none (glossy draws as a mirror).
    if (!shaders.prefilter.text.empty())
        if (Status built = build_prefilter(programs, dialect_); !built) return built;
    programs_ = std::move(programs);
    glossy_state_.built = false;  // the prefilter may have changed: made again when next needed
    glossy_failure_.clear();
    return Ok{};
}

void Renderer::set_prefilter_source(const ShaderSource& prefilter) {
    programs_.sources.prefilter = prefilter;
    programs_.prefilter = {};
    programs_.prefilter_failure.clear();
    glossy_state_.built = false;
    glossy_failure_.clear();
}

int Renderer::built_programs() const {
    int count = programs_.prefilter.program ? 1 : 0;
    for (const ModeProgram& program : programs_.modes) count += program.program ? 1 : 0;
    return count;
}

void Renderer::cube_map_changed(int face_size, bool hdr) {
    has_cube_map_ = true;
    has_radiance_ = false;
    cube_face_size_ = face_size;
    cube_hdr_ = hdr;
    cube_mipmaps_ = false;  // the new images have no mipmaps yet; set_sampling made the filter LINEAR
    cube_trilinear_ = false;
    glossy_state_.built = false;
    glossy_failure_.clear();
    ++cube_generation_;  // the moon's map shows the old environment: all six faces again
}

void Renderer::set_cube_map(const CubeMap& cube_map) {
    begin_cube_map(cube_map.size(), cube_map.faces[0].hdr());
    for (int i = 0; i < kFaceCount; ++i)
        fill_pending_face(i, [&](GLenum target, int face) { upload_rgba(target, cube_map.faces[face]); });
    end_cube_map();
}
void Renderer::set_cube_map(ImageUpload upload, int face_size, bool hdr) {
    begin_cube_map(face_size, hdr);
    for (int i = 0; i < kFaceCount; ++i) upload_cube_face(upload, i);
    end_cube_map();
}

void Renderer::begin_cube_map(int face_size, bool hdr) {
    allocate_cube_map(pending_cube_map_, face_size, hdr);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_map_.id());  // the one in use stays bound
    pending_size_ = face_size;
    pending_hdr_ = hdr;
    pending_faces_ = 0;
}
void Renderer::upload_cube_face(ImageUpload upload, int face) { fill_pending_face(face, upload); }
bool Renderer::end_cube_map() {
    if (!pending_cube_map_ || pending_faces_ != (1 << kFaceCount) - 1) {
        pending_cube_map_.reset();  // faces left out (or none begun): nothing changes
        return false;
    }
    cube_map_ = std::move(pending_cube_map_);  // the old texture goes, pending_cube_map_ is empty
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_map_.id());
    cube_map_changed(pending_size_, pending_hdr_);
    return true;
}

void Renderer::set_normal_map(const Image& normal_map) {
    // The course uploads with UNPACK_FLIP_Y_WEBGL: t = 0 is the image's bottom row.
    Image flipped = normal_map;
    flip_rows(flipped);
    fill_normal_map(normal_map_, flipped.width, flipped.height, [&](GLenum target, int) { upload_rgba(target, flipped); });
    has_normal_map_ = true;
}
void Renderer::set_normal_map(ImageUpload upload, int width, int height) {
    fill_normal_map(normal_map_, width, height, upload);
    has_normal_map_ = true;
}

void Renderer::set_environment_filter(bool mipmaps) {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_map_.id());
    if (mipmaps && has_cube_map_ && !cube_mipmaps_) {
        // WebGL2 makes the mipmaps of RGBA16F only where it renders into half floats.
        if (cube_hdr_) enable_float_render_targets();
        glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
        cube_mipmaps_ = true;
    }
    const bool trilinear = mipmaps && cube_mipmaps_;
    if (trilinear != cube_trilinear_) {
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, trilinear ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
        cube_trilinear_ = trilinear;
    }
}

Status Renderer::build_glossy() {
    if (glossy_state_.built) return Ok{};
    if (!glossy_failure_.empty()) return Error{glossy_failure_};
    if (Status built = build_prefilter(programs_, dialect_); !built) return built;
    if (!has_cube_map_) return Ok{};  // nothing to filter yet: made when the cube map comes

    // The texture: every level of every face, in half floats if the context renders into them.
    const GLuint previous_framebuffer = bound_framebuffer();
    if (!glossy_framebuffer_) glossy_framebuffer_ = Framebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, glossy_framebuffer_.id());
    auto allocate = [&](bool half_float) {  // a new texture each time: WebGL's storage is immutable
        glossy_ = Texture::create();
        glActiveTexture(GL_TEXTURE2);
        glBindTexture(GL_TEXTURE_CUBE_MAP, glossy_.id());
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, kGlossyLevels - 1);
        allocate_levels(GL_TEXTURE_CUBE_MAP, half_float, kGlossyBaseSize, kGlossyBaseSize, kGlossyLevels);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_X, glossy_.id(), 0);
        return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    };
    if (!glossy_) {
        glossy_state_.half_float = enable_float_render_targets() && allocate(true);
        if (!glossy_state_.half_float && !allocate(false)) {  // RGBA8: where half floats do not render
            glossy_.reset();
            glBindFramebuffer(GL_FRAMEBUFFER, previous_framebuffer);
            glossy_failure_ = no_cube_map_target();
            return Error{glossy_failure_};
        }
    }

    // The source: the environment with its mipmaps, sampled trilinearly while the levels are drawn.
    set_environment_filter(true);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    const PrefilterProgram& p = programs_.prefilter;
    glUseProgram(p.program.id());
    const glm::mat4 identity(1.0f);
    glUniform1f(p.source_size, float(cube_face_size_));
    glBindVertexArray(quad_vao_.id());
    for (int level = 0; level < kGlossyLevels; ++level) {
        const int size = kGlossyBaseSize >> level;
        glViewport(0, 0, size, size);
        glUniform1f(p.roughness, float(level) / float(kGlossyLevels - 1));
        glUniform1f(p.min_lod, std::max(0.0f, std::log2(float(cube_face_size_) / float(size))));
        glUniform1i(p.samples, kGlossySamples[level]);
        for (int face = 0; face < kFaceCount; ++face) {
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_X + face,
                                   glossy_.id(), level);
            p.matrices.set(identity, identity, identity, face_matrix(face));
            glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        }
    }
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, previous_framebuffer);
    glossy_state_.built = true;
    ++glossy_state_.builds;
    return Ok{};
}

// Part 6's table of (A, B) in the red and green of half floats (RGBA16F: filterable everywhere
// GLES3 is), n.v across and roughness up.
void Renderer::build_dfg() {
    dfg_ = Texture::create();
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, dfg_.id());
    allocate_levels(GL_TEXTURE_2D, true, kDfgSize, kDfgSize, 1);
    set_sampling(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    const std::vector<std::uint16_t> texels = dfg_texels();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kDfgSize, kDfgSize, GL_RGBA, GL_HALF_FLOAT, texels.data());
    glActiveTexture(GL_TEXTURE0);
}

// Part 6's light from the environment in use: its six faces read back (level 0, through a
// framebuffer; half floats as floats, where the context renders into them), then projected.
Status Renderer::project_environment() {
    if (!has_cube_map_) return Ok{};  // nothing to light with yet: projected when the cube map comes
    const GLuint previous_framebuffer = bound_framebuffer();
    Framebuffer framebuffer = Framebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.id());
    const int size = cube_face_size_;
    const std::size_t texels = std::size_t(size) * size;
    CubeMap cube;
    std::vector<float> floats(cube_hdr_ ? texels * 4 : 0);
    bool complete = !cube_hdr_ || enable_float_render_targets();
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    for (int face = 0; face < kFaceCount && complete; ++face) {
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, cube_map_.id(), 0);
        complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
        Image& image = cube.faces[face];
        image.width = image.height = size;
        if (!complete) break;
        if (cube_hdr_) {
            glReadPixels(0, 0, size, size, GL_RGBA, GL_FLOAT, floats.data());
            image.half.resize(texels * 4);
            for (std::size_t i = 0; i < floats.size(); ++i) image.half[i] = glm::packHalf1x16(floats[i]);
        } else {
            image.rgba.resize(texels * 4);
            glReadPixels(0, 0, size, size, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, previous_framebuffer);
    if (!complete) return Error{no_environment_readback()};
    radiance_ = project_radiance(cube);
    has_radiance_ = true;
    return Ok{};
}

[[gnu::noinline]] void Renderer::prepare_lighting(const DrawDescription& description) {
    const bool lit = std::any_of(description.draws, description.draws + description.draw_count,
                                 [](const DrawCall& call) { return (call.textures & texture_bit(TextureUnit::Dfg)) != 0; });
    if (lit) build_dfg();
}

// The programs the moon's draws use: the background's and part 1's, PLAIN into the dynamic map, and
// part 1's as the background's in the frame.
[[gnu::noinline]] void Renderer::prepare_dynamic(const DrawDescription& description, Status& programs) {
    const bool plain = description.draws[kBackgroundDraw].plain != 0;
    for (const auto& [mode, mode_plain] : {std::pair{kModeBackground, true}, {kModeNormal, true}, {kModeNormal, plain}})
        if (Status built = build_mode(programs_, dialect_, mode, false, mode_plain); programs && !built) programs = built;
}

Status Renderer::prepare(const DrawDescription& description) {
    if (!dfg_) prepare_lighting(description);
    Status programs = build_for(programs_, description);
    if (description.dynamic.size) prepare_dynamic(description, programs);
    if (description.mipmaps) set_environment_filter(true);
    const bool glossy = std::any_of(description.draws, description.draws + description.draw_count,
                                    [](const DrawCall& call) { return call.glossy != 0; });
    Status glossy_map = glossy ? build_glossy() : Status(Ok{});
    return programs ? glossy_map : programs;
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

std::vector<DrawDescription> Renderer::describe_all(const Frame& frame) {
    if (!drawn_as_grid(frame)) return {describe(frame)};
    std::vector<DrawDescription> descriptions;
    describe_grid(frame, [this](const Frame& cell) { return describe(cell); }, descriptions);
    return descriptions;
}

// Into the moon's dynamic cube map: `dynamic.faces` of its faces (all six while it is new), each
// the background and then the moon, as stored (PLAIN), from the origin.
[[gnu::noinline]] void Renderer::draw_dynamic(const DynamicMap& dynamic) {
    const ModeProgram& background = programs_.modes[program_index(kModeBackground, false, true)];
    const ModeProgram& moon = programs_.modes[program_index(kModeNormal, false, true)];
    if (!background.program || !moon.program) return;
    if (!dynamic_) dynamic_ = std::make_unique<Dynamic>();
    Dynamic& d = *dynamic_;
    const bool hdr = dynamic.hdr != 0;
    glActiveTexture(GL_TEXTURE0);
    if (d.generation != cube_generation_) d.complete = false, d.generation = cube_generation_;
    if (!d.map || d.size != dynamic.size || hdr != d.hdr) {
        // Half floats for an HDR environment where the context renders into them, else RGBA8.
        const bool half_float = hdr && enable_float_render_targets();
        d.map = Texture::create();
        glBindTexture(GL_TEXTURE_CUBE_MAP, d.map.id());
        allocate_levels(GL_TEXTURE_CUBE_MAP, half_float, dynamic.size, dynamic.size, 1);
        set_sampling(GL_TEXTURE_CUBE_MAP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
        if (!d.framebuffer) d.framebuffer = Framebuffer::create();
        d.size = dynamic.size;
        d.hdr = half_float;
        d.complete = false;
    }
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_map_.id());
    const GLuint previous_framebuffer = bound_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, d.framebuffer.id());
    glViewport(0, 0, dynamic.size, dynamic.size);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    const glm::mat4 identity(1.0f);
    const int count = d.complete ? std::clamp(dynamic.faces, 1, kFaceCount) : kFaceCount;
    for (int k = 0; k < count; ++k) {
        const int face = d.next_face;
        d.next_face = (face + 1) % kFaceCount;
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, d.map.id(), 0);
        glUseProgram(background.program.id());
        background.matrices.set(identity, identity, identity, dynamic.face_texture[face]);
        glBindVertexArray(quad_vao_.id());
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        if (!(dynamic.moon_faces & (1 << face))) continue;  // the moon is not in this face's view
        glUseProgram(moon.program.id());
        moon.matrices.set(identity, dynamic.face_view[face], dynamic.face_projection, identity);
        glBindVertexArray(sphere_vao_.id());
        glDrawElements(GL_TRIANGLES, sphere_index_count_, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, previous_framebuffer);
    d.complete = true;
    d.faces_drawn += count;
}

// The sphere of a frame with a moon, its program in use: with its lookups from the dynamic map
// where the description says so (in the environment's place on unit 0); then the moon, part 1's
// program, shown as the background is.
[[gnu::noinline]] void Renderer::draw_with_moon(const DrawDescription& description, const DrawCall& sphere) {
    const bool dynamic = (sphere.textures & texture_bit(TextureUnit::Dynamic)) != 0 && dynamic_;
    glActiveTexture(GL_TEXTURE0);
    if (dynamic) glBindTexture(GL_TEXTURE_CUBE_MAP, dynamic_->map.id());
    glBindVertexArray(sphere_vao_.id());
    glDrawElements(GL_TRIANGLES, sphere_index_count_, GL_UNSIGNED_INT, nullptr);
    if (dynamic) glBindTexture(GL_TEXTURE_CUBE_MAP, cube_map_.id());
    const ModeProgram& moon = programs_.modes[program_index(kModeNormal, false, description.draws[kBackgroundDraw].plain != 0)];
    if (!moon.program) return;
    glUseProgram(moon.program.id());
    const glm::mat4 identity(1.0f);
    moon.matrices.set(identity, description.dynamic.moon_view, description.uniforms.projection, identity);
    set_shown_uniforms(moon, description.uniforms, description.uniforms.background_view);
    glBindVertexArray(sphere_vao_.id());
    glDrawElements(GL_TRIANGLES, sphere_index_count_, GL_UNSIGNED_INT, nullptr);
}

void Renderer::draw(const DrawDescription& description) {
    static_cast<void>(prepare(description));  // what failed is left out (see draw's comment); prepare() tells
    const DrawUniforms& u = description.uniforms;
    if (description.subdivisions != sphere_level_) build_sphere(description.subdivisions);
    set_environment_filter(description.mipmaps != 0);
    if (description.dynamic.size) draw_dynamic(description.dynamic);

    glViewport(description.x, description.y, description.width, description.height);
    glScissor(description.x, description.y, description.width, description.height);
    glEnable(GL_SCISSOR_TEST);  // the clear stays in the viewport (a cell of the grid)
    glClearColor(u.clear_colour.r, u.clear_colour.g, u.clear_colour.b, u.clear_colour.a);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);

    // Every texture on its unit (TextureUnit): each draw samples those its `textures` names.
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_map_.id());
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, normal_map_.id());
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_CUBE_MAP, glossy_.id());
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, dfg_.id());

    const glm::mat4 identity(1.0f);
    for (int i = 0; i < description.draw_count; ++i) {
        const DrawCall& call = description.draws[i];
        const Mode mode = static_cast<Mode>(call.mode);
        // Glossy where the prefiltered map is there; else the exact lookups.
        const ModeProgram& glossy_program = programs_.modes[program_index(mode, true, call.plain, call.room)];
        const bool glossy = call.glossy && glossy_state_.built && glossy_program.program;
        const ModeProgram& program =
            glossy ? glossy_program : programs_.modes[program_index(mode, false, call.plain, call.room)];
        if (!program.program) continue;
        glUseProgram(program.program.id());
        // The quad's corners are in clip space already: M_tex turns them into directions.
        const bool quad = is_quad(mode);
        program.matrices.set(identity, quad ? identity : u.view, quad ? identity : u.projection,
                             quad ? u.texture_matrix : identity);
        set_shown_uniforms(program, u, quad ? u.background_view : u.sphere_view);
        if (glossy) glUniform1f(program.glossy_lod, description.uniforms.glossy_lod);
        if (mode == kModeGlass) {
            glUniform3fv(program.ior, 1, glm::value_ptr(u.ior));  // eta - S, eta, eta + S
            glUniform1f(program.fresnel, u.ior.w);
        }
        if (mode == kModeLit) set_lighting_uniforms(program, u);
        if (call.room) set_room_uniforms(program, u);
        if (quad) {
            glBindVertexArray(quad_vao_.id());
            glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        } else if (description.dynamic.size) {
            draw_with_moon(description, call);
        } else {
            glBindVertexArray(sphere_vao_.id());
            glDrawElements(GL_TRIANGLES, sphere_index_count_, GL_UNSIGNED_INT, nullptr);
        }
    }
    glBindVertexArray(0);
}

Image read_pixels(int width, int height) {
    Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4), {}};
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

// Draws a frame's description (core/draw.hpp) with GL. Owns every GL object it uses: the programs, the sphere and quad buffers,
// and the textures. It draws into whatever framebuffer is bound; the shells decide where the
// pixels go (a canvas, a window, a PNG).
#pragma once

#include <array>
#include <memory>
#include <string>

#include <glm/mat4x4.hpp>

#include "core/cubemap.hpp"
#include "core/draw.hpp"
#include "core/frame.hpp"
#include "core/image.hpp"
#include "objects.hpp"
#include "program.hpp"

namespace envmap {

class Renderer {
public:
    // Needs a current context with the GL functions loaded. Compiles the vertex stage and the
    // programs that `first` needs, and no others: it fails, with the driver's log, if those do not
    // build. Every other program is built the first time a frame needs it (prepare, draw).
    // Until the shell gives the textures, the cube map is black and part 4 is drawn as part 3.
    static Result<Renderer> create(const ShaderSources& shaders, const Frame& first = Frame{});
    // The same, built in place, for a shell that keeps its renderers behind a pointer and never
    // moves one (the course page: a move of all the GL objects is code its first frame would load).
    // `built` is the outcome; a renderer built with an error must be dropped unused.
    Renderer(const ShaderSources& shaders, const Frame& first, Status& built);

    // Builds every program from these sources at once, so that a broken shader shows now whichever
    // part it breaks. On failure the last good programs (and sources) stay in use and the error says why.
    Status reload_shaders(const ShaderSources& shaders);
    // The prefilter's source alone, given later (the course page fetches it once the first frame
    // is out): built the next time a glossy frame needs it; the other programs stay as they are.
    void set_prefilter_source(const ShaderSource& prefilter);
    // The same shaders' whole text, in place of the copy the programs so far were built from (the
    // course page's first frame builds from a copy with only its part's code): the programs built
    // stay, and the others are built from this text when a frame first needs them.
    void replace_sources(const ShaderSources& shaders) { programs_.sources = shaders; }

    // Uploads the six faces (GL order, already oriented) to texture unit 0: RGBA8, or RGBA16F
    // (half floats, linear radiance) for HDR faces (Image::hdr). An HDR environment is tone mapped.
    void set_cube_map(const CubeMap& cube_map);
    // Uploads a normal map (rows top first, as decoded) to texture unit 1.
    void set_normal_map(const Image& normal_map);

    // The same, for images the shell keeps and uploads itself (the course page hands the browser's
    // decoded images straight to WebGL): the renderer makes a texture of that size (immutable
    // storage, every mipmap level for a cube map) and sets its sampling, and upload(target, i) fills
    // level 0 of face i (GL order, rows bottom first, as GL reads them) or of the normal map (i = 0,
    // rows already bottom first, as set_normal_map turns them) by glTexSubImage2D. `face_size`: the
    // faces' width in texels. `hdr`: the faces are linear radiance (the shell uploads them as
    // RGBA16F / HALF_FLOAT), tone mapped like set_cube_map's HDR faces.
    using ImageUpload = void (*)(GLenum target, int index);
    void set_cube_map(ImageUpload upload, int face_size, bool hdr);
    // The same, face by face as each one decodes (the course page): begin_cube_map makes the new
    // texture, upload_cube_face fills face `face` of it by upload(target, face), and end_cube_map
    // puts it in use if all six are in (else it drops it: false, and nothing changes). Until then the
    // cube map in use stays, and stays bound.
    void begin_cube_map(int face_size, bool hdr);
    void upload_cube_face(ImageUpload upload, int face);
    bool end_cube_map();
    // Whether the environment now in use is HDR (linear radiance).
    bool hdr_environment() const { return cube_hdr_; }
    void set_normal_map(ImageUpload upload, int width, int height);

    // `frame`'s description for this renderer (GL's clip depth; part 4 bumps once the normal map is
    // in; the environment tone mapped if it is HDR; part 6 lit by the environment in use, whose light
    // is worked out here the first time: see radiance_): what the shells hand to prepare() and
    // draw().
    DrawDescription describe(const Frame& frame) {
        if (frame.part == Part::Lit && !has_radiance_) static_cast<void>(project_environment());
        return describe_draw(frame, cube_hdr_, has_normal_map_, ClipDepth::MinusOneToOne, has_radiance_ ? &radiance_ : nullptr);
    }

    // `frame`'s descriptions, to prepare() and draw() in turn: its one, or part 6's material grid
    // cell by cell (grid_cells), each into its rectangle of the target (DrawDescription::x, y).
    std::vector<DrawDescription> describe_all(const Frame& frame);

    // Makes what the description needs and is not there yet: the programs of its draws (a program
    // that failed is not tried again until reload_shaders); with mipmaps on, the environment's
    // mipmaps; for a glossy draw, the glossy cube map, once per cube map (prefiltered with the GGX
    // lobe: see shaders/prefilter.frag). draw() calls it; a shell may call it before, to learn of
    // a shader that does not build (the error names the file, MODE and the driver's log) or to
    // time the work. It leaves the bound framebuffer bound.
    Status prepare(const DrawDescription& description);

    // Clears and draws the description's draws into the bound framebuffer, viewport (x, y, width,
    // height), the clear kept to it. What prepare could not build is left out: a program that does not build is not
    // drawn, and a glossy draw without its prefiltered map is drawn with the exact lookups.
    void draw(const DrawDescription& description);

    // The glossy cube map: the core's kGlossyLevels mip levels, level k holding roughness
    // k / (kGlossyLevels - 1), kGlossyBaseSize texels a side at level 0 (core/draw.hpp).
    // Half floats (RGBA16F, clamped to 65504) where the context renders to them, else RGBA8.
    // The moon's dynamic cube map, as made for the descriptions so far.
    struct DynamicState {
        int size = 0;            // texels a side (0: none made)
        bool half_float = false;  // RGBA16F (else RGBA8)
        int faces_drawn = 0;     // faces drawn in all (tests: the round robin)
    };
    DynamicState dynamic_state() const {
        return dynamic_ ? DynamicState{dynamic_->size, dynamic_->hdr, dynamic_->faces_drawn} : DynamicState{};
    }

    struct GlossyState {
        bool built = false;       // for the current cube map
        bool half_float = false;  // RGBA16F (else RGBA8)
        int builds = 0;           // how many times it was made (tests: once per cube map)
    };
    const GlossyState& glossy_state() const { return glossy_state_; }

    // How many programs are built now (the modes, their glossy variants, the prefilter): what the
    // first frame costs in compiles.
    int built_programs() const;

private:
    // The MODE values of shaders/envmap.frag: the core's LookupMode (draw.hpp), counted.
    enum Mode : int {
        kModeNormal = int(LookupMode::Normal),
        kModeBackground = int(LookupMode::Background),
        kModeMirror = int(LookupMode::Mirror),
        kModeBumpMirror = int(LookupMode::BumpMirror),
        kModeGlass = int(LookupMode::Glass),
        kModeLit = int(LookupMode::Lit),
        kModeDfg = int(LookupMode::Dfg),
        kModeCount
    };
    // One program per MODE, a second, GLOSSY, one for the reflecting spheres (parts 3-6), each of
    // those again as PLAIN (shaded and shown as stored, the tone map and view folded away), and all
    // of them again as ROOM (box projection, for a frame with --room).
    static constexpr int kProgramCount = 8 * kModeCount;
    static constexpr int program_index(Mode mode, bool glossy, bool plain = false, bool room = false) {
        return mode + (glossy ? kModeCount : 0) + (plain ? 2 * kModeCount : 0) + (room ? 4 * kModeCount : 0);
    }
    static bool has_glossy_variant(Mode mode) {
        return mode == kModeMirror || mode == kModeBumpMirror || mode == kModeGlass || mode == kModeLit;
    }
    // The modes drawn with the quad (its corners in clip space): the background, part 6's DFG table.
    static bool is_quad(Mode mode) { return mode == kModeBackground || mode == kModeDfg; }

    // A program's uniforms looked up by name (glGetUniformLocation). With `strict` (natively, for
    // the project's own files: ShaderSources::own_files) it notes the first that this variant uses
    // and the program has not: location -1, not declared or left out by the compiler as unused, so
    // the renderer's value would be set in vain, silently. A person's edits may leave one out on
    // purpose (a lookup with the normal instead of the reflected ray has no use for u_eye); the
    // page builds the same files, which every native test builds.
    struct UniformLookup {
        GLuint program;
        bool strict;
        const char* missing = nullptr;
        GLint operator()(const char* name, bool used = true);
    };
    // The matrices of shaders/envmap.vert, which every program shares (M_tex used by the background
    // and the prefilter only).
    struct VertexUniforms {
        GLint model = -1, view = -1, projection = -1, texture_matrix = -1;
        void locate(UniformLookup& find, bool texture_matrix_used);
        void set(const glm::mat4& model, const glm::mat4& view, const glm::mat4& projection,
                 const glm::mat4& texture_matrix) const;
    };
    struct ModeProgram {
        Program program;
        VertexUniforms matrices;
        GLint eye = -1, glossy_lod = -1, ior = -1, fresnel = -1;
        GLint tonemap = -1, exposure = -1, decode_srgb = -1, view = -1;
        GLint irradiance = -1, base_color = -1, metallic = -1, roughness = -1, lighting = -1;  // MODE_LIT's
        GLint room_min = -1, room_max = -1, probe = -1;  // ROOM's
    };
    struct PrefilterProgram {
        Program program;
        VertexUniforms matrices;
        GLint roughness = -1, source_size = -1, min_lod = -1, samples = -1;
    };
    // The programs as built so far, from one set of sources and one compiled vertex stage.
    // A program issued (compiled and linked) but not yet asked about (start_mode).
    struct PendingProgram {
        Shader fragment;
        Program program;
        std::string path;  // for messages: "shaders/envmap.frag (MODE 2)"
    };
    struct Programs {
        ShaderSources sources;
        Shader vertex;
        Shader lit_vertex;  // part 6's (envmap.vert with MODE_LIT), compiled when first needed
        std::array<ModeProgram, kProgramCount> modes;
        std::array<PendingProgram, kProgramCount> pending;
        std::array<std::string, kProgramCount> failures;  // why a program did not build ("" if not tried)
        PrefilterProgram prefilter;
        std::string prefilter_failure;
    };
    static void start_mode(Programs& programs, GlslDialect dialect, Mode mode, bool glossy, bool plain = false,
                           bool room = false);
    static Status build_mode(Programs& programs, GlslDialect dialect, Mode mode, bool glossy, bool plain = false,
                             bool room = false);
    static const Shader& lit_vertex(Programs& programs, GlslDialect dialect);
    static void locate_room(ModeProgram& p, UniformLookup& find);
    static void set_room_uniforms(const ModeProgram& program, const DrawUniforms& u);
    static Status check_lit_vertex(const Programs& programs);
    static Status build_prefilter(Programs& programs, GlslDialect dialect);
    // The programs that the description draws with (and the prefilter, if a draw is glossy).
    void start_for(Programs& programs, const DrawDescription& description) const;
    Status build_for(Programs& programs, const DrawDescription& description) const;

    Renderer() = default;
    void build_sphere(int level);
    void cube_map_changed(int face_size, bool hdr);
    Status build_glossy();
    void set_environment_filter(bool mipmaps);

    GlslDialect dialect_ = GlslDialect::Es300;
    Programs programs_;

    VertexArray sphere_vao_;
    Buffer sphere_positions_, sphere_indices_;
    GLsizei sphere_index_count_ = 0;
    int sphere_level_ = -1;

    VertexArray quad_vao_;
    Buffer quad_positions_;

    Texture cube_map_, normal_map_;
    Texture pending_cube_map_;  // begin_cube_map's, until end_cube_map
    // Face `face` of the pending cube map by upload(target, face); the cube map in use stays bound.
    template <typename Upload>
    void fill_pending_face(int face, Upload&& upload) {
        if (!pending_cube_map_) return;
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_CUBE_MAP, pending_cube_map_.id());
        upload(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, face);
        glBindTexture(GL_TEXTURE_CUBE_MAP, cube_map_.id());
        pending_faces_ |= 1 << face;
    }
    int pending_size_ = 0, pending_faces_ = 0;  // pending_faces_: a bit per face uploaded
    bool pending_hdr_ = false;
    bool has_cube_map_ = false, has_normal_map_ = false;
    int cube_face_size_ = 0;
    bool cube_hdr_ = false;        // RGBA16F faces of linear radiance (else 8-bit sRGB-encoded ones)
    bool cube_mipmaps_ = false;    // the environment's mipmaps are made (for this cube map)
    bool cube_trilinear_ = false;  // its minification filter is LINEAR_MIPMAP_LINEAR (else LINEAR)

    Texture dfg_;  // texture unit 3: part 6's DFG table (core/lighting.hpp), made when first drawn
    // Part 6's light: the spherical-harmonic coefficients of the environment now in use
    // (project_radiance), worked out the first time a frame of part 6 is described, from the faces
    // read back from the cube-map texture (level 0, as uploaded: every shell alike, the page's
    // images included); a new cube map forgets them.
    bool has_radiance_ = false;
    Sh9 radiance_{};
    void build_dfg();
    Status project_environment();
    // Part 6's own: its uniforms' locations, their values for a draw, and the DFG table when a
    // description first samples it (out of line: the page's first frame runs none of them).
    void prepare_lighting(const DrawDescription& description);
    static void locate_lighting(ModeProgram& program, UniformLookup& find);
    static void set_lighting_uniforms(const ModeProgram& program, const DrawUniforms& u);

    // The moon's dynamic cube map (core/draw.hpp's DynamicMap): made for the size and format a
    // description asks for, all six faces drawn while it is new or the environment changed, then
    // `faces` a frame from next_face on. Made with the first frame that has a moon.
    struct Dynamic {
        Texture map;
        Framebuffer framebuffer;
        int size = 0, next_face = 0, faces_drawn = 0;
        int generation = 0;  // the cube map's (cube_generation_) that it shows
        bool hdr = false, complete = false;
    };
    std::unique_ptr<Dynamic> dynamic_;
    int cube_generation_ = 0;  // counts the cube maps put in use
    void prepare_dynamic(const DrawDescription& description, Status& programs);
    void draw_dynamic(const DynamicMap& dynamic);
    void draw_with_moon(const DrawDescription& description, const DrawCall& sphere);
    // The uniforms of the environment's display (tone map, exposure, decoding, debug view) and eye.
    [[gnu::always_inline]] static void set_shown_uniforms(const ModeProgram& program, const DrawUniforms& u,
                                                          std::int32_t view) {
        glUniform3fv(program.eye, 1, &u.eye.x);  // xyz
        glUniform1i(program.tonemap, u.tonemap);
        glUniform1f(program.exposure, u.exposure);
        glUniform1i(program.decode_srgb, u.decode_srgb);
        glUniform1i(program.view, view);
    }

    Texture glossy_;  // texture unit 2
    Framebuffer glossy_framebuffer_;
    GlossyState glossy_state_;
    std::string glossy_failure_;  // why the glossy map could not be made for this cube map
};

// Reads the bound framebuffer's colour into an image, top row first.
Image read_pixels(int width, int height);

// A colour + depth framebuffer for rendering without a window (EGL surfaceless has no default one).
class RenderTarget {
public:
    static Result<RenderTarget> create(int width, int height);
    void bind() const;

private:
    Framebuffer framebuffer_;
    Renderbuffer colour_, depth_;
};

}  // namespace envmap

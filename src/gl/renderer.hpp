// Draws a Frame with GL. Owns every GL object it uses: the program, the sphere and quad buffers,
// and the two textures. It draws into whatever framebuffer is bound; the shells decide where the
// pixels go (a canvas, a window, a PNG).
#pragma once

#include <array>

#include "core/cubemap.hpp"
#include "core/frame.hpp"
#include "core/image.hpp"
#include "objects.hpp"
#include "program.hpp"

namespace envmap {

class Renderer {
public:
    // Needs a current context with the GL functions loaded. Fails if the shaders do not build.
    // Until the shell gives the textures, the cube map is black and part 4 is drawn as part 3.
    static Result<Renderer> create(const ShaderSources& shaders);

    // Rebuilds the programs. On failure the last good ones stay in use and the error says why.
    Status reload_shaders(const ShaderSources& shaders);

    // Uploads the six faces (GL order, already oriented) to texture unit 0.
    void set_cube_map(const CubeMap& cube_map);
    // Uploads a normal map (rows top first, as decoded) to texture unit 1.
    void set_normal_map(const Image& normal_map);

    // The same, for images the shell keeps and uploads itself (the course page hands the browser's
    // decoded images straight to WebGL): the renderer binds its texture and sets its sampling, and
    // calls upload(target, i) for face i (GL order, rows bottom first, as GL reads them) or for the
    // normal map (i = 0, rows already bottom first, as set_normal_map turns them).
    using ImageUpload = void (*)(GLenum target, int index);
    void set_cube_map(ImageUpload upload);
    void set_normal_map(ImageUpload upload);

    // Clears and draws the frame into the bound framebuffer, viewport (0, 0, width, height).
    void draw(const Frame& frame);

private:
    // One program per MODE of shaders/envmap.frag (the sphere of each part, and the background),
    // with its uniform locations.
    struct ModeProgram {
        Program program;
        GLint model = -1, view = -1, projection = -1, texture_matrix = -1, eye = -1;
    };
    // The MODE values of shaders/envmap.frag.
    enum Mode : int { kModeNormal = 0, kModeBackground = 1, kModeMirror = 2, kModeBumpMirror = 3, kModeCount };
    using Programs = std::array<ModeProgram, kModeCount>;
    static Result<Programs> build_programs(const ShaderSources& shaders, GlslDialect dialect);

    Renderer() = default;
    void build_sphere(int level);

    GlslDialect dialect_ = GlslDialect::Es300;
    Programs programs_;

    VertexArray sphere_vao_;
    Buffer sphere_positions_, sphere_indices_;
    GLsizei sphere_index_count_ = 0;
    int sphere_level_ = -1;

    VertexArray quad_vao_;
    Buffer quad_positions_;

    Texture cube_map_, normal_map_;
    bool has_normal_map_ = false;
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

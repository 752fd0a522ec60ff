// Draws a Frame with GL. Owns every GL object it uses: the program, the sphere and quad buffers,
// and the two textures. It draws into whatever framebuffer is bound; the shells decide where the
// pixels go (a canvas, a window, a PNG).
#pragma once

#include "core/cubemap.hpp"
#include "core/frame.hpp"
#include "core/image.hpp"
#include "objects.hpp"
#include "program.hpp"

namespace envmap {

class Renderer {
public:
    // Needs a current context with the GL functions loaded. Fails if the shaders do not build.
    static Result<Renderer> create(const ShaderSources& shaders);

    // Rebuilds the program. On failure the last good program stays in use and the error says why.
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
    Renderer() = default;
    void use_program(Program program);
    void build_sphere(int level);

    GlslDialect dialect_ = GlslDialect::Es300;
    Program program_;
    struct Uniforms {
        GLint model = -1, view = -1, projection = -1, texture_matrix = -1, eye = -1, mode = -1;
    } uniforms_;

    VertexArray sphere_vao_;
    Buffer sphere_positions_, sphere_indices_;
    GLsizei sphere_index_count_ = 0;
    int sphere_level_ = -1;

    VertexArray quad_vao_;
    Buffer quad_positions_;

    Texture cube_map_, normal_map_;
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

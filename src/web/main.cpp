// The web shell: the course page's WebGL2 canvas, driven by web/main.js through the functions
// below, which are the whole boundary: named calls that go one way, from the page into C++, and
// the WebGL calls the renderer makes, which web/main.js's own small glue forwards to the canvas's
// context (envmap.wasm is a standalone module: no Emscripten runtime). C++ owns the scene: the
// Frame and camera (URL values go through the same parser as the command line), the checks on
// every texture (the same limits and messages as natively) and the Renderer. JavaScript does the
// DOM, the fetches and the image decoding, and keeps the decoded images (ImageBitmaps, which WebGL
// takes as they are, and which outlive a lost context) by handle: C++ is given the handles, and
// hands each back to envmap_upload_image when the renderer uploads. Every "const char*" these
// functions return is "" for success or a message for the page to show as text.
#include <emscripten/emscripten.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/cubemap.hpp"
#include "core/lighting.hpp"
#include "core/mistakes.hpp"
#include "core/options.hpp"
#include "core/parse.hpp"
#include "core/sphere.hpp"
#include "core/viewer.hpp"
#include "gl/mistake_variant.hpp"
#include "gl/renderer.hpp"

using namespace envmap;

namespace {

// The page opens on the mirror sphere, seen from a little above (as scripts/run's renders were),
// slowly orbiting; URL parameters override each of these.
SceneOptions initial_scene() {
    SceneOptions scene;
    scene.frame.part = kPagePart;
    scene.frame.camera.eye = {1.6f, 0.9f, 2.2f};
    return scene;
}

struct Page {
    SceneOptions scene = initial_scene();  // the address's settings; envmap_settings hands its frame to the viewer
    bool fixed_size = false;  // size=WxH was given: the canvas keeps exactly that drawing buffer
    Viewer viewer{scene.frame, true};  // what is shown and how it moves

    bool context_lost = false;
    TextureLimits limits;  // the core's caps and budget; the device's limits once the context is made
    std::uint64_t claimed[2] = {};  // texture bytes of the cube map (0) and normal map (1) let through
    std::unique_ptr<Renderer> renderer;

    // What the renderer was given, kept to rebuild it after a context loss: the shader sources, and
    // whether web/main.js holds a checked cube map and normal map (uploaded by envmap_upload_image).
    std::optional<ShaderSources> shaders;
    bool have_cube_map = false, have_normal_map = false;
    bool hdr = false;  // the cube map holds half floats (linear radiance)
    bool furnace_shown = false;  // the renderers hold part 6's white furnace, not those faces (use_furnace)

    // The shader editor: a part whose fragment shader the reader edited is drawn by a renderer of
    // its own, built from the edited text (kept, to build it again after a context loss); the
    // others, and the live check's reference, by the page's renderer from the files.
    std::array<std::optional<std::string>, kPartCount + 1> edited_text;
    std::array<std::unique_ptr<Renderer>, kPartCount + 1> edited;

    // A cube map coming in face by face (envmap_begin_faces, then envmap_face as each decodes):
    // what has come so far. `size` is the first face's width, the new texture's.
    struct PendingFaces {
        std::array<ImageInfo, kFaceCount> sizes{};
        std::array<std::string, kFaceCount> names;
        std::array<int, kFaceCount> images{};
        int arrived = 0;  // a bit per face
        int size = 0;
        bool hdr = false;
    } pending;

    // The images web/main.js keeps, by the handles it gave: the six faces (GL order) and the normal map.
    std::array<int, kFaceCount> face_images{};
    int face_size = 0;
    int normal_map_image = 0;
    ImageInfo normal_map_size;

    Image view;  // envmap_render_view's picture, for web/main.js to read (envmap_pixels)

    // The picture check's named mistakes (envmap_render_mistake): shaders/mistakes.frag once the
    // page has given it, the renderer of the mistake drawn last, its faces, and the scores so far.
    std::string mistakes_frag;
    std::unique_ptr<Renderer> mistaken;
    FaceChange faces_changed;
    std::vector<VariantScore> scores;

    std::string message;  // the last message returned to JavaScript

    // The WebGPU twin (backend=webgpu, web/webgpu.js): no GL context is made; the page draws what
    // envmap_gpu_frame describes. gpu_ready: its pipelines and textures are in; gpu_lost: the device
    // was lost (time stands still, as for a lost GL context).
    bool webgpu = false;  // backend=webgpu (else webgl2)
    bool side_by_side = false;  // side-by-side=on: WebGPU's picture beside WebGL2's (web/side-by-side.js)
    bool gpu_ready = false, gpu_lost = false;
    DrawDescription gpu_description;  // what envmap_gpu_frame / envmap_gpu_snapshot point to
    std::vector<DrawDescription> gpu_cells;  // part 6's grid, cell by cell (envmap_gpu_cells)
    std::optional<Sh9> gpu_radiance;  // part 6's light from the faces (envmap_gpu_radiance); a new cube map forgets it
    SphereMesh gpu_mesh;              // envmap_gpu_mesh's
};

Page page;

// Uploads the image web/main.js keeps as `image` (a handle it gave with envmap_face or
// envmap_normal_map) into the bound texture's `target`: the page's glue (web/main.js).
// `flip`: its rows upside down (a mistake's faces).
extern "C" __attribute__((import_module("env"), import_name("envmap_upload_image"))) void
envmap_upload_image(GLenum target, int image, int flip);

void upload_face(GLenum target, int face) { envmap_upload_image(target, page.face_images[face], 0); }
void upload_pending_face(GLenum target, int face) { envmap_upload_image(target, page.pending.images[face], 0); }
void upload_normal_map(GLenum target, int) { envmap_upload_image(target, page.normal_map_image, 0); }
void upload_changed_face(GLenum target, int face) {
    envmap_upload_image(target, page.face_images[page.faces_changed.source[face]], page.faces_changed.flip);
}

const char* reply(std::string message) {
    page.message = std::move(message);
    return page.message.c_str();
}
const char* ok() { return reply({}); }

// The page's own messages, in words: out of line and cold (see core/parse.hpp's expected), so that
// their text stays out of the page's first module.
enum class Says { NoSuchFace, Backend, NoPixels };
[[gnu::noinline, gnu::cold]] std::string says(Says what, const std::string& name = {}) {
    switch (what) {
        case Says::NoSuchFace: return "envmap_face: no such face, or given twice";
        case Says::Backend: return "backend: expected webgl2 or webgpu on the page (osmesa or egl are the native renderer's)";
        case Says::NoPixels: return name + ": no pixels";
    }
    return {};
}
// The budget's message for check_image (below), with the words for what the image needs.
[[gnu::noinline, gnu::cold]] std::string budget_message(int kind, int width, int height, const std::string& name,
                                                     std::uint64_t bytes) {
    const int side = std::max(width, height);
    const std::string what = kind ? size_text(width, height) + " needs" : "six faces of " + size_text(side, side) + " need";
    return check_texture_budget(name, what, bytes, page.claimed[!kind], page.limits).error();
}
[[gnu::noinline, gnu::cold]] std::string prefixed(const char* name, const std::string& what) {
    return std::string(name) + ": " + what;
}

// The textures the frame's picture needs: the cube map, and the normal map in part 4 only (parts
// 1-3 and 5 are complete without it).
bool have_textures() {
    return page.have_cube_map && (page.have_normal_map || page.viewer.frame().part != Part::BumpMirror);
}
bool ready() { return page.renderer && have_textures() && !page.context_lost; }
// The same for the WebGPU twin: the textures are checked and kept, and web/webgpu.js has them in.
bool gpu_ready() { return have_textures() && page.gpu_ready && !page.gpu_lost; }
bool webgpu() { return page.webgpu; }

// A renderer from these shaders with the textures web/main.js keeps (the faces by `faces`),
// compiling what `frame` needs.
Result<std::unique_ptr<Renderer>> make_renderer(const ShaderSources& shaders, const Frame& frame,
                                                Renderer::ImageUpload faces = upload_face) {
    Status built = Ok{};
    auto renderer = std::make_unique<Renderer>(shaders, frame, built);
    if (!built) return Error{built.error()};
    if (page.have_cube_map) renderer->set_cube_map(faces, page.face_size, page.hdr);
    if (page.have_normal_map) renderer->set_normal_map(upload_normal_map, page.normal_map_size.width, page.normal_map_size.height);
    return renderer;
}

// The edited shader of `part`, as a renderer, from the kept text.
Status build_edited(int part) {
    ShaderSources sources = *page.shaders;
    sources.fragment.text = *page.edited_text[part];
    Frame frame = page.viewer.frame();
    frame.part = Part(part);
    Result<std::unique_ptr<Renderer>> renderer = make_renderer(sources, frame);
    if (!renderer) return Error{renderer.error()};
    page.edited[part] = std::move(renderer).value();
    return Ok{};
}

// Creates the renderers from what is kept: at start and after the context comes back.
std::string build_renderer() {
    if (!page.shaders || page.context_lost || webgpu()) return {};  // webgpu: no GL context to build in
    Result<std::unique_ptr<Renderer>> renderer = make_renderer(*page.shaders, page.viewer.frame());
    if (!renderer) return renderer.error();
    page.renderer = std::move(renderer).value();
    page.furnace_shown = false;
    for (int part = 1; part <= kPartCount; ++part)
        if (page.edited_text[part] && !build_edited(part)) page.edited_text[part].reset();
    page.viewer.invalidate();
    return {};
}

// Every renderer that holds the textures, for a new cube map or normal map.
template <class Use>
void each_renderer(Use use) {
    if (page.renderer) use(*page.renderer);
    for (std::unique_ptr<Renderer>& edited : page.edited)
        if (edited) use(*edited);
}

// The renderer that draws `frame`: the edited one of its part, if there is one.
Renderer& renderer_for(const Frame& frame) {
    std::unique_ptr<Renderer>& edited = page.edited[int(frame.part)];
    return edited ? *edited : *page.renderer;
}

// Whether a cube-map face (kind 0) or a normal map (1) of this size may be decoded and kept: the
// core's caps, the device's limits, and the texture memory budget for one cube map and one normal
// map together (half-float faces take 8 bytes a texel). "" or the message; what passes is counted
// against the budget.
std::string check_image(int kind, int width, int height, const std::string& name, int bytes_per_texel = 4) {
    if (width <= 0 || height <= 0) return says(Says::NoPixels, name);
    Status fits = kind ? check_normal_map_size(name, width, height, page.limits)
                       : check_cube_face_size(name, width, height, page.limits);
    if (!fits) return fits.error();
    const int side = std::max(width, height);
    const std::uint64_t bytes = kind ? texture_bytes(width, height) : cube_map_bytes(side, bytes_per_texel);
    if (!texture_budget_fits(bytes, page.claimed[!kind], page.limits)) return budget_message(kind, width, height, name, bytes);
    page.claimed[kind] = bytes;
    return {};
}

// Part 6's white furnace (--furnace): while a frame asks for it, the renderers hold a constant
// radiance of 1 instead of the page's faces, which go back in (from the images kept by handle) when
// it goes off. The native shells pick the furnace's cube map the same way (native/assets.hpp's
// environment_of).
[[gnu::noinline]] void use_furnace(bool on) {
    page.furnace_shown = on;
    each_renderer([on](Renderer& renderer) {
        if (on) renderer.set_cube_map(furnace_cube_map());
        else if (page.have_cube_map) renderer.set_cube_map(upload_face, page.face_size, page.hdr);
    });
}
void show_environment_of(const Frame& frame) {
    if (frame.furnace != page.furnace_shown) use_furnace(frame.furnace);
}

// Part 6's material grid, cell by cell (out of line: no first frame draws it).
[[gnu::noinline]] void draw_grid(Renderer& renderer, const Frame& frame) {
    for (const DrawDescription& description : renderer.describe_all(frame)) renderer.draw(description);
}

void draw() {
    show_environment_of(page.viewer.frame());
    Renderer& renderer = renderer_for(page.viewer.frame());
    if (drawn_as_grid(page.viewer.frame())) {
        draw_grid(renderer, page.viewer.frame());
    } else {
        renderer.draw(renderer.describe(page.viewer.frame()));
    }
    page.viewer.drawn();
}
// A picture taken of a frame with a moon: every face of its dynamic map drawn for it (out of line:
// no first frame takes one).
[[gnu::noinline]] void draw_still() {
    show_environment_of(page.viewer.frame());
    Renderer& renderer = renderer_for(page.viewer.frame());
    DrawDescription description = renderer.describe(page.viewer.frame());
    description.dynamic.faces = kFaceCount;
    renderer.draw(description);
    page.viewer.drawn();
}

// Whether an offscreen picture of this size can be drawn (envmap_render_view, envmap_render_mistake).
bool drawable(int width, int height) {
    return width > 0 && height > 0 && width <= kMaxFramebufferSide && height <= kMaxFramebufferSide;
}

// Draws `description` (of a frame of this size) with `renderer` into an offscreen target and reads it back.
Result<Image> render_offscreen(Renderer& renderer, int width, int height, const DrawDescription& description) {
    Result<RenderTarget> target = RenderTarget::create(width, height);
    if (!target) return Error{target.error()};
    if (Status prepared = renderer.prepare(description); !prepared) return Error{prepared.error()};
    target->bind();
    renderer.draw(description);
    Image image = read_pixels(width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    page.viewer.invalidate();  // the canvas is drawn again
    return image;
}
Result<Image> render_offscreen(Renderer& renderer, const Frame& frame) {
    show_environment_of(frame);
    return render_offscreen(renderer, frame.width, frame.height, renderer.describe(frame));
}

// The shell draw_mistake_variant (gl/mistake_variant.hpp) draws a named mistake with, for a frame
// of the picture's size.
struct MistakeShell {
    const Frame& frame;
    Result<Image> draw(Renderer& renderer, const DrawDescription& description) {
        return render_offscreen(renderer, frame.width, frame.height, description);
    }
    Result<Renderer*> renderer_for(const Mistake& mistake) {
        ShaderSources sources = *page.shaders;
        if (mistake.kind == MistakeKind::Shader) {  // web/check.js gives mistakes.frag first
            sources.fragment = {"shaders/mistakes.frag (" + std::string(mistake.id) + ")",
                                mistake_shader(mistake, page.shaders->fragment.text, page.mistakes_frag)};
            sources.own_files = false;  // a variant may leave a uniform unused (normal-lookup: u_eye)
        }
        page.mistaken.reset();
        page.faces_changed = mistake_faces(mistake);
        Result<std::unique_ptr<Renderer>> renderer = make_renderer(sources, frame, upload_changed_face);
        if (!renderer) return Error{renderer.error()};
        page.mistaken = std::move(renderer).value();
        return &*page.mistaken;
    }
};

// One setting by its URL name, with the URL's syntax.
std::string apply_setting(const std::string& key, const std::string& value) {
    if (key == "backend") {  // which renderer the page draws with
        if (value != "webgl2" && value != "webgpu") return says(Says::Backend);
        page.webgpu = value == "webgpu";
        return {};
    }
    if (key == "animate" || key == "side-by-side") {  // the page's switches
        Result<bool> on = parse_bool(value);
        if (!on) return prefixed(key.c_str(), on.error());
        if (key == "animate") page.viewer.set_animate(*on);
        else page.side_by_side = *on;
        return {};
    }
    Result<bool> applied = apply_scene_option(Argument{key, value, true}, page.scene, OptionSyntax::Address);
    if (!applied) return applied.error();
    if (*applied && key == "size") page.fixed_size = true;
    return {};
}

}  // namespace

extern "C" {

// Start-up, in this order.

// The address's query, as "name=value" lines (decoded by the page): each through the same parser
// as the command line, then what no single one can check (the eye at the target, up along the
// sight). Unknown names are ignored (links may carry other parameters). "" or the first error.
EMSCRIPTEN_KEEPALIVE const char* envmap_settings(const char* lines) {
    for (const std::string_view line : split(lines, '\n')) {
        const std::size_t equals = std::min(line.find('='), line.size());
        const std::string key(line.substr(0, equals));
        const std::string value(line.substr(std::min(equals + 1, line.size())));
        if (std::string error = apply_setting(key, value); !error.empty()) return reply(error);
    }
    Status valid = validate_scene(page.scene, OptionSyntax::Address);
    if (!valid) return reply(valid.error());
    page.viewer.set_frame(page.scene.frame);
    return ok();
}

// A cube-map folder's own room (its room.txt: `text`, read from `file`; "" for a folder without one)
// for the environment coming in: its --room and --probe, each unless the address gave it. "" or
// the message, naming the file or the options the room does not hold; the view stays as it was.
EMSCRIPTEN_KEEPALIVE const char* envmap_folder_room(const char* file, const char* text) {
    FolderRoom room;
    if (*text) {
        Result<FolderRoom> parsed = parse_folder_options(text, file);
        if (!parsed) return reply(parsed.error());
        room = *parsed;
    }
    Frame frame = page.viewer.frame();
    if (Status used = use_folder_room(frame, room, page.scene, OptionSyntax::Address); !used) return reply(used.error());
    page.viewer.set_frame(frame);
    return ok();
}

// What the address asked for, read back by the page once: the paths ("" when not given), whether
// size=WxH fixed the drawing buffer, and whether the first frame needs the glossy prefilter.
EMSCRIPTEN_KEEPALIVE const char* envmap_cubemap() { return page.scene.cubemap.c_str(); }
EMSCRIPTEN_KEEPALIVE const char* envmap_normalmap() { return page.scene.normalmap.c_str(); }
EMSCRIPTEN_KEEPALIVE int envmap_fixed_size() { return page.fixed_size; }
EMSCRIPTEN_KEEPALIVE int envmap_glossy() { return glossy(page.viewer.frame()); }

// The WebGL2 context the page made on its canvas (web/main.js owns it and its attributes): its
// limits, for the checks on every texture.
EMSCRIPTEN_KEEPALIVE void envmap_start(int max_cube_map_size, int max_texture_size) {
    page.limits.device_max_cube_face = max_cube_map_size;
    page.limits.device_max_texture = max_texture_size;
}

// The shader files as fetched: compiles and links what the first frame needs (the message carries
// the driver's log). The page gives the stripped copies (comments out, lines kept, so that the
// driver's line numbers are the files'); the roughness prefilter comes later (envmap_prefilter).
EMSCRIPTEN_KEEPALIVE const char* envmap_set_shaders(const char* vertex_path, const char* vertex,
                                                     const char* fragment_path, const char* fragment) {
    ShaderSources sources{{vertex_path, vertex}, {fragment_path, fragment}};
    if (page.shaders) sources.prefilter = page.shaders->prefilter;
    page.shaders = sources;
    if (page.renderer) {
        Status reloaded = page.renderer->reload_shaders(*page.shaders);
        page.viewer.invalidate();
        return reloaded ? ok() : reply(reloaded.error());
    }
    const std::string error = build_renderer();
    if (!error.empty()) page.shaders.reset();
    return reply(error);
}

// The shader files themselves once the first frame is out (envmap_set_shaders had their first-frame
// copies, with only that part's code): every program from now on is built from them, and those
// built stay (their code is the same).
EMSCRIPTEN_KEEPALIVE void envmap_whole_shaders(const char* vertex_path, const char* vertex, const char* fragment_path,
                                               const char* fragment) {
    if (!page.shaders) return;
    page.shaders->vertex = {vertex_path, vertex};
    page.shaders->fragment = {fragment_path, fragment};
    each_renderer([](Renderer& renderer) { renderer.replace_sources(*page.shaders); });
}

// The roughness prefilter's shader (fetched before the first frame only if it is glossy): built
// when a glossy frame first needs it.
EMSCRIPTEN_KEEPALIVE void envmap_prefilter(const char* path, const char* text) {
    if (!page.shaders) page.shaders.emplace();
    page.shaders->prefilter = {path, text};
    each_renderer([](Renderer& renderer) { renderer.set_prefilter_source(page.shaders->prefilter); });
    if (glossy(page.viewer.frame())) page.viewer.invalidate();
}

// The size in an image file's header, before the browser decodes it: "" when a cube-map face
// (kind 0) or normal map (1) that large may be decoded, else why not (with both sizes).
EMSCRIPTEN_KEEPALIVE const char* envmap_check_image(int kind, int width, int height, const char* name) {
    return reply(check_image(kind, width, height, name));
}

// A new cube map, face by face: envmap_begin_faces, then envmap_face for each face as it decodes
// (any order; GL order's index), with its size, the page's image handle and its name; `hdr`
// whether they hold half floats. Each face is checked against the limits and goes into a new
// texture at once; the sixth also checks them together as the native build does (square, all the
// same size). "" or why not; until the six are in and pass, the last cube map stays.
EMSCRIPTEN_KEEPALIVE void envmap_begin_faces(int hdr) {
    page.pending = {};
    page.pending.hdr = hdr;
}
EMSCRIPTEN_KEEPALIVE const char* envmap_face(int face, int width, int height, int image, const char* name) {
    Page::PendingFaces& faces = page.pending;
    if (face < 0 || face >= kFaceCount || (faces.arrived >> face & 1)) return reply(says(Says::NoSuchFace));
    if (std::string error = check_image(0, width, height, name, faces.hdr ? 8 : 4); !error.empty()) return reply(error);
    faces.sizes[face] = {width, height};
    faces.names[face] = name;
    faces.images[face] = image;
    faces.arrived |= 1 << face;
    if (!faces.size) {
        faces.size = width;
        each_renderer([](Renderer& renderer) { renderer.begin_cube_map(page.pending.size, page.pending.hdr); });
    }
    if (width == faces.size && height == faces.size)
        each_renderer([face](Renderer& renderer) { renderer.upload_cube_face(upload_pending_face, face); });
    if (faces.arrived != (1 << kFaceCount) - 1) return ok();

    const Status valid = validate_faces(faces.sizes, faces.names);
    if (valid) {
        page.face_images = faces.images;
        page.face_size = faces.size;
        page.hdr = faces.hdr;
        page.have_cube_map = true;
    }
    // A renderer made after the first face (or after a lost context) has none of them: all six.
    each_renderer([&valid](Renderer& renderer) {
        if (!renderer.end_cube_map() && valid) renderer.set_cube_map(upload_face, page.face_size, page.hdr);
    });
    page.furnace_shown = false;  // the new faces are in: the next frame puts the furnace back if it asks for it
    if (valid) page.gpu_radiance.reset();
    page.pending = {};
    page.viewer.invalidate();
    return valid ? ok() : reply(valid.error());
}

// The decoded normal map (rows already bottom first), by its handle: checked as its header was.
EMSCRIPTEN_KEEPALIVE const char* envmap_normal_map(int width, int height, int image, const char* name) {
    if (std::string error = check_image(1, width, height, name); !error.empty()) return reply(error);
    page.normal_map_image = image;
    page.normal_map_size = {width, height};
    page.have_normal_map = true;
    each_renderer([](Renderer& renderer) {
        renderer.set_normal_map(upload_normal_map, page.normal_map_size.width, page.normal_map_size.height);
    });
    page.viewer.invalidate();
    return ok();
}

// The browser took the context away (webglcontextlost): the renderer's GL objects are gone.
EMSCRIPTEN_KEEPALIVE void envmap_context_lost() {
    page.context_lost = true;
    page.renderer.reset();
    page.mistaken.reset();
    for (std::unique_ptr<Renderer>& edited : page.edited) edited.reset();
}

// The context is back (webglcontextrestored): every GL object is made again from the shaders and
// textures kept in memory, with nothing downloaded again.
EMSCRIPTEN_KEEPALIVE const char* envmap_context_restored() {
    page.context_lost = false;
    return reply(build_renderer());
}

// Called once per animation frame with its time stamp: moves the orbit and draws when something
// changed. Returns 1 when it drew a complete frame. While the context is lost, time stands still.
EMSCRIPTEN_KEEPALIVE int envmap_frame(double time_ms) {
    if (page.context_lost) return page.viewer.reset_clock(), 0;
    page.viewer.advance_to(time_ms / 1000.0);
    if (!ready() || !page.viewer.needs_redraw()) return 0;
    draw();
    return 1;
}

// Draws the current frame, for web/main.js to read back at once (its snapshot(), for tests and
// bug reports; `still` 1: every face of the moon's dynamic map drawn for it). 0 until the textures are in.
EMSCRIPTEN_KEEPALIVE int envmap_snapshot(int still) {
    if (!ready()) return 0;
    if (still && page.viewer.frame().moon.on) draw_still();
    else draw();
    return 1;
}

// The view, for the page's controls.

EMSCRIPTEN_KEEPALIVE int envmap_part() { return int(page.viewer.frame().part); }
EMSCRIPTEN_KEEPALIVE int envmap_width() { return page.viewer.frame().width; }
EMSCRIPTEN_KEEPALIVE int envmap_height() { return page.viewer.frame().height; }
EMSCRIPTEN_KEEPALIVE int envmap_subdivisions() { return page.viewer.frame().subdivisions; }
EMSCRIPTEN_KEEPALIVE int envmap_animating() { return page.viewer.animating(); }
EMSCRIPTEN_KEEPALIVE int envmap_hdr() { return page.hdr; }

// A setting changed on the live page (a slider, a switch, a menu), by its URL name and with the
// URL's syntax: Viewer::change, an interactive change (the pair's other value moves: keep_valid);
// on an error the view stays as it was and the message says why.
EMSCRIPTEN_KEEPALIVE const char* envmap_change(const char* name, const char* value) {
    Status changed = page.viewer.change(name, value, OptionSyntax::Address);
    return changed ? ok() : reply(changed.error());
}

// A setting of the view as text, by its URL name (options.def's), as the address writes it:
// "0.25", "on", "aces" ("auto" when not given), "512x512"; "" for any other name.
EMSCRIPTEN_KEEPALIVE const char* envmap_get(const char* name) {
    if (std::string_view(name) == "side-by-side") return reply(page.side_by_side ? "on" : "off");  // the page's own
    const OptionSpec* option = find_option(name);
    SceneOptions scene;
    scene.frame = page.viewer.frame();
    return reply(option ? option_value(*option, scene) : std::string());
}

// The current view as the command line's options ("--part=3 --size=512x512 --eye=... "), for the
// page's reference view and the picture check: the same names as the address, which the page
// writes without the dashes.
EMSCRIPTEN_KEEPALIVE const char* envmap_view_options() {
    SceneOptions scene;
    scene.frame = page.viewer.frame();
    return reply(view_options(scene));
}

// The current view at `width` x `height`, drawn offscreen by the files' program (`edited` 0) or by
// the reader's edited one of its part (1), for the picture check and the editor's live check
// (compared by the environment module), its sphere at `subdivisions` (the view's if out of range:
// the check draws the reference at compare.hpp's kFairSubdivisions too): "" when drawn, and
// envmap_pixels() has it (RGBA, top row first), else why not.
// The view to draw offscreen at `width` x `height` (and `subdivisions` where it is a level), when
// the renderer is `is_ready`; else why it cannot be drawn.
Result<Frame> offscreen_frame(bool is_ready, int width, int height, int subdivisions = -1) {
    if (!is_ready) return Error{"The page is still loading; check your picture once the view is drawn."};
    if (!drawable(width, height)) return Error{size_text(width, height) + " is larger than any picture this page draws"};
    Frame frame = page.viewer.frame();
    frame.width = width, frame.height = height;
    if (subdivisions >= kMinSubdivisions && subdivisions <= kMaxSubdivisions) frame.subdivisions = subdivisions;
    return frame;
}
constexpr const char* kNotEdited = "This part draws with the file's own shader: nothing to compare.";

EMSCRIPTEN_KEEPALIVE const char* envmap_render_view(int width, int height, int edited, int subdivisions) {
    Result<Frame> frame = offscreen_frame(ready(), width, height, subdivisions);
    if (!frame) return reply(frame.error());
    std::unique_ptr<Renderer>& mine = page.edited[int(frame->part)];
    if (edited && !mine) return reply(kNotEdited);
    Result<Image> view = render_offscreen(edited ? *mine : *page.renderer, *frame);
    if (!view) return reply(view.error());
    page.view = std::move(view).value();
    return ok();
}
EMSCRIPTEN_KEEPALIVE const std::uint8_t* envmap_pixels() { return page.view.rgba.data(); }

// The picture check's named mistakes (core/mistakes.hpp), as envmap-render --compare names them:
// web/check.js gives shaders/mistakes.frag, has each variant of the view's part drawn in turn at the
// picture's size, scores it against the picture, and asks which one is likely.
EMSCRIPTEN_KEEPALIVE void envmap_set_mistakes_shader(const char* text) { page.mistakes_frag = text; }
// Draws the variant `index` of the part's mistakes: "" when drawn, and envmap_pixels() has it;
// "end" past the last; "skip" where it cannot be drawn in this view; else why not. -1: a new set
// of scores begins (envmap_score_mistake).
EMSCRIPTEN_KEEPALIVE const char* envmap_render_mistake(int index, int width, int height) {
    if (index < 0) return page.scores.clear(), ok();
    Result<Frame> frame = offscreen_frame(ready(), width, height);
    if (!frame) return reply(frame.error());
    const std::vector<const Mistake*> mistakes = mistakes_for(frame->part);
    if (index >= int(mistakes.size())) return page.mistaken.reset(), reply("end");
    MistakeShell shell{*frame};
    Result<std::optional<Image>> drawn = draw_mistake_variant(*mistakes[index], *frame, *page.renderer, shell);
    if (!drawn) return reply(drawn.error());
    if (!*drawn) return reply("skip");
    page.view = std::move(**drawn);
    return ok();
}
// The PSNR of variant `index` (drawn last) against the picture.
EMSCRIPTEN_KEEPALIVE void envmap_score_mistake(int index, double psnr) {
    const std::vector<const Mistake*> mistakes = mistakes_for(page.viewer.frame().part);
    if (index >= 0 && index < int(mistakes.size())) page.scores.push_back({mistakes[index], psnr});
}
// The likely mistake among those scored: "ID PSNR" (the PSNR as a number, or inf), or "" for none
// known. Its words are the environment module's (environment_mistake_line), so that this module
// does not carry them.
EMSCRIPTEN_KEEPALIVE const char* envmap_likely_mistake(double reference_psnr, double min_psnr) {
    const VariantScore* likely = likely_mistake(page.scores, reference_psnr, min_psnr);
    if (!likely) return ok();
    return reply(likely->mistake->id + (" " + (std::isinf(likely->psnr) ? std::string("inf") : format_number(likely->psnr))));
}

// The shader editor: `text` as part `part`'s fragment shader. "" when it built (the part now draws
// with it), else the driver's log, and the last program that built keeps drawing.
EMSCRIPTEN_KEEPALIVE const char* envmap_edit_shader(int part, const char* text) {
    if (part < 1 || part > kPartCount || !page.shaders) return reply("no such part");
    std::optional<std::string> last = page.edited_text[part];
    page.edited_text[part] = text;
    if (page.context_lost || webgpu()) return ok();  // built when the context comes back (never without GL)
    if (Status built = build_edited(part); !built) {
        page.edited_text[part] = std::move(last);
        return reply(built.error());
    }
    page.viewer.invalidate();
    return ok();
}
// Back to the file's own shader for `part`.
EMSCRIPTEN_KEEPALIVE void envmap_reset_shader(int part) {
    if (part < 1 || part > kPartCount) return;
    page.edited_text[part].reset();
    page.edited[part].reset();
    page.viewer.invalidate();
}

// What the environment module may make (web/environment.js), JSON: {"maxCubeFace": N, "maxTexture": N,
// "bytesLeft": N}, the device's sides and the texture bytes left beside the normal map.
EMSCRIPTEN_KEEPALIVE const char* envmap_environment_limits() {
    const std::uint64_t left = page.limits.max_bytes - std::min(page.claimed[1], page.limits.max_bytes);
    return reply("{\"maxCubeFace\":" + std::to_string(page.limits.device_max_cube_face) + ",\"maxTexture\":" +
                 std::to_string(page.limits.device_max_texture) + ",\"bytesLeft\":" + std::to_string(left) + "}");
}

// The controls: events for the viewer (core/viewer.hpp), the same as the desktop window's.
EMSCRIPTEN_KEEPALIVE void envmap_set_part(int part) { page.viewer.set_part(part); }
EMSCRIPTEN_KEEPALIVE void envmap_set_subdivisions(int level) { page.viewer.set_subdivisions(level); }
EMSCRIPTEN_KEEPALIVE void envmap_set_animate(int on) { page.viewer.set_animate(on); }
// A drag of (dx, dy) CSS pixels over a view `height` CSS pixels tall: the sphere follows the pointer.
EMSCRIPTEN_KEEPALIVE void envmap_drag(float dx, float dy, float height) { page.viewer.drag(dx, dy, height); }
// factor < 1 moves closer (a pinch).
EMSCRIPTEN_KEEPALIVE void envmap_zoom(float factor) { page.viewer.pinch(factor); }
// Wheel notches: > 0 moves closer.
EMSCRIPTEN_KEEPALIVE void envmap_zoom_steps(float steps) { page.viewer.wheel(steps); }
// A key that moves the camera: a ViewerKey's number (arrows 0-3, + 4, - 5).
EMSCRIPTEN_KEEPALIVE void envmap_key(int key) { page.viewer.key(ViewerKey(key)); }
// The canvas's drawing buffer size (ignored when size=WxH fixed it).
EMSCRIPTEN_KEEPALIVE void envmap_resize(int width, int height) {
    if (!page.fixed_size) page.viewer.resize(width, height);
}

// The WebGPU twin (backend=webgpu, web/webgpu.js): the same core draws, described rather than
// drawn (core/draw.hpp: DrawDescription, its byte layout in the site's constants.js; its uniforms
// as envmap.wgsl's struct Uniforms), for WebGPU's clip depth (0 to 1).

// Part 6 on WebGPU: the light of the environment in use, from the faces' pixels that web/webgpu.js
// hands in the first time a frame is lit (envmap_gpu_needs_radiance, envmap_gpu_radiance), or the
// white furnace's (which web/webgpu.js draws in while envmap_gpu_furnace says so, as an HDR cube).
[[gnu::noinline]] const Sh9* gpu_light(const Frame& frame) {
    static const Sh9 furnace = project_radiance(furnace_cube_map());
    return frame.furnace ? &furnace : page.gpu_radiance ? &*page.gpu_radiance : nullptr;
}
DrawDescription describe_gpu(const Frame& frame) {
    return describe_draw(frame, page.hdr || frame.furnace, page.have_normal_map, ClipDepth::ZeroToOne,
                         frame.part == Part::Lit ? gpu_light(frame) : nullptr);
}
// Part 6's material grid on WebGPU: the cells of the frame envmap_gpu_frame or envmap_gpu_snapshot
// described last (its description is the first), or 0 where it is no grid; envmap_gpu_cell(i) is
// cell i's (DrawDescription::x, y: its rectangle, from the lower left).
[[gnu::noinline]] void describe_gpu_cells(const Frame& frame) { describe_grid(frame, describe_gpu, page.gpu_cells); }
const DrawDescription* describe_gpu_frame() {
    const Frame& frame = page.viewer.frame();
    page.gpu_description = describe_gpu(frame);
    if (drawn_as_grid(frame)) describe_gpu_cells(frame);
    else page.gpu_cells.clear();
    return &page.gpu_description;
}
// The current frame's description whether or not the page is ready (web/webgpu.js primes the
// first frame's pipelines with it).
EMSCRIPTEN_KEEPALIVE const DrawDescription* envmap_gpu_describe() { return describe_gpu_frame(); }
EMSCRIPTEN_KEEPALIVE int envmap_gpu_cells() { return int(page.gpu_cells.size()); }
EMSCRIPTEN_KEEPALIVE const DrawDescription* envmap_gpu_cell(int i) { return &page.gpu_cells[std::size_t(i)]; }

EMSCRIPTEN_KEEPALIVE int envmap_gpu_furnace() { return page.viewer.frame().furnace ? 1 : 0; }
EMSCRIPTEN_KEEPALIVE int envmap_gpu_needs_radiance() {
    const Frame& frame = page.viewer.frame();
    return frame.part == Part::Lit && !frame.furnace && page.have_cube_map && !page.gpu_radiance;
}
// The six faces of the cube map in use (GL order, rows as uploaded), one after another: RGBA bytes,
// or RGBA half floats where `hdr`, `size` texels a side.
EMSCRIPTEN_KEEPALIVE void envmap_gpu_radiance(int size, int hdr, const std::uint8_t* pixels) {
    CubeMap cube;
    const std::size_t texels = std::size_t(size) * size;
    for (int face = 0; face < kFaceCount; ++face) {
        Image& image = cube.faces[face];
        image.width = image.height = size;
        if (hdr) {
            const auto* half = reinterpret_cast<const std::uint16_t*>(pixels) + face * texels * 4;
            image.half.assign(half, half + texels * 4);
        } else {
            image.rgba.assign(pixels + face * texels * 4, pixels + (face + 1) * texels * 4);
        }
    }
    page.gpu_radiance = project_radiance(cube);
    page.viewer.invalidate();
}
// Part 6's DFG table as RGBA half floats, kDfgSize texels a side (core/lighting.hpp), made once.
EMSCRIPTEN_KEEPALIVE const std::uint16_t* envmap_gpu_dfg() {
    static const std::vector<std::uint16_t> texels = dfg_texels();
    return texels.data();
}

// Called once per animation frame, as envmap_frame: moves the orbit, and when something changed
// and the page is ready for WebGPU, returns the frame to draw (marked drawn); else null. While the
// device is lost, time stands still.
EMSCRIPTEN_KEEPALIVE const DrawDescription* envmap_gpu_frame(double time_ms) {
    if (page.gpu_lost) return page.viewer.reset_clock(), nullptr;
    page.viewer.advance_to(time_ms / 1000.0);
    if (!gpu_ready() || !page.viewer.needs_redraw()) return nullptr;
    page.viewer.drawn();
    return describe_gpu_frame();
}

// The current frame's description whether or not it changed (web/webgpu.js's snapshot, for tests
// and bug reports); null until the page is ready for WebGPU. It leaves needs_redraw as it was.
EMSCRIPTEN_KEEPALIVE const DrawDescription* envmap_gpu_snapshot() {
    if (!gpu_ready()) return nullptr;
    return describe_gpu_frame();
}

// The picture check and the editor's live check on WebGPU: what envmap_render_view and
// envmap_render_mistake draw on GL, described for web/webgpu.js to draw offscreen and read back.
// `index` -1: the current view at `width` x `height` (its sphere at `subdivisions`, if a level) by
// the files' program (`edited` 0) or the reader's, which web/webgpu.js holds (`has_edited`);
// `index` >= 0: variant `index` of the part's named mistakes. "" when described (envmap_gpu_offscreen()
// says what to draw), else as envmap_render_view and envmap_render_mistake ("end", "skip" or why not).
struct GpuOffscreen {
    const DrawDescription* description;
    // How to draw a mistake's variant: mistakes.wgsl's MISTAKE (0: the files' program), the faces
    // (face i from face source[i], flipped or not), and the picture flipped or not.
    std::int32_t shader, flip_faces, flip_picture;
    std::int32_t source[kFaceCount];
};
GpuOffscreen gpu_offscreen;
EMSCRIPTEN_KEEPALIVE const GpuOffscreen* envmap_gpu_offscreen() { return &gpu_offscreen; }
EMSCRIPTEN_KEEPALIVE const char* envmap_gpu_describe_offscreen(int index, int width, int height, int edited, int has_edited,
                                                               int subdivisions) {
    Result<Frame> frame = offscreen_frame(gpu_ready(), width, height, index < 0 ? subdivisions : -1);
    if (!frame) return reply(frame.error());
    GpuOffscreen& drawn = gpu_offscreen;
    drawn = {&page.gpu_description, 0, 0, 0, {0, 1, 2, 3, 4, 5}};
    DrawDescription& description = page.gpu_description;
    if (index < 0) {
        if (edited && !has_edited) return reply(kNotEdited);
        description = describe_gpu(*frame);
        return ok();
    }
    const std::vector<const Mistake*> mistakes = mistakes_for(frame->part);
    if (index >= int(mistakes.size())) return reply("end");
    const Mistake& mistake = *mistakes[index];
    description = describe_gpu(mistake_frame(mistake, *frame));
    change_description(mistake, description);
    const bool shader = mistake.kind == MistakeKind::Shader;
    if (shader && !description.draws[kSphereDraw].plain) return reply("skip");  // as draw_mistake_variant
    const FaceChange faces = mistake_faces(mistake);
    drawn.shader = shader ? mistake.shader : 0;
    drawn.flip_faces = faces.flip;
    drawn.flip_picture = flips_picture(mistake);
    std::copy(faces.source.begin(), faces.source.end(), drawn.source);
    return ok();
}

// web/webgpu.js's pipelines and textures are in (1), or its device was lost (0: time stands still
// until it says 1 again, and then the frame is drawn again).
EMSCRIPTEN_KEEPALIVE void envmap_gpu_ready(int ready) {
    page.gpu_ready = ready != 0;
    page.gpu_lost = ready == 0;
    if (ready) page.viewer.invalidate();
}

// The sphere of `level` subdivisions (make_sphere, as the GL renderer draws it), kept for the three
// functions below: its index count (3 per triangle, counter-clockwise from outside), or 0 for a
// level outside kMinSubdivisions..kMaxSubdivisions (the mesh kept is then unchanged).
EMSCRIPTEN_KEEPALIVE int envmap_gpu_mesh(int level) {
    if (level < kMinSubdivisions || level > kMaxSubdivisions) return 0;
    page.gpu_mesh = make_sphere(level);
    return int(page.gpu_mesh.indices.size());
}
// Its vertices: x, y, z each (3 floats, 12 bytes a vertex; the normal is the position).
static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "positions as packed floats");
EMSCRIPTEN_KEEPALIVE const float* envmap_gpu_positions() {
    return reinterpret_cast<const float*>(page.gpu_mesh.positions.data());
}
EMSCRIPTEN_KEEPALIVE int envmap_gpu_vertex_count() { return int(page.gpu_mesh.positions.size()); }
EMSCRIPTEN_KEEPALIVE const std::uint32_t* envmap_gpu_indices() { return page.gpu_mesh.indices.data(); }

}  // extern "C"

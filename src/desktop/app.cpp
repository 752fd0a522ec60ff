#include "app.hpp"

#include <cstdio>
#include <filesystem>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "core/lighting.hpp"
#include "core/parse.hpp"
#include "core/viewer.hpp"
#include "gl/renderer.hpp"
#include "native/assets.hpp"
#include "desktop_options.hpp"
#include "window.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>  // the key codes

namespace envmap::desktop {
namespace {

// A cube map that C can switch to.
struct CubeMapChoice {
    std::string label;
    std::string folder;
};

// The keys that move the camera as they do on the course page.
std::optional<ViewerKey> viewer_key(int key) {
    switch (key) {
        case GLFW_KEY_LEFT: return ViewerKey::OrbitLeft;
        case GLFW_KEY_RIGHT: return ViewerKey::OrbitRight;
        case GLFW_KEY_UP: return ViewerKey::OrbitUp;
        case GLFW_KEY_DOWN: return ViewerKey::OrbitDown;
        case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD: return ViewerKey::ZoomIn;
        case GLFW_KEY_MINUS: case GLFW_KEY_KP_SUBTRACT: return ViewerKey::ZoomOut;
    }
    return std::nullopt;
}

class App final : Window::Listener {
public:
    explicit App(const DesktopOptions& options)
        : options_(options), viewer_(options.scene.frame, options.animate_at_start()), window_(*this) {
        cube_maps_.push_back({"sky (default)", default_cubemap_dir()});
        cube_maps_.push_back({"debug", debug_cubemap_dir()});
        cube_maps_.push_back({"sunny sky (HDR)", sunsky_file()});
        cube_maps_.push_back({"room (box projection)", room_cubemap_dir()});
        if (!options.scene.cubemap.empty()) {
            cube_maps_.push_back({"--cubemap", options.scene.cubemap});
            cube_map_index_ = cube_maps_.size() - 1;
        }
    }

    int run() {
        // Every input is checked before a window opens, as envmap-render does before its context.
        Result<SceneTextures> textures = load_scene_textures(options_.scene);
        if (!textures) return complain(textures.error()), kExitBadInput;
        if (Status room = use_room_of(*textures); !room) return complain(room.error()), kExitBadOption;
        Result<ShaderSources> shaders = load_shaders();
        if (!shaders) return complain(shaders.error()), kExitBadInput;

        if (!window_.open(viewer_.frame().width, viewer_.frame().height, title())) return kExitNoContext;
        if (Status fits = check_device_limits(*textures); !fits) return complain(fits.error()), kExitBadInput;

        Result<Renderer> renderer = Renderer::create(*shaders, viewer_.frame());
        if (!renderer) return complain(renderer.error()), kExitRenderFailed;
        renderer_.emplace(std::move(renderer).value());
        renderer_->set_cube_map(environment_of(*textures, viewer_.frame()));
        renderer_->set_normal_map(textures->normal_map);
        return loop();
    }

private:
    int loop() {
        const bool scripted = options_.frames > 0;
        double title_time = window_.time(), frame_seconds_sum = 0.0;
        int frames_since_title = 0, drawn = 0;
        viewer_.advance_to(title_time);  // the clock starts
        while (!window_.should_close()) {
            // Scripted runs and animation draw every frame; otherwise the window sleeps until an
            // event changes something.
            if (scripted || viewer_.animating() || viewer_.needs_redraw() || screenshot_wanted_)
                window_.poll();
            else
                window_.wait(0.5);
            if (window_.should_close()) break;

            const double now = window_.time();
            viewer_.advance_to(now);
            if (!(scripted || viewer_.needs_redraw() || screenshot_wanted_)) continue;

            const double start = window_.time();
            if (!draw()) {  // minimized: nothing to draw into until it comes back
                window_.wait(0.1);
                continue;
            }
            viewer_.drawn();
            ++drawn;
            // Read before the swap: the back buffer is the frame just drawn, at framebuffer size.
            if (screenshot_wanted_) {
                screenshot_wanted_ = false;
                save_screenshot(next_screenshot_path(), false);
            }
            const bool last = scripted && drawn >= options_.frames;
            if (last && !options_.screenshot.empty())
                return save_screenshot(options_.screenshot, true) ? kExitOk : kExitBadInput;
            window_.swap();
            if (last) return kExitOk;

            frame_seconds_sum += window_.time() - start;
            ++frames_since_title;
            if (now - title_time >= 0.5) {
                frame_ms_ = 1000.0 * frame_seconds_sum / frames_since_title;
                update_title();
                title_time = now, frame_seconds_sum = 0.0, frames_since_title = 0;
            }
        }
        // Closed by the user (Esc or the window's close button): the final frame, drawn once more.
        if (!options_.screenshot.empty()) {
            if (!draw()) return complain("--screenshot: the window has no framebuffer to read"), kExitRenderFailed;
            return save_screenshot(options_.screenshot, true) ? kExitOk : kExitBadInput;
        }
        return kExitOk;
    }

    // Draws the frame at the framebuffer's size (pixels, not screen coordinates: HiDPI).
    bool draw() {
        int width = 0, height = 0;
        window_.framebuffer_size(width, height);
        if (width <= 0 || height <= 0) return false;
        viewer_.resize(width, height);
        // Programs are built when a frame first needs them (a part, glossy): one that does not build
        // is reported once, and the frame is drawn without it.
        std::string error;
        // A still (a screenshot) has every face of the moon's dynamic map drawn for it.
        const bool still = screenshot_wanted_ || !options_.screenshot.empty();
        for (DrawDescription& description : renderer_->describe_all(viewer_.frame())) {
            if (still) description.dynamic.faces = kFaceCount;
            Status prepared = renderer_->prepare(description);
            if (!prepared && error.empty()) error = prepared.error();
            renderer_->draw(description);
        }
        if (!error.empty() && error != draw_error_) complain(error);
        draw_error_ = error;
        return true;
    }

    bool save_screenshot(const std::string& path, bool final_frame) {
        const Image image = read_pixels(viewer_.frame().width, viewer_.frame().height);
        if (Status written = write_png(path, image); !written) {
            complain((final_frame ? "--screenshot: " : "screenshot: ") + written.error());
            return false;
        }
        std::error_code error;
        const std::filesystem::path absolute = std::filesystem::absolute(path, error);
        say("envmap: saved %s%dx%d screenshot %s", final_frame ? "the final frame as a " : "a ", image.width,
            image.height, (error ? path : absolute.string()).c_str());
        return true;
    }

    // envmap-W07P3-001.png, the first name not taken in the current folder.
    std::string next_screenshot_path() const {
        for (int number = 1;; ++number) {
            char name[64];
            std::snprintf(name, sizeof name, "envmap-%s-%03d.png", part_code(viewer_.frame().part), number);
            std::error_code error;
            if (!std::filesystem::exists(name, error) || number >= 9999) return name;
        }
    }

    // "W07P3 mirror sphere"; "Glass sphere" for part 5 and "Part 6 environment as light" (their codes
    // are words).
    static std::string part_name(Part part) {
        if (part == Part::Glass) return "Glass sphere";
        if (part == Part::Lit) return std::string(part_label(part)) + " " + part_title(part);
        return std::string(part_code(part)) + " " + part_title(part);
    }

    std::string title() const {
        std::string text = part_name(viewer_.frame().part) + tone_and_view_label(viewer_.frame()) + " \u2014 envmap";
        if (frame_ms_ > 0.0) {
            char ms[32];
            std::snprintf(ms, sizeof ms, " \u2014 %.1f ms", frame_ms_);
            text += ms;
        }
        return text;
    }
    void update_title() { window_.set_title(title()); }

    // The window's events. Keys are GLFW's codes: the physical keys of a US layout.
    void key_pressed(int key, bool shift) override {
        const Frame& frame = viewer_.frame();
        const int step = shift ? -1 : 1;  // Shift goes down
        switch (key) {
            case GLFW_KEY_1: case GLFW_KEY_2: case GLFW_KEY_3: case GLFW_KEY_4: case GLFW_KEY_5: case GLFW_KEY_6:
                viewer_.set_part(key - GLFW_KEY_1 + 1);
                update_title();  // at once: the title names the part
                say("envmap: %s", part_name(frame.part).c_str());
                break;
            case GLFW_KEY_I:
                viewer_.step_ior(step);
                say("envmap: index of refraction %.2f (dispersion %.2f)", double(frame.ior), double(frame.dispersion));
                break;
            case GLFW_KEY_D:
                viewer_.step_dispersion(step);
                say("envmap: dispersion %.2f (index of refraction %.2f)", double(frame.dispersion), double(frame.ior));
                break;
            case GLFW_KEY_G:
                viewer_.step_roughness(step);
                say("envmap: roughness %.2f", double(frame.roughness));
                break;
            case GLFW_KEY_K:
                viewer_.step_metallic(step);
                say("envmap: metallic %.2f", double(frame.metallic));
                break;
            case GLFW_KEY_L:
                change([](Frame& f) { f.lighting = Lighting((int(f.lighting) + 1) % (int(Lighting::Dfg) + 1)); });
                say("envmap: lighting %s", lighting_name(frame.lighting));
                break;
            case GLFW_KEY_H:
                change([](Frame& f) { f.sh_window = f.sh_window == ShWindow::None ? ShWindow::Hanning : ShWindow::None; });
                say("envmap: spherical-harmonic window %s", sh_window_name(frame.sh_window));
                break;
            case GLFW_KEY_W: toggle_furnace(); break;
            case GLFW_KEY_B:
                change([](Frame& f) { f.grid = !f.grid; });
                say("envmap: material grid %s", frame.grid ? "on" : "off");
                break;
            case GLFW_KEY_P: next_preset(); break;
            case GLFW_KEY_E: say("envmap: Fresnel %s", viewer_.toggle_fresnel() ? "on" : "off"); break;
            case GLFW_KEY_M: say("envmap: mipmaps %s", viewer_.toggle_mipmaps() ? "on" : "off"); break;
            case GLFW_KEY_LEFT_BRACKET: case GLFW_KEY_RIGHT_BRACKET: {
                const int steps = key == GLFW_KEY_RIGHT_BRACKET ? 1 : -1;
                change([&](Frame& f) { f.exposure = stepped_exposure(f.exposure, steps); });
                say("envmap: exposure %s EV (%s)", format_number(frame.exposure).c_str(), tonemap_name(frame.tonemap));
                update_title();
                break;
            }
            case GLFW_KEY_T:
                change([](Frame& f) { f.tonemap = next_tonemap(f.tonemap); });
                say("envmap: tone map %s (exposure %s EV)", tonemap_name(frame.tonemap),
                    format_number(frame.exposure).c_str());
                update_title();
                break;
            case GLFW_KEY_V:
                change([](Frame& f) { f.view = next_view(f); });
                say("envmap: %s view", view_name(frame.view));
                update_title();
                break;
            case GLFW_KEY_SPACE: say("envmap: orbit animation %s", viewer_.toggle_animate() ? "on" : "off"); break;
            case GLFW_KEY_C: cycle_cube_map(); break;
            case GLFW_KEY_R: reload(); break;
            case GLFW_KEY_S: screenshot_wanted_ = true; break;
            case GLFW_KEY_F: case GLFW_KEY_F11: window_.toggle_fullscreen(); break;
            case GLFW_KEY_ESCAPE: window_.close(); break;
            default:
                if (std::optional<ViewerKey> moves = viewer_key(key)) viewer_.key(*moves);
                return;
        }
        viewer_.invalidate();
    }
    void dragged(float dx, float dy, float view_height) override { viewer_.drag(dx, dy, view_height); }
    void scrolled(float steps) override { viewer_.wheel(steps); }
    void exposed() override { viewer_.invalidate(); }

    // Files dropped on the window: the environment, from a file, a folder or six faces. One that
    // does not load is reported in one line and the environment in use stays.
    void dropped(const std::vector<std::string>& paths) override {
        Result<std::string> source = dropped_environment(paths);
        if (!source) return complain(source.error());
        Result<SceneTextures> textures = load_textures(*source);
        if (!textures) return complain("drop: " + textures.error());
        renderer_->set_cube_map(environment_of(*textures, viewer_.frame()));
        if (cube_maps_.back().label != "dropped") cube_maps_.push_back({"dropped", *source});
        cube_maps_.back().folder = *source;  // C cycles through the last one dropped
        cube_map_index_ = cube_maps_.size() - 1;
        say("envmap: cube map %s (dropped)", source->c_str());
        viewer_.invalidate();
    }

    // A change of the frame that the viewer has no call for (exposure, tone map, view).
    template <class Change>
    void change(Change&& apply) {
        Frame frame = viewer_.frame();
        apply(frame);
        viewer_.set_frame(frame);
    }

    // W: part 6's white furnace on or off: its constant radiance in the renderer, or the cube map in
    // use loaded again.
    void toggle_furnace() {
        Frame frame = viewer_.frame();
        frame.furnace = !frame.furnace;
        if (frame.furnace) {
            renderer_->set_cube_map(furnace_cube_map());
        } else {
            Result<SceneTextures> textures = load_textures(cube_maps_[cube_map_index_].folder);
            if (!textures) return complain("W: the cube map did not load again, the furnace stays: " + textures.error());
            renderer_->set_cube_map(textures->cube_map);
        }
        viewer_.set_frame(frame);
        say("envmap: white furnace %s", frame.furnace ? "on" : "off");
    }

    // P: part 6's next material (core/lighting.hpp's kMaterialPresets).
    void next_preset() {
        preset_ = (preset_ + 1) % std::size(kMaterialPresets);
        const MaterialPreset& preset = kMaterialPresets[preset_];
        change([&preset](Frame& f) {
            f.base_color = preset.base_color;
            f.metallic = preset.metallic;
            f.roughness = preset.roughness;
        });
        say("envmap: %s (base colour %s,%s,%s, metallic %s, roughness %s)", preset.name,
            format_number(preset.base_color.r).c_str(), format_number(preset.base_color.g).c_str(),
            format_number(preset.base_color.b).c_str(), format_number(preset.metallic).c_str(),
            format_number(preset.roughness).c_str());
    }

    // C: the next cube map that loads; one that does not is reported and passed over.
    void cycle_cube_map() {
        for (std::size_t tries = 1; tries < cube_maps_.size() + 1; ++tries) {
            const std::size_t index = (cube_map_index_ + tries) % cube_maps_.size();
            if (index == cube_map_index_) return;
            const CubeMapChoice& choice = cube_maps_[index];
            Result<SceneTextures> textures = load_textures(choice.folder);
            if (!textures) {
                complain("cube map " + choice.label + ": " + textures.error());
                continue;
            }
            if (Status room = use_room_of(*textures); !room) {
                complain("cube map " + choice.label + ": " + room.error() + "; passed over");
                continue;
            }
            renderer_->set_cube_map(environment_of(*textures, viewer_.frame()));
            cube_map_index_ = index;
            say("envmap: cube map %s (%s)%s", choice.label.c_str(), choice.folder.c_str(),
                viewer_.frame().room.on ? ", a box room" : "");
            return;
        }
    }

    // R: shaders and textures from disk again. What fails to load or build is reported and the
    // pictures in use stay.
    void reload() {
        Result<ShaderSources> shaders = load_shaders();
        if (!shaders) {
            complain("R: shaders not reloaded: " + shaders.error());
        } else if (Status built = renderer_->reload_shaders(*shaders); !built) {
            complain("R: the shaders did not build; the last good program stays in use:\n" + built.error());
        } else {
            say("envmap: reloaded shaders %s, %s and %s", shaders->vertex.path.c_str(),
                shaders->fragment.path.c_str(), shaders->prefilter.path.c_str());
            draw_error_.clear();
        }

        const std::string& folder = cube_maps_[cube_map_index_].folder;
        Result<SceneTextures> textures = load_textures(folder);
        if (!textures) {
            complain("R: textures not reloaded: " + textures.error());
            return;
        }
        renderer_->set_cube_map(environment_of(*textures, viewer_.frame()));
        renderer_->set_normal_map(textures->normal_map);
        say("envmap: reloaded textures (cube map %s, normal map %s)", folder.c_str(),
            textures->normal_map_path.c_str());
    }

    // The room of a cube map: its folder's own (textures/room/room.txt), or none, each of --room and
    // --probe unless given; refused (the frame as it was) where it does not hold the view.
    Status use_room_of(const SceneTextures& textures) {
        Frame frame = viewer_.frame();
        if (Status room = use_folder_room(frame, textures.room.value_or(FolderRoom{}), options_.scene); !room) return room;
        viewer_.set_frame(frame);
        return Ok{};
    }

    // The scene's textures with the cube map from `folder`, checked against this device's limits.
    Result<SceneTextures> load_textures(const std::string& folder) const {
        SceneOptions scene = options_.scene;
        scene.cubemap = folder;
        Result<SceneTextures> textures = load_scene_textures(scene);
        if (!textures) return textures;
        if (Status fits = check_device_limits(*textures); !fits) return Error{fits.error()};
        return textures;
    }

    const DesktopOptions& options_;
    Viewer viewer_;
    Window window_;                   // before the renderer: its GL objects go while the context is there
    std::optional<Renderer> renderer_;
    std::vector<CubeMapChoice> cube_maps_;
    std::size_t cube_map_index_ = 0;
    std::size_t preset_ = std::size(kMaterialPresets) - 1;  // P's last: the first P gives the first
    bool screenshot_wanted_ = false;
    std::string draw_error_;  // what prepare() said last, reported once
    double frame_ms_ = 0.0;
};

}  // namespace

int run(const DesktopOptions& options) {
    App app(options);
    return app.run();
}

}  // namespace envmap::desktop

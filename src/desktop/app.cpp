#include "app.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gl/renderer.hpp"
#include "gl_version.hpp"
#include "native/assets.hpp"

#define GLFW_INCLUDE_NONE  // GL comes from gl/gl.hpp's loader, not from a system header
#include <GLFW/glfw3.h>

namespace envmap::desktop {
namespace {

// Lines for the user: stdout for what happened, stderr for what went wrong. Flushed at once, so
// that a script reading the output sees each line when it happens.
void say(const char* format, ...) {
    std::va_list args;
    va_start(args, format);
    std::vfprintf(stdout, format, args);
    va_end(args);
    std::fputc('\n', stdout);
    std::fflush(stdout);
}
void complain(const std::string& message) { std::fprintf(stderr, "envmap: %s\n", message.c_str()); }

// GLFW reports errors through a callback: the last one is kept for the message that explains a
// failed start; once running, each is printed.
std::string g_last_glfw_error;
bool g_print_glfw_errors = false;
void on_glfw_error(int code, const char* description) {
    char number[32];
    std::snprintf(number, sizeof number, " (GLFW error 0x%X)", unsigned(code));
    g_last_glfw_error = std::string(description ? description : "no description") + number;
    if (g_print_glfw_errors) complain("GLFW: " + g_last_glfw_error);
}

void* get_proc_address(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

// A cube map that C can switch to.
struct CubeMapChoice {
    std::string label;
    std::string folder;
};

class Shell {
public:
    explicit Shell(const DesktopOptions& options) : options_(options), frame_(options.scene.frame) {
        cube_maps_.push_back({"sky (default)", default_cubemap_dir()});
        cube_maps_.push_back({"debug", debug_cubemap_dir()});
        if (!options.scene.cubemap.empty()) {
            cube_maps_.push_back({"--cubemap", options.scene.cubemap});
            cube_map_index_ = 2;
        }
        animate_ = options.animate_at_start();
    }
    ~Shell() {
        renderer_.reset();  // its GL objects go while the context is still there
        if (window_) glfwDestroyWindow(window_);
        glfwTerminate();
    }
    Shell(const Shell&) = delete;
    Shell& operator=(const Shell&) = delete;

    int run() {
        // Every input is checked before a window opens, as envmap-render does before its context.
        Result<SceneTextures> textures = load_scene_textures(options_.scene);
        if (!textures) return complain(textures.error()), kExitBadInput;
        Result<ShaderSources> shaders = load_shaders();
        if (!shaders) return complain(shaders.error()), kExitBadInput;

        if (int status = open_window(); status != kExitOk) return status;
        if (Status fits = check_device_limits(*textures); !fits) return complain(fits.error()), kExitBadInput;

        Result<Renderer> renderer = Renderer::create(*shaders);
        if (!renderer) return complain(renderer.error()), kExitRenderFailed;
        renderer_.emplace(std::move(renderer).value());
        renderer_->set_cube_map(textures->cube_map);
        renderer_->set_normal_map(textures->normal_map);
        return loop();
    }

private:
    int open_window() {
        glfwSetErrorCallback(on_glfw_error);
        if (!glfwInit()) {
            complain("cannot open a window: GLFW did not start: " + g_last_glfw_error);
            return kExitNoContext;
        }
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, kRequiredGlVersion.major);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, kRequiredGlVersion.minor);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
        glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // HiDPI on Windows and X11; macOS: retina framebuffer
        glfwWindowHint(GLFW_DEPTH_BITS, 24);
        window_ = glfwCreateWindow(frame_.width, frame_.height, title().c_str(), nullptr, nullptr);
        if (!window_) {
            const std::string reported = g_last_glfw_error;
            complain("no OpenGL 3.3 context: asked GLFW for a " + std::to_string(frame_.width) + "x" +
                     std::to_string(frame_.height) +
                     " window with an OpenGL 3.3 core profile, forward-compatible context; GLFW reported: " +
                     reported + "; " + offered_context());
            return kExitNoContext;
        }
        glfwMakeContextCurrent(window_);

        // The version the driver actually gave, before anything else is asked of it.
        auto get_string = reinterpret_cast<PFNGLGETSTRINGPROC>(glfwGetProcAddress("glGetString"));
        const GLubyte* version_text = get_string ? get_string(GL_VERSION) : nullptr;
        const std::string version_string = version_text ? reinterpret_cast<const char*>(version_text) : "";
        Result<GlVersion> version = parse_gl_version(version_string);
        if (!version) {
            complain("asked for an OpenGL 3.3 core context and got one whose version cannot be read: " +
                     (version_string.empty() ? std::string("glGetString(GL_VERSION) gave nothing") : version.error()));
            return kExitNoContext;
        }
        if (!at_least(*version, kRequiredGlVersion)) {
            complain("asked for OpenGL 3.3 core and got OpenGL " + version_string + ": the shaders need 3.3 or later");
            return kExitNoContext;
        }
        if (Status loaded = load_gl(get_proc_address); !loaded) {
            complain("OpenGL " + version_string + ": " + loaded.error());
            return kExitNoContext;
        }
        g_print_glfw_errors = true;
        glfwSwapInterval(1);  // vsync

        glfwSetWindowUserPointer(window_, this);
        glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
            if (action == GLFW_PRESS) self(w).on_key(key);
        });
        glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
            self(w).on_mouse_button(button, action);
        });
        glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) { self(w).on_cursor(x, y); });
        glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double y) { self(w).on_scroll(y); });
        glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int, int) { self(w).dirty_ = true; });
        glfwSetWindowRefreshCallback(window_, [](GLFWwindow* w) { self(w).dirty_ = true; });

        int window_width = 0, window_height = 0, fb_width = 0, fb_height = 0;
        glfwGetWindowSize(window_, &window_width, &window_height);
        glfwGetFramebufferSize(window_, &fb_width, &fb_height);
        say("envmap: OpenGL %s; window %dx%d, framebuffer %dx%d; keys 1-4 Space C R S F Esc (see --help)",
            gl_description().c_str(), window_width, window_height, fb_width, fb_height);
        return kExitOk;
    }

    // What the display gives when nothing is asked for: names what is there when 3.3 core is not.
    static std::string offered_context() {
        glfwDefaultWindowHints();
        glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
        GLFWwindow* probe = glfwCreateWindow(64, 64, "envmap probe", nullptr, nullptr);
        if (!probe) return "no OpenGL context at all could be made either (" + g_last_glfw_error + ")";
        glfwMakeContextCurrent(probe);
        auto get_string = reinterpret_cast<PFNGLGETSTRINGPROC>(glfwGetProcAddress("glGetString"));
        const GLubyte* version = get_string ? get_string(GL_VERSION) : nullptr;
        const GLubyte* renderer = get_string ? get_string(GL_RENDERER) : nullptr;
        std::string offered = "the most this display gives without those requests is OpenGL " +
                              std::string(version ? reinterpret_cast<const char*>(version) : "(unknown version)") +
                              (renderer ? ", " + std::string(reinterpret_cast<const char*>(renderer)) : "");
        glfwMakeContextCurrent(nullptr);
        glfwDestroyWindow(probe);
        return offered;
    }

    static Shell& self(GLFWwindow* window) { return *static_cast<Shell*>(glfwGetWindowUserPointer(window)); }

    int loop() {
        const bool scripted = options_.frames > 0;
        double last_time = glfwGetTime();
        double title_time = last_time, frame_seconds_sum = 0.0;
        int frames_since_title = 0, drawn = 0;
        while (!glfwWindowShouldClose(window_)) {
            // Scripted runs and animation draw every frame; otherwise the window sleeps until an
            // event changes something.
            if (scripted || animate_ || dirty_ || screenshot_wanted_)
                glfwPollEvents();
            else
                glfwWaitEventsTimeout(0.5);
            if (glfwWindowShouldClose(window_)) break;

            const double now = glfwGetTime();
            const double elapsed = std::min(now - last_time, 0.1);  // no jump after a pause
            last_time = now;
            if (animate_) frame_.camera = animate_orbit(frame_.camera, float(elapsed)), dirty_ = true;
            if (!(scripted || dirty_ || screenshot_wanted_)) continue;

            const double start = glfwGetTime();
            if (!draw()) {  // minimized: nothing to draw into until it comes back
                glfwWaitEventsTimeout(0.1);
                continue;
            }
            dirty_ = false;
            ++drawn;
            // Read before the swap: the back buffer is the frame just drawn, at framebuffer size.
            if (screenshot_wanted_) {
                screenshot_wanted_ = false;
                save_screenshot(next_screenshot_path(), false);
            }
            const bool last = scripted && drawn >= options_.frames;
            if (last && !options_.screenshot.empty())
                return save_screenshot(options_.screenshot, true) ? kExitOk : kExitBadInput;
            glfwSwapBuffers(window_);
            if (last) return kExitOk;

            frame_seconds_sum += glfwGetTime() - start;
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
        glfwGetFramebufferSize(window_, &width, &height);
        if (width <= 0 || height <= 0) return false;
        frame_.width = width, frame_.height = height;
        renderer_->draw(frame_);
        return true;
    }

    bool save_screenshot(const std::string& path, bool final_frame) {
        const Image image = read_pixels(frame_.width, frame_.height);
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
            std::snprintf(name, sizeof name, "envmap-%s-%03d.png", part_code(frame_.part), number);
            std::error_code error;
            if (!std::filesystem::exists(name, error) || number >= 9999) return name;
        }
    }

    std::string title() const {
        std::string text = std::string(part_code(frame_.part)) + " " + part_title(frame_.part) + " \u2014 envmap";
        if (frame_ms_ > 0.0) {
            char ms[32];
            std::snprintf(ms, sizeof ms, " \u2014 %.1f ms", frame_ms_);
            text += ms;
        }
        return text;
    }
    void update_title() { glfwSetWindowTitle(window_, title().c_str()); }

    void on_key(int key) {
        switch (key) {
            case GLFW_KEY_1: case GLFW_KEY_2: case GLFW_KEY_3: case GLFW_KEY_4:
                frame_.part = Part(key - GLFW_KEY_1 + 1);
                update_title();  // at once: the title names the part
                say("envmap: %s %s", part_code(frame_.part), part_title(frame_.part));
                break;
            case GLFW_KEY_SPACE:
                animate_ = !animate_;
                say("envmap: orbit animation %s", animate_ ? "on" : "off");
                break;
            case GLFW_KEY_C: cycle_cube_map(); break;
            case GLFW_KEY_R: reload(); break;
            case GLFW_KEY_S: screenshot_wanted_ = true; break;
            case GLFW_KEY_F: case GLFW_KEY_F11: toggle_fullscreen(); break;
            case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window_, GLFW_TRUE); break;
            default: return;
        }
        dirty_ = true;
    }

    void on_mouse_button(int button, int action) {
        if (button != GLFW_MOUSE_BUTTON_LEFT) return;
        dragging_ = action == GLFW_PRESS;
        // The drag starts where the last pointer event left the cursor, not where it is now: events
        // queue up, and by the time this press is handled the pointer may have moved on.
        if (dragging_ && !cursor_known_) glfwGetCursorPos(window_, &cursor_x_, &cursor_y_), cursor_known_ = true;
    }

    void on_cursor(double x, double y) {
        if (dragging_ && cursor_known_) {
            int width = 0, height = 0;
            glfwGetWindowSize(window_, &width, &height);  // cursor positions are in screen coordinates too
            frame_.camera = orbit_by_drag(frame_.camera, float(x - cursor_x_), float(y - cursor_y_), float(height));
            dirty_ = true;
        }
        cursor_x_ = x, cursor_y_ = y, cursor_known_ = true;
    }

    void on_scroll(double steps) {
        frame_.camera = zoom_by_steps(frame_.camera, float(steps));
        dirty_ = true;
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
            renderer_->set_cube_map(textures->cube_map);
            cube_map_index_ = index;
            say("envmap: cube map %s (%s)", choice.label.c_str(), choice.folder.c_str());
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
            say("envmap: reloaded shaders %s and %s", shaders->vertex.path.c_str(), shaders->fragment.path.c_str());
        }

        const std::string& folder = cube_maps_[cube_map_index_].folder;
        Result<SceneTextures> textures = load_textures(folder);
        if (!textures) {
            complain("R: textures not reloaded: " + textures.error());
            return;
        }
        renderer_->set_cube_map(textures->cube_map);
        renderer_->set_normal_map(textures->normal_map);
        say("envmap: reloaded textures (cube map %s, normal map %s)", folder.c_str(),
            textures->normal_map_path.c_str());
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

    void toggle_fullscreen() {
        if (glfwGetWindowMonitor(window_)) {
            glfwSetWindowMonitor(window_, nullptr, windowed_x_, windowed_y_, windowed_width_, windowed_height_, 0);
            say("envmap: windowed %dx%d", windowed_width_, windowed_height_);
        } else {
            GLFWmonitor* monitor = glfwGetPrimaryMonitor();
            const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
            if (!mode) return complain("fullscreen: no monitor to go fullscreen on");
            glfwGetWindowPos(window_, &windowed_x_, &windowed_y_);
            glfwGetWindowSize(window_, &windowed_width_, &windowed_height_);
            glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
            say("envmap: fullscreen %dx%d", mode->width, mode->height);
        }
        glfwSwapInterval(1);
    }

    const DesktopOptions& options_;
    Frame frame_;
    GLFWwindow* window_ = nullptr;
    std::optional<Renderer> renderer_;
    std::vector<CubeMapChoice> cube_maps_;
    std::size_t cube_map_index_ = 0;

    bool animate_ = false;
    bool dirty_ = true;
    bool screenshot_wanted_ = false;
    bool dragging_ = false;
    bool cursor_known_ = false;  // cursor_x_/y_ hold the position of the last pointer event
    double cursor_x_ = 0, cursor_y_ = 0;
    double frame_ms_ = 0.0;
    int windowed_x_ = 0, windowed_y_ = 0, windowed_width_ = 0, windowed_height_ = 0;
};

}  // namespace

int run(const DesktopOptions& options) {
    Shell shell(options);
    return shell.run();
}

}  // namespace envmap::desktop

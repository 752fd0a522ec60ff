#include "window.hpp"

#include "gl/gl.hpp"
#include "gl_version.hpp"

#define GLFW_INCLUDE_NONE  // GL comes from gl/gl.hpp's loader, not from a system header
#include <GLFW/glfw3.h>

namespace envmap::desktop {
namespace {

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

// What the display gives when nothing is asked for: names what is there when 3.3 core is not.
std::string offered_context() {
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

}  // namespace

Window::~Window() {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

bool Window::open(int width, int height, const std::string& title) {
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) {
        complain("cannot open a window: GLFW did not start: " + g_last_glfw_error);
        return false;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, kRequiredGlVersion.major);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, kRequiredGlVersion.minor);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // HiDPI on Windows and X11; macOS: retina framebuffer
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        const std::string reported = g_last_glfw_error;
        complain("no OpenGL 3.3 context: asked GLFW for a " + std::to_string(width) + "x" + std::to_string(height) +
                 " window with an OpenGL 3.3 core profile, forward-compatible context; GLFW reported: " +
                 reported + "; " + offered_context());
        return false;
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
        return false;
    }
    if (!at_least(*version, kRequiredGlVersion)) {
        complain("asked for OpenGL 3.3 core and got OpenGL " + version_string + ": the shaders need 3.3 or later");
        return false;
    }
    if (Status loaded = load_gl(get_proc_address); !loaded) {
        complain("OpenGL " + version_string + ": " + loaded.error());
        return false;
    }
    g_print_glfw_errors = true;
    glfwSwapInterval(1);  // vsync

    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
        if (action == GLFW_PRESS) self(w).listener_.key_pressed(key, (mods & GLFW_MOD_SHIFT) != 0);
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
        self(w).on_mouse_button(button, action);
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) { self(w).on_cursor(x, y); });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double y) { self(w).listener_.scrolled(float(y)); });
    glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int, int) { self(w).listener_.exposed(); });
    glfwSetWindowRefreshCallback(window_, [](GLFWwindow* w) { self(w).listener_.exposed(); });
    glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
        self(w).listener_.dropped(std::vector<std::string>(paths, paths + count));
    });

    int window_width = 0, window_height = 0, fb_width = 0, fb_height = 0;
    glfwGetWindowSize(window_, &window_width, &window_height);
    glfwGetFramebufferSize(window_, &fb_width, &fb_height);
    say("envmap: OpenGL %s; window %dx%d, framebuffer %dx%d; keys 1-6 Space C R S F Esc, I D G E M [ ] T V, K P L H W B (see --help)",
        gl_description().c_str(), window_width, window_height, fb_width, fb_height);
    return true;
}

Window& Window::self(GLFWwindow* window) { return *static_cast<Window*>(glfwGetWindowUserPointer(window)); }

void Window::on_mouse_button(int button, int action) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    dragging_ = action == GLFW_PRESS;
    // The drag starts where the last pointer event left the cursor, not where it is now: events
    // queue up, and by the time this press is handled the pointer may have moved on.
    if (dragging_ && !cursor_known_) glfwGetCursorPos(window_, &cursor_x_, &cursor_y_), cursor_known_ = true;
}

void Window::on_cursor(double x, double y) {
    if (dragging_ && cursor_known_) {
        int width = 0, height = 0;
        glfwGetWindowSize(window_, &width, &height);  // cursor positions are in screen coordinates too
        listener_.dragged(float(x - cursor_x_), float(y - cursor_y_), float(height));
    }
    cursor_x_ = x, cursor_y_ = y, cursor_known_ = true;
}

bool Window::should_close() const { return glfwWindowShouldClose(window_); }
void Window::close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::poll() { glfwPollEvents(); }
void Window::wait(double seconds) { glfwWaitEventsTimeout(seconds); }
double Window::time() const { return glfwGetTime(); }
void Window::framebuffer_size(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }
void Window::swap() { glfwSwapBuffers(window_); }
void Window::set_title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

void Window::toggle_fullscreen() {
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

}  // namespace envmap::desktop

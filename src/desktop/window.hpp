// The desktop window: GLFW, a window with an OpenGL 3.3 core context (checked, and explained when
// the display cannot give one), its events turned into calls on a Listener, and fullscreen.
// Nothing here knows the scene: the app (app.cpp) turns the events into the viewer's.
#pragma once

#include <cstdarg>
#include <cstdio>
#include <string>
#include <vector>

struct GLFWwindow;

namespace envmap::desktop {

// Lines for the user: stdout for what happened, stderr for what went wrong. Flushed at once, so
// that a script reading the output sees each line when it happens.
inline void say(const char* format, ...) {
    std::va_list args;
    va_start(args, format);
    std::vfprintf(stdout, format, args);
    va_end(args);
    std::fputc('\n', stdout);
    std::fflush(stdout);
}
inline void complain(const std::string& message) { std::fprintf(stderr, "envmap: %s\n", message.c_str()); }

class Window {
public:
    // What the window's events become. Positions and sizes are in screen coordinates.
    class Listener {
    public:
        virtual void key_pressed(int glfw_key, bool shift) = 0;  // shift: with a Shift key held
        // The pointer moved by (dx, dy) with the left button down, over a view view_height tall.
        virtual void dragged(float dx, float dy, float view_height) = 0;
        virtual void scrolled(float steps) = 0;  // wheel notches, > 0 away from the user
        virtual void exposed() = 0;              // resized or uncovered: draw again
        virtual void dropped(const std::vector<std::string>& paths) = 0;  // files or folders dropped on it

    protected:
        ~Listener() = default;
    };

    explicit Window(Listener& listener) : listener_(listener) {}
    ~Window();  // closes the window and GLFW
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    // Starts GLFW and opens a width x height window with an OpenGL 3.3 core context, made current
    // and loaded, with vsync, and prints the line that says what it got. On failure it prints why
    // (what was asked for, what the display gives) and returns false.
    bool open(int width, int height, const std::string& title);

    bool should_close() const;
    void close();
    void poll();                   // handles the events that are there
    void wait(double seconds);     // sleeps until an event comes, at most `seconds`
    double time() const;           // seconds, only going forward
    void framebuffer_size(int& width, int& height) const;  // pixels (HiDPI), 0x0 while minimized
    void swap();
    void set_title(const std::string& title);
    void toggle_fullscreen();      // the primary monitor's mode, and back to the window as it was

private:
    static Window& self(GLFWwindow* window);
    void on_mouse_button(int button, int action);
    void on_cursor(double x, double y);

    Listener& listener_;
    GLFWwindow* window_ = nullptr;
    bool dragging_ = false;
    bool cursor_known_ = false;  // cursor_x_/y_ hold the position of the last pointer event
    double cursor_x_ = 0, cursor_y_ = 0;
    int windowed_x_ = 0, windowed_y_ = 0, windowed_width_ = 0, windowed_height_ = 0;
};

}  // namespace envmap::desktop

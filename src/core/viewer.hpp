// The live view that the desktop window and the course page both show: one Frame that input
// events change (part, drag, wheel, pinch, keys, size, subdivisions, the glass and the surface) and that time moves (the orbit
// animation), and whether it needs drawing again. The shells keep only their event plumbing: they
// turn their own events (GLFW callbacks, DOM events) into these calls, draw frame() when
// needs_redraw() says so, and then call drawn().
#pragma once

#include <optional>
#include <string_view>

#include "frame.hpp"
#include "options.hpp"
#include "result.hpp"

namespace envmap {

// A longer step of the clock is cut to this: after a pause (a busy machine, a hidden tab, a window
// being dragged) the orbit goes on from where it was instead of jumping.
constexpr double kMaxTimeStep = 0.1;  // seconds

// An arrow key turns the eye as a drag across this fraction of the view's height does (pi/24).
constexpr float kKeyOrbitFraction = 1.0f / 24.0f;

// One key press's change of the glass and the surface: frame.hpp's kIorStep and the others.

// The keys that move the camera, the same in every shell; each shell maps its own key codes to
// these (arrow keys, + and -). web/main.js sends them as these numbers.
enum class ViewerKey : int {
    OrbitLeft = 0,   // as a drag to the left
    OrbitRight = 1,
    OrbitUp = 2,     // as a drag up the screen
    OrbitDown = 3,
    ZoomIn = 4,      // one wheel notch towards the screen
    ZoomOut = 5,
};

class Viewer {
public:
    Viewer() = default;
    Viewer(const Frame& frame, bool animate) : frame_(frame), animate_(animate) {}

    const Frame& frame() const { return frame_; }
    bool animating() const { return animate_; }

    // A whole new frame (the shell's settings, read before the first draw).
    void set_frame(const Frame& frame);
    // One scene option (options.def) by name and value, as a slider or a menu sets it: the same
    // path as the command line's and the address's, with the rules of an interactive change
    // (keep_valid: the pair's other value moves). A path option, an unknown name or a bad value is
    // refused, naming the option in `syntax`, and the frame stays as it was.
    Status change(std::string_view name, std::string_view value, OptionSyntax syntax);

    // Input events; each that changes the view marks a redraw.
    bool set_part(int number);        // 1..kPartCount (5 the glass); false (nothing changes) for any other number;
                                      // a view the part has not (uv outside part 4) goes back to shaded
    bool set_subdivisions(int level);  // kMinSubdivisions..kMaxSubdivisions; false for any other level
    void set_animate(bool on);
    bool toggle_animate();             // returns whether the animation is now on
    // A drag of (dx, dy) over a view view_height tall, in the units of the pointer (core's orbit_by_drag).
    void drag(float dx, float dy, float view_height);
    void wheel(float steps);           // notches, > 0 towards the screen (core's zoom_by_steps)
    void pinch(float factor);          // the distance times factor, < 1 closer (core's zoom)
    bool key(ViewerKey key);           // false for a number that is no ViewerKey
    void resize(int width, int height);  // the drawing buffer in pixels; ignored unless both are > 0

    // The glass and the surface (Frame's ior, dispersion, fresnel, roughness, mipmaps): sliders and
    // switches. A value outside its range (kMinIor..kMaxIor, 0..kMaxDispersion, 0..kMaxRoughness)
    // returns false and changes nothing. The value set wins when the pair would break
    // ior - dispersion >= 1 (keep_valid, options.hpp: the same rule as change()'s): set_ior lowers
    // the dispersion to ior - 1, set_dispersion raises the ior to 1 + dispersion.
    bool set_ior(float ior);
    bool set_dispersion(float dispersion);
    bool set_roughness(float roughness);
    void set_fresnel(bool on);
    void set_mipmaps(bool on);
    bool toggle_fresnel();  // returns whether it is now on
    bool toggle_mipmaps();
    // Keys: `steps` steps up (> 0) or down of the option's step (options.def: kIorStep,
    // kDispersionStep, kRoughnessStep), onto that step's grid and kept inside the option's range
    // (and ior - dispersion >= 1, as above).
    void step_ior(int steps);
    void step_dispersion(int steps);
    void step_roughness(int steps);
    void step_metallic(int steps);  // part 6's (kMetallicStep)
    void invalidate() { redraw_ = true; }  // what is drawn changed outside the frame (textures, shaders, window)

    // Time: `seconds` since the last step, cut to [0, kMaxTimeStep]; turns the orbit while animating.
    void advance(double seconds);
    // The same from a clock's reading (seconds, only going forward): the step is the time since the
    // last reading, 0 for the first one and for the first after reset_clock() (time stood still).
    void advance_to(double now_seconds);
    void reset_clock() { last_time_.reset(); }

    bool needs_redraw() const { return redraw_; }
    void drawn() { redraw_ = false; }

private:
    // The camera moved (a drag, the wheel, a pinch, the animation) to `moved`, kept in the room when
    // there is one (see move()).
    void move(Camera moved);
    bool set_number(const char* name, float value);
    void step_number(const char* name, float value, int steps);

    Frame frame_;
    bool animate_ = false;
    bool redraw_ = true;  // nothing is drawn yet
    std::optional<double> last_time_;
};

}  // namespace envmap

#include "viewer.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "options.hpp"
#include "parse.hpp"

namespace envmap {

Status Viewer::change(std::string_view name, std::string_view value, OptionSyntax syntax) {
    if (const OptionSpec* option = find_option(name); option && option->kind == OptionKind::Path)
        return Error{option_name(option->name, syntax) + ": not a setting of the view"};
    SceneOptions scene;
    scene.frame = frame_;
    if (Status changed = change_option(scene, name, value, Change::Interactive, syntax); !changed) return changed;
    frame_ = scene.frame;
    redraw_ = true;
    return Ok{};
}

void Viewer::set_frame(const Frame& frame) {
    frame_ = frame;
    redraw_ = true;
}

// The typed setters (the desktop's keys, the page's part buttons) take the same path as change().
bool Viewer::set_part(int number) { return bool(change("part", std::to_string(number), OptionSyntax::CommandLine)); }

bool Viewer::set_subdivisions(int level) {
    return bool(change("subdivisions", std::to_string(level), OptionSyntax::CommandLine));
}

void Viewer::set_animate(bool on) { animate_ = on; }

bool Viewer::toggle_animate() { return animate_ = !animate_; }

namespace {

// In a room (--room) the eye stays inside it, as the options require: a move that would take it
// out stops 5 cm from the wall, on its line to the target. False where even that is not possible (a
// target outside the room, an eye that would come closer than kMinZoomDistance): the camera stays
// put.
bool keep_in_room(const Room& room, Camera& moved) {
    constexpr float kMargin = 0.05f;
    if (!inside(room, moved.target, kMargin)) return false;
    const glm::vec3 offset = moved.eye - moved.target;
    float scale = 1.0f;
    for (int k = 0; k < 3; ++k) {
        if (offset[k] != 0.0f)
            scale = std::min(scale, ((offset[k] > 0.0f ? room.max[k] - kMargin : room.min[k] + kMargin) - moved.target[k]) / offset[k]);
    }
    if (scale * glm::length(offset) < kMinZoomDistance) return false;
    moved.eye = moved.target + scale * offset;
    return true;
}

// With a moon (--moon) the eye stays out of it, with the near plane's room to spare: a move that
// would take it in does not happen.
bool clear_of_moon(const Moon& moon, const Camera& moved) {
    return glm::length(moved.eye - moon.centre) > moon.radius + moved.near_plane;
}
// Both: whether `moved` may be the camera (kept in the room). Out of line: only a frame with a
// room or a moon runs it.
[[gnu::noinline]] bool keep_near(const Frame& frame, Camera& moved) {
    if (frame.room.on && !keep_in_room(frame.room, moved)) return false;
    return !frame.moon.on || clear_of_moon(frame.moon, moved);
}

// While the animation runs the moon orbits the y axis, in the sense of the eye's orbit and faster
// (so that it catches the eye up from behind, and the eye moves on out of its way): a step that
// would take the eye into it waits.
[[gnu::noinline]] bool orbit_moon(Frame& frame, float seconds) {
    const float a = -kMoonOrbitSpeed * seconds, c = std::cos(a), s = std::sin(a);
    Moon moved = frame.moon;
    moved.centre.x = c * frame.moon.centre.x + s * frame.moon.centre.z;
    moved.centre.z = c * frame.moon.centre.z - s * frame.moon.centre.x;
    if (!clear_of_moon(moved, frame.camera)) return false;
    frame.moon = moved;
    return true;
}

}  // namespace

void Viewer::move(Camera moved) {
    if ((frame_.room.on || frame_.moon.on) && !keep_near(frame_, moved)) return;
    frame_.camera = moved;
    redraw_ = true;
}

void Viewer::drag(float dx, float dy, float view_height) { move(orbit_by_drag(frame_.camera, dx, dy, view_height)); }

void Viewer::wheel(float steps) { move(zoom_by_steps(frame_.camera, steps)); }

void Viewer::pinch(float factor) { move(zoom(frame_.camera, factor)); }

bool Viewer::key(ViewerKey key) {
    switch (key) {
        case ViewerKey::OrbitLeft: drag(-kKeyOrbitFraction, 0.0f, 1.0f); return true;
        case ViewerKey::OrbitRight: drag(kKeyOrbitFraction, 0.0f, 1.0f); return true;
        case ViewerKey::OrbitUp: drag(0.0f, -kKeyOrbitFraction, 1.0f); return true;
        case ViewerKey::OrbitDown: drag(0.0f, kKeyOrbitFraction, 1.0f); return true;
        case ViewerKey::ZoomIn: wheel(1.0f); return true;
        case ViewerKey::ZoomOut: wheel(-1.0f); return true;
    }
    return false;
}

void Viewer::resize(int width, int height) {
    if (width <= 0 || height <= 0 || (width == frame_.width && height == frame_.height)) return;
    frame_.width = width, frame_.height = height;
    redraw_ = true;
}

// As text, the same value a slider or the address would give (format_number: to a thousandth).
bool Viewer::set_number(const char* name, float value) {
    return bool(change(name, format_number(value), OptionSyntax::CommandLine));  // NaN is no number: refused
}

bool Viewer::set_ior(float ior) { return set_number("ior", ior); }
bool Viewer::set_dispersion(float dispersion) { return set_number("dispersion", dispersion); }
bool Viewer::set_roughness(float roughness) { return set_number("roughness", roughness); }
void Viewer::set_fresnel(bool on) { static_cast<void>(change("fresnel", on ? "on" : "off", OptionSyntax::CommandLine)); }
void Viewer::set_mipmaps(bool on) { static_cast<void>(change("mipmaps", on ? "on" : "off", OptionSyntax::CommandLine)); }

bool Viewer::toggle_fresnel() {
    set_fresnel(!frame_.fresnel);
    return frame_.fresnel;
}

bool Viewer::toggle_mipmaps() {
    set_mipmaps(!frame_.mipmaps);
    return frame_.mipmaps;
}

namespace {

// `value` moved by `steps` steps onto the grid of `step` (1.52 up one 0.05 step is 1.55, not 1.57),
// kept within [min, max].
float stepped(float value, int steps, float step, float min, float max) {
    // The grid point at or below the value when going up, at or above it when going down (the
    // 1e-3 absorbs the float rounding of a value already on the grid: 1.9f / 0.05f is 37.999999).
    const double ratio = double(value) / double(step);
    const double from = steps > 0 ? std::floor(ratio + 1e-3) : std::ceil(ratio - 1e-3);
    return float(std::clamp((from + steps) * double(step), double(min), double(max)));
}

}  // namespace

// A number option's value `steps` of its step (options.def) away, within its range.
void Viewer::step_number(const char* name, float value, int steps) {
    const OptionSpec& option = *find_option(name);
    set_number(name, stepped(value, steps, option.step, option.min, option.max));
}

void Viewer::step_ior(int steps) { step_number("ior", frame_.ior, steps); }
void Viewer::step_dispersion(int steps) { step_number("dispersion", frame_.dispersion, steps); }
void Viewer::step_roughness(int steps) { step_number("roughness", frame_.roughness, steps); }
void Viewer::step_metallic(int steps) { step_number("metallic", frame_.metallic, steps); }

void Viewer::advance(double seconds) {
    const double step = seconds > 0.0 ? std::min(seconds, kMaxTimeStep) : 0.0;  // NaN too: no step
    if (!animate_) return;
    if (frame_.moon.on && orbit_moon(frame_, float(step))) redraw_ = true;
    move(animate_orbit(frame_.camera, float(step)));
}

void Viewer::advance_to(double now_seconds) {
    const double seconds = last_time_ ? now_seconds - *last_time_ : 0.0;
    last_time_ = now_seconds;
    advance(seconds);
}

}  // namespace envmap

#include "viewer.hpp"

#include <algorithm>

namespace envmap {

void Viewer::set_frame(const Frame& frame) {
    frame_ = frame;
    redraw_ = true;
}

bool Viewer::set_part(int number) {
    if (number < 1 || number > kPartCount) return false;
    frame_.part = Part(number);
    redraw_ = true;
    return true;
}

bool Viewer::set_subdivisions(int level) {
    if (level < kMinSubdivisions || level > kMaxSubdivisions) return false;
    frame_.subdivisions = level;
    redraw_ = true;
    return true;
}

void Viewer::set_animate(bool on) { animate_ = on; }

bool Viewer::toggle_animate() { return animate_ = !animate_; }

void Viewer::drag(float dx, float dy, float view_height) {
    frame_.camera = orbit_by_drag(frame_.camera, dx, dy, view_height);
    redraw_ = true;
}

void Viewer::wheel(float steps) {
    frame_.camera = zoom_by_steps(frame_.camera, steps);
    redraw_ = true;
}

void Viewer::pinch(float factor) {
    frame_.camera = zoom(frame_.camera, factor);
    redraw_ = true;
}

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

void Viewer::advance(double seconds) {
    const double step = seconds > 0.0 ? std::min(seconds, kMaxTimeStep) : 0.0;  // NaN too: no step
    if (!animate_) return;
    frame_.camera = animate_orbit(frame_.camera, float(step));
    redraw_ = true;
}

void Viewer::advance_to(double now_seconds) {
    const double seconds = last_time_ ? now_seconds - *last_time_ : 0.0;
    last_time_ = now_seconds;
    advance(seconds);
}

}  // namespace envmap

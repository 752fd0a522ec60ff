#include "frame.hpp"

namespace envmap {

const char* part_code(Part part) {
    switch (part) {
        case Part::Sphere: return "W07P1";
        case Part::Background: return "W07P2";
        case Part::Mirror: return "W07P3";
        case Part::BumpMirror: return "W07P4";
        case Part::Glass: return "Glass";
        case Part::Lit: return "Light";
    }
    return "W07P?";
}

const char* part_label(Part part) {
    return part == Part::Glass ? "Part 5" : part == Part::Lit ? "Part 6" : part_code(part);
}

const char* part_title(Part part) {
    switch (part) {
        case Part::Sphere: return "cube-mapped sphere";
        case Part::Background: return "environment background";
        case Part::Mirror: return "mirror sphere";
        case Part::BumpMirror: return "bump-mapped mirror";
        case Part::Glass: return "glass sphere";
        case Part::Lit: return "environment as light";
    }
    return "unknown part";
}

const char* tonemap_name(Tonemap tonemap) {
    switch (tonemap) {
        case Tonemap::Auto: return "auto";
        case Tonemap::Aces: return "aces";
        case Tonemap::Reinhard: return "reinhard";
        case Tonemap::Clamp: return "clamp";
    }
    return "?";
}

const char* view_name(View view) {
    switch (view) {
        case View::Shaded: return "shaded";
        case View::Direction: return "direction";
        case View::Face: return "face";
        case View::Uv: return "uv";
    }
    return "?";
}

const char* lighting_name(Lighting lighting) {
    switch (lighting) {
        case Lighting::Both: return "both";
        case Lighting::Diffuse: return "diffuse";
        case Lighting::Specular: return "specular";
        case Lighting::Dfg: return "dfg";
    }
    return "?";
}

const char* sh_window_name(ShWindow window) { return window == ShWindow::Hanning ? "hanning" : "none"; }

glm::vec3 face_view_colour(int face) {
    // Opposite faces in opposite hues: +X red, -X cyan, +Y green, -Y magenta, +Z blue, -Z yellow.
    static const glm::vec3 kColours[6] = {{1.0f, 0.2f, 0.2f}, {0.0f, 0.8f, 0.8f}, {0.2f, 0.8f, 0.2f},
                                          {0.8f, 0.2f, 0.8f}, {0.2f, 0.4f, 1.0f}, {1.0f, 0.8f, 0.0f}};
    return face >= 0 && face < 6 ? kColours[face] : glm::vec3(0.0f);
}

}  // namespace envmap

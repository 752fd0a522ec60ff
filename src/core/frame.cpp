#include "frame.hpp"

namespace envmap {

const char* part_code(Part part) {
    switch (part) {
        case Part::Sphere: return "W07P1";
        case Part::Background: return "W07P2";
        case Part::Mirror: return "W07P3";
        case Part::BumpMirror: return "W07P4";
        case Part::Glass: return "Glass";
    }
    return "W07P?";
}

const char* part_title(Part part) {
    switch (part) {
        case Part::Sphere: return "cube-mapped sphere";
        case Part::Background: return "environment background";
        case Part::Mirror: return "mirror sphere";
        case Part::BumpMirror: return "bump-mapped mirror";
        case Part::Glass: return "glass sphere";
    }
    return "unknown part";
}

}  // namespace envmap

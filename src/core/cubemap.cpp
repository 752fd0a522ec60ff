#include "cubemap.hpp"

namespace envmap {

const std::array<CubeMapLayout, 4> kCubeMapLayouts = {{
    {"posx/negx", {"posx", "negx", "posy", "negy", "posz", "negz"}, false},
    {"px/nx", {"px", "nx", "py", "ny", "pz", "nz"}, false},
    {"right/left", {"right", "left", "top", "bottom", "front", "back"}, false},
    // The course names its faces from inside the cube looking down -Z: +X is cm_left.
    {"course cm_*", {"cm_left", "cm_right", "cm_top", "cm_bottom", "cm_back", "cm_front"}, true},
}};

const std::array<const char*, 3> kImageExtensions = {".png", ".jpg", ".jpeg"};

const char* face_label(Face face) {
    static const char* const labels[kFaceCount] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    return labels[int(face)];
}

Status validate_faces(const std::array<Image, kFaceCount>& faces,
                      const std::array<std::string, kFaceCount>& names) {
    auto size_text = [](const Image& image) {
        return std::to_string(image.width) + "x" + std::to_string(image.height);
    };
    for (int i = 0; i < kFaceCount; ++i) {
        const Image& face = faces[i];
        if (face.width != face.height)
            return Error{names[i] + ": " + size_text(face) + ", but cube map faces must be square"};
        if (face.width != faces[0].width)
            return Error{names[i] + ": " + size_text(face) + ", but " + names[0] + " is " +
                         size_text(faces[0]) + "; all six faces must be the same size"};
    }
    return Ok{};
}

}  // namespace envmap

#include "face_files.hpp"

#include <vector>

#include <glm/gtc/packing.hpp>

#include "hdr.hpp"
#include "image.hpp"

namespace envmap {

const CubeMapLayout* layout_named(std::string_view name) {
    // kCubeMapLayouts's order: posx/negx, px/nx, right/left, the course's.
    if (name == "posx") return &kCubeMapLayouts[0];
    if (name == "px") return &kCubeMapLayouts[1];
    if (name == "right") return &kCubeMapLayouts[2];
    if (name == "course") return &kCubeMapLayouts[3];
    return nullptr;
}

Result<std::array<FaceFile, kFaceCount>> face_files(const CubeMap& cube_map, const CubeMapLayout& layout) {
    std::array<FaceFile, kFaceCount> files;
    for (int face = 0; face < kFaceCount; ++face) {
        Image image = cube_map.faces[face];
        if (layout.flip_rows) flip_rows(image);
        FaceFile& file = files[face];
        if (image.hdr()) {
            std::vector<float> rgb(std::size_t(image.width) * image.height * 3);
            for (std::size_t i = 0; i < rgb.size() / 3; ++i)
                for (int c = 0; c < 3; ++c) rgb[3 * i + c] = glm::unpackHalf1x16(image.half[4 * i + c]);
            file = {std::string(layout.stems[face]) + ".hdr", encode_hdr(image.width, image.height, rgb, true)};
        } else {
            Result<std::string> png = encode_png(image, 3);  // the faces are opaque
            if (!png) return Error{png.error()};
            file = {std::string(layout.stems[face]) + ".png", std::move(png).value()};
        }
    }
    return files;
}

}  // namespace envmap

// The course page's second, lazily loaded module (envmap-environment.wasm): environments the
// browser cannot hand to WebGL as they are. web/environment.js loads it only when one is chosen:
//   - one file as the whole environment (a panorama, a cross or a strip: core/environment.hpp),
//     decoded here with the native build's decoders and converted into six faces;
//   - a Radiance .hdr face of a six-file cube map (browsers do not decode .hdr).
// The same core code as natively: the same checks, in the same order (the header first, nothing
// large allocated for a bad file), and the same messages. It holds no GL: the faces go back to
// web/main.js as bytes (RGBA8 or half floats), which the page's module uploads.
#include <emscripten/emscripten.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/cubemap.hpp"
#include "core/environment.hpp"
#include "core/hdr.hpp"
#include "core/image.hpp"

using namespace envmap;

namespace {

std::vector<std::uint8_t> file;  // the bytes of the file, written by web/environment.js
CubeMap cube_map;                // what the last call made: six faces, or one decoded face in faces[0]
std::string message;

const char* reply(std::string text) {
    message = std::move(text);
    return message.c_str();
}

std::string_view bytes(int length) {
    return {reinterpret_cast<const char*>(file.data()), std::size_t(length) <= file.size() ? std::size_t(length) : 0};
}

TextureLimits device_limits(int max_cube_face, int max_texture, double max_bytes) {
    TextureLimits limits;
    limits.device_max_cube_face = max_cube_face;
    limits.device_max_texture = max_texture;
    if (max_bytes > 0) limits.max_bytes = std::uint64_t(max_bytes);
    return limits;
}

}  // namespace

extern "C" {

// Where web/environment.js writes a file of `length` bytes (null if there is no memory for it).
EMSCRIPTEN_KEEPALIVE std::uint8_t* environment_buffer(int length) {
    if (length <= 0) return nullptr;
    file.assign(std::size_t(length), 0);
    return file.data();
}

// The file in the buffer as the whole environment: its header read and checked (the kind by its
// aspect, the sides, the texture budget of `max_bytes` given the device's sizes) before it is
// decoded, then converted. "" when done: environment_face(i) then has face i (GL order, rows in
// GL's order), environment_face_size() its side and environment_hdr() whether it holds half floats.
EMSCRIPTEN_KEEPALIVE const char* environment_convert(int length, const char* name, int max_cube_face,
                                                     int max_texture, double max_bytes) {
    cube_map = {};
    const TextureLimits limits = device_limits(max_cube_face, max_texture, max_bytes);
    Result<ImageInfo> info = read_image_info(bytes(length), name);
    if (!info) return reply(info.error());
    const bool hdr = is_radiance(bytes(length));
    Result<EnvironmentKind> kind = check_environment(*info, hdr ? 8 : 4, name, limits);
    if (!kind) return reply(kind.error());
    Result<Image> image = decode_image(bytes(length), name);
    file = {};  // the decoded picture replaces the file's bytes
    if (!image) return reply(image.error());
    Result<CubeMap> faces = unwrap_environment(*image, *kind, name, limits);
    if (!faces) return reply(faces.error());
    cube_map = std::move(faces).value();
    return reply(std::string(environment_kind_name(*kind)));
}

// One face file in the buffer (a Radiance .hdr face of a folder), its header checked against the
// limits (as a face of six, half floats) before it is decoded as the native build does, and turned
// upside down if `flip` (the course's layout); the page's module checks it again with the other
// five. "" when decoded: environment_face(0) has it, and environment_width/height its size.
EMSCRIPTEN_KEEPALIVE const char* environment_decode(int length, const char* name, int flip, int max_cube_face,
                                                    int max_texture, double max_bytes) {
    cube_map = {};
    const TextureLimits limits = device_limits(max_cube_face, max_texture, max_bytes);
    Result<ImageInfo> info = read_image_info(bytes(length), name);
    if (!info) return reply(info.error());
    if (Status fits = check_cube_face_size(name, info->width, info->height, limits); !fits) return reply(fits.error());
    const int side = std::max(info->width, info->height);
    if (Status fits = check_texture_budget(name, "six faces of " + size_text(side, side) + " need",
                                           cube_map_bytes(side, 8), 0, limits);
        !fits)
        return reply(fits.error());
    Result<Image> image = decode_image(bytes(length), name);
    file = {};
    if (!image) return reply(image.error());
    cube_map.faces[0] = std::move(image).value();
    if (flip) flip_rows(cube_map.faces[0]);
    return reply({});
}

EMSCRIPTEN_KEEPALIVE const void* environment_face(int face) {
    if (face < 0 || face >= kFaceCount) return nullptr;
    const Image& image = cube_map.faces[face];
    return image.hdr() ? static_cast<const void*>(image.half.data()) : static_cast<const void*>(image.rgba.data());
}
EMSCRIPTEN_KEEPALIVE int environment_width() { return cube_map.faces[0].width; }
EMSCRIPTEN_KEEPALIVE int environment_height() { return cube_map.faces[0].height; }
EMSCRIPTEN_KEEPALIVE int environment_hdr() { return cube_map.faces[0].hdr(); }
// Lets the faces go once web/main.js has its copies.
EMSCRIPTEN_KEEPALIVE void environment_release() { cube_map = {}; }

}  // extern "C"

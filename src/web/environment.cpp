// The course page's second, lazily loaded module (envmap-environment.wasm): what the first frame
// does not need. web/environment.js loads it on first use:
//   - one file as the whole environment (a panorama, a cross or a strip: core/environment.hpp),
//     decoded here with the native build's decoders and converted into six faces;
//   - a Radiance .hdr face of a six-file cube map (browsers do not decode .hdr);
//   - dropped or chosen files matched to the six faces by the layouts' names;
//   - "Check my picture" and the editor's live check: two pictures compared as envmap-render
//     --compare does (core/compare.hpp).
// The same core code as natively: the same checks, in the same order (the header first, nothing
// large allocated for a bad file), and the same messages. It holds no GL: the faces go back to
// web/main.js as bytes (RGBA8 or half floats), which the page's module uploads.
#include <emscripten/emscripten.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/compare.hpp"
#include "core/cubemap.hpp"
#include "core/environment.hpp"
#include "core/face_files.hpp"
#include "core/hdr.hpp"
#include "core/image.hpp"
#include "core/json.hpp"
#include "core/limits.hpp"
#include "core/mistakes.hpp"
#include "core/options.hpp"
#include "core/parse.hpp"

using namespace envmap;

namespace {

std::vector<std::uint8_t> file;  // the bytes of the file, written by web/environment.js
CubeMap cube_map;                // what the last call made: six faces, or one decoded face in faces[0]
std::string message;
std::vector<std::uint8_t> pictures;  // the reference and the picture to compare, one after the other
Comparison comparison;
Image heat_map;
std::array<FaceFile, kFaceCount> exported;  // the last faces given as files

const char* reply(std::string text) {
    message = std::move(text);
    return message.c_str();
}
// The JSON replies' failure: {"error": "..."}.
const char* reply_error(const std::string& error) { return reply("{\"error\":" + json_string(error) + "}"); }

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
// decoded, then converted. JSON: {"kind": "equirectangular panorama"} when done (environment_face(i)
// then has face i, GL order, rows in GL's order; environment_width() its side and environment_hdr()
// whether it holds half floats), else {"error": "..."}.
EMSCRIPTEN_KEEPALIVE const char* environment_convert(int length, const char* name, int max_cube_face,
                                                     int max_texture, double max_bytes) {
    cube_map = {};
    const TextureLimits limits = device_limits(max_cube_face, max_texture, max_bytes);
    Result<ImageInfo> info = read_image_info(bytes(length), name);
    if (!info) return reply_error(info.error());
    const bool hdr = is_radiance(bytes(length));
    Result<EnvironmentKind> kind = check_environment(*info, hdr ? 8 : 4, name, limits);
    if (!kind) return reply_error(kind.error());
    Result<Image> image = decode_image(bytes(length), name);
    file = {};  // the decoded picture replaces the file's bytes
    if (!image) return reply_error(image.error());
    Result<CubeMap> faces = unwrap_environment(*image, *kind, name, limits);
    if (!faces) return reply_error(faces.error());
    cube_map = std::move(faces).value();
    return reply("{\"kind\":" + json_string(environment_kind_name(*kind)) + "}");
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

// Files the reader dropped or chose (their names, one a line) as a cube map: the six of them that
// make the faces, found by the same names as in a folder (match_cube_map_files). JSON:
// {"flip": true|false, "names": [six names, GL order]} (flip for the course's upside-down files),
// or {"error": "..."}.
EMSCRIPTEN_KEEPALIVE const char* environment_match_faces(const char* names, const char* what) {
    std::vector<std::string> list;
    for (const std::string_view name : split(names, '\n')) list.emplace_back(name);
    Result<CubeMapFiles> files = match_cube_map_files(what, list);
    if (!files) return reply_error(files.error());
    std::string text = std::string("{\"flip\":") + (files->layout->flip_rows ? "true" : "false") + ",\"names\":[";
    for (std::size_t i = 0; i < files->paths.size(); ++i)
        text += (i ? "," : "") + json_string(files->paths[i].substr(std::string(what).size() + 1));
    return reply(text + "]}");
}

// The picture check's likely mistake in words (core/mistakes.hpp): "likely mistake: ID: what
// (NN.N dB)" and on a second line where to look, or "likely mistake: none known" for "" or an
// unknown id. envmap.wasm names the id (envmap_likely_mistake) and this module the words.
EMSCRIPTEN_KEEPALIVE const char* environment_mistake_line(const char* id, double psnr) {
    const Mistake* mistake = find_mistake(id);
    const VariantScore score{mistake, psnr};
    static std::string line;
    line = likely_mistake_line(mistake ? &score : nullptr) + (mistake ? std::string("\n") + mistake_text(*mistake).hint : "");
    return line.c_str();
}

// Where web/environment.js writes two pictures of `width` x `height` to compare (RGBA, top row
// first): the reference, then the picture; null when no picture the page draws is that large.
EMSCRIPTEN_KEEPALIVE std::uint8_t* environment_pictures(int width, int height) {
    if (width <= 0 || height <= 0 || width > kMaxFramebufferSide || height > kMaxFramebufferSide) return nullptr;
    pictures.assign(std::size_t(width) * height * 8, 0);
    return pictures.data();
}

// The two pictures of the view `view` (the page's envmap_view_options: "--part=3 --size=... --eye=..."),
// at the pictures' size, compared as envmap-render --compare does (the band at the silhouette left
// out; `name` names the picture in messages). "" when compared: environment_comparison has the
// figures, and environment_heat_map the differences (RGBA, top row first).
EMSCRIPTEN_KEEPALIVE const char* environment_compare(const char* view, int width, int height, const char* name) {
    if (pictures.size() != std::size_t(width) * height * 8) return reply(std::string(name) + ": no pixels");
    // The view's options are a command line ("--part=3 --size=..."): read as envmap-render reads one.
    const std::vector<std::string_view> pieces = split(view, ' ');
    std::vector<std::string> words(pieces.begin(), pieces.end());
    std::vector<const char*> argv{"envmap-render"};
    for (const std::string& word : words) argv.push_back(word.c_str());
    Result<std::vector<Argument>> arguments = split_arguments(int(argv.size()), argv.data(), {});
    if (!arguments) return reply(arguments.error());
    SceneOptions scene;
    for (const Argument& argument : *arguments)
        if (Result<bool> applied = apply_scene_option(argument, scene); !applied) return reply(applied.error());
    Frame& frame = scene.frame;
    frame.width = width, frame.height = height;
    const std::size_t bytes = std::size_t(width) * height * 4;
    const Image reference{width, height, std::vector<std::uint8_t>(pictures.begin(), pictures.begin() + bytes)};
    const Image picture{width, height, std::vector<std::uint8_t>(pictures.begin() + bytes, pictures.end())};
    const std::vector<std::uint8_t> mask = comparison_mask(frame);
    Result<Comparison> compared = compare_pictures(reference, picture, mask, name, default_min_psnr(frame.part));
    if (!compared) return reply(compared.error());
    comparison = *compared;
    heat_map = difference_map(reference, picture, mask);
    return reply({});
}
// The last comparison's figures, JSON: {"psnr": dB (null when the pictures agree), "off": percent of
// the compared pixels more than kOffLevels off, "compared": pixels, "pixels": all, "matches": bool,
// "threshold": dB}.
EMSCRIPTEN_KEEPALIVE const char* environment_comparison() {
    const Comparison& c = comparison;
    return reply("{\"psnr\":" + json_number(std::isinf(c.psnr) ? NAN : double(float(c.psnr))) +
                 ",\"off\":" + json_number(float(100.0 * c.off_share)) + ",\"compared\":" + std::to_string(c.compared) +
                 ",\"pixels\":" + std::to_string(c.pixels) + ",\"matches\":" + (c.matches ? "true" : "false") +
                 ",\"threshold\":" + json_number(float(c.min_psnr)) + "}");
}
EMSCRIPTEN_KEEPALIVE const std::uint8_t* environment_heat_map() { return heat_map.rgba.data(); }
// "Download these faces": where web/environment.js writes face `face` (GL order, rows in GL's order:
// RGBA8, or RGBA half floats if `hdr`) of `side` x `side`; null for a bad face or size.
EMSCRIPTEN_KEEPALIVE void* environment_face_buffer(int face, int side, int hdr) {
    if (face < 0 || face >= kFaceCount || side <= 0 || side > kMaxImageSide) return nullptr;
    Image& image = cube_map.faces[face];
    image = Image{side, side, {}, {}};
    if (hdr) {
        image.half.assign(std::size_t(side) * side * 4, 0);
        return image.half.data();
    }
    image.rgba.assign(std::size_t(side) * side * 4, 0);
    return image.rgba.data();
}
// The six faces written there as files of the layout named `layout` (face_files.hpp: course, posx,
// px, right). JSON: {"files": [{"name": "cm_left.png", "at": pointer, "length": bytes}, ...]}, the
// bytes staying until the next call; or {"error": "..."}.
EMSCRIPTEN_KEEPALIVE const char* environment_face_files(const char* layout) {
    const CubeMapLayout* named = layout_named(layout);
    if (!named) return reply_error(std::string("layout: expected ") + kLayoutNames);
    Result<std::array<FaceFile, kFaceCount>> files = face_files(cube_map, *named);
    cube_map = {};
    if (!files) return reply_error(files.error());
    exported = std::move(files).value();
    std::string text = "{\"files\":[";
    for (std::size_t i = 0; i < exported.size(); ++i)
        text += std::string(i ? "," : "") + "{\"name\":" + json_string(exported[i].name) + ",\"at\":" +
                std::to_string(reinterpret_cast<std::uintptr_t>(exported[i].bytes.data())) + ",\"length\":" +
                std::to_string(exported[i].bytes.size()) + "}";
    return reply(text + "]}");
}

// core/compare.hpp's kReferenceView: "--size=512x512 --eye=1.9,0.45,2.0 ...".
EMSCRIPTEN_KEEPALIVE const char* environment_reference_view() { return kReferenceView; }

}  // extern "C"

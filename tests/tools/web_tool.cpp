// envmap-web-tool: the image work of the browser tests (tests/web/), so that they need no image
// library of their own.
//
//   envmap-web-tool cubemap --out DIR --layout N --face-size S --seed K [--face I:WxH] [--hdr on]
//       writes the random cube map test::random_cube_map(S, K) as PNGs named by layout N of the
//       core (0 posx.., 1 px.., 2 right.., 3 the course's cm_*, upside down as the course keeps
//       them). --face I:WxH writes face I as a random image of another size instead (bad input).
//       --hdr on writes Radiance .hdr faces (flat and run-length by turns) of the linear values
//       whose sRGB encoding the PNG would hold: drawn with tonemap=clamp, the same picture.
//   envmap-web-tool environment --out FILE --kind KIND --face-size S --seed K [--hdr on]
//       one file as the whole environment (core/environment.hpp's conventions, laid out here on
//       their own): KIND hcross, vcross, hstrip or vstrip holds the faces of random_cube_map(S, K)
//       texel for texel, so `compare` with the same seed has its reference; KIND panorama is a
//       4S x 2S equirectangular picture of a smooth function of the direction (for the browser
//       against envmap-render only). PNG, or with --hdr on a run-length Radiance file of the same
//       values (linear, 0..1), times 4 for the panorama. --value L makes every texel L instead
//       (a constant environment, for tone maps at known values).
//   envmap-web-tool normalmap --out FILE --seed K
//       a random 32x16 normal map, near (0, 0, 1) like a real one.
//   envmap-web-tool compare --browser B.png --native N.png --face-size S --seed K
//                           [--normalmap FILE] [--dump DIR] SCENE OPTIONS
//       the CPU reference (tests/render/reference.hpp) of the view that SCENE OPTIONS (--part,
//       --eye, --size, ... as envmap-render takes them) give, with the cube map as written by
//       `cubemap` (regenerated from the seed, not read back), and the PSNR of the browser render
//       against it and against the native render, over the reference's mask (away from
//       silhouettes and face edges). Part 3 with a --roughness above 0 is compared with the
//       brute-force GGX integral (reference::render_glossy_mirror) at every other pixel; the
//       other glossy parts with the native render alone. Prints one line of JSON:
//       {"browser_vs_reference": dB, "browser_vs_native": dB, "native_vs_reference": dB,
//        "browser_vs_native_plain": dB, "compared": fraction}   (identical images give 999)
//       --panorama on|hdr takes as the cube map the function that `environment --kind panorama`
//       draws (--hdr on: hdr), not the random one; --hdr on, the random one as `cubemap --hdr on`
//       writes it (linear half floats, which the GPU filters as such).
//       Part 4's picture depends on the GPU's filter precision for the normal map (llvmpipe
//       weighs texels with 8 bits, SwiftShader with more); the reference gives, per pixel, the
//       range that precision allows (low..high). browser_vs_native counts only the part of each
//       difference beyond that range; for parts 1-3 the range is empty and it is the plain PSNR,
//       which browser_vs_native_plain always is.
//
//   envmap-web-tool mistake --out FILE --id ID --face-size S --seed K [--panorama on] SCENE OPTIONS
//       a student's mistaken picture of the view, from the CPU reference (see write_mistake).
//   envmap-web-tool sh --cubemap DIR|FILE
//       the environment's spherical harmonics (project_radiance) as JSON, for the check against
//       three.js's LightProbeGenerator.
//   cubemap and mistake take --panorama on: the smooth function of `environment --kind panorama`
//   as the cube map (128 texels a side) instead of the random one, for checks that name mistakes
//   (a random cube map's texels make every small difference large).
//
// Exit status: 0 done, 2 bad usage, 3 bad input file.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/packing.hpp>
#include <glm/vec3.hpp>

#include "native/files.hpp"
#include "core/cubemap.hpp"
#include "core/hdr.hpp"
#include "core/image.hpp"
#include "core/lighting.hpp"
#include "core/options.hpp"
#include "core/parse.hpp"
#include "render/reference.hpp"
#include "support/test_support.hpp"

using namespace envmap;

namespace {

int fail(int status, const std::string& message) {
    std::fprintf(stderr, "envmap-web-tool: %s\n", message.c_str());
    return status;
}

// The value of --name among the arguments, or "".
struct Options {
    std::vector<Argument> arguments;
    std::string get(const std::string& name) const {
        for (const Argument& argument : arguments)
            if ("--" + argument.name == name) return argument.value;
        return {};
    }
};

Result<int> integer(const Options& options, const std::string& name, int min, int max) {
    Result<int> value = parse_int(options.get(name), min, max);
    if (!value) return Error{name + ": " + value.error()};
    return value;
}

// The linear value whose sRGB encoding is the 8-bit level c.
float linear(std::uint8_t level) {
    const double c = level / 255.0;
    return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

CubeMap panorama_cube_map(bool hdr);

int write_cube(const Options& options) {
    const std::string out = options.get("--out");
    Result<int> layout = integer(options, "--layout", 0, int(kCubeMapLayouts.size()) - 1);
    Result<int> size = integer(options, "--face-size", 1, 4096);
    Result<int> seed = integer(options, "--seed", 0, 1 << 30);
    if (out.empty()) return fail(2, "--out: required");
    for (const Result<int>* value : {&layout, &size, &seed})
        if (!*value) return fail(2, value->error());

    CubeMap cube = options.get("--panorama") == "on" ? panorama_cube_map(false) : test::random_cube_map(*size, std::uint32_t(*seed));
    if (const std::string odd = options.get("--face"); !odd.empty()) {
        const std::size_t colon = odd.find(':');
        Result<int> face = parse_int(odd.substr(0, colon), 0, kFaceCount - 1);
        Result<Size> other = colon == std::string::npos ? Result<Size>(Error{"missing :WxH"})
                                                        : parse_size(odd.substr(colon + 1));
        if (!face || !other) return fail(2, "--face: expected I:WxH, e.g. 3:8x8");
        cube.faces[*face] = test::random_image(other->width, other->height, std::uint32_t(*seed) + 99);
    }
    const CubeMapLayout& chosen = kCubeMapLayouts[*layout];
    const bool hdr = options.get("--hdr") == "on";
    std::error_code error;
    std::filesystem::create_directories(out, error);
    for (int i = 0; i < kFaceCount; ++i) {
        Image face = cube.faces[i];
        if (chosen.flip_rows) flip_rows(face);
        const std::string stem = out + "/" + chosen.stems[i];
        if (hdr) {
            // Radiance whose sRGB encoding is the 8-bit face: with the clamp tone map the screen shows
            // the same values as the PNG faces (within RGBE's precision).
            std::vector<float> rgb(std::size_t(face.width) * face.height * 3);
            for (std::size_t p = 0; p < rgb.size() / 3; ++p)
                for (int k = 0; k < 3; ++k) rgb[p * 3 + k] = linear(face.rgba[p * 4 + k]);
            if (Status written = write_file(stem + ".hdr", encode_hdr(face.width, face.height, rgb, i % 2 == 0)); !written)
                return fail(3, written.error());
        } else if (Status written = write_png(stem + ".png", face); !written) {
            return fail(3, written.error());
        }
    }
    return 0;
}

// Where face i of a cube map sits in a cross or strip of `kind`, in cells, and whether it is turned
// by 180 degrees (the vertical cross's -Z).
struct Cell {
    int column, row;
    bool turned;
};
Cell cell_of(const std::string& kind, int face) {
    // GL order: +X, -X, +Y, -Y, +Z, -Z.
    static const Cell hcross[] = {{2, 1, false}, {0, 1, false}, {1, 0, false}, {1, 2, false}, {1, 1, false}, {3, 1, false}};
    static const Cell vcross[] = {{2, 1, false}, {0, 1, false}, {1, 0, false}, {1, 2, false}, {1, 1, false}, {1, 3, true}};
    if (kind == "hcross") return hcross[face];
    if (kind == "vcross") return vcross[face];
    if (kind == "hstrip") return {face, 0, false};
    return {0, face, false};
}

// A smooth, asymmetric function of the direction for the panorama: every direction a different
// colour, no two faces alike.
glm::vec3 panorama_colour(double x, double y, double z) {
    return {float(0.5 + 0.45 * x * (0.6 + 0.4 * y)), float(0.5 + 0.45 * y), float(0.5 + 0.3 * z + 0.15 * std::sin(5.0 * x))};
}

int write_environment(const Options& options) {
    const std::string out = options.get("--out"), kind = options.get("--kind");
    Result<int> size = integer(options, "--face-size", 1, 4096);
    Result<int> seed = integer(options, "--seed", 0, 1 << 30);
    const bool hdr = options.get("--hdr") == "on";
    if (out.empty()) return fail(2, "--out: required");
    for (const Result<int>* value : {&size, &seed})
        if (!*value) return fail(2, value->error());
    const int s = *size;
    int width = 0, height = 0;
    if (kind == "panorama") width = 4 * s, height = 2 * s;
    else if (kind == "hcross") width = 4 * s, height = 3 * s;
    else if (kind == "vcross") width = 3 * s, height = 4 * s;
    else if (kind == "hstrip") width = 6 * s, height = s;
    else if (kind == "vstrip") width = s, height = 6 * s;
    else return fail(2, "--kind: expected panorama, hcross, vcross, hstrip or vstrip");

    std::vector<float> rgb(std::size_t(width) * height * 3, 0.0f);
    if (const std::string constant = options.get("--value"); !constant.empty()) {
        Result<float> value = parse_float(constant);
        if (!value) return fail(2, "--value: " + value.error());
        std::fill(rgb.begin(), rgb.end(), *value);
    } else if (kind == "panorama") {
        const double pi = 3.14159265358979323846;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                // u = atan2(z, x) / 2pi + 0.5, v = asin(y) / pi + 0.5, the top row v = 1.
                const double u = (x + 0.5) / width, v = 1.0 - (y + 0.5) / height;
                const double longitude = (u - 0.5) * 2.0 * pi, latitude = (v - 0.5) * pi;
                const glm::vec3 c = panorama_colour(std::cos(latitude) * std::cos(longitude), std::sin(latitude),
                                                    std::cos(latitude) * std::sin(longitude));
                for (int k = 0; k < 3; ++k) rgb[(std::size_t(y) * width + x) * 3 + k] = c[k] * (hdr ? 4.0f : 1.0f);
            }
    } else {
        const CubeMap cube = test::random_cube_map(s, std::uint32_t(*seed));
        for (int face = 0; face < kFaceCount; ++face) {
            const Cell cell = cell_of(kind, face);
            for (int t = 0; t < s; ++t)
                for (int u = 0; u < s; ++u) {
                    const int from_t = cell.turned ? s - 1 - t : t, from_u = cell.turned ? s - 1 - u : u;
                    const std::uint8_t* texel = &cube.faces[face].rgba[(std::size_t(from_t) * s + from_u) * 4];
                    const std::size_t at = (std::size_t(cell.row * s + t) * width + cell.column * s + u) * 3;
                    for (int k = 0; k < 3; ++k) rgb[at + k] = texel[k] / 255.0f;
                }
        }
    }
    std::string bytes;
    if (hdr) {
        bytes = encode_hdr(width, height, rgb, true);
    } else {
        Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4, 255)};
        for (std::size_t i = 0; i < std::size_t(width) * height; ++i)
            for (int k = 0; k < 3; ++k)
                image.rgba[i * 4 + k] = std::uint8_t(std::lround(std::clamp(rgb[i * 3 + k], 0.0f, 1.0f) * 255.0f));
        Result<std::string> png = encode_png(image, 3);
        if (!png) return fail(3, png.error());
        bytes = std::move(png).value();
    }
    if (Status written = write_file(out, bytes); !written) return fail(3, written.error());
    return 0;
}

// The function `environment --kind panorama` draws, as a cube map whose texel centres hold it (128
// texels a side: the reference's bilinear lookups follow the smooth function closely): 8-bit, or
// with `hdr` the panorama's radiance (times 4) as half floats.
CubeMap panorama_cube_map(bool hdr) {
    constexpr int side = 128;
    CubeMap cube;
    for (int face = 0; face < kFaceCount; ++face) {
        Image& image = cube.faces[face];
        image.width = image.height = side;
        if (hdr) image.half.assign(std::size_t(side) * side * 4, glm::packHalf1x16(1.0f));
        else image.rgba.assign(std::size_t(side) * side * 4, 255);
        for (int t = 0; t < side; ++t)
            for (int u = 0; u < side; ++u) {
                // The GL major-axis table backwards: face, s, t to a direction.
                const double a = 2.0 * (u + 0.5) / side - 1.0, b = 2.0 * (t + 0.5) / side - 1.0;
                const double directions[kFaceCount][3] = {{1, -b, -a}, {-1, -b, a}, {a, 1, b}, {a, -1, -b}, {a, -b, 1}, {-a, -b, -1}};
                const double* d = directions[face];
                const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                const glm::vec3 c = panorama_colour(d[0] / length, d[1] / length, d[2] / length);
                for (int k = 0; k < 3; ++k) {
                    const std::size_t at = (std::size_t(t) * side + u) * 4 + k;
                    if (hdr) image.half[at] = glm::packHalf1x16(4.0f * c[k]);
                    else image.rgba[at] = std::uint8_t(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
                }
            }
    }
    return cube;
}

int write_normal_map(const Options& options) {
    const std::string out = options.get("--out");
    Result<int> seed = integer(options, "--seed", 0, 1 << 30);
    if (out.empty()) return fail(2, "--out: required");
    if (!seed) return fail(2, seed.error());
    if (Status written = write_png(out, test::random_normal_map(32, 16, std::uint32_t(*seed))); !written)
        return fail(3, written.error());
    return 0;
}

// PSNR of a against b over the mask, where each channel's difference first shrinks by the width of
// the reference's allowed range there (high - low): what is left is not explained by precision.
double psnr_beyond_allowed(const Image& a, const Image& b, const reference::Picture& expected) {
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t p = 0; p < expected.mask.size(); ++p) {
        if (!expected.mask[p]) continue;
        for (int c = 0; c < 3; ++c) {
            const std::size_t i = p * 4 + c;
            const double width = double(expected.high.rgba[i]) - double(expected.low.rgba[i]);
            const double d = std::fmax(0.0, std::fabs(double(a.rgba[i]) - double(b.rgba[i])) - width);
            sum += d * d;
        }
        count += 3;
    }
    if (count == 0) return 0.0;
    if (sum == 0.0) return 999.0;
    return 10.0 * std::log10(255.0 * 255.0 / (sum / double(count)));
}

Image mask_image(const std::vector<std::uint8_t>& mask, int width, int height) {
    Image image = solid_image(width, height, 0, 0, 0);
    for (std::size_t p = 0; p < mask.size(); ++p)
        for (int c = 0; c < 3; ++c) image.rgba[p * 4 + c] = mask[p] ? 255 : 0;
    return image;
}

// SCENE OPTIONS (as envmap-render takes them), --face-size and --seed: compare's and mistake's.
struct SceneArguments {
    SceneOptions scene;
    int size = 0, seed = 0;
};
Result<SceneArguments> scene_arguments(const Options& options) {
    SceneArguments parsed;
    for (const Argument& argument : options.arguments) {
        Result<bool> applied = apply_scene_option(argument, parsed.scene);
        if (!applied) return Error{applied.error()};
    }
    if (Status valid = validate_scene(parsed.scene); !valid) return Error{valid.error()};
    Result<int> size = integer(options, "--face-size", 1, 4096);
    Result<int> seed = integer(options, "--seed", 0, 1 << 30);
    for (const Result<int>* value : {&size, &seed})
        if (!*value) return Error{value->error()};
    parsed.size = *size, parsed.seed = *seed;
    return parsed;
}

int compare(const Options& options) {
    Result<SceneArguments> parsed = scene_arguments(options);
    if (!parsed) return fail(2, parsed.error());
    const SceneOptions& scene = parsed->scene;

    Result<Image> browser = load_image(options.get("--browser"));
    if (!browser) return fail(3, "--browser: " + browser.error());
    Result<Image> native = load_image(options.get("--native"));
    if (!native) return fail(3, "--native: " + native.error());
    Image normal_map = solid_image(1, 1, 128, 128, 255);
    if (const std::string file = options.get("--normalmap"); !file.empty()) {
        Result<Image> loaded = load_image(file);
        if (!loaded) return fail(3, "--normalmap: " + loaded.error());
        normal_map = std::move(loaded).value();
    }
    const Frame& frame = scene.frame;
    for (const Image* image : {&*browser, &*native})
        if (image->width != frame.width || image->height != frame.height)
            return fail(3, "a render is " + std::to_string(image->width) + "x" + std::to_string(image->height) +
                               ", but --size is " + std::to_string(frame.width) + "x" + std::to_string(frame.height));

    const std::string panorama = options.get("--panorama");
    CubeMap cube = panorama.empty() ? test::random_cube_map(parsed->size, std::uint32_t(parsed->seed)) : panorama_cube_map(panorama == "hdr");
    if (options.get("--hdr") == "on")  // the faces `cubemap --hdr on` writes: filtered as linear values
        for (Image& face : cube.faces) {
            face.half.resize(face.rgba.size());
            for (std::size_t i = 0; i < face.rgba.size(); ++i)
                face.half[i] = glm::packHalf1x16(i % 4 == 3 ? 1.0f : linear(face.rgba[i]));
            face.rgba.clear();
        }
    // Part 6's white furnace: the constant radiance the page and envmap-render draw in instead.
    if (frame.furnace) cube = furnace_cube_map();
    // Part 3 with a roughness: the brute-force GGX integral at every other pixel (the reference
    // models no other glossy part; part 6's glossy light is exact only in the furnace).
    const bool glossy_mirror = frame.part == Part::Mirror && frame.roughness > 0.0f;
    const reference::Picture expected =
        glossy_mirror ? reference::render_glossy_mirror(frame, reference::GgxIntegral(cube, 2 * cube.size()), 2)
                      : reference::render(frame, cube, normal_map);
    auto db = [](double value) { return std::isinf(value) ? 999.0 : value; };
    const double browser_reference = db(test::psnr(*browser, expected.nearest_allowed(*browser), expected.mask));
    const double native_reference = db(test::psnr(*native, expected.nearest_allowed(*native), expected.mask));
    const double browser_native_plain = db(test::psnr(*browser, *native, expected.mask));
    const double browser_native = psnr_beyond_allowed(*browser, *native, expected);

    if (const std::string dir = options.get("--dump"); !dir.empty()) {
        std::error_code error;
        std::filesystem::create_directories(dir, error);
        for (const Status& written : {write_png(dir + "/reference.png", expected.image),
                                      write_png(dir + "/mask.png", mask_image(expected.mask, frame.width, frame.height))})
            if (!written) return fail(3, written.error());
    }
    std::printf("{\"browser_vs_reference\": %.2f, \"browser_vs_native\": %.2f, \"native_vs_reference\": %.2f, "
                "\"browser_vs_native_plain\": %.2f, \"compared\": %.4f}\n",
                browser_reference, browser_native, native_reference, browser_native_plain, expected.compared_fraction());
    return 0;
}

// A student's mistaken picture, from the CPU reference alone (tests/render/reference.hpp): the
// view that SCENE OPTIONS give with the random cube map of the seed, made as the mistake --id says,
// each change made here (not by the core's variants, which the page and envmap-render draw): flipped-vertically, x-faces-swapped, faces-not-flipped, eye-reversed, normal-lookup,
// reflect-arguments-swapped, view-not-inverted. Another part's picture is --part of that part.
int write_mistake(const Options& options) {
    Result<SceneArguments> parsed = scene_arguments(options);
    if (!parsed) return fail(2, parsed.error());
    const SceneOptions& scene = parsed->scene;
    CubeMap cube = options.get("--panorama") == "on" ? panorama_cube_map(false) : test::random_cube_map(parsed->size, std::uint32_t(parsed->seed));
    const std::string id = options.get("--id");
    reference::Mistaken mistaken;
    bool flip_picture = false;
    if (id == "flipped-vertically") flip_picture = true;
    else if (id == "x-faces-swapped") std::swap(cube.faces[0], cube.faces[1]);
    else if (id == "faces-not-flipped")
        for (Image& face : cube.faces) flip_rows(face);
    else if (id == "eye-reversed") mistaken.eye_reversed = true;
    else if (id == "normal-lookup") mistaken.normal_lookup = true;
    else if (id == "reflect-arguments-swapped") mistaken.reflect_arguments_swapped = true;
    else if (id == "view-not-inverted") mistaken.view_not_inverted = true;
    else return fail(2, "--id: " + id + " is not one this tool makes");
    Image picture = reference::render(scene.frame, cube, solid_image(1, 1, 128, 128, 255), {}, mistaken).image;
    if (flip_picture) flip_rows(picture);
    if (Status written = write_png(options.get("--out"), picture); !written) return fail(3, written.error());
    return 0;
}

}  // namespace

// The spherical harmonics of the environment at --cubemap (a folder or one file, as envmap-render
// loads it): project_radiance's nine RGB coefficients as JSON, [[r, g, b], ...].
int write_sh(const Options& options) {
    Result<CubeMap> cube = load_cube_map(options.get("--cubemap"));
    if (!cube) return fail(3, cube.error());
    const Sh9 radiance = project_radiance(*cube);
    std::printf("[");
    for (int k = 0; k < kShCount; ++k)
        std::printf("%s[%.9g, %.9g, %.9g]", k ? ", " : "", radiance[k].r, radiance[k].g, radiance[k].b);
    std::printf("]\n");
    return 0;
}

int main(int argc, char** argv) {
    if (argc < 2) return fail(2, "usage: envmap-web-tool cubemap|normalmap|compare --option value ...");
    const std::string command = argv[1];
    Result<std::vector<Argument>> arguments = split_arguments(argc - 1, argv + 1, {});
    if (!arguments) return fail(2, arguments.error());
    const Options options{std::move(arguments).value()};
    if (command == "cubemap") return write_cube(options);
    if (command == "normalmap") return write_normal_map(options);
    if (command == "environment") return write_environment(options);
    if (command == "compare") return compare(options);
    if (command == "mistake") return write_mistake(options);
    if (command == "sh") return write_sh(options);
    return fail(2, "unknown command \"" + command + "\" (cubemap, normalmap, environment, compare, mistake or sh)");
}

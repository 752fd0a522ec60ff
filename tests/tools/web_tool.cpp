// envmap-web-tool: the image work of the browser tests (tests/web/), so that they need no image
// library of their own.
//
//   envmap-web-tool cubemap --out DIR --layout N --face-size S --seed K [--face I:WxH]
//       writes the random cube map test::random_cube_map(S, K) as PNGs named by layout N of the
//       core (0 posx.., 1 px.., 2 right.., 3 the course's cm_*, upside down as the course keeps
//       them). --face I:WxH writes face I as a random image of another size instead (bad input).
//   envmap-web-tool normalmap --out FILE --seed K
//       a random 32x16 normal map, near (0, 0, 1) like a real one.
//   envmap-web-tool compare --browser B.png --native N.png --face-size S --seed K
//                           [--normalmap FILE] [--dump DIR] SCENE OPTIONS
//       the CPU reference (tests/render/reference.hpp) of the view that SCENE OPTIONS (--part,
//       --eye, --size, ... as envmap-render takes them) give, with the cube map as written by
//       `cubemap` (regenerated from the seed, not read back), and the PSNR of the browser render
//       against it and against the native render, over the reference's mask (away from
//       silhouettes and face edges). Prints one line of JSON:
//       {"browser_vs_reference": dB, "browser_vs_native": dB, "native_vs_reference": dB,
//        "browser_vs_native_plain": dB, "compared": fraction}   (identical images give 999)
//       Part 4's picture depends on the GPU's filter precision for the normal map (llvmpipe
//       weighs texels with 8 bits, SwiftShader with more); the reference gives, per pixel, the
//       range that precision allows (low..high). browser_vs_native counts only the part of each
//       difference beyond that range; for parts 1-3 the range is empty and it is the plain PSNR,
//       which browser_vs_native_plain always is.
//
// Exit status: 0 done, 2 bad usage, 3 bad input file.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "native/files.hpp"
#include "core/cubemap.hpp"
#include "core/image.hpp"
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
            if (argument.name == name) return argument.value;
        return {};
    }
};

Result<int> integer(const Options& options, const std::string& name, int min, int max) {
    Result<int> value = parse_int(options.get(name), min, max);
    if (!value) return Error{name + ": " + value.error()};
    return value;
}

int write_cube(const Options& options) {
    const std::string out = options.get("--out");
    Result<int> layout = integer(options, "--layout", 0, int(kCubeMapLayouts.size()) - 1);
    Result<int> size = integer(options, "--face-size", 1, 4096);
    Result<int> seed = integer(options, "--seed", 0, 1 << 30);
    if (out.empty()) return fail(2, "--out: required");
    for (const Result<int>* value : {&layout, &size, &seed})
        if (!*value) return fail(2, value->error());

    CubeMap cube = test::random_cube_map(*size, std::uint32_t(*seed));
    if (const std::string odd = options.get("--face"); !odd.empty()) {
        const std::size_t colon = odd.find(':');
        Result<int> face = parse_int(odd.substr(0, colon), 0, kFaceCount - 1);
        Result<Size> other = colon == std::string::npos ? Result<Size>(Error{"missing :WxH"})
                                                        : parse_size(odd.substr(colon + 1));
        if (!face || !other) return fail(2, "--face: expected I:WxH, e.g. 3:8x8");
        cube.faces[*face] = test::random_image(other->width, other->height, std::uint32_t(*seed) + 99);
    }
    const CubeMapLayout& chosen = kCubeMapLayouts[*layout];
    std::error_code error;
    std::filesystem::create_directories(out, error);
    for (int i = 0; i < kFaceCount; ++i) {
        Image face = cube.faces[i];
        if (chosen.flip_rows) flip_rows(face);
        if (Status written = write_png(out + "/" + chosen.stems[i] + ".png", face); !written)
            return fail(3, written.error());
    }
    return 0;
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

int compare(const Options& options) {
    SceneOptions scene;
    for (const Argument& argument : options.arguments) {
        Result<bool> applied = apply_scene_option(argument, scene);
        if (!applied) return fail(2, applied.error());
    }
    if (Status valid = validate_scene(scene); !valid) return fail(2, valid.error());
    Result<int> size = integer(options, "--face-size", 1, 4096);
    Result<int> seed = integer(options, "--seed", 0, 1 << 30);
    for (const Result<int>* value : {&size, &seed})
        if (!*value) return fail(2, value->error());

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

    const CubeMap cube = test::random_cube_map(*size, std::uint32_t(*seed));
    const reference::Picture expected = reference::render(frame, cube, normal_map);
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

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) return fail(2, "usage: envmap-web-tool cubemap|normalmap|compare --option value ...");
    const std::string command = argv[1];
    Result<std::vector<Argument>> arguments = split_arguments(argc - 1, argv + 1, {});
    if (!arguments) return fail(2, arguments.error());
    const Options options{std::move(arguments).value()};
    if (command == "cubemap") return write_cube(options);
    if (command == "normalmap") return write_normal_map(options);
    if (command == "compare") return compare(options);
    return fail(2, "unknown command \"" + command + "\" (cubemap, normalmap or compare)");
}

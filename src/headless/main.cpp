// envmap-render: draws one part of week 7 into a PNG, with no display and no GPU.
#include <cstdio>
#include <string>

#include "context.hpp"
#include "core/compare.hpp"
#include "core/exit.hpp"
#include "core/options.hpp"
#include "gl/renderer.hpp"
#include "native/assets.hpp"

using namespace envmap;

namespace {

int fail(int status, const std::string& message) {
    std::fprintf(stderr, "envmap-render: %s\n", message.c_str());
    return status;
}

void print_usage() {
    std::printf("Usage: envmap-render --part N [options] --output FILE.png\n"
                "       envmap-render --part N [options] --compare IMAGE.png [--diff DIFF.png] [--min-psnr DB]\n"
                "Renders one exercise of week 7 (environment and normal mapping) without a display.\n\n"
                "%s"
                "  --backend NAME       which backend draws: osmesa (default) or egl (EGL surfaceless);\n"
                "                       on the course page backend=webgl2 (default) or webgpu\n"
                "  --output FILE.png    where to write the picture (required unless --compare is given)\n"
                "  --compare IMAGE.png  check a picture of the same view (PNG or JPEG, the size of --size)\n"
                "                       against this render, and print one line: the PSNR over R, G, B,\n"
                "                       the share of pixels more than %d levels off in a channel, and\n"
                "                       \"matches\" or \"differs\". Pixels within %g px of the sphere's\n"
                "                       silhouette are left out (meshes differ there); alpha is ignored\n"
                "  --diff DIFF.png      with --compare: write a heat map of the differences, black where\n"
                "                       the pictures agree, red, yellow, white from %d levels off; the\n"
                "                       band left out is dim grey\n"
                "  --min-psnr DB        with --compare: the PSNR a match needs, %g to %g (default %g;\n"
                "                       %g for part 4, whose bumps make the normal map's filtering show)\n"
                "  --help               this text\n\n"
                "Exit status: 0 done (with --compare: matches), 1 differs (--compare), 2 bad option,\n"
                "3 bad input file (or a picture to compare of another size), 4 no GL context, 5 render failed.\n",
                scene_options_help().c_str(), kOffLevels, kSilhouetteBand, kDifferenceMapWhite, kMinPsnrLowest,
                kMinPsnrHighest, kDefaultMinPsnr, kBumpMirrorMinPsnr);
}

}  // namespace

int main(int argc, char** argv) {
    Result<std::vector<Argument>> arguments = split_arguments(argc, argv, {"--help"});
    if (!arguments) return fail(kExitBadOption, arguments.error());

    SceneOptions scene;
    std::string output;
    std::string compare, diff;  // --compare, --diff
    double min_psnr = 0.0;  // --min-psnr, or the part's default
    bool min_psnr_given = false;
    Backend backend = Backend::OSMesa;
    for (const Argument& argument : *arguments) {
        if (argument.name == "help") return print_usage(), kExitOk;
        Result<bool> applied = apply_scene_option(argument, scene);
        if (!applied) return fail(kExitBadOption, applied.error());
        if (*applied) continue;
        if (argument.name == "output") {
            if (!argument.has_value) return fail(kExitBadOption, "--output: missing value (the PNG file to write)");
            output = argument.value;
        } else if (argument.name == "compare" || argument.name == "diff") {
            if (!argument.has_value) return fail(kExitBadOption, "--" + argument.name + ": missing value");
            if (argument.value.empty()) return fail(kExitBadOption, "--" + argument.name + ": empty path");
            (argument.name == "compare" ? compare : diff) = argument.value;
        } else if (argument.name == "min-psnr") {
            if (!argument.has_value) return fail(kExitBadOption, "--min-psnr: missing value");
            Result<double> parsed = parse_min_psnr(argument.value);
            if (!parsed) return fail(kExitBadOption, "--min-psnr: " + parsed.error());
            min_psnr = *parsed;
            min_psnr_given = true;
        } else if (argument.name == "backend") {
            if (argument.value != "osmesa" && argument.value != "egl")
                return fail(kExitBadOption, "--backend: expected osmesa or egl, got \"" + argument.value + "\"");
            backend = argument.value == "egl" ? Backend::Egl : Backend::OSMesa;
        } else {
            return fail(kExitBadOption, "--" + argument.name + ": unknown option (see --help)");
        }
    }
    if (output.empty() && compare.empty())
        return fail(kExitBadOption, "--output: required (the PNG file to write), unless --compare is given");
    if (compare.empty() && !diff.empty()) return fail(kExitBadOption, "--diff: needs --compare IMAGE.png");
    if (compare.empty() && min_psnr_given) return fail(kExitBadOption, "--min-psnr: needs --compare IMAGE.png");
    if (!compare.empty() && (output == compare || diff == compare))
        return fail(kExitBadOption, (output == compare ? "--output" : "--diff") + std::string(": must not overwrite ") +
                                        "the picture to compare, " + compare);
    if (Status valid = validate_scene(scene); !valid) return fail(kExitBadOption, valid.error());

    // The picture to compare is read first: not an image, or not the size of the view, is said
    // before anything is rendered.
    Image picture;
    if (!compare.empty()) {
        Result<Image> loaded = load_image(compare);
        if (!loaded) return fail(kExitBadInput, loaded.error());
        picture = std::move(loaded).value();
        if (Status same = check_picture_size(picture, scene.frame.width, scene.frame.height, compare); !same)
            return fail(kExitBadInput, same.error());
    }

    // Every input is checked before a context is made: bad files fail fast, with no GL involved.
    Result<SceneTextures> textures = load_scene_textures(scene);
    if (!textures) return fail(kExitBadInput, textures.error());
    Result<ShaderSources> shaders = load_shaders();
    if (!shaders) return fail(kExitBadInput, shaders.error());

    Result<std::unique_ptr<HeadlessContext>> context = HeadlessContext::create(backend);
    if (!context) return fail(kExitNoContext, context.error());
    if (Status fits = check_device_limits(*textures); !fits) return fail(kExitBadInput, fits.error());
    const Frame& frame = scene.frame;
    Result<RenderTarget> target = RenderTarget::create(frame.width, frame.height);
    if (!target) return fail(kExitRenderFailed, target.error());
    target->bind();
    Result<Renderer> renderer = Renderer::create(*shaders, frame);
    if (!renderer) return fail(kExitRenderFailed, renderer.error());
    renderer->set_cube_map(textures->cube_map);
    renderer->set_normal_map(textures->normal_map);
    // The textures are in: what the frame needs beyond its programs (mipmaps, the glossy map).
    const DrawDescription description = renderer->describe(frame);
    if (Status prepared = renderer->prepare(description); !prepared) return fail(kExitRenderFailed, prepared.error());
    renderer->draw(description);

    const Image render = read_pixels(frame.width, frame.height);
    if (compare.empty()) {
        if (Status written = write_png(output, render); !written) return fail(kExitBadInput, written.error());
        return kExitOk;
    }

    // Compared before anything is written, so that a failure leaves no file behind.
    const std::vector<std::uint8_t> mask = comparison_mask(frame);
    Result<Comparison> comparison =
        compare_pictures(render, picture, mask, compare, min_psnr_given ? min_psnr : default_min_psnr(frame.part));
    if (!comparison) return fail(kExitBadOption, comparison.error());
    if (!output.empty())
        if (Status written = write_png(output, render); !written) return fail(kExitBadInput, written.error());
    if (!diff.empty())
        if (Status written = write_png(diff, difference_map(render, picture, mask)); !written)
            return fail(kExitBadInput, written.error());
    std::printf("%s\n", comparison_line(*comparison).c_str());
    return comparison->matches ? kExitOk : kExitDiffers;
}

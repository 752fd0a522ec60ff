// envmap-render: draws one part of week 7 into a PNG, with no display and no GPU.
#include <cstdio>
#include <filesystem>
#include <string>

#include "context.hpp"
#include "core/compare.hpp"
#include "core/exit.hpp"
#include "core/face_files.hpp"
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
                "  --export-faces DIR   write the environment (--cubemap) as six face files in DIR and\n"
                "                       exit: PNG, or .hdr for HDR environments, for your own program\n"
                "  --layout L           with --export-faces: course (cm_left.png ... cm_front.png, upside\n"
                "                       down, as the course's code loads them with UNPACK_FLIP_Y; default),\n"
                "                       posx, px or right\n"
                "  --help               this text\n\n"
                "Exit status: 0 done (with --compare: matches), 1 differs (--compare), 2 bad option,\n"
                "3 bad input file (or a picture to compare of another size), 4 no GL context, 5 render failed.\n",
                scene_options_help().c_str(), kOffLevels, kSilhouetteBand, kDifferenceMapWhite, kMinPsnrLowest,
                kMinPsnrHighest, kDefaultMinPsnr, kBumpMirrorMinPsnr);
}

// --export-faces DIR: the environment's six faces as files of `layout` in DIR (made if missing), for
// a student's own program; nothing is rendered.
int export_faces(const SceneOptions& scene, const std::string& folder, const std::string& layout_name) {
    const CubeMapLayout* layout = layout_named(layout_name);
    if (!layout)
        return fail(kExitBadOption, "--layout: expected " + std::string(kLayoutNames) + ", got \"" + layout_name + "\"");
    Result<CubeMap> cube_map = load_cube_map(scene.cubemap.empty() ? default_cubemap_dir() : scene.cubemap);
    if (!cube_map) return fail(kExitBadInput, cube_map.error());
    Result<std::array<FaceFile, kFaceCount>> files = face_files(*cube_map, *layout);
    if (!files) return fail(kExitBadInput, files.error());
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error || !std::filesystem::is_directory(folder))
        return fail(kExitBadInput, folder + ": cannot make the folder (" + (error ? error.message() : "not a folder") + ")");
    std::string names;
    for (const FaceFile& file : *files) {
        if (Status written = write_file(folder + "/" + file.name, file.bytes); !written)
            return fail(kExitBadInput, written.error());
        names += (names.empty() ? "" : " ") + file.name;
    }
    std::printf("envmap-render: %s: %s (%dx%d, the %s layout%s)\n", folder.c_str(), names.c_str(), cube_map->size(),
                cube_map->size(), layout_name.c_str(), layout->flip_rows ? ", upside down: load them with UNPACK_FLIP_Y" : "");
    return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
    Result<std::vector<Argument>> arguments = split_arguments(argc, argv, {"--help"});
    if (!arguments) return fail(kExitBadOption, arguments.error());

    SceneOptions scene;
    std::string output;
    std::string compare, diff;  // --compare, --diff
    std::string export_dir, layout_name;  // --export-faces, --layout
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
        } else if (argument.name == "export-faces" || argument.name == "layout") {
            if (!argument.has_value || argument.value.empty())
                return fail(kExitBadOption, "--" + argument.name + ": missing value");
            (argument.name == "layout" ? layout_name : export_dir) = argument.value;
        } else if (argument.name == "backend") {
            if (argument.value != "osmesa" && argument.value != "egl")
                return fail(kExitBadOption, "--backend: expected osmesa or egl, got \"" + argument.value + "\"");
            backend = argument.value == "egl" ? Backend::Egl : Backend::OSMesa;
        } else {
            return fail(kExitBadOption, "--" + argument.name + ": unknown option (see --help)");
        }
    }
    if (!layout_name.empty() && export_dir.empty()) return fail(kExitBadOption, "--layout: needs --export-faces DIR");
    if (!export_dir.empty()) {
        if (!output.empty() || !compare.empty())
            return fail(kExitBadOption, "--export-faces: writes the faces and nothing else (leave out --output and --compare)");
        return export_faces(scene, export_dir, layout_name.empty() ? "course" : layout_name);
    }
    if (output.empty() && compare.empty())
        return fail(kExitBadOption, "--output: required (the PNG file to write), unless --compare or --export-faces is given");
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
    // Differs at the view's level: the reference at the levels a student's sphere may have instead.
    Image reference = render;
    for (int level : kFairSubdivisions) {
        if (comparison->matches || level == frame.subdivisions) continue;
        Frame coarser = frame;
        coarser.subdivisions = level;
        renderer->draw(renderer->describe(coarser));
        Image other = read_pixels(frame.width, frame.height);
        Result<Comparison> closer = compare_pictures(other, picture, mask, compare, comparison->min_psnr);
        if (closer && closer->psnr > comparison->psnr) {
            comparison = closer;
            comparison->subdivisions = level;
            reference = std::move(other);
        }
    }
    if (!output.empty())
        if (Status written = write_png(output, reference); !written) return fail(kExitBadInput, written.error());
    if (!diff.empty())
        if (Status written = write_png(diff, difference_map(reference, picture, mask)); !written)
            return fail(kExitBadInput, written.error());
    std::printf("%s\n", comparison_line(*comparison).c_str());
    return comparison->matches ? kExitOk : kExitDiffers;
}

// envmap-render: draws one part of week 7 into a PNG, with no display and no GPU.
#include <cstdio>
#include <string>

#include "context.hpp"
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
                "Renders one exercise of week 7 (environment and normal mapping) without a display.\n\n"
                "%s"
                "  --backend NAME       osmesa (default) or egl (EGL surfaceless)\n"
                "  --output FILE.png    where to write the picture (required)\n"
                "  --help               this text\n\n"
                "Exit status: 0 done, 2 bad option, 3 bad input file, 4 no GL context, 5 render failed.\n",
                scene_options_help());
}

}  // namespace

int main(int argc, char** argv) {
    Result<std::vector<Argument>> arguments = split_arguments(argc, argv, {"--help"});
    if (!arguments) return fail(kExitBadOption, arguments.error());

    SceneOptions scene;
    std::string output;
    Backend backend = Backend::OSMesa;
    for (const Argument& argument : *arguments) {
        if (argument.name == "--help") return print_usage(), kExitOk;
        Result<bool> applied = apply_scene_option(argument, scene);
        if (!applied) return fail(kExitBadOption, applied.error());
        if (*applied) continue;
        if (argument.name == "--output") {
            output = argument.value;
        } else if (argument.name == "--backend") {
            if (argument.value != "osmesa" && argument.value != "egl")
                return fail(kExitBadOption, "--backend: expected osmesa or egl, got \"" + argument.value + "\"");
            backend = argument.value == "egl" ? Backend::Egl : Backend::OSMesa;
        } else {
            return fail(kExitBadOption, argument.name + ": unknown option (see --help)");
        }
    }
    if (output.empty()) return fail(kExitBadOption, "--output: required (the PNG file to write)");
    if (Status valid = validate_scene(scene); !valid) return fail(kExitBadOption, valid.error());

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
    if (Status prepared = renderer->prepare(frame); !prepared) return fail(kExitRenderFailed, prepared.error());
    renderer->draw(frame);

    if (Status written = write_png(output, read_pixels(frame.width, frame.height)); !written)
        return fail(kExitBadInput, written.error());
    return kExitOk;
}

#include "assets.hpp"

#include <cstdlib>

namespace envmap {

std::string shader_dir() {
    const char* override_dir = std::getenv("ENVMAP_SHADER_DIR");
    return override_dir && *override_dir ? override_dir : ENVMAP_SOURCE_DIR "/shaders";
}
std::string texture_dir() { return ENVMAP_SOURCE_DIR "/textures"; }
std::string default_cubemap_dir() { return texture_dir() + "/sky"; }
std::string debug_cubemap_dir() { return texture_dir() + "/debug"; }
std::string default_normalmap() { return texture_dir() + "/normalmap.png"; }

Result<ShaderSources> load_shaders() {
    ShaderSources sources{{shader_dir() + "/envmap.vert", {}}, {shader_dir() + "/envmap.frag", {}}};
    for (ShaderSource* source : {&sources.vertex, &sources.fragment}) {
        Result<std::string> text = read_file(source->path);
        if (!text) return Error{text.error()};
        source->text = std::move(text).value();
    }
    return sources;
}

Result<SceneTextures> load_scene_textures(const SceneOptions& options) {
    Result<CubeMap> cube_map = load_cube_map(options.cubemap.empty() ? default_cubemap_dir() : options.cubemap);
    if (!cube_map) return Error{cube_map.error()};
    const std::string normalmap_path = options.normalmap.empty() ? default_normalmap() : options.normalmap;
    Result<Image> normal_map = load_image(normalmap_path);
    if (!normal_map) return Error{normal_map.error()};
    return SceneTextures{std::move(cube_map).value(), std::move(normal_map).value()};
}

}  // namespace envmap

#include "assets.hpp"

#include <algorithm>
#include <cstdlib>

#include "gl/gl.hpp"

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

Result<SceneTextures> load_scene_textures(const SceneOptions& options, const TextureLimits& limits) {
    const std::string cubemap_dir = options.cubemap.empty() ? default_cubemap_dir() : options.cubemap;
    Result<CubeMapFiles> files = find_cube_map_files(cubemap_dir);
    if (!files) return Error{files.error()};
    Result<CubeMap> cube_map = load_cube_map(cubemap_dir, limits);
    if (!cube_map) return Error{cube_map.error()};
    // The normal map gets what the cube map left of the texture memory.
    TextureLimits rest = limits;
    rest.max_bytes -= std::min(rest.max_bytes, cube_map_bytes(cube_map->size()));
    const std::string normalmap_path = options.normalmap.empty() ? default_normalmap() : options.normalmap;
    Result<Image> normal_map = load_normal_map(normalmap_path, rest);
    if (!normal_map) return Error{normal_map.error()};
    return SceneTextures{std::move(cube_map).value(), std::move(normal_map).value(), files->paths[0], normalmap_path};
}

Status check_device_limits(const SceneTextures& textures) {
    TextureLimits device;
    glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &device.device_max_cube_face);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &device.device_max_texture);
    // The fixed caps were checked when the files were read; here only the device's limits count.
    device.max_cube_face = device.max_normal_map = kMaxImageSide;
    const CubeMap& cube = textures.cube_map;
    if (Status fits = check_cube_face_size(textures.cube_map_face, cube.size(), cube.size(), device); !fits)
        return fits;
    const Image& normal = textures.normal_map;
    return check_normal_map_size(textures.normal_map_path, normal.width, normal.height, device);
}

}  // namespace envmap

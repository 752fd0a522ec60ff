#include "assets.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "core/lighting.hpp"
#include "gl/gl.hpp"

namespace envmap {

namespace {

std::string environment(const char* name) {
    const char* value = std::getenv(name);
    return value && *value ? value : "";
}

// The folder of the running program, from the kernel (not argv[0], which a shell may have found
// on PATH or a caller may have set to anything).
std::filesystem::path program_dir() {
    std::error_code error;
    const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
    return error ? std::filesystem::path(".") : program.parent_path();
}

}  // namespace

std::string data_dir() {
    if (std::string given = environment("ENVMAP_DATA_DIR"); !given.empty()) return given;
    return (program_dir().parent_path() / "share" / "envmap").lexically_normal().string();
}

std::string shader_dir() {
    if (std::string given = environment("ENVMAP_SHADER_DIR"); !given.empty()) return given;
    return data_dir() + "/shaders";
}
std::string default_cubemap_dir() { return data_dir() + "/textures/sky"; }
std::string debug_cubemap_dir() { return data_dir() + "/textures/debug"; }
std::string sunsky_file() { return data_dir() + "/textures/sunsky.hdr"; }
std::string room_cubemap_dir() { return data_dir() + "/textures/room"; }
std::string default_normalmap() { return data_dir() + "/textures/normalmap.png"; }

Result<ShaderSources> load_shaders() {
    ShaderSources sources{{shader_dir() + "/envmap.vert", {}}, {shader_dir() + "/envmap.frag", {}},
                          {shader_dir() + "/prefilter.frag", {}}};
    for (ShaderSource* source : {&sources.vertex, &sources.fragment, &sources.prefilter}) {
        Result<std::string> text = read_file(source->path);
        if (!text) return Error{text.error()};
        source->text = std::move(text).value();
    }
    sources.own_files = environment("ENVMAP_SHADER_DIR").empty();
    return sources;
}

Result<SceneTextures> load_scene_textures(const SceneOptions& options, const TextureLimits& limits) {
    const std::string cubemap_dir = options.cubemap.empty() ? default_cubemap_dir() : options.cubemap;
    Result<CubeMapFiles> files = find_cube_map_files(cubemap_dir);
    if (!files) return Error{files.error()};
    Result<CubeMap> cube_map = load_cube_map(cubemap_dir, limits);
    if (!cube_map) return Error{cube_map.error()};
    // The normal map gets what the cube map left of the texture memory.
    const std::string normalmap_path = options.normalmap.empty() ? default_normalmap() : options.normalmap;
    Result<Image> normal_map = load_normal_map(normalmap_path, limits, cube_map_bytes(cube_map->size(), cube_map->faces[0].bytes_per_texel()));
    if (!normal_map) return Error{normal_map.error()};
    SceneTextures textures{std::move(cube_map).value(), std::move(normal_map).value(), files->paths[0], normalmap_path, {}};
    const std::string room_file = cubemap_dir + "/" + kFolderOptionsFile;
    std::error_code error;
    if (std::filesystem::is_directory(cubemap_dir, error) && std::filesystem::is_regular_file(room_file, error)) {
        // A line of options: anything long is not one (checked before it is read).
        if (std::filesystem::file_size(room_file, error) > 4096)
            return Error{room_file + ": more than 4 KB, which no --room and --probe line needs"};
        Result<std::string> text = read_file(room_file);
        if (!text) return Error{text.error()};
        Result<FolderRoom> room = parse_folder_options(*text, room_file);
        if (!room) return Error{room.error()};
        textures.room = *room;
    }
    return textures;
}

const CubeMap& environment_of(const SceneTextures& textures, const Frame& frame) {
    static const CubeMap furnace = furnace_cube_map();
    return frame.furnace ? furnace : textures.cube_map;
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

// What the native programs (desktop window, headless renderer) read from disk: the shaders and the
// textures of a scene. The web page fetches the same files over http instead.
#pragma once

#include <optional>
#include <string>

#include "core/cubemap.hpp"
#include "core/options.hpp"
#include "gl/program.hpp"
#include "native/files.hpp"

namespace envmap {

// The data folder: ENVMAP_DATA_DIR if set, else share/envmap beside the program's own bin/ folder
// (PREFIX/bin/envmap-render reads PREFIX/share/envmap; the build tree has the same layout).
std::string data_dir();
// Its parts; ENVMAP_SHADER_DIR overrides the shaders' folder (for R-reloading edited shaders).
std::string shader_dir();
std::string default_cubemap_dir();  // textures/sky
std::string debug_cubemap_dir();    // textures/debug
std::string sunsky_file();           // textures/sunsky.hdr: the HDR panorama (a bright sun)
std::string room_cubemap_dir();      // textures/room: a box room with its room.txt (box projection)
std::string default_normalmap();    // textures/normalmap.png

// envmap.vert, envmap.frag and prefilter.frag from shader_dir().
Result<ShaderSources> load_shaders();

struct SceneTextures {
    CubeMap cube_map;
    Image normal_map;
    std::string cube_map_face;    // the first face's file, for messages
    std::string normal_map_path;  // for messages
    // The cube-map folder's own room (its kFolderOptionsFile), if it has one.
    std::optional<FolderRoom> room;
};
// The environment a frame is drawn in: the loaded cube map, or part 6's white furnace (--furnace,
// a constant radiance of 1).
const CubeMap& environment_of(const SceneTextures& textures, const Frame& frame);

// The cube map and normal map that the options name, or the defaults, within the limits: all
// textures together take at most limits.max_bytes.
Result<SceneTextures> load_scene_textures(const SceneOptions& options, const TextureLimits& limits = {});

// Refuses textures larger than the GL device takes (GL_MAX_CUBE_MAP_TEXTURE_SIZE and
// GL_MAX_TEXTURE_SIZE of the current context), with a message that gives both sizes.
Status check_device_limits(const SceneTextures& textures);

}  // namespace envmap

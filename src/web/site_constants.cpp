// The core's data that the course page's JavaScript needs, written out at build time, so that
// web/*.js has no copy of its own (src/web/CMakeLists.txt runs this with node):
//   (no argument)  JSON for index.html's head, before the wasm is there: the cube-map layouts
//                  (each face's file stem, and whether the files are upside down) and the image
//                  extensions, in the core's order;
//   --first-modes PART  the MODEs that part's first frame draws, for its first-frame copy of envmap.frag
//   --module       constants.js, an ES module for the scripts loaded after the first frame
//                  (controls.js, webgpu.js): the byte layout of core/draw.hpp's DrawDescription,
//                  the shaders' MODE, TONEMAP and VIEW constants, the texture units, envmap.wgsl's
//                  bindings, the background quad, the glossy levels, viewer/ViewerKey, the parts'
//                  labels and titles, the face view's legend and the triangles per level.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/compare.hpp"
#include "core/cubemap.hpp"
#include "core/frame.hpp"
#include "core/lighting.hpp"
#include "core/options.hpp"
#include "core/parse.hpp"
#include "core/sphere.hpp"
#include "core/draw.hpp"
#include "core/shader_interface.hpp"
#include "core/viewer.hpp"

namespace {

using namespace envmap;

void head_json() {
    std::printf("{\"layouts\":[");
    for (std::size_t i = 0; i < std::size(kCubeMapLayouts); ++i) {
        std::printf("%s{\"flip\":%d,\"stems\":[", i ? "," : "", kCubeMapLayouts[i].flip_rows ? 1 : 0);
        for (int face = 0; face < kFaceCount; ++face)
            std::printf("%s\"%s\"", face ? "," : "", kCubeMapLayouts[i].stems[face]);
        std::printf("]}");
    }
    std::printf("],\"extensions\":[");
    for (std::size_t i = 0; i < kImageExtensions.size(); ++i)
        std::printf("%s\"%s\"", i ? "," : "", kImageExtensions[i]);
    std::printf("],\"part\":%d,\"parts\":%d}\n", int(kPagePart), kPartCount);
}

// The MODEs of shaders/envmap.frag that the first frame of `part` can draw: "PART MODE...", those
// of the draws describe_draw gives it, with its normal map and without (part 4 draws as part 3
// until the map is in), and for part 6 with the ball and with the DFG table (--lighting dfg).
// web/assemble.mjs keeps only their code in that part's first-frame copy.
int first_modes(int part) {
    if (part < 1 || part > kPartCount) return std::fprintf(stderr, "--first-modes: no part %d\n", part), 2;
    Frame frame;
    frame.part = Part(part);
    int modes = 0;  // a bit per LookupMode
    for (const Lighting lighting : {Lighting::Both, Lighting::Dfg}) {
        frame.lighting = lighting;
        for (const bool has_normal_map : {true, false}) {
            const DrawDescription description = describe_draw(frame, false, has_normal_map, ClipDepth::MinusOneToOne);
            for (int i = 0; i < description.draw_count; ++i) modes |= 1 << int(description.draws[i].mode);
        }
    }
    std::printf("%d", part);
    for (int mode = 0; mode <= int(LookupMode::Dfg); ++mode)
        if (modes >> mode & 1) std::printf(" %d", mode);
    std::printf("\n");
    return 0;
}

// `export const NAME = {A: 0, B: 1};` of the shader constants whose names start with `prefix`.
void shader_constants(const char* name, const char* prefix) {
    std::printf("export const %s = {", name);
    const char* comma = "";
    for (const ShaderConstant& constant : kShaderConstants) {
        if (std::strncmp(constant.name, prefix, std::strlen(prefix)) != 0) continue;
        std::printf("%s%s: %d", comma, constant.name + std::strlen(prefix), constant.value);
        comma = ", ";
    }
    std::printf("};\n");
}

void module() {
    std::printf("// Written at build time by src/web/site_constants.cpp from the core's headers: not to be edited.\n");
    std::printf("// DrawDescription's byte layout (core/draw.hpp): offsets of its fields, of each DrawCall's\n"
                "// and of the uniforms' clear colour, in bytes.\n");
    std::printf("export const DESCRIPTION = {bytes: %zu, width: %zu, height: %zu, subdivisions: %zu, mipmaps: %zu, "
                "drawCount: %zu, roughness: %zu, x: %zu, y: %zu, draws: %zu, uniforms: %zu, uniformBytes: %zu, "
                "clearColour: %zu};\n",
                sizeof(DrawDescription), offsetof(DrawDescription, width), offsetof(DrawDescription, height),
                offsetof(DrawDescription, subdivisions), offsetof(DrawDescription, mipmaps),
                offsetof(DrawDescription, draw_count), offsetof(DrawDescription, roughness),
                offsetof(DrawDescription, x), offsetof(DrawDescription, y), offsetof(DrawDescription, draws),
                offsetof(DrawDescription, uniforms), sizeof(DrawUniforms), offsetof(DrawUniforms, clear_colour));
    std::printf("// The moon's dynamic cube map (DynamicMap), at DESCRIPTION.dynamic: its numbers, and its 14 matrices from\n"
                "// `matrices` on (moon_view, face_projection, face_view[6], face_texture[6]).\n"
                "export const DYNAMIC = {at: %zu, size: %zu, faces: %zu, hdr: %zu, moonFaces: %zu, matrices: %zu};\n",
                offsetof(DrawDescription, dynamic), offsetof(DynamicMap, size), offsetof(DynamicMap, faces),
                offsetof(DynamicMap, hdr), offsetof(DynamicMap, moon_faces), offsetof(DynamicMap, moon_view));
    std::printf("export const DRAW_CALL = {bytes: %zu, mode: %zu, plain: %zu, glossy: %zu, textures: %zu, room: %zu};\n",
                sizeof(DrawCall), offsetof(DrawCall, mode), offsetof(DrawCall, plain), offsetof(DrawCall, glossy),
                offsetof(DrawCall, textures), offsetof(DrawCall, room));
    shader_constants("MODE", "MODE_");
    std::printf("export const MODE_COUNT = %d;\n", int(LookupMode::Dfg) + 1);
    shader_constants("TONEMAP", "TONEMAP_");
    shader_constants("VIEW", "VIEW_");
    std::printf("export const TEXTURE_UNIT = {CUBE_MAP: %d, NORMAL_MAP: %d, GLOSSY: %d, DFG: %d, DYNAMIC: %d};\n",
                int(TextureUnit::CubeMap), int(TextureUnit::NormalMap), int(TextureUnit::Glossy), int(TextureUnit::Dfg),
                int(TextureUnit::Dynamic));
    std::printf("export const BINDING = {");
    for (std::size_t i = 0; i < std::size(kWgslBindings); ++i)
        std::printf("%s%s: %d", i ? ", " : "", kWgslBindings[i].name, kWgslBindings[i].binding);
    std::printf("};\n");
    std::printf("export const QUAD = [");
    for (std::size_t i = 0; i < std::size(kBackgroundQuad); ++i) std::printf("%s%g", i ? ", " : "", double(kBackgroundQuad[i]));
    std::printf("];\n");
    std::printf("export const GLOSSY_LEVELS = %d;\n", kGlossyLevels);
    std::printf("export const DFG_SIZE = %d;  // part 6's DFG table, texels a side (core/lighting.hpp)\n", kDfgSize);
    std::printf("// The glossy map's level 0 size and the GGX samples per texel of each level (core/draw.hpp).\n"
                "export const GLOSSY = {baseSize: %d, samples: [", kGlossyBaseSize);
    for (int level = 0; level < kGlossyLevels; ++level) std::printf("%s%d", level ? ", " : "", kGlossySamples[level]);
    std::printf("]};\n");
    std::printf("// The levels the picture check draws the reference at too (core/compare.hpp).\nexport const FAIR_SUBDIVISIONS = [");
    for (std::size_t i = 0; i < std::size(kFairSubdivisions); ++i) std::printf("%s%d", i ? ", " : "", kFairSubdivisions[i]);
    std::printf("];\n");
    // The parts (indexed by number: PARTS[0] is none), the face view's legend (face_label and
    // face_view_colour, GL order) and the sphere's triangles per subdivision level.
    std::printf("export const PARTS = [null");
    for (int part = 1; part <= kPartCount; ++part)
        std::printf(", {label: '%s', title: '%s'}", part_label(Part(part)), part_title(Part(part)));
    std::printf("];\nexport const FACES = [");
    for (int face = 0; face < kFaceCount; ++face) {
        const glm::vec3 colour = face_view_colour(face);
        std::printf("%s{label: '%s', colour: '#", face ? ", " : "", face_label(Face(face)));
        for (int c = 0; c < 3; ++c) std::printf("%02x", int(std::lround(std::clamp(colour[c], 0.0f, 1.0f) * 255.0f)));
        std::printf("'}");
    }
    std::printf("];\n// The views by name, each with the parts that have it (view_allowed).\nexport const VIEWS = {");
    for (int view = 0; view <= int(View::Uv); ++view) {
        std::printf("%s%s: [", view ? ", " : "", view_name(View(view)));
        const char* comma = "";
        for (int part = 1; part <= kPartCount; ++part)
            if (view_allowed(View(view), Part(part))) std::printf("%s%d", comma, part), comma = ", ";
        std::printf("]");
    }
    std::printf("};\nexport const TRIANGLES = [");
    for (int level = kMinSubdivisions; level <= kMaxSubdivisions; ++level)
        std::printf("%s%d", level ? ", " : "", sphere_triangle_count(level));
    std::printf("];\n");
    std::printf("// Part 6's materials (core/lighting.hpp), as the options' values.\nexport const PRESETS = {");
    for (std::size_t i = 0; i < std::size(kMaterialPresets); ++i) {
        const MaterialPreset& preset = kMaterialPresets[i];
        std::printf("%s%s: {'base-color': '%s,%s,%s', metallic: '%s', roughness: '%s'}", i ? ", " : "", preset.name,
                    format_number(preset.base_color.r).c_str(), format_number(preset.base_color.g).c_str(),
                    format_number(preset.base_color.b).c_str(), format_number(preset.metallic).c_str(),
                    format_number(preset.roughness).c_str());
    }
    std::printf("};\n");
    std::printf("export const VIEWER_KEY = {ORBIT_LEFT: %d, ORBIT_RIGHT: %d, ORBIT_UP: %d, ORBIT_DOWN: %d, ZOOM_IN: %d, "
                "ZOOM_OUT: %d};\n",
                int(ViewerKey::OrbitLeft), int(ViewerKey::OrbitRight), int(ViewerKey::OrbitUp),
                int(ViewerKey::OrbitDown), int(ViewerKey::ZoomIn), int(ViewerKey::ZoomOut));
}

}  // namespace

int main(int argc, char** argv) {
    if (argc > 1 && std::strcmp(argv[1], "--module") == 0)
        module();
    else if (argc > 2 && std::strcmp(argv[1], "--first-modes") == 0)
        return first_modes(std::atoi(argv[2]));
    else
        head_json();
    return 0;
}

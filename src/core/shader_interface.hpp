// What the shaders share with the core, declared once: the constants of shaders/envmap.frag and its
// WebGPU twin shaders/envmap.wgsl (MODE_*, TONEMAP_*, VIEW_*) with the core's values, the fields of
// envmap.wgsl's `struct Uniforms` (core/draw.hpp's DrawUniforms, copied as bytes), the GLSL uniforms
// the GL renderer sets, and the helpers both languages define. tests/core/shader_twins_test.cpp reads
// the three shader files and checks them against these tables, naming any constant, field, uniform
// or helper that drifted. Platform-free.
#pragma once

#include <cstddef>
#include <cstdint>

#include "draw.hpp"
#include "frame.hpp"

namespace envmap {

struct ShaderConstant {
    const char* name;  // as both shader files spell it
    int value;
};
// The lookups (LookupMode), part 6's lighting (Lighting; its DFG view is MODE_DFG), the tone maps
// (Tonemap; NONE is "shown as stored") and the views (View).
inline constexpr ShaderConstant kShaderConstants[] = {
    {"MODE_NORMAL", int(LookupMode::Normal)},
    {"MODE_BACKGROUND", int(LookupMode::Background)},
    {"MODE_MIRROR", int(LookupMode::Mirror)},
    {"MODE_BUMP_MIRROR", int(LookupMode::BumpMirror)},
    {"MODE_GLASS", int(LookupMode::Glass)},
    {"MODE_LIT", int(LookupMode::Lit)},
    {"MODE_DFG", int(LookupMode::Dfg)},
    {"DFG_SIZE", kDfgSize},
    {"LIGHTING_BOTH", int(Lighting::Both)},
    {"LIGHTING_DIFFUSE", int(Lighting::Diffuse)},
    {"LIGHTING_SPECULAR", int(Lighting::Specular)},
    {"TONEMAP_NONE", 0},
    {"TONEMAP_ACES", int(Tonemap::Aces)},
    {"TONEMAP_REINHARD", int(Tonemap::Reinhard)},
    {"TONEMAP_CLAMP", int(Tonemap::Clamp)},
    {"VIEW_SHADED", int(View::Shaded)},
    {"VIEW_DIRECTION", int(View::Direction)},
    {"VIEW_FACE", int(View::Face)},
    {"VIEW_UV", int(View::Uv)},
};

// One field of DrawUniforms as envmap.wgsl's `struct Uniforms` declares it, in order, with its byte
// offset in the C++ struct (which WGSL's alignment rules must give too).
struct UniformField {
    const char* name;
    const char* wgsl_type;
    std::size_t offset;
};
inline constexpr UniformField kUniformFields[] = {
    {"view", "mat4x4<f32>", offsetof(DrawUniforms, view)},
    {"projection", "mat4x4<f32>", offsetof(DrawUniforms, projection)},
    {"texture_matrix", "mat4x4<f32>", offsetof(DrawUniforms, texture_matrix)},
    {"eye", "vec4<f32>", offsetof(DrawUniforms, eye)},
    {"ior", "vec4<f32>", offsetof(DrawUniforms, ior)},
    {"clear_colour", "vec4<f32>", offsetof(DrawUniforms, clear_colour)},
    {"exposure", "f32", offsetof(DrawUniforms, exposure)},
    {"tonemap", "i32", offsetof(DrawUniforms, tonemap)},
    {"decode_srgb", "i32", offsetof(DrawUniforms, decode_srgb)},
    {"sphere_view", "i32", offsetof(DrawUniforms, sphere_view)},
    {"background_view", "i32", offsetof(DrawUniforms, background_view)},
    {"glossy_lod", "f32", offsetof(DrawUniforms, glossy_lod)},
    {"lighting", "i32", offsetof(DrawUniforms, lighting)},
    {"roughness", "f32", offsetof(DrawUniforms, roughness)},
    {"material", "vec4<f32>", offsetof(DrawUniforms, material)},
    {"irradiance", "array<vec4<f32>, 9>", offsetof(DrawUniforms, irradiance)},
    {"room_min", "vec4<f32>", offsetof(DrawUniforms, room_min)},
    {"room_max", "vec4<f32>", offsetof(DrawUniforms, room_max)},
    {"probe", "vec4<f32>", offsetof(DrawUniforms, probe)},
};

// A GLSL uniform that the GL renderer (src/gl/renderer.cpp) sets, as the shader declares it.
struct GlslUniform {
    const char* name;
    const char* type;
};
// envmap.vert's: the sphere's model, view and projection, and the background's M_tex; in MODE_LIT
// (part 6's own vertex stage) the eye, E(n) / pi, the DFG table, the roughness where it is read
// and the material.
inline constexpr GlslUniform kEnvmapVertUniforms[] = {
    {"u_model", "mat4"}, {"u_view", "mat4"},           {"u_projection", "mat4"}, {"u_texture_matrix", "mat4"},
    {"u_eye", "vec3"},   {"u_irradiance", "vec3"},     {"u_dfg", "sampler2D"},   {"u_roughness", "float"},
    {"u_base_color", "vec3"}, {"u_metallic", "float"}, {"u_lighting", "int"},
};
// envmap.frag's (u_glossy and u_glossy_lod under GLOSSY, u_ior and u_fresnel in MODE_GLASS only,
// u_dfg in MODE_DFG; u_tonemap, u_exposure, u_decode_srgb
// and u_debug_view are constants under PLAIN; the room's three under ROOM).
inline constexpr GlslUniform kEnvmapFragUniforms[] = {
    {"u_cube_map", "samplerCube"}, {"u_normal_map", "sampler2D"}, {"u_eye", "vec3"},
    {"u_glossy", "samplerCube"},   {"u_glossy_lod", "float"},     {"u_ior", "vec3"},
    {"u_fresnel", "float"},        {"u_dfg", "sampler2D"},
    {"u_tonemap", "int"},          {"u_exposure", "float"},       {"u_decode_srgb", "bool"},
    {"u_debug_view", "int"},
    {"u_room_min", "vec3"},        {"u_room_max", "vec3"},        {"u_probe", "vec3"},
};
// prefilter.frag's.
inline constexpr GlslUniform kPrefilterUniforms[] = {
    {"u_cube_map", "samplerCube"}, {"u_roughness", "float"}, {"u_source_size", "float"},
    {"u_min_lod", "float"},        {"u_samples", "int"},
};

// envmap.wgsl's bindings, all in group 0 (web/webgpu.js makes its bind group from these).
struct WgslBinding {
    const char* name;
    int binding;
};
inline constexpr WgslBinding kWgslBindings[] = {
    {"u", 0}, {"cube_sampler", 1}, {"cube_map", 2}, {"normal_sampler", 3}, {"normal_map", 4},
    {"glossy_sampler", 5}, {"glossy_map", 6}, {"dfg_map", 7},
};

// The functions that prefilter.frag and its twin prefilter.wgsl both define.
inline constexpr const char* kPrefilterHelpers[] = {"hammersley"};

// The functions that envmap.frag and envmap.wgsl both define, by the same name.
inline constexpr const char* kSharedHelpers[] = {
    "rotate_to_normal", "spherical_uv", "cube_face", "seen", "environment", "tone_map", "through_ball", "schlick",
    "dfg_coordinates", "irradiance_sh", "shade_lit", "toward", "exit_point", "environment_from",
};

}  // namespace envmap

#include "draw.hpp"

#include <algorithm>
#include <cmath>

namespace envmap {

LookupMode sphere_mode(const Frame& frame, bool has_normal_map) {
    switch (frame.part) {
        case Part::Sphere: case Part::Background: return LookupMode::Normal;
        case Part::Mirror: return LookupMode::Mirror;
        case Part::BumpMirror: return has_normal_map ? LookupMode::BumpMirror : LookupMode::Mirror;
        case Part::Glass: return LookupMode::Glass;
        case Part::Lit: return LookupMode::Lit;
    }
    return LookupMode::Normal;
}

namespace {

// Part 6 lights in linear values and always shows the result through the exposure, the tone map
// and the sRGB encoding: an 8-bit environment is decoded at every lookup, and where it would be
// shown as stored (no tone map asked for) the clamp is its tone map, so that its background is as
// stored. The DFG view draws the table over the frame with the quad, alone.
// Out of line: the page's first frame (parts 1-5) does not run it (web/split.mjs moves it).
[[gnu::noinline]] void describe_lighting(const Frame& frame, bool hdr_environment, const Sh9* radiance,
                                         DrawDescription& draw) {
    DrawUniforms& u = draw.uniforms;
    u.decode_srgb = hdr_environment ? 0 : 1;
    u.tonemap = std::int32_t(frame.tonemap == Tonemap::Auto && !hdr_environment ? Tonemap::Clamp : effective_tonemap(frame));
    u.lighting = std::int32_t(frame.lighting);
    u.roughness = frame.roughness;
    u.material = glm::vec4(frame.base_color, frame.metallic);
    if (radiance) {
        const Sh9 coefficients = irradiance_over_pi(*radiance, frame.sh_window);
        for (int k = 0; k < kShCount; ++k) u.irradiance[k] = glm::vec4(glm::vec3(coefficients[k]), 0.0f);
    }
    DrawCall& sphere = draw.draws[kSphereDraw];
    sphere.plain = draw.draws[kBackgroundDraw].plain = 0;
    sphere.textures |= texture_bit(TextureUnit::Dfg);
    if (frame.lighting == Lighting::Dfg) {  // shown as stored: no tone map, no decoding
        sphere = DrawCall{LookupMode::Dfg, 1, 0, texture_bit(TextureUnit::Dfg)};
        draw.draw_count = 1;
        draw.roughness = 0.0f;
        u.tonemap = u.decode_srgb = 0;
    }
}

}  // namespace

namespace {

// Box projection: every lookup made from a point (part 1's, by the normal, is not). Out of line:
// only a frame with a room runs it.
[[gnu::noinline]] void describe_room(const Frame& frame, DrawDescription& draw) {
    DrawCall& sphere = draw.draws[kSphereDraw];
    sphere.room = sphere.mode != LookupMode::Normal && sphere.mode != LookupMode::Dfg ? 1 : 0;
    draw.draws[kBackgroundDraw].room = 1;
    draw.uniforms.room_min = glm::vec4(frame.room.min, 1.0f);
    draw.uniforms.room_max = glm::vec4(frame.room.max, 1.0f);
    draw.uniforms.probe = glm::vec4(frame.probe, 1.0f);
}

}  // namespace

DrawDescription describe_draw(const Frame& frame, bool hdr_environment, bool has_normal_map, ClipDepth depth,
                              const Sh9* radiance) {
    DrawDescription draw;
    DrawCall& sphere = draw.draws[kSphereDraw];
    DrawCall& background = draw.draws[kBackgroundDraw];
    sphere.mode = sphere_mode(frame, has_normal_map);
    background.mode = LookupMode::Background;
    draw.draw_count = frame.part != Part::Sphere ? 2 : 1;
    draw.width = frame.width;
    draw.height = frame.height;
    draw.subdivisions = frame.subdivisions;
    draw.mipmaps = frame.mipmaps ? 1 : 0;

    DrawUniforms& u = draw.uniforms;
    u.view = frame.camera.view();
    u.projection = frame.camera.projection(float(frame.width) / float(frame.height), depth);
    u.texture_matrix = texture_matrix(u.view, u.projection);  // from the inverse of this projection
    u.eye = glm::vec4(frame.camera.eye, 1.0f);
    // eta - S, eta, eta + S; the options keep eta - S >= 1 (up to rounding, cut off here).
    u.ior = glm::vec4(std::max(1.0f, frame.ior - frame.dispersion), frame.ior, frame.ior + frame.dispersion,
                      frame.fresnel ? 1.0f : 0.0f);
    u.clear_colour = glm::vec4(frame.clear_colour, 1.0f);
    // pow, not exp2: the page's build takes pow from the browser's Math (exp2f would pull libm's
    // bitcode into the link after LTO, which Emscripten 3.1.6 refuses).
    u.exposure = std::pow(2.0f, frame.exposure);
    // The tone map (TONEMAP_NONE, 0, where the values are shown as stored); an 8-bit environment
    // that is tone mapped is decoded from sRGB at each lookup first.
    const bool mapped = tone_mapped(frame, hdr_environment);
    u.tonemap = mapped ? std::int32_t(effective_tonemap(frame)) : 0;
    u.decode_srgb = mapped && !hdr_environment ? 1 : 0;
    // The debug view: uv only where the normal map is drawn, else the shaded picture.
    const auto shown = [&](LookupMode mode) {
        return std::int32_t(frame.view == View::Uv && mode != LookupMode::BumpMirror ? View::Shaded : frame.view);
    };
    u.sphere_view = shown(sphere.mode);
    u.background_view = shown(LookupMode::Background);
    const auto plain = [&](std::int32_t view) { return u.tonemap == 0 && !u.decode_srgb && view == 0 ? 1 : 0; };
    sphere.plain = plain(u.sphere_view);
    background.plain = plain(u.background_view);

    // The textures: the sphere's lookups read the environment, or with roughness its glossy copy;
    // part 4's bumps read the normal map too.
    if (glossy(frame)) {
        sphere.glossy = 1;
        draw.roughness = frame.roughness;
        u.glossy_lod = frame.roughness * float(kGlossyLevels - 1);
    }
    sphere.textures = texture_bit(sphere.glossy ? TextureUnit::Glossy : TextureUnit::CubeMap) |
                      (sphere.mode == LookupMode::BumpMirror ? texture_bit(TextureUnit::NormalMap) : 0);
    background.textures = texture_bit(TextureUnit::CubeMap);
    if (frame.part == Part::Lit) describe_lighting(frame, hdr_environment, radiance, draw);
    if (frame.room.on) describe_room(frame, draw);
    return draw;
}

}  // namespace envmap

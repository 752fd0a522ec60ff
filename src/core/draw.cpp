#include "draw.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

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

// The moon: its dynamic cube map's cameras, and the sphere's exact lookups read from that map
// (part 1's and 2's sphere, by the normal, do not reflect). Out of line: only a frame with a moon
// runs it.
[[gnu::noinline]] void describe_moon(const Frame& frame, bool hdr_environment, ClipDepth depth, DrawDescription& draw) {
    DrawCall& sphere = draw.draws[kSphereDraw];
    if (sphere.mode == LookupMode::Dfg || drawn_as_grid(frame)) return;  // the table over the frame alone; the grid
    DynamicMap& dynamic = draw.dynamic;
    dynamic.size = frame.dynamic_size;
    dynamic.faces = frame.dynamic_faces;
    dynamic.hdr = hdr_environment ? 1 : 0;
    const Moon& moon = frame.moon;
    const glm::mat4 placing = glm::scale(glm::translate(glm::mat4(1.0f), moon.centre), glm::vec3(moon.radius));
    dynamic.moon_view = draw.uniforms.view * placing;
    // The moon's nearest point is more than 1 from the origin (validate_scene keeps it off the sphere).
    const float near = 0.5f, far = glm::length(moon.centre) + moon.radius + 1.0f, fovy = glm::radians(90.0f);
    dynamic.face_projection = depth == ClipDepth::ZeroToOne ? glm::perspectiveRH_ZO(fovy, 1.0f, near, far)
                                                            : glm::perspectiveRH_NO(fovy, 1.0f, near, far);
    // A face's window row j must be its t row j: GL's row 0 is NDC y = -1, WebGPU's (ZeroToOne)
    // is y = +1, so there the face's t runs down NDC y (and the moon's triangles turn clockwise).
    if (depth == ClipDepth::ZeroToOne) dynamic.face_projection[1][1] = -dynamic.face_projection[1][1];
    for (int face = 0; face < 6; ++face) {
        const glm::mat4 view = cube_face_view(face);
        dynamic.face_view[face] = view * placing;
        dynamic.face_texture[face] = texture_matrix(view, dynamic.face_projection);
        // The face's view is the pyramid x.m >= |x.s|, x.m >= |x.t|; the moon may be in it unless it
        // lies wholly outside one of the four sides (a conservative test).
        const auto [s, t, m] = cube_face_axes(face);
        bool seen = true;
        for (const glm::vec3& side : {m - s, m + s, m - t, m + t})
            seen = seen && glm::dot(moon.centre, glm::normalize(side)) >= -moon.radius;
        if (seen) dynamic.moon_faces |= 1 << face;
    }
    if (sphere.mode != LookupMode::Normal && !sphere.glossy)
        sphere.textures = (sphere.textures & ~texture_bit(TextureUnit::CubeMap)) | texture_bit(TextureUnit::Dynamic);
}

}  // namespace

CubeFaceAxes cube_face_axes(int face) {
    // The s axis, the t axis and the major axis of each face.
    static const signed char kAxes[6][3][3] = {
        {{0, 0, -1}, {0, -1, 0}, {1, 0, 0}},   // +X: (1, -tc, -sc)
        {{0, 0, 1}, {0, -1, 0}, {-1, 0, 0}},   // -X: (-1, -tc, sc)
        {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}},     // +Y: (sc, 1, tc)
        {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}},   // -Y: (sc, -1, -tc)
        {{1, 0, 0}, {0, -1, 0}, {0, 0, 1}},    // +Z: (sc, -tc, 1)
        {{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}},  // -Z: (-sc, -tc, -1)
    };
    const auto& a = kAxes[face];
    return {{a[0][0], a[0][1], a[0][2]}, {a[1][0], a[1][1], a[1][2]}, {a[2][0], a[2][1], a[2][2]}};
}

glm::mat4 cube_face_view(int face) {
    const CubeFaceAxes axes = cube_face_axes(face);
    glm::mat4 view(1.0f);
    for (int k = 0; k < 3; ++k) {  // glm is column-major: view[column][row]
        view[k][0] = axes.s[k];
        view[k][1] = axes.t[k];
        view[k][2] = -axes.major[k];
    }
    return view;
}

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
    if (frame.moon.on) describe_moon(frame, hdr_environment, depth, draw);
    return draw;
}

}  // namespace envmap

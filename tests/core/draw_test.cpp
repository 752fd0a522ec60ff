// describe_draw: one frame's draws for every renderer (the GL renderer and the page's WebGPU one).
// The modes per part, the projection for both clip depths, M_tex against eye rays worked out here
// from the camera's basis alone, the tone-map and view rules, and the byte layout the page reads.
#include <cmath>
#include <cstddef>
#include <cstring>
#include <utility>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "core/draw.hpp"

namespace envmap {
namespace {

Frame frame_of(Part part) {
    Frame frame;
    frame.part = part;
    return frame;
}

TEST(DescribeDraw, SphereModePerPart) {
    const struct {
        Part part;
        LookupMode with_normal_map, without_normal_map;
    } cases[] = {
        {Part::Sphere, LookupMode::Normal, LookupMode::Normal},
        {Part::Background, LookupMode::Normal, LookupMode::Normal},
        {Part::Mirror, LookupMode::Mirror, LookupMode::Mirror},
        {Part::BumpMirror, LookupMode::BumpMirror, LookupMode::Mirror},  // a flat normal map until it is there
        {Part::Glass, LookupMode::Glass, LookupMode::Glass},
        {Part::Lit, LookupMode::Lit, LookupMode::Lit},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(int(c.part));
        const Frame frame = frame_of(c.part);
        EXPECT_EQ(describe_draw(frame, false, true, ClipDepth::MinusOneToOne).draws[kSphereDraw].mode, c.with_normal_map);
        EXPECT_EQ(describe_draw(frame, false, false, ClipDepth::MinusOneToOne).draws[kSphereDraw].mode, c.without_normal_map);
        EXPECT_EQ(describe_draw(frame, true, false, ClipDepth::ZeroToOne).draws[kSphereDraw].mode, c.without_normal_map);
        EXPECT_EQ(sphere_mode(frame, true), c.with_normal_map);
        const DrawDescription d = describe_draw(frame, false, true, ClipDepth::ZeroToOne);
        EXPECT_EQ(d.draw_count, c.part == Part::Sphere ? 1 : 2) << "the background quad, unless part 1";
        EXPECT_EQ(d.draws[kBackgroundDraw].mode, LookupMode::Background);
    }
}

// The MODE values against the shader files: tests/core/shader_twins_test.cpp.

TEST(DescribeDraw, CopiesTheFramesSizesAndSwitches) {
    Frame frame = frame_of(Part::Glass);
    frame.width = 640, frame.height = 360, frame.subdivisions = 3, frame.mipmaps = true;
    frame.clear_colour = {0.25f, 0.5f, 0.75f};
    frame.camera.eye = {1.5f, -0.5f, 2.0f};
    const DrawDescription d = describe_draw(frame, false, true, ClipDepth::MinusOneToOne);
    EXPECT_EQ(d.width, 640);
    EXPECT_EQ(d.height, 360);
    EXPECT_EQ(d.subdivisions, 3);
    EXPECT_EQ(d.mipmaps, 1);
    frame.mipmaps = false;
    EXPECT_EQ(describe_draw(frame, false, true, ClipDepth::MinusOneToOne).mipmaps, 0);
    EXPECT_EQ(d.uniforms.clear_colour, glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
    EXPECT_EQ(glm::vec3(d.uniforms.eye), frame.camera.eye);
    EXPECT_EQ(d.uniforms.view, frame.camera.view());
    EXPECT_EQ(d.uniforms.projection, frame.camera.projection(640.0f / 360.0f));
    EXPECT_EQ(d.uniforms.texture_matrix, texture_matrix(frame.camera.view(), frame.camera.projection(640.0f / 360.0f)));
}

TEST(DescribeDraw, IorAndFresnel) {
    Frame frame = frame_of(Part::Glass);
    frame.ior = 1.5f, frame.dispersion = 0.1f, frame.fresnel = true;
    glm::vec4 ior = describe_draw(frame, false, true, ClipDepth::ZeroToOne).uniforms.ior;
    EXPECT_FLOAT_EQ(ior.x, 1.4f);
    EXPECT_FLOAT_EQ(ior.y, 1.5f);
    EXPECT_FLOAT_EQ(ior.z, 1.6f);
    EXPECT_EQ(ior.w, 1.0f);
    frame.ior = 1.05f, frame.dispersion = 0.1f, frame.fresnel = false;  // eta - S below 1: cut off at 1
    ior = describe_draw(frame, false, true, ClipDepth::ZeroToOne).uniforms.ior;
    EXPECT_EQ(ior.x, 1.0f);
    EXPECT_FLOAT_EQ(ior.y, 1.05f);
    EXPECT_FLOAT_EQ(ior.z, 1.15f);
    EXPECT_EQ(ior.w, 0.0f);
}

// Clip-space depth of a point on the line of sight at eye distance `distance`.
float clip_depth(const glm::mat4& projection, float distance) {
    const glm::vec4 clip = projection * glm::vec4(0.0f, 0.0f, -distance, 1.0f);
    return clip.z / clip.w;
}

TEST(DescribeDraw, ProjectionForEitherDepthRange) {
    Camera camera;
    camera.near_plane = 0.25f, camera.far_plane = 20.0f;
    const glm::mat4 no = camera.projection(1.5f, ClipDepth::MinusOneToOne);
    const glm::mat4 zo = camera.projection(1.5f, ClipDepth::ZeroToOne);
    EXPECT_EQ(no, camera.projection(1.5f));  // GL's is the default
    EXPECT_NEAR(clip_depth(no, 0.25f), -1.0f, 1e-5f);
    EXPECT_NEAR(clip_depth(no, 20.0f), 1.0f, 1e-5f);
    EXPECT_NEAR(clip_depth(zo, 0.25f), 0.0f, 1e-5f);
    EXPECT_NEAR(clip_depth(zo, 20.0f), 1.0f, 1e-5f);
    // x and y do not depend on the depth range.
    const glm::vec4 p(0.3f, -0.2f, -2.0f, 1.0f);
    const glm::vec4 a = no * p, b = zo * p;
    EXPECT_FLOAT_EQ(a.x, b.x);
    EXPECT_FLOAT_EQ(a.y, b.y);
    EXPECT_FLOAT_EQ(a.w, b.w);

    Frame frame;
    frame.camera = camera;
    frame.width = 600, frame.height = 400;
    EXPECT_EQ(describe_draw(frame, false, true, ClipDepth::ZeroToOne).uniforms.projection, zo);
    EXPECT_EQ(describe_draw(frame, false, true, ClipDepth::MinusOneToOne).uniforms.projection, no);
}

// The world direction of the eye ray through NDC (x, y), from the camera's basis alone.
glm::dvec3 expected_ray(const Camera& camera, double aspect, double x, double y) {
    const glm::dvec3 eye(camera.eye), target(camera.target), up(camera.up);
    const glm::dvec3 forward = glm::normalize(target - eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, up));
    const glm::dvec3 true_up = glm::cross(right, forward);
    const double half = std::tan(double(camera.fovy_degrees) * 3.14159265358979323846 / 360.0);
    return glm::normalize(forward + x * half * aspect * right + y * half * true_up);
}

TEST(DescribeDraw, TextureMatrixGivesTheSameRaysForBothDepthRanges) {
    Frame frame = frame_of(Part::Background);
    frame.camera.eye = {-1.2f, 0.8f, 2.5f};
    frame.camera.target = {0.1f, -0.2f, 0.3f};
    frame.camera.up = {0.1f, 1.0f, 0.05f};
    frame.camera.fovy_degrees = 60.0f;
    frame.width = 800, frame.height = 500;
    const double aspect = 800.0 / 500.0;
    const glm::mat4 m_no = describe_draw(frame, false, true, ClipDepth::MinusOneToOne).uniforms.texture_matrix;
    const glm::mat4 m_zo = describe_draw(frame, false, true, ClipDepth::ZeroToOne).uniforms.texture_matrix;
    for (float x : {-1.0f, 1.0f}) {
        for (float y : {-1.0f, 1.0f}) {
            SCOPED_TRACE(testing::Message() << "corner " << x << ", " << y);
            const glm::dvec3 expected = expected_ray(frame.camera, aspect, x, y);
            // The near plane (-1 in GL's range, 0 in WebGPU's), the background quad's depth (0.999,
            // in front of the far plane) and the far plane itself (1 in both): one ray through the pixel.
            for (const auto& [m, near] : {std::pair{&m_no, -1.0f}, std::pair{&m_zo, 0.0f}}) {
                for (float z : {near, 0.999f, 1.0f}) {
                    SCOPED_TRACE(testing::Message() << "z " << z);
                    const glm::vec4 d = *m * glm::vec4(x, y, z, 1.0f);
                    EXPECT_EQ(d.w, 0.0f);
                    const glm::dvec3 ray = glm::normalize(glm::dvec3(d));
                    EXPECT_NEAR(ray.x, expected.x, 2e-5);
                    EXPECT_NEAR(ray.y, expected.y, 2e-5);
                    EXPECT_NEAR(ray.z, expected.z, 2e-5);
                }
            }
        }
    }
}

TEST(DescribeDraw, ToneMapAndDecodeRules) {
    Frame frame = frame_of(Part::Mirror);
    // 8-bit, EV 0, auto: shown as stored.
    DrawUniforms u = describe_draw(frame, false, true, ClipDepth::MinusOneToOne).uniforms;
    EXPECT_EQ(u.tonemap, 0);
    EXPECT_EQ(u.decode_srgb, 0);
    // HDR, auto: ACES, no decoding (half floats are linear already).
    u = describe_draw(frame, true, true, ClipDepth::MinusOneToOne).uniforms;
    EXPECT_EQ(u.tonemap, int(Tonemap::Aces));
    EXPECT_EQ(u.decode_srgb, 0);
    // 8-bit with a tone map asked for: decoded first.
    frame.tonemap = Tonemap::Reinhard;
    u = describe_draw(frame, false, true, ClipDepth::MinusOneToOne).uniforms;
    EXPECT_EQ(u.tonemap, int(Tonemap::Reinhard));
    EXPECT_EQ(u.decode_srgb, 1);
    u = describe_draw(frame, true, true, ClipDepth::ZeroToOne).uniforms;
    EXPECT_EQ(u.tonemap, int(Tonemap::Reinhard));
    EXPECT_EQ(u.decode_srgb, 0);
    // 8-bit with an exposure and auto: ACES, decoded.
    frame.tonemap = Tonemap::Auto;
    frame.exposure = 1.0f;
    u = describe_draw(frame, false, true, ClipDepth::MinusOneToOne).uniforms;
    EXPECT_EQ(u.tonemap, int(Tonemap::Aces));
    EXPECT_EQ(u.decode_srgb, 1);
    frame.tonemap = Tonemap::Clamp;
    EXPECT_EQ(describe_draw(frame, false, true, ClipDepth::MinusOneToOne).uniforms.tonemap, int(Tonemap::Clamp));
}

TEST(DescribeDraw, Exposure) {
    Frame frame = frame_of(Part::Mirror);
    for (const auto& [ev, factor] : {std::pair{0.0f, 1.0f}, {1.0f, 2.0f}, {-2.0f, 0.25f}}) {
        frame.exposure = ev;
        EXPECT_FLOAT_EQ(describe_draw(frame, true, true, ClipDepth::ZeroToOne).uniforms.exposure, factor) << ev;
    }
}

TEST(DescribeDraw, ViewRules) {
    for (View view : {View::Shaded, View::Direction, View::Face}) {
        for (Part part : {Part::Sphere, Part::Background, Part::Mirror, Part::BumpMirror, Part::Glass}) {
            Frame frame = frame_of(part);
            frame.view = view;
            const DrawUniforms u = describe_draw(frame, false, true, ClipDepth::MinusOneToOne).uniforms;
            EXPECT_EQ(u.sphere_view, int(view));
            EXPECT_EQ(u.background_view, int(view));
        }
    }
    // uv: shown only by the bumpy mirror's sphere; the background and every other sphere are shaded.
    Frame frame = frame_of(Part::BumpMirror);
    frame.view = View::Uv;
    DrawUniforms u = describe_draw(frame, false, true, ClipDepth::MinusOneToOne).uniforms;
    EXPECT_EQ(u.sphere_view, int(View::Uv));
    EXPECT_EQ(u.background_view, int(View::Shaded));
    u = describe_draw(frame, false, false, ClipDepth::MinusOneToOne).uniforms;  // drawn as part 3
    EXPECT_EQ(u.sphere_view, int(View::Shaded));
    for (Part part : {Part::Sphere, Part::Background, Part::Mirror, Part::Glass}) {
        frame.part = part;
        u = describe_draw(frame, false, true, ClipDepth::ZeroToOne).uniforms;
        EXPECT_EQ(u.sphere_view, int(View::Shaded)) << int(part);
        EXPECT_EQ(u.background_view, int(View::Shaded)) << int(part);
    }
}

// Glossy: the sphere of parts 3-5 with a roughness above 0 reads the glossy map at roughness * 6;
// each draw names the textures it samples.
TEST(DescribeDraw, GlossyDrawsAndTheTexturesEachSamples) {
    const int cube = texture_bit(TextureUnit::CubeMap), normal = texture_bit(TextureUnit::NormalMap),
              glossy = texture_bit(TextureUnit::Glossy);
    for (Part part : {Part::Sphere, Part::Background, Part::Mirror, Part::BumpMirror, Part::Glass}) {
        SCOPED_TRACE(int(part));
        Frame frame = frame_of(part);
        frame.roughness = 0.5f;
        const bool reflects = part == Part::Mirror || part == Part::BumpMirror || part == Part::Glass;
        DrawDescription d = describe_draw(frame, false, true, ClipDepth::MinusOneToOne);
        EXPECT_EQ(d.draws[kSphereDraw].glossy, reflects ? 1 : 0);
        EXPECT_FLOAT_EQ(d.uniforms.glossy_lod, reflects ? 0.5f * (kGlossyLevels - 1) : 0.0f);
        EXPECT_FLOAT_EQ(d.roughness, reflects ? 0.5f : 0.0f);
        EXPECT_EQ(d.draws[kSphereDraw].textures, (reflects ? glossy : cube) | (part == Part::BumpMirror ? normal : 0));
        EXPECT_EQ(d.draws[kBackgroundDraw].textures, cube);
        EXPECT_EQ(d.draws[kBackgroundDraw].glossy, 0) << "the background is never glossy";
        frame.roughness = 0.0f;
        d = describe_draw(frame, false, false, ClipDepth::ZeroToOne);  // part 4 before its normal map: part 3
        EXPECT_EQ(d.draws[kSphereDraw].glossy, 0);
        EXPECT_EQ(d.draws[kSphereDraw].textures, cube);
    }
}

// PLAIN: shaded and shown as stored, for each draw on its own.
TEST(DescribeDraw, PlainRules) {
    Frame frame = frame_of(Part::Mirror);
    DrawDescription d = describe_draw(frame, false, true, ClipDepth::MinusOneToOne);
    EXPECT_EQ(d.draws[kSphereDraw].plain, 1);
    EXPECT_EQ(d.draws[kBackgroundDraw].plain, 1);
    EXPECT_EQ(describe_draw(frame, true, true, ClipDepth::ZeroToOne).draws[kSphereDraw].plain, 0);  // HDR: ACES
    frame.exposure = 1.0f;  // 8-bit, EV +1: tone mapped and decoded
    d = describe_draw(frame, false, true, ClipDepth::MinusOneToOne);
    EXPECT_EQ(d.draws[kSphereDraw].plain, 0);
    EXPECT_EQ(d.draws[kBackgroundDraw].plain, 0);
    frame = frame_of(Part::BumpMirror);
    frame.view = View::Uv;  // the sphere shows its uv, the background stays shaded
    d = describe_draw(frame, false, true, ClipDepth::MinusOneToOne);
    EXPECT_EQ(d.draws[kSphereDraw].plain, 0);
    EXPECT_EQ(d.draws[kBackgroundDraw].plain, 1);
    frame.view = View::Face;
    EXPECT_EQ(describe_draw(frame, false, true, ClipDepth::MinusOneToOne).draws[kBackgroundDraw].plain, 0);
}

// Part 6: always linear, always shown through a tone map (an 8-bit environment decoded, clamped and
// encoded where none is asked for); the material, the roughness and the irradiance's coefficients
// (the window applied) in the uniforms; the DFG table sampled; lighting=dfg draws the table alone.
TEST(DescribeDraw, PartSixLightsInLinearValues) {
    Frame frame = frame_of(Part::Lit);
    frame.base_color = {0.25f, 0.5f, 0.75f};
    frame.metallic = 0.4f;
    frame.roughness = 0.3f;
    frame.lighting = Lighting::Specular;
    Sh9 radiance{};
    for (int k = 0; k < kShCount; ++k) radiance[k] = glm::dvec3(k + 1.0, 2.0 * k, -1.0);
    DrawDescription d = describe_draw(frame, false, true, ClipDepth::MinusOneToOne, &radiance);
    EXPECT_EQ(d.uniforms.decode_srgb, 1);
    EXPECT_EQ(d.uniforms.tonemap, int(Tonemap::Clamp));
    EXPECT_EQ(d.draws[kSphereDraw].plain, 0);
    EXPECT_EQ(d.draws[kBackgroundDraw].plain, 0);
    EXPECT_EQ(describe_draw(frame, true, true, ClipDepth::MinusOneToOne).uniforms.tonemap, int(Tonemap::Aces));
    EXPECT_EQ(describe_draw(frame, true, true, ClipDepth::MinusOneToOne).uniforms.decode_srgb, 0);
    EXPECT_EQ(d.uniforms.material, glm::vec4(0.25f, 0.5f, 0.75f, 0.4f));
    EXPECT_FLOAT_EQ(d.uniforms.roughness, 0.3f);
    EXPECT_EQ(d.uniforms.lighting, int(Lighting::Specular));
    EXPECT_EQ(d.draws[kSphereDraw].glossy, 1);
    EXPECT_EQ(d.draws[kSphereDraw].textures, texture_bit(TextureUnit::Glossy) | texture_bit(TextureUnit::Dfg));
    // A_l / pi = 1, 2/3, 1/4 by band; Hanning weighs them 1, 0.75, 0.25 more.
    const double band[kShCount] = {1, 2.0 / 3, 2.0 / 3, 2.0 / 3, 0.25, 0.25, 0.25, 0.25, 0.25};
    for (int k = 0; k < kShCount; ++k) EXPECT_FLOAT_EQ(d.uniforms.irradiance[k].x, float((k + 1.0) * band[k])) << k;
    frame.sh_window = ShWindow::Hanning;
    d = describe_draw(frame, false, true, ClipDepth::MinusOneToOne, &radiance);
    EXPECT_FLOAT_EQ(d.uniforms.irradiance[2].y, float(4.0 * 2.0 / 3 * 0.75));
    EXPECT_FLOAT_EQ(d.uniforms.irradiance[8].z, float(-1.0 * 0.25 * 0.25));
    // No coefficients yet: no diffuse light.
    EXPECT_EQ(describe_draw(frame, false, true, ClipDepth::MinusOneToOne).uniforms.irradiance[0], glm::vec4(0.0f));

    frame.lighting = Lighting::Dfg;
    d = describe_draw(frame, false, true, ClipDepth::MinusOneToOne, &radiance);
    ASSERT_EQ(d.draw_count, 1);
    EXPECT_EQ(d.draws[kSphereDraw].mode, LookupMode::Dfg);
    EXPECT_EQ(d.draws[kSphereDraw].textures, texture_bit(TextureUnit::Dfg));
    EXPECT_EQ(d.draws[kSphereDraw].glossy, 0);
}

TEST(DescribeDraw, ByteLayoutOfTheUniforms) {
    EXPECT_EQ(sizeof(DrawUniforms), 480u);
    EXPECT_EQ(offsetof(DrawUniforms, view), 0u);
    EXPECT_EQ(offsetof(DrawUniforms, projection), 64u);
    EXPECT_EQ(offsetof(DrawUniforms, texture_matrix), 128u);
    EXPECT_EQ(offsetof(DrawUniforms, eye), 192u);
    EXPECT_EQ(offsetof(DrawUniforms, ior), 208u);
    EXPECT_EQ(offsetof(DrawUniforms, clear_colour), 224u);
    EXPECT_EQ(offsetof(DrawUniforms, exposure), 240u);
    EXPECT_EQ(offsetof(DrawUniforms, tonemap), 244u);
    EXPECT_EQ(offsetof(DrawUniforms, decode_srgb), 248u);
    EXPECT_EQ(offsetof(DrawUniforms, sphere_view), 252u);
    EXPECT_EQ(offsetof(DrawUniforms, background_view), 256u);
    EXPECT_EQ(offsetof(DrawUniforms, glossy_lod), 260u);
    EXPECT_EQ(offsetof(DrawUniforms, lighting), 264u);
    EXPECT_EQ(offsetof(DrawUniforms, roughness), 268u);
    EXPECT_EQ(offsetof(DrawUniforms, material), 272u);
    EXPECT_EQ(offsetof(DrawUniforms, irradiance), 288u);  // 9 x 16 bytes: WGSL's array<vec4<f32>, 9>
    EXPECT_EQ(offsetof(DrawUniforms, room_min), 432u);
    EXPECT_EQ(offsetof(DrawUniforms, room_max), 448u);
    EXPECT_EQ(offsetof(DrawUniforms, probe), 464u);
}

// The moon's dynamic cube map: each face's camera puts the face's (s, t) on NDC (x, y), with GL's
// major-axis table (the reference's cube_face_coordinates is its independent twin), in front of
// the camera; its background M_tex turns the NDC corner back into that direction.
TEST(DescribeDraw, TheDynamicMapsFaceCamerasAreGlsCubeFaces) {
    Frame frame;
    frame.moon = Moon{true, {2.0f, 0.5f, 1.0f}, 0.4f};
    for (const ClipDepth depth : {ClipDepth::MinusOneToOne, ClipDepth::ZeroToOne}) {
        const DrawDescription d = describe_draw(frame, false, true, depth);
        ASSERT_EQ(d.dynamic.size, 256);
        for (int face = 0; face < 6; ++face) {
            const glm::mat4 view = cube_face_view(face);
            for (const glm::vec2 st : {glm::vec2(0.5f, 0.5f), glm::vec2(0.1f, 0.8f), glm::vec2(0.9f, 0.3f)}) {
                const float sc = 2.0f * st.x - 1.0f, tc = 2.0f * st.y - 1.0f;
                // GL's table run backwards (the GL spec, 8.13: the major axis and its sc, tc).
                const glm::vec3 directions[6] = {{1, -tc, -sc}, {-1, -tc, sc}, {sc, 1, tc}, {sc, -1, -tc}, {sc, -tc, 1}, {-sc, -tc, -1}};
                const glm::vec4 clip = d.dynamic.face_projection * view * glm::vec4(directions[face], 1.0f);
                EXPECT_GT(clip.w, 0.0f) << face;
                EXPECT_NEAR(clip.x / clip.w, sc, 1e-5) << face;
                // WebGPU's window row 0 is NDC y = +1: there t runs down.
                EXPECT_NEAR(clip.y / clip.w, depth == ClipDepth::ZeroToOne ? -tc : tc, 1e-5) << face;
                const float y = depth == ClipDepth::ZeroToOne ? -tc : tc;
                const glm::vec3 back = glm::vec3(d.dynamic.face_texture[face] * glm::vec4(sc, y, 0.999f, 1.0f));
                EXPECT_NEAR(glm::dot(glm::normalize(back), glm::normalize(directions[face])), 1.0f, 1e-5) << face;
            }
            // The moon's placing: its centre lands where the face's camera sees the centre.
            const glm::vec4 centre = d.dynamic.face_view[face] * glm::vec4(0, 0, 0, 1);
            EXPECT_NEAR(glm::distance(glm::vec3(centre), glm::vec3(view * glm::vec4(frame.moon.centre, 1.0f))), 0.0f, 1e-5);
        }
    }
}

// The faces whose view the moon may be in: every face that a ray from the origin to a point of the
// moon lands on (the GL major-axis rule) is among them; a moon well inside one face's view is in
// that one alone.
TEST(DescribeDraw, TheMoonIsDrawnIntoTheFacesItIsSeenIn) {
    const auto face_of = [](const glm::vec3& d) {
        const glm::vec3 a = glm::abs(d);
        if (a.x >= a.y && a.x >= a.z) return d.x >= 0.0f ? 0 : 1;
        if (a.y >= a.z) return d.y >= 0.0f ? 2 : 3;
        return d.z >= 0.0f ? 4 : 5;
    };
    Frame frame;
    frame.camera.eye = {0.0f, 0.0f, 9.0f};
    frame.moon = Moon{true, {0.2f, -0.3f, 4.0f}, 0.5f};
    EXPECT_EQ(describe_draw(frame, false, true, ClipDepth::MinusOneToOne).dynamic.moon_faces, 1 << 4) << "+Z alone";
    for (const Moon& moon : {Moon{true, {2.0f, 2.1f, 0.3f}, 0.6f}, Moon{true, {-1.8f, 1.7f, -1.9f}, 0.4f},
                             Moon{true, {0.0f, -2.5f, 0.4f}, 0.9f}, Moon{true, {3.0f, 0.1f, -2.9f}, 1.0f}}) {
        frame.moon = moon;
        const int faces = describe_draw(frame, false, true, ClipDepth::MinusOneToOne).dynamic.moon_faces;
        int seen = 0;
        for (int i = 0; i < 4000; ++i) {  // points of the moon's surface, spread by the golden angle
            const float z = 1.0f - 2.0f * (i + 0.5f) / 4000.0f, r = std::sqrt(1.0f - z * z), phi = 2.39996323f * i;
            seen |= 1 << face_of(moon.centre + moon.radius * glm::vec3(r * std::cos(phi), r * std::sin(phi), z));
        }
        EXPECT_EQ(faces & seen, seen) << moon.centre.x << "," << moon.centre.y << "," << moon.centre.z;
        EXPECT_LT(__builtin_popcount(unsigned(faces)), 6) << "not every face";
    }
}

// Which draws read the dynamic map: the sphere's exact lookups of parts 3-6, not part 1's, not a
// glossy one, not the DFG table; without a moon, nothing.
TEST(DescribeDraw, TheMoonsMapIsReadByTheExactMirrorsAlone) {
    const auto reads_dynamic = [](const DrawDescription& d) {
        return (d.draws[kSphereDraw].textures & texture_bit(TextureUnit::Dynamic)) != 0;
    };
    Frame frame;
    EXPECT_EQ(describe_draw(frame, false, true, ClipDepth::MinusOneToOne).dynamic.size, 0);
    frame.moon = Moon{true, {2.0f, 0.5f, 1.0f}, 0.4f};
    frame.dynamic_size = 64;
    frame.dynamic_faces = 3;
    for (const Part part : {Part::Sphere, Part::Background, Part::Mirror, Part::BumpMirror, Part::Glass, Part::Lit}) {
        frame.part = part;
        const DrawDescription d = describe_draw(frame, true, true, ClipDepth::MinusOneToOne);
        EXPECT_EQ(d.dynamic.size, 64);
        EXPECT_EQ(d.dynamic.faces, 3);
        EXPECT_EQ(d.dynamic.hdr, 1);
        EXPECT_EQ(reads_dynamic(d), part != Part::Sphere && part != Part::Background) << int(part);
    }
    frame.part = Part::Mirror;
    frame.roughness = 0.5f;
    EXPECT_FALSE(reads_dynamic(describe_draw(frame, false, true, ClipDepth::MinusOneToOne))) << "glossy: the static map";
    frame.part = Part::Lit;
    frame.lighting = Lighting::Dfg;
    EXPECT_EQ(describe_draw(frame, false, true, ClipDepth::MinusOneToOne).dynamic.size, 0) << "the table alone";
}

TEST(DescribeDraw, ByteLayoutOfTheDescription) {
    EXPECT_EQ(sizeof(DrawDescription), 552u + 16u + 14u * 64u);
    EXPECT_EQ(offsetof(DrawDescription, dynamic), 552u);
    EXPECT_EQ(offsetof(DynamicMap, moon_view), 16u);
    EXPECT_EQ(offsetof(DynamicMap, face_projection), 80u);
    EXPECT_EQ(offsetof(DynamicMap, face_view), 144u);
    EXPECT_EQ(offsetof(DynamicMap, face_texture), 528u);
    EXPECT_EQ(offsetof(DrawDescription, width), 0u);
    EXPECT_EQ(offsetof(DrawDescription, height), 4u);
    EXPECT_EQ(offsetof(DrawDescription, subdivisions), 8u);
    EXPECT_EQ(offsetof(DrawDescription, mipmaps), 12u);
    EXPECT_EQ(offsetof(DrawDescription, draw_count), 16u);
    EXPECT_EQ(offsetof(DrawDescription, roughness), 20u);
    EXPECT_EQ(offsetof(DrawDescription, draws), 32u);
    EXPECT_EQ(sizeof(DrawCall), 20u);
    EXPECT_EQ(offsetof(DrawCall, mode), 0u);
    EXPECT_EQ(offsetof(DrawCall, plain), 4u);
    EXPECT_EQ(offsetof(DrawCall, glossy), 8u);
    EXPECT_EQ(offsetof(DrawCall, textures), 12u);
    EXPECT_EQ(offsetof(DrawCall, room), 16u);
    EXPECT_EQ(offsetof(DrawDescription, uniforms), 72u);
    // Column-major matrices, as WGSL's mat4x4<f32>: element [c][r] at 4 * (4c + r) bytes.
    DrawDescription d;
    d.uniforms.projection[3][2] = 42.0f;
    float copied = 0.0f;
    std::memcpy(&copied, reinterpret_cast<const unsigned char*>(&d) + 72 + 64 + 4 * (4 * 3 + 2), sizeof copied);
    EXPECT_EQ(copied, 42.0f);
}

}  // namespace
}  // namespace envmap

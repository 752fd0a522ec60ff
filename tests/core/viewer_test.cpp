// The viewer state that the desktop window and the course page share: its events, its clock (the
// 0.1 s cut, the animation) and when it asks to be drawn again.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core/options.hpp"
#include "core/viewer.hpp"

namespace envmap {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A frame whose eye is 3 from the target, on the +z axis, up +y: yaw turns the eye in the xz plane.
Frame test_frame() {
    Frame frame;
    frame.part = Part::Mirror;
    frame.camera.eye = {0.0f, 0.0f, 3.0f};
    frame.width = 320, frame.height = 240;
    frame.subdivisions = 4;
    return frame;
}

// The angle (radians) the eye turned about the target between two cameras.
double turned(const Camera& before, const Camera& after) {
    const glm::vec3 a = glm::normalize(before.eye - before.target), b = glm::normalize(after.eye - after.target);
    return std::acos(std::fmin(1.0, double(glm::dot(a, b))));
}
double distance(const Camera& camera) { return glm::length(camera.eye - camera.target); }

void expect_same_eye(const Camera& actual, const Camera& expected) {
    EXPECT_EQ(actual.eye.x, expected.eye.x);
    EXPECT_EQ(actual.eye.y, expected.eye.y);
    EXPECT_EQ(actual.eye.z, expected.eye.z);
}

TEST(Viewer, StartsWithTheFrameItIsGivenAndAsksToBeDrawn) {
    Viewer viewer(test_frame(), true);
    EXPECT_EQ(viewer.frame().part, Part::Mirror);
    EXPECT_EQ(viewer.frame().width, 320);
    EXPECT_EQ(viewer.frame().height, 240);
    EXPECT_EQ(viewer.frame().subdivisions, 4);
    EXPECT_TRUE(viewer.animating());
    EXPECT_TRUE(viewer.needs_redraw());
    viewer.drawn();
    EXPECT_FALSE(viewer.needs_redraw());
    viewer.invalidate();
    EXPECT_TRUE(viewer.needs_redraw());
}

TEST(Viewer, AnimationTurnsTheEyeByHalfARadianPerSecond) {
    Viewer viewer(test_frame(), true);
    viewer.drawn();
    viewer.advance(0.04);
    EXPECT_NEAR(turned(test_frame().camera, viewer.frame().camera), 0.02, 1e-5);
    EXPECT_NEAR(distance(viewer.frame().camera), 3.0, 1e-5);
    EXPECT_NEAR(viewer.frame().camera.eye.y, 0.0, 1e-6) << "the orbit turns about the up vector";
    expect_same_eye(viewer.frame().camera, animate_orbit(test_frame().camera, 0.04f));
    EXPECT_TRUE(viewer.needs_redraw());
}

TEST(Viewer, AStepLongerThanATenthOfASecondIsCut) {
    for (double seconds : {0.1, 0.5, 5.0, 3600.0}) {
        Viewer viewer(test_frame(), true);
        viewer.advance(seconds);
        EXPECT_NEAR(turned(test_frame().camera, viewer.frame().camera), 0.05, 1e-5) << seconds << " s";
        expect_same_eye(viewer.frame().camera, animate_orbit(test_frame().camera, 0.1f));
    }
    EXPECT_EQ(kMaxTimeStep, 0.1);
}

TEST(Viewer, NoStepBackwardsOrFromNotANumber) {
    for (double seconds : {-1.0, -0.01, 0.0, std::numeric_limits<double>::quiet_NaN()}) {
        Viewer viewer(test_frame(), true);
        viewer.advance(seconds);
        expect_same_eye(viewer.frame().camera, test_frame().camera);
    }
}

TEST(Viewer, WithTheAnimationOffTimeMovesNothingAndAsksForNoRedraw) {
    Viewer viewer(test_frame(), false);
    viewer.drawn();
    viewer.advance(0.05);
    viewer.advance_to(1.0);
    viewer.advance_to(1.05);
    expect_same_eye(viewer.frame().camera, test_frame().camera);
    EXPECT_FALSE(viewer.needs_redraw());

    viewer.set_animate(true);
    viewer.advance(0.05);
    EXPECT_NEAR(turned(test_frame().camera, viewer.frame().camera), 0.025, 1e-5);
    EXPECT_TRUE(viewer.needs_redraw());
}

TEST(Viewer, ToggleAnimateReturnsTheNewState) {
    Viewer viewer(test_frame(), false);
    EXPECT_TRUE(viewer.toggle_animate());
    EXPECT_TRUE(viewer.animating());
    EXPECT_FALSE(viewer.toggle_animate());
    EXPECT_FALSE(viewer.animating());
}

TEST(Viewer, TheClockStepsFromItsLastReadingAndStandsStillAfterAReset) {
    Viewer viewer(test_frame(), true);
    viewer.advance_to(100.0);  // the first reading: nothing to step from
    expect_same_eye(viewer.frame().camera, test_frame().camera);
    viewer.advance_to(100.06);
    EXPECT_NEAR(turned(test_frame().camera, viewer.frame().camera), 0.03, 1e-4);

    Camera before = viewer.frame().camera;
    viewer.advance_to(130.0);  // half a minute later: cut to 0.1 s
    EXPECT_NEAR(turned(before, viewer.frame().camera), 0.05, 1e-4);

    before = viewer.frame().camera;
    viewer.reset_clock();  // e.g. while the page's context was lost
    viewer.advance_to(500.0);
    expect_same_eye(viewer.frame().camera, before);
    viewer.advance_to(500.02);
    EXPECT_NEAR(turned(before, viewer.frame().camera), 0.01, 1e-4);
}

TEST(Viewer, DragIsTheCoresOrbitByDrag) {
    Viewer viewer(test_frame(), false);
    viewer.drawn();
    viewer.drag(30.0f, -12.0f, 240.0f);
    expect_same_eye(viewer.frame().camera, orbit_by_drag(test_frame().camera, 30.0f, -12.0f, 240.0f));
    EXPECT_TRUE(viewer.needs_redraw());

    Viewer across(test_frame(), false);
    across.drag(120.0f, 0.0f, 240.0f);  // half the view's height: a quarter turn
    EXPECT_NEAR(turned(test_frame().camera, across.frame().camera), kPi / 2, 1e-5);
    EXPECT_NEAR(distance(across.frame().camera), 3.0, 1e-5);
}

TEST(Viewer, WheelAndPinchZoom) {
    Viewer viewer(test_frame(), false);
    viewer.drawn();
    viewer.wheel(1.0f);
    EXPECT_NEAR(distance(viewer.frame().camera), 2.7, 1e-5);
    EXPECT_TRUE(viewer.needs_redraw());
    viewer.wheel(-2.0f);
    EXPECT_NEAR(distance(viewer.frame().camera), 2.7 / 0.81, 1e-5);
    expect_same_eye(viewer.frame().camera, zoom_by_steps(zoom_by_steps(test_frame().camera, 1.0f), -2.0f));

    Viewer pinched(test_frame(), false);
    pinched.pinch(0.8f);
    EXPECT_NEAR(distance(pinched.frame().camera), 2.4, 1e-5);
    pinched.pinch(0.1f);
    EXPECT_NEAR(distance(pinched.frame().camera), kMinZoomDistance, 1e-5);
}

// In a room the eye stays inside it: zooming out stops 5 cm from the wall on the line to the
// target, orbiting along a near wall slides the eye in, and a move the room cannot take is not made.
TEST(Viewer, InARoomTheEyeStaysInside) {
    Frame frame = test_frame();
    frame.room = Room{true, {-3.0f, -2.0f, -4.0f}, {4.0f, 3.0f, 3.5f}};
    Viewer viewer(frame, true);
    viewer.wheel(-20.0f);  // far out, towards +z
    EXPECT_NEAR(viewer.frame().camera.eye.z, 3.45, 1e-5);
    EXPECT_NEAR(viewer.frame().camera.eye.x, 0.0, 1e-6);
    const auto inside = [&](const glm::vec3& eye) {
        for (int k = 0; k < 3; ++k)
            if (!(eye[k] > frame.room.min[k] && eye[k] < frame.room.max[k])) return false;
        return true;
    };
    viewer.advance_to(0.0);
    for (int step = 1; step <= 200; ++step) {
        viewer.advance_to(step * 0.05);  // ten seconds of orbit, most of a turn
        ASSERT_TRUE(inside(viewer.frame().camera.eye)) << "step " << step;
    }
    for (int i = 0; i < 40; ++i) viewer.key(ViewerKey::OrbitUp), viewer.key(ViewerKey::ZoomOut);
    EXPECT_TRUE(inside(viewer.frame().camera.eye));
    EXPECT_GE(distance(viewer.frame().camera), kMinZoomDistance - 1e-5);

    // A room hardly larger than the sphere: no move leaves the eye nearer than kMinZoomDistance.
    Frame tight = test_frame();
    tight.camera.eye = {0.0f, 0.0f, 1.3f};
    tight.room = Room{true, {-1.1f, -1.1f, -1.1f}, {1.1f, 1.1f, 1.4f}};
    Viewer held(tight, false);
    held.drag(100.0f, 0.0f, 240.0f);
    EXPECT_EQ(held.frame().camera.eye, tight.camera.eye) << "a quarter turn would end 1.05 from the target";
}

// With a moon, the animation turns it about the y axis (kMoonOrbitSpeed, its distance from the
// origin kept), the eye never comes into it, and a zoom that would take the eye in is not made.
TEST(Viewer, TheMoonOrbitsWhileAnimatingAndTheEyeStaysOutOfIt) {
    Frame frame = test_frame();
    frame.moon = Moon{true, {2.0f, 0.3f, 0.0f}, 0.5f};
    Viewer viewer(frame, true);
    viewer.advance_to(0.0);
    viewer.drawn();
    for (int step = 1; step <= 10; ++step) viewer.advance_to(step * 0.05);
    const glm::vec3 moved = viewer.frame().moon.centre;
    EXPECT_TRUE(viewer.needs_redraw());
    // 0.4 radians in the eye's sense (its azimuth atan2(x, z) going down): x = 2 cos 0.4, z = 2 sin 0.4.
    EXPECT_NEAR(moved.x, 2.0 * std::cos(0.4), 1e-4);
    EXPECT_NEAR(moved.z, 2.0 * std::sin(0.4), 1e-4);
    EXPECT_FLOAT_EQ(moved.y, 0.3f);

    // A moon on the eye's own orbit catches it up, waits behind it, and goes on.
    Frame crossing = test_frame();
    crossing.moon = Moon{true, {3.0f, 0.0f, 0.0f}, 0.5f};
    Viewer both(crossing, true);
    both.advance_to(0.0);
    int waited = 0;
    float turned = 0.0f;
    for (int step = 1; step <= 600; ++step) {  // thirty seconds: the moon gains 9 radians on the eye
        const glm::vec3 before = both.frame().moon.centre;
        both.advance_to(step * 0.05);
        const Frame& now = both.frame();
        ASSERT_GT(glm::length(now.camera.eye - now.moon.centre), now.moon.radius + now.camera.near_plane) << "step " << step;
        ASSERT_NEAR(glm::length(glm::vec2(now.moon.centre.x, now.moon.centre.z)), 3.0, 1e-3) << "step " << step;
        waited += now.moon.centre == before ? 1 : 0;
        turned += glm::length(now.moon.centre - before) / 3.0f;
    }
    EXPECT_GT(waited, 0) << "the moon reached the eye";
    EXPECT_GT(turned, 15.0f) << "and went on (0.8 radians a second for thirty seconds is 24)";

    // The eye zoomed out towards a moon behind it stops short of it.
    Frame behind = test_frame();
    behind.moon = Moon{true, {0.0f, 0.0f, 4.5f}, 0.5f};
    Viewer held(behind, false);
    for (int i = 0; i < 10; ++i) held.wheel(-1.0f);
    const Camera& camera = held.frame().camera;
    EXPECT_GT(glm::length(camera.eye - behind.moon.centre), 0.5f + camera.near_plane);
    EXPECT_GT(camera.eye.z, 3.5f) << "the zoom went as far as the moon lets it";
}

TEST(Viewer, KeysOrbitByATwentyFourthOfTheViewAndZoomByANotch) {
    struct Case {
        ViewerKey key;
        float dx, dy;
    };
    for (const Case& c : {Case{ViewerKey::OrbitLeft, -1, 0}, Case{ViewerKey::OrbitRight, 1, 0},
                          Case{ViewerKey::OrbitUp, 0, -1}, Case{ViewerKey::OrbitDown, 0, 1}}) {
        Viewer viewer(test_frame(), false);
        viewer.drawn();
        EXPECT_TRUE(viewer.key(c.key));
        EXPECT_TRUE(viewer.needs_redraw());
        EXPECT_NEAR(turned(test_frame().camera, viewer.frame().camera), kPi / 24, 1e-5) << int(c.key);
        expect_same_eye(viewer.frame().camera, orbit_by_drag(test_frame().camera, c.dx, c.dy, 24.0f));
    }
    Viewer viewer(test_frame(), false);
    EXPECT_TRUE(viewer.key(ViewerKey::ZoomIn));
    EXPECT_NEAR(distance(viewer.frame().camera), 2.7, 1e-5);
    EXPECT_TRUE(viewer.key(ViewerKey::ZoomOut));
    EXPECT_NEAR(distance(viewer.frame().camera), 3.0, 1e-5);

    // The numbers web/main.js sends.
    EXPECT_EQ(int(ViewerKey::OrbitLeft), 0);
    EXPECT_EQ(int(ViewerKey::OrbitRight), 1);
    EXPECT_EQ(int(ViewerKey::OrbitUp), 2);
    EXPECT_EQ(int(ViewerKey::OrbitDown), 3);
    EXPECT_EQ(int(ViewerKey::ZoomIn), 4);
    EXPECT_EQ(int(ViewerKey::ZoomOut), 5);
}

TEST(Viewer, ANumberThatIsNoKeyChangesNothing) {
    Viewer viewer(test_frame(), false);
    viewer.drawn();
    for (int number : {-1, 6, 99}) EXPECT_FALSE(viewer.key(ViewerKey(number))) << number;
    expect_same_eye(viewer.frame().camera, test_frame().camera);
    EXPECT_FALSE(viewer.needs_redraw());
}

TEST(Viewer, PartsOneToSixAndNothingElse) {
    Viewer viewer(test_frame(), false);
    const Part parts[] = {Part::Sphere, Part::Background, Part::Mirror, Part::BumpMirror, Part::Glass, Part::Lit};
    for (int number = 1; number <= kPartCount; ++number) {
        viewer.drawn();
        EXPECT_TRUE(viewer.set_part(number));
        EXPECT_EQ(viewer.frame().part, parts[number - 1]);
        EXPECT_TRUE(viewer.needs_redraw());
    }
    EXPECT_EQ(kPartCount, 6);
    viewer.drawn();
    for (int number : {0, 7, -3}) EXPECT_FALSE(viewer.set_part(number)) << number;
    EXPECT_EQ(viewer.frame().part, Part::Lit);
    EXPECT_FALSE(viewer.needs_redraw());
}

// --- The glass and the surface: sliders (set_*), switches (toggle_*) and keys (step_*) ---

TEST(Viewer, SettersTakeTheirRangeAndRedraw) {
    Viewer viewer(test_frame(), false);
    EXPECT_EQ(viewer.frame().ior, 1.5f);
    EXPECT_EQ(viewer.frame().dispersion, 0.0f);
    EXPECT_TRUE(viewer.frame().fresnel);
    EXPECT_EQ(viewer.frame().roughness, 0.0f);
    EXPECT_FALSE(viewer.frame().mipmaps);

    viewer.drawn();
    EXPECT_TRUE(viewer.set_ior(2.4f));
    EXPECT_EQ(viewer.frame().ior, 2.4f);
    EXPECT_TRUE(viewer.needs_redraw());
    viewer.drawn();
    EXPECT_TRUE(viewer.set_dispersion(0.2f));
    EXPECT_EQ(viewer.frame().dispersion, 0.2f);
    EXPECT_TRUE(viewer.needs_redraw());
    viewer.drawn();
    EXPECT_TRUE(viewer.set_roughness(1.0f));
    EXPECT_EQ(viewer.frame().roughness, 1.0f);
    EXPECT_TRUE(viewer.needs_redraw());
    viewer.drawn();
    viewer.set_fresnel(false);
    EXPECT_FALSE(viewer.frame().fresnel);
    EXPECT_TRUE(viewer.needs_redraw());
    viewer.drawn();
    viewer.set_mipmaps(true);
    EXPECT_TRUE(viewer.frame().mipmaps);
    EXPECT_TRUE(viewer.needs_redraw());

    viewer.drawn();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (float ior : {0.99f, 3.01f, -1.0f, nan}) EXPECT_FALSE(viewer.set_ior(ior)) << ior;
    for (float dispersion : {-0.01f, 0.21f, nan}) EXPECT_FALSE(viewer.set_dispersion(dispersion)) << dispersion;
    for (float roughness : {-0.1f, 1.1f, nan}) EXPECT_FALSE(viewer.set_roughness(roughness)) << roughness;
    EXPECT_EQ(viewer.frame().ior, 2.4f);
    EXPECT_EQ(viewer.frame().dispersion, 0.2f);
    EXPECT_EQ(viewer.frame().roughness, 1.0f);
    EXPECT_FALSE(viewer.needs_redraw());
}

TEST(Viewer, TheValueSetKeepsIorMinusDispersionAtLeastOne) {
    Viewer viewer(test_frame(), false);
    ASSERT_TRUE(viewer.set_dispersion(0.15f));
    ASSERT_TRUE(viewer.set_ior(1.1f));  // the ior wins: the dispersion comes down to 0.1
    EXPECT_EQ(viewer.frame().ior, 1.1f);
    EXPECT_NEAR(viewer.frame().dispersion, 0.1f, 1e-6f);
    EXPECT_TRUE(ior_and_dispersion_fit(viewer.frame().ior, viewer.frame().dispersion));
    ASSERT_TRUE(viewer.set_dispersion(0.2f));  // the dispersion wins: the ior goes up to 1.2
    EXPECT_EQ(viewer.frame().dispersion, 0.2f);
    EXPECT_NEAR(viewer.frame().ior, 1.2f, 1e-6f);
    EXPECT_TRUE(ior_and_dispersion_fit(viewer.frame().ior, viewer.frame().dispersion));
    ASSERT_TRUE(viewer.set_ior(1.0f));
    EXPECT_EQ(viewer.frame().dispersion, 0.0f);
}

TEST(Viewer, TogglesReturnTheNewState) {
    Viewer viewer(test_frame(), false);
    viewer.drawn();
    EXPECT_FALSE(viewer.toggle_fresnel());
    EXPECT_FALSE(viewer.frame().fresnel);
    EXPECT_TRUE(viewer.needs_redraw());
    EXPECT_TRUE(viewer.toggle_fresnel());
    EXPECT_TRUE(viewer.toggle_mipmaps());
    EXPECT_TRUE(viewer.frame().mipmaps);
    EXPECT_FALSE(viewer.toggle_mipmaps());
}

TEST(Viewer, StepsGoOnTheirGridAndStopAtTheEnds) {
    Viewer viewer(test_frame(), false);
    viewer.drawn();
    viewer.step_ior(1);
    EXPECT_NEAR(viewer.frame().ior, 1.55f, 1e-6f);
    EXPECT_TRUE(viewer.needs_redraw());
    viewer.step_ior(-2);
    EXPECT_NEAR(viewer.frame().ior, 1.45f, 1e-6f);
    ASSERT_TRUE(viewer.set_ior(1.52f));  // off the grid: onto it
    viewer.step_ior(1);
    EXPECT_NEAR(viewer.frame().ior, 1.55f, 1e-6f);
    ASSERT_TRUE(viewer.set_ior(1.52f));
    viewer.step_ior(-1);
    EXPECT_NEAR(viewer.frame().ior, 1.50f, 1e-6f);
    for (int i = 0; i < 100; ++i) viewer.step_ior(1);
    EXPECT_EQ(viewer.frame().ior, kMaxIor);
    for (int i = 0; i < 100; ++i) viewer.step_ior(-1);
    EXPECT_EQ(viewer.frame().ior, kMinIor);

    // 20 steps of 0.01 make exactly the largest dispersion, and none goes past it.
    ASSERT_TRUE(viewer.set_ior(2.0f));
    for (int i = 0; i < 20; ++i) viewer.step_dispersion(1);
    EXPECT_NEAR(viewer.frame().dispersion, kMaxDispersion, 1e-6f);
    viewer.step_dispersion(1);
    EXPECT_LE(viewer.frame().dispersion, kMaxDispersion);
    for (int i = 0; i < 30; ++i) viewer.step_dispersion(-1);
    EXPECT_EQ(viewer.frame().dispersion, 0.0f);

    viewer.step_roughness(1);
    EXPECT_NEAR(viewer.frame().roughness, kRoughnessStep, 1e-6f);
    for (int i = 0; i < 30; ++i) viewer.step_roughness(1);
    EXPECT_EQ(viewer.frame().roughness, kMaxRoughness);
    viewer.step_roughness(-1);
    EXPECT_NEAR(viewer.frame().roughness, 0.95f, 1e-6f);
    for (int i = 0; i < 30; ++i) viewer.step_roughness(-1);
    EXPECT_EQ(viewer.frame().roughness, 0.0f);

    // At ior 1 a dispersion step raises the ior with it.
    ASSERT_TRUE(viewer.set_ior(1.0f));
    viewer.step_dispersion(1);
    EXPECT_NEAR(viewer.frame().dispersion, 0.01f, 1e-6f);
    EXPECT_NEAR(viewer.frame().ior, 1.01f, 1e-6f);
}

TEST(Viewer, SubdivisionsWithinTheRendererRange) {
    Viewer viewer(test_frame(), false);
    for (int level : {kMinSubdivisions, 2, kMaxSubdivisions}) {
        viewer.drawn();
        EXPECT_TRUE(viewer.set_subdivisions(level));
        EXPECT_EQ(viewer.frame().subdivisions, level);
        EXPECT_TRUE(viewer.needs_redraw());
    }
    viewer.drawn();
    for (int level : {-1, 9, 100}) EXPECT_FALSE(viewer.set_subdivisions(level)) << level;
    EXPECT_EQ(viewer.frame().subdivisions, 8);
    EXPECT_FALSE(viewer.needs_redraw());
}

TEST(Viewer, ResizeRedrawsOnlyForANewSize) {
    Viewer viewer(test_frame(), false);
    viewer.drawn();
    viewer.resize(320, 240);
    EXPECT_FALSE(viewer.needs_redraw()) << "the same size";
    viewer.resize(0, 200);
    viewer.resize(200, -1);
    EXPECT_FALSE(viewer.needs_redraw()) << "no pixels";
    EXPECT_EQ(viewer.frame().width, 320);
    EXPECT_EQ(viewer.frame().height, 240);
    viewer.resize(640, 480);
    EXPECT_TRUE(viewer.needs_redraw());
    EXPECT_EQ(viewer.frame().width, 640);
    EXPECT_EQ(viewer.frame().height, 480);
}

TEST(Viewer, SetFrameReplacesTheFrameAndKeepsTheAnimation) {
    Viewer viewer;
    EXPECT_FALSE(viewer.animating());
    viewer.set_animate(true);
    viewer.drawn();
    Frame frame = test_frame();
    frame.part = Part::Background;
    viewer.set_frame(frame);
    EXPECT_EQ(viewer.frame().part, Part::Background);
    EXPECT_EQ(viewer.frame().width, 320);
    EXPECT_TRUE(viewer.animating());
    EXPECT_TRUE(viewer.needs_redraw());
}

}  // namespace
}  // namespace envmap

// The GL side of the render suites (render_test.cpp, tone_view_test.cpp,
// environment_render_test.cpp, showcase_test.cpp): one OSMesa context and one renderer for the
// whole run (a gtest Environment, registered before main), an offscreen target per frame size, and
// frames drawn in-process and read back. Also what more than one of them draws from: the two
// views, a frame of them, and where failing renders are kept.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>

#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include "core/frame.hpp"
#include "core/image.hpp"
#include "gl/renderer.hpp"
#include "headless/context.hpp"

namespace envmap::test {

class GlEnvironment : public ::testing::Environment {
public:
    void SetUp() override;
    void TearDown() override;

    // Null when the context, the shaders or the renderer could not be made (a failure says why).
    Renderer* renderer() { return renderer_.get(); }

    // Draws the frame into an offscreen target of its size and reads it back, top row first.
    Image draw(const Frame& frame);

private:
    std::unique_ptr<HeadlessContext> context_;
    std::unique_ptr<Renderer> renderer_;
    std::map<std::pair<int, int>, RenderTarget> targets_;
};

// The run's one environment (gl_fixture.cpp).
extern GlEnvironment* const gl;

// A size x size frame of `part`, the camera looking at the origin.
Frame make_frame(Part part, glm::vec3 eye, glm::vec3 up, float fovy, int subdivisions, int size = 256);

// The views every part is compared from: the brief's oblique one, and one from below and behind
// with a rolled up vector, a wider lens and a finer mesh.
struct Viewpoint {
    const char* name;
    glm::vec3 eye, up;
    float fovy;
    int subdivisions;
};
extern const Viewpoint kViews[2];

// Where failing renders are kept: render-test-output/NAME.png in the folder the tests run in (the
// build folder under ctest). Returns the file's path.
std::string keep(const std::string& name, const Image& image);

}  // namespace envmap::test

// The first line of every test that draws.
#define REQUIRE_GL() \
    ASSERT_NE(::envmap::test::gl->renderer(), nullptr) << "no OSMesa context or renderer (see the first failure)"

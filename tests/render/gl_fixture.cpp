#include "render/gl_fixture.hpp"

#include <filesystem>

#include "native/assets.hpp"
#include "native/files.hpp"

namespace envmap::test {

void GlEnvironment::SetUp() {
    Result<std::unique_ptr<HeadlessContext>> context = HeadlessContext::create(Backend::OSMesa);
    ASSERT_TRUE(context) << context.error();
    context_ = std::move(context).value();
    Result<ShaderSources> shaders = load_shaders();
    ASSERT_TRUE(shaders) << shaders.error();
    Result<Renderer> renderer = Renderer::create(*shaders);
    ASSERT_TRUE(renderer) << renderer.error();
    renderer_ = std::make_unique<Renderer>(std::move(renderer).value());
}

void GlEnvironment::TearDown() {
    targets_.clear();
    renderer_.reset();
    context_.reset();
}

Image GlEnvironment::draw(const Frame& frame) {
    auto key = std::make_pair(frame.width, frame.height);
    auto found = targets_.find(key);
    if (found == targets_.end()) {
        Result<RenderTarget> target = RenderTarget::create(frame.width, frame.height);
        if (!target) {
            ADD_FAILURE() << target.error();
            return {};
        }
        found = targets_.emplace(key, std::move(target).value()).first;
    }
    found->second.bind();
    for (const DrawDescription& description : renderer_->describe_all(frame)) renderer_->draw(description);
    return read_pixels(frame.width, frame.height);
}

GlEnvironment* const gl = static_cast<GlEnvironment*>(::testing::AddGlobalTestEnvironment(new GlEnvironment));

Frame make_frame(Part part, glm::vec3 eye, glm::vec3 up, float fovy, int subdivisions, int size) {
    Frame frame;
    frame.part = part;
    frame.camera.eye = eye;
    frame.camera.target = glm::vec3(0.0f);
    frame.camera.up = up;
    frame.camera.fovy_degrees = fovy;
    frame.width = frame.height = size;
    frame.subdivisions = subdivisions;
    return frame;
}

const Viewpoint kViews[2] = {
    {"front-oblique", {1.2f, 0.8f, 2.5f}, {0.0f, 1.0f, 0.0f}, 45.0f, 6},
    {"below-behind", {-2.1f, -1.3f, -1.6f}, {0.25f, 1.0f, -0.15f}, 55.0f, 7},
};

std::string keep(const std::string& name, const Image& image) {
    const std::filesystem::path dir = std::filesystem::absolute("render-test-output");
    std::filesystem::create_directories(dir);
    const std::string path = (dir / (name + ".png")).string();
    if (Status written = write_png(path, image); !written) ADD_FAILURE() << written.error();
    return path;
}

}  // namespace envmap::test

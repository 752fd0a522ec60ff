// The HDR showcase, textures/sunsky.hdr (tools/textures/sun_sky.cpp), as the programs load it from
// their data folder (share/envmap/textures), drawn on OSMesa in part 3 (the mirror sphere) from the
// default camera (eye 1.6, 0.9, 2.2 looking at the origin) with the ACES tone map, and what the file
// is there to show, in numbers:
//   - at EV 0 the sun in the mirror is a saturated white blob (every channel at least 250, a
//     connected region round the brightest pixel, on the sphere's face), under every tone map;
//   - at EV -8 it is a disc with structure: its centre still bright, the pixels a few px out from
//     it no longer saturated, falling off into a dim aureole, and the saturated area a small, round
//     one inside the blob of EV 0.
// The figures measured are printed (a line for each exposure).
//
// ENVMAP_RENDER_TEST_DUMP=DIR writes the two renders there, to look at.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/cubemap.hpp"
#include "core/frame.hpp"
#include "core/image.hpp"
#include "gl/renderer.hpp"
#include "native/assets.hpp"
#include "native/files.hpp"
#include "render/gl_fixture.hpp"

namespace envmap {
namespace {

namespace fs = std::filesystem;
using test::gl;

constexpr int kSize = 512;

Frame showcase_frame(float exposure) {
    Frame frame;
    frame.part = Part::Mirror;
    frame.camera.eye = {1.6f, 0.9f, 2.2f};
    frame.camera.target = {0.0f, 0.0f, 0.0f};
    frame.camera.up = {0.0f, 1.0f, 0.0f};
    frame.camera.fovy_degrees = 45.0f;
    frame.width = frame.height = kSize;
    frame.subdivisions = 6;
    frame.exposure = exposure;
    frame.tonemap = Tonemap::Aces;
    return frame;
}

void dump(const std::string& name, const Image& render) {
    const char* dir = std::getenv("ENVMAP_RENDER_TEST_DUMP");
    if (!dir || !*dir) return;
    fs::create_directories(dir);
    if (Status written = write_png(std::string(dir) + "/" + name + ".png", render); !written)
        ADD_FAILURE() << written.error();
}

struct Pixel {
    int x = 0, y = 0;
};

const std::uint8_t* at(const Image& image, int x, int y) { return &image.rgba[(std::size_t(y) * image.width + x) * 4]; }
int min_channel(const Image& image, int x, int y) {
    const std::uint8_t* p = at(image, x, y);
    return std::min({p[0], p[1], p[2]});
}
int sum(const Image& image, int x, int y) {
    const std::uint8_t* p = at(image, x, y);
    return p[0] + p[1] + p[2];
}
bool saturated(const Image& image, int x, int y) { return min_channel(image, x, y) >= 250; }

// The centre of the sun: the centroid of the pixels of the largest channel sum (there may be
// several, all saturated).
Pixel brightest(const Image& image) {
    int best = -1;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) best = std::max(best, sum(image, x, y));
    long sx = 0, sy = 0, n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (sum(image, x, y) == best) sx += x, sy += y, ++n;
    return {int(std::lround(double(sx) / n)), int(std::lround(double(sy) / n))};
}

// The saturated pixels connected (4-neighbours) to `seed`, and their bounding box.
struct Blob {
    int pixels = 0;
    int x0 = 0, x1 = -1, y0 = 0, y1 = -1;
    int width() const { return x1 - x0 + 1; }
    int height() const { return y1 - y0 + 1; }
};
Blob saturated_blob(const Image& image, Pixel seed) {
    Blob blob;
    if (!saturated(image, seed.x, seed.y)) return blob;
    std::vector<std::uint8_t> seen(std::size_t(image.width) * image.height, 0);
    std::vector<Pixel> stack = {seed};
    seen[std::size_t(seed.y) * image.width + seed.x] = 1;
    blob.x0 = blob.x1 = seed.x;
    blob.y0 = blob.y1 = seed.y;
    while (!stack.empty()) {
        const Pixel p = stack.back();
        stack.pop_back();
        ++blob.pixels;
        blob.x0 = std::min(blob.x0, p.x), blob.x1 = std::max(blob.x1, p.x);
        blob.y0 = std::min(blob.y0, p.y), blob.y1 = std::max(blob.y1, p.y);
        const Pixel next[4] = {{p.x + 1, p.y}, {p.x - 1, p.y}, {p.x, p.y + 1}, {p.x, p.y - 1}};
        for (const Pixel& q : next) {
            if (q.x < 0 || q.y < 0 || q.x >= image.width || q.y >= image.height) continue;
            std::uint8_t& s = seen[std::size_t(q.y) * image.width + q.x];
            if (s || !saturated(image, q.x, q.y)) continue;
            s = 1;
            stack.push_back(q);
        }
    }
    return blob;
}

int count_saturated(const Image& image) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) n += saturated(image, x, y);
    return n;
}

// The pixels whose centres lie between radii r0 and r1 of c: how many, how many saturated, and the
// mean and largest channel sum.
struct Ring {
    int pixels = 0, saturated = 0, max_sum = 0;
    double mean_sum = 0.0;
};
Ring ring(const Image& image, Pixel c, double r0, double r1) {
    Ring out;
    long total = 0;
    for (int y = std::max(0, c.y - int(r1) - 1); y <= std::min(image.height - 1, c.y + int(r1) + 1); ++y)
        for (int x = std::max(0, c.x - int(r1) - 1); x <= std::min(image.width - 1, c.x + int(r1) + 1); ++x) {
            const double r = std::hypot(x - c.x, y - c.y);
            if (r < r0 || r >= r1) continue;
            ++out.pixels;
            out.saturated += saturated(image, x, y);
            out.max_sum = std::max(out.max_sum, sum(image, x, y));
            total += sum(image, x, y);
        }
    out.mean_sum = out.pixels ? double(total) / out.pixels : 0.0;
    return out;
}

class Showcase : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        path_ = new std::string((fs::path(data_dir()) / "textures" / "sunsky.hdr").string());
        Result<CubeMap> loaded = load_cube_map(*path_);
        if (loaded) cube_ = new CubeMap(std::move(loaded).value());
        else error_ = new std::string(loaded.error());
    }
    static void TearDownTestSuite() {
        delete cube_;
        delete error_;
        delete path_;
        cube_ = nullptr, error_ = nullptr, path_ = nullptr;
    }
    void SetUp() override {
        ASSERT_NE(cube_, nullptr) << *path_ << ": " << (error_ ? *error_ : "");
        ASSERT_TRUE(cube_->faces[0].hdr()) << *path_ << " should load as HDR";
        ASSERT_NE(gl->renderer(), nullptr) << "no OSMesa context or renderer (see the first failure)";
        gl->renderer()->set_cube_map(*cube_);
    }
    static CubeMap* cube_;
    static std::string* error_;
    static std::string* path_;
};
CubeMap* Showcase::cube_ = nullptr;
std::string* Showcase::error_ = nullptr;
std::string* Showcase::path_ = nullptr;

TEST_F(Showcase, TheFileIsAPanoramaConvertedToFacesOfAQuarterItsWidth) {
    EXPECT_EQ(cube_->faces[0].width, 256);
    EXPECT_EQ(cube_->faces[0].height, 256);
}

TEST_F(Showcase, AtEv0TheSunInTheMirrorIsASaturatedWhiteBlob) {
    REQUIRE_GL();
    const Image image = gl->draw(showcase_frame(0.0f));
    dump("showcase-ev0", image);
    const Pixel sun = brightest(image);
    const Blob blob = saturated_blob(image, sun);
    const int all = count_saturated(image);
    std::printf("EV 0: brightest at (%d, %d), (%d, %d, %d); saturated blob %d px (%dx%d); %d saturated px in all\n",
                sun.x, sun.y, at(image, sun.x, sun.y)[0], at(image, sun.x, sun.y)[1], at(image, sun.x, sun.y)[2],
                blob.pixels, blob.width(), blob.height(), all);
    EXPECT_GE(min_channel(image, sun.x, sun.y), 250);
    // a blob, not a stray pixel: at least a disc of radius ~4 px
    EXPECT_GE(blob.pixels, 50);
    EXPECT_GE(blob.width(), 7);
    EXPECT_GE(blob.height(), 7);
    // on the sphere's face (its silhouette is ~430 px across, centred), well inside its rim
    EXPECT_LT(std::hypot(sun.x - kSize / 2, sun.y - kSize / 2), 0.3 * kSize);
    // and the only saturated thing: the sky and clouds elsewhere are not white
    EXPECT_LE(all, blob.pixels * 3) << "more saturated pixels than the sun's blob";
}

TEST_F(Showcase, AtEv0TheSunSaturatesUnderEveryToneMap) {
    REQUIRE_GL();
    const Pixel sun = brightest(gl->draw(showcase_frame(-8.0f)));  // the disc's centre
    for (Tonemap tonemap : {Tonemap::Aces, Tonemap::Reinhard, Tonemap::Clamp}) {
        Frame frame = showcase_frame(0.0f);
        frame.tonemap = tonemap;
        const Image image = gl->draw(frame);
        const Blob blob = saturated_blob(image, sun);
        std::printf("EV 0, %s: the sun's centre (%d, %d) is (%d, %d, %d), in a saturated blob of %d px\n",
                    tonemap_name(tonemap), sun.x, sun.y, at(image, sun.x, sun.y)[0], at(image, sun.x, sun.y)[1],
                    at(image, sun.x, sun.y)[2], blob.pixels);
        EXPECT_GE(min_channel(image, sun.x, sun.y), 250) << tonemap_name(tonemap);
        EXPECT_GE(blob.pixels, 50) << tonemap_name(tonemap);
    }
}

TEST_F(Showcase, AtEvMinus8TheSunIsADiscThatFallsOffAroundItsCentre) {
    REQUIRE_GL();
    const Image bright = gl->draw(showcase_frame(0.0f));
    const Image image = gl->draw(showcase_frame(-8.0f));
    dump("showcase-ev-8", image);
    const Pixel sun = brightest(image);
    const Pixel sun0 = brightest(bright);
    const Blob disc = saturated_blob(image, sun);
    const Blob blob0 = saturated_blob(bright, sun0);
    const Ring near = ring(image, sun, 0.0, 2.5), mid = ring(image, sun, 7.0, 9.0), out = ring(image, sun, 12.0, 16.0);
    std::printf("EV -8: brightest at (%d, %d), (%d, %d, %d); saturated disc %d px (%dx%d, %d px at EV 0)\n",
                sun.x, sun.y, at(image, sun.x, sun.y)[0], at(image, sun.x, sun.y)[1], at(image, sun.x, sun.y)[2],
                disc.pixels, disc.width(), disc.height(), blob0.pixels);
    std::printf("EV -8: mean channel sum within 2.5 px %.1f (%d of %d saturated), 7-9 px %.1f (%d of %d saturated, "
                "max %d), 12-16 px %.1f (%d of %d saturated, max %d)\n",
                near.mean_sum, near.saturated, near.pixels, mid.mean_sum, mid.saturated, mid.pixels, mid.max_sum,
                out.mean_sum, out.saturated, out.pixels, out.max_sum);
    // the same sun: its centre is inside the blob that was saturated at EV 0 (which takes in the
    // aureole and the lit cloud edges round it, so that its own brightest pixels lie anywhere in it)
    EXPECT_TRUE(saturated(bright, sun.x, sun.y));
    EXPECT_TRUE(sun.x >= blob0.x0 && sun.x <= blob0.x1 && sun.y >= blob0.y0 && sun.y <= blob0.y1);
    // its centre still bright
    EXPECT_GE(min_channel(image, sun.x, sun.y), 230);
    EXPECT_GE(near.mean_sum, 3 * 230);
    // a disc: a few px across, round, much smaller than the blob at EV 0
    EXPECT_GE(disc.pixels, 12);
    EXPECT_LT(disc.pixels, blob0.pixels);
    EXPECT_GE(disc.width(), 4);
    EXPECT_LE(disc.width(), 20);
    EXPECT_LE(std::abs(disc.width() - disc.height()), std::max(3, disc.width() / 3)) << "not round";
    // falling off a few px out: no longer saturated, then dim (the aureole)
    EXPECT_EQ(mid.saturated, 0);
    EXPECT_LT(mid.mean_sum, 0.6 * near.mean_sum);
    EXPECT_EQ(out.saturated, 0);
    EXPECT_LT(out.mean_sum, mid.mean_sum);
    EXPECT_LT(out.max_sum, 3 * 160);
}

}  // namespace
}  // namespace envmap

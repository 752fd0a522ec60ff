// The comparison behind envmap-render --compare: the band left out at the sphere's silhouette,
// against geometry worked out here independently, and PSNR, the share of pixels off, the verdict,
// the line and the heat map on small pictures whose differences are known exactly.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include "core/compare.hpp"
#include "core/text_matchers.hpp"

namespace envmap {
namespace {

constexpr double kPi = 3.14159265358979323846;

Frame default_view(int width = 512, int height = 512) {
    Frame frame;  // eye (0,0,3) looking at the origin, up +Y, fovy 45
    frame.width = width;
    frame.height = height;
    return frame;
}

// From eye (0,0,3) the sphere's tangent rays make asin(1/3) with the axis: tan = 1/sqrt(8). On the
// picture plane at distance 1, half the height is tan(22.5 degrees): the silhouette is a circle about
// the picture's centre with a radius of (H/2) tan(asin(1/3)) / tan(22.5 degrees) = 218.51 px at 512.
double default_radius(int height) { return 0.5 * height / std::sqrt(8.0) / std::tan(22.5 * kPi / 180.0); }

TEST(SilhouetteBand, DistanceOnTheAxisIsTheDistanceToTheCircle) {
    const Frame frame = default_view();
    const double r = default_radius(512);
    EXPECT_NEAR(r, 218.51, 0.01);
    for (double angle : {0.0, 0.3, 1.0, 2.0, 3.14159, 4.0, 5.5})
        for (double offset : {-40.0, -5.0, -2.01, -1.0, -0.25, 0.0, 0.25, 1.0, 1.99, 2.01, 5.0, 30.0}) {
            const double rho = r + offset;
            const double d = silhouette_distance(frame, 256.0 + rho * std::cos(angle), 256.0 + rho * std::sin(angle));
            EXPECT_NEAR(d, std::abs(offset), 1e-6) << "angle " << angle << ", offset " << offset;
        }
}

TEST(SilhouetteBand, MaskLeavesOutExactlyThePixelsWithin2PxOfTheCircle) {
    for (int size : {512, 101}) {
        const Frame frame = default_view(size, size);
        const double r = default_radius(size), centre = size / 2.0;
        const std::vector<std::uint8_t> mask = comparison_mask(frame);
        ASSERT_EQ(mask.size(), std::size_t(size) * size);
        int left_out = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const double off = std::abs(std::hypot(x + 0.5 - centre, y + 0.5 - centre) - r);
                if (std::abs(off - kSilhouetteBand) < 1e-6) continue;  // on the band's edge: either way
                const bool in_band = off < kSilhouetteBand;
                EXPECT_EQ(mask[std::size_t(y) * size + x], in_band ? 0 : 1) << size << ": pixel " << x << "," << y;
                left_out += in_band;
            }
        // An annulus 4 px wide: 4 * 2 pi r pixels, give or take the pixel grid.
        EXPECT_NEAR(left_out, 4.0 * 2.0 * kPi * r, 0.02 * 4.0 * 2.0 * kPi * r) << size;
    }
    // Well inside and well outside, kept; on the radius, left out.
    const std::vector<std::uint8_t> mask = comparison_mask(default_view());
    auto kept = [&](int x, int y) { return mask[std::size_t(y) * 512 + x] == 1; };
    EXPECT_TRUE(kept(256, 256));
    EXPECT_TRUE(kept(0, 0));
    EXPECT_TRUE(kept(256 + 214, 256));
    EXPECT_TRUE(kept(256 + 222, 256));
    EXPECT_FALSE(kept(256 + 218, 256));  // centre 474.5: 0.01 px outside the circle
    EXPECT_FALSE(kept(256, 256 - 219));  // the top of the circle
    EXPECT_FALSE(kept(256 - 220, 256));  // centre 36.5: 1.0 px outside
}

// The silhouette of an off-centre view, found here by bisection on whether the ray through a point
// of the picture hits the unit sphere (the reference's ray-sphere test), then densely sampled: the
// distance to the nearest sample is what silhouette_distance must give near the silhouette.
struct Bisected {
    const Frame& frame;
    glm::dvec3 eye, forward, right, up;
    double half_height, half_width;

    explicit Bisected(const Frame& f) : frame(f) {
        eye = glm::dvec3(f.camera.eye);
        forward = glm::normalize(glm::dvec3(f.camera.target) - eye);
        right = glm::normalize(glm::cross(forward, glm::dvec3(f.camera.up)));
        up = glm::cross(right, forward);
        half_height = std::tan(double(f.camera.fovy_degrees) * kPi / 360.0);
        half_width = half_height * f.width / f.height;
    }
    bool hits(double px, double py) const {
        const glm::dvec3 d = glm::normalize(forward + (2.0 * px / frame.width - 1.0) * half_width * right +
                                            (1.0 - 2.0 * py / frame.height) * half_height * up);
        const double b = glm::dot(eye, d), c = glm::dot(eye, eye) - 1.0;
        return b * b - c >= 0.0 && -b - std::sqrt(b * b - c) > 0.0;
    }
    // Points of the silhouette: from a point inside, outwards in `n` directions.
    std::vector<std::array<double, 2>> outline(double cx, double cy, int n) const {
        std::vector<std::array<double, 2>> points;
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * kPi * i / n, dx = std::cos(a), dy = std::sin(a);
            double lo = 0.0, hi = 4.0 * (frame.width + frame.height);
            for (int step = 0; step < 80; ++step) {
                const double mid = 0.5 * (lo + hi);
                (hits(cx + mid * dx, cy + mid * dy) ? lo : hi) = mid;
            }
            points.push_back({cx + lo * dx, cy + lo * dy});
        }
        return points;
    }
};

TEST(SilhouetteBand, OffCentreViewMatchesABisectedOutline) {
    Frame frame = default_view(320, 256);
    frame.camera.eye = {1.2f, 0.8f, 2.5f};
    frame.camera.target = {0.3f, 0.1f, 0.0f};
    frame.camera.fovy_degrees = 50.0f;
    const Bisected geometry(frame);
    // A point inside the sphere's picture: where the ray to the centre goes through the picture.
    double cx = 0, cy = 0;
    {
        const glm::dvec3 c = -geometry.eye;
        const double z = glm::dot(c, geometry.forward);
        cx = (glm::dot(c, geometry.right) / z / geometry.half_width + 1.0) * 0.5 * frame.width;
        cy = (1.0 - glm::dot(c, geometry.up) / z / geometry.half_height) * 0.5 * frame.height;
        ASSERT_TRUE(geometry.hits(cx, cy));
        ASSERT_GT(std::abs(cx - 160.0), 20.0) << "the sphere is off the picture's centre";
    }
    const std::vector<std::array<double, 2>> outline = geometry.outline(cx, cy, 50000);  // 0.02 px apart
    std::mt19937 random(3);
    std::uniform_real_distribution<double> along(0.0, 1.0), across(-6.0, 6.0);
    for (int i = 0; i < 400; ++i) {
        // A random point up to 6 px either side of the outline, along the ray from the inside point.
        const std::array<double, 2>& on = outline[std::size_t(along(random) * (outline.size() - 1))];
        const double dx = on[0] - cx, dy = on[1] - cy, length = std::hypot(dx, dy), t = across(random);
        const double px = on[0] + t * dx / length, py = on[1] + t * dy / length;
        double nearest = std::numeric_limits<double>::infinity();
        for (const auto& q : outline) nearest = std::min(nearest, std::hypot(q[0] - px, q[1] - py));
        EXPECT_NEAR(silhouette_distance(frame, px, py), nearest, 0.01) << px << "," << py;
    }
    // And the mask agrees with the outline on every pixel clearly inside or outside the band.
    const std::vector<std::uint8_t> mask = comparison_mask(frame);
    int checked = 0;
    auto nearest_of = [&](double px, double py, std::size_t stride) {
        double nearest = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < outline.size(); k += stride)
            nearest = std::min(nearest, std::hypot(outline[k][0] - px, outline[k][1] - py));
        return nearest;
    };
    for (int y = 0; y < frame.height; y += 2)
        for (int x = 0; x < frame.width; x += 2) {
            double nearest = nearest_of(x + 0.5, y + 0.5, 50);  // samples 1 px apart: within 0.5 px
            if (nearest < 10.0) nearest = nearest_of(x + 0.5, y + 0.5, 5);  // 0.1 px apart: within 0.05
            if (std::abs(nearest - kSilhouetteBand) < 0.1) continue;
            EXPECT_EQ(mask[std::size_t(y) * frame.width + x], nearest < kSilhouetteBand ? 0 : 1) << x << "," << y;
            checked += nearest < kSilhouetteBand;
        }
    EXPECT_GT(checked, 50) << "the band was sampled";
}

TEST(SilhouetteBand, EveryPixelThatTheSilhouetteCrossesIsLeftOut) {
    // A pixel whose corners do not all agree on hit or miss holds a piece of the silhouette.
    Frame frame = default_view(200, 150);
    frame.camera.eye = {-1.5f, 0.6f, 2.4f};
    frame.camera.fovy_degrees = 60.0f;
    const Bisected geometry(frame);
    const std::vector<std::uint8_t> mask = comparison_mask(frame);
    int crossed = 0;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const bool a = geometry.hits(x, y), b = geometry.hits(x + 1, y), c = geometry.hits(x, y + 1),
                       d = geometry.hits(x + 1, y + 1);
            if (a == b && b == c && c == d) continue;
            ++crossed;
            EXPECT_EQ(mask[std::size_t(y) * frame.width + x], 0) << x << "," << y;
        }
    EXPECT_GT(crossed, 100);
}

TEST(SilhouetteBand, NoSilhouetteNothingLeftOut) {
    Frame inside = default_view(64, 64);
    inside.camera.eye = {0.0f, 0.0f, 0.5f};  // inside the sphere: the renderer culls its inside
    Frame away = default_view(64, 64);
    away.camera.target = {0.0f, 0.0f, 6.0f};  // looking away from the sphere
    for (const Frame& frame : {inside, away}) {
        const std::vector<std::uint8_t> mask = comparison_mask(frame);
        EXPECT_EQ(std::count(mask.begin(), mask.end(), std::uint8_t(1)), 64 * 64);
        EXPECT_GT(silhouette_distance(frame, 32, 32), 100.0);
    }
}

// --- PSNR, share, verdict ---

Image grey(int width, int height, std::uint8_t value) {
    Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4, value), {}};
    for (std::size_t p = 3; p < image.rgba.size(); p += 4) image.rgba[p] = 255;
    return image;
}

TEST(ComparePictures, OneChannelOffBy10OnAQuarterOfThePixels) {
    const Image reference = grey(20, 10, 100);
    Image picture = reference;
    for (std::size_t p = 0; p < 200; p += 4) picture.rgba[p * 4 + 1] = 110;  // green, 50 of 200 pixels
    Result<Comparison> c = compare_pictures(reference, picture, {}, "p.png");
    ASSERT_TRUE(c) << c.error();
    // MSE over R, G, B: 50 * 10^2 / (200 * 3).
    EXPECT_DOUBLE_EQ(c->psnr, 10.0 * std::log10(255.0 * 255.0 / (5000.0 / 600.0)));  // 38.92 dB
    EXPECT_DOUBLE_EQ(c->off_share, 0.25);
    EXPECT_EQ(c->max_difference, 10);
    EXPECT_EQ(c->compared, 200u);
    EXPECT_EQ(c->pixels, 200u);
    EXPECT_TRUE(c->matches);
    Result<Comparison> strict = compare_pictures(reference, picture, {}, "p.png", 39.0);
    ASSERT_TRUE(strict);
    EXPECT_FALSE(strict->matches);
    EXPECT_EQ(strict->psnr, c->psnr);
}

TEST(ComparePictures, OffMeansMoreThan8LevelsInAnyChannel) {
    const Image reference = grey(4, 1, 100);
    Image picture = reference;
    picture.rgba[0 * 4 + 0] = 108;  // 8: not off
    picture.rgba[1 * 4 + 2] = 91;   // 9: off
    picture.rgba[2 * 4 + 0] = 105, picture.rgba[2 * 4 + 1] = 95, picture.rgba[2 * 4 + 2] = 107;  // 5, 5, 7: not off
    picture.rgba[3 * 4 + 3] = 0;    // alpha: not compared at all
    Result<Comparison> c = compare_pictures(reference, picture, {}, "p.png");
    ASSERT_TRUE(c) << c.error();
    EXPECT_DOUBLE_EQ(c->off_share, 0.25);
    EXPECT_EQ(c->max_difference, 9);
    EXPECT_DOUBLE_EQ(c->psnr, 10.0 * std::log10(255.0 * 255.0 / ((64.0 + 81.0 + 25.0 + 25.0 + 49.0) / 12.0)));
}

TEST(ComparePictures, TheMaskDecidesWhatCounts) {
    const Image reference = grey(10, 10, 50);
    Image picture = reference;
    std::vector<std::uint8_t> mask(100, 1);
    for (int p = 0; p < 10; ++p) {
        picture.rgba[p * 4 + 0] = 250;  // the top row: 200 levels off in red
        mask[p] = 0;                    // and left out
    }
    Result<Comparison> kept = compare_pictures(reference, picture, mask, "p.png");
    ASSERT_TRUE(kept) << kept.error();
    EXPECT_TRUE(std::isinf(kept->psnr));
    EXPECT_EQ(kept->off_share, 0.0);
    EXPECT_EQ(kept->max_difference, 0);
    EXPECT_EQ(kept->compared, 90u);
    EXPECT_TRUE(kept->matches);
    mask[0] = 1;  // one of them back in: 1 of 91 pixels off by 200 in one channel
    Result<Comparison> one = compare_pictures(reference, picture, mask, "p.png");
    ASSERT_TRUE(one);
    EXPECT_DOUBLE_EQ(one->off_share, 1.0 / 91.0);
    EXPECT_DOUBLE_EQ(one->psnr, 10.0 * std::log10(255.0 * 255.0 / (40000.0 / 273.0)));
    EXPECT_FALSE(one->matches);  // 26.5 dB
}

TEST(ComparePictures, SizeMismatchAndNothingToCompareAreErrors) {
    Result<Comparison> sizes = compare_pictures(grey(8, 6, 0), grey(6, 8, 0), {}, "sub/alice.png");
    ASSERT_FALSE(sizes);
    EXPECT_CONTAINS(sizes.error(), "sub/alice.png");
    EXPECT_CONTAINS(sizes.error(), "6x8");
    EXPECT_CONTAINS(sizes.error(), "8x6");
    EXPECT_EQ(sizes.error().find('\n'), std::string::npos);
    Status same = check_picture_size(grey(6, 8, 0), 6, 8, "a.png");
    EXPECT_TRUE(same);
    Result<Comparison> nothing = compare_pictures(grey(2, 2, 0), grey(2, 2, 9), std::vector<std::uint8_t>(4, 0), "a.png");
    ASSERT_FALSE(nothing);
    EXPECT_CONTAINS(nothing.error(), "a.png");
}

TEST(ComparePictures, TheLine) {
    Comparison c;
    c.psnr = 41.2749;
    c.off_share = 0.0035;
    c.pixels = 1000;
    c.compared = 979;
    c.min_psnr = 35.0;
    c.matches = true;
    EXPECT_EQ(comparison_line(c),
              "PSNR 41.27 dB, 0.35% of pixels more than 8 levels off (2.1% left out at the silhouette; threshold 35 dB): "
              "matches");
    c.psnr = std::numeric_limits<double>::infinity();
    c.min_psnr = 40.5;
    EXPECT_EQ(comparison_line(c).substr(0, 13), "PSNR inf dB, ");
    EXPECT_CONTAINS(comparison_line(c), "threshold 40.5 dB): matches");
    c.psnr = 20.0;
    c.matches = false;
    EXPECT_EQ(comparison_line(c).substr(comparison_line(c).size() - 9), ": differs");
}

TEST(DifferenceMap, BlackRedYellowWhiteAndGreyWhereLeftOut) {
    const Image reference = grey(8, 1, 100);
    Image picture = reference;
    const std::array<int, 8> offsets{0, 16, 32, 48, 64, 96, 150, 0};
    for (int x = 0; x < 8; ++x) picture.rgba[x * 4 + 2] = std::uint8_t(100 + offsets[x]);  // blue channel
    picture.rgba[7 * 4 + 0] = 0;  // the last pixel 100 off in red, but left out
    std::vector<std::uint8_t> mask(8, 1);
    mask[7] = 0;
    const Image heat = difference_map(reference, picture, mask);
    ASSERT_EQ(heat.width, 8);
    ASSERT_EQ(heat.height, 1);
    auto at = [&](int x) {
        return std::array<int, 4>{heat.rgba[x * 4], heat.rgba[x * 4 + 1], heat.rgba[x * 4 + 2], heat.rgba[x * 4 + 3]};
    };
    EXPECT_EQ(at(0), (std::array<int, 4>{0, 0, 0, 255}));        // agree: black
    EXPECT_EQ(at(1), (std::array<int, 4>{128, 0, 0, 255}));      // 16: dark red
    EXPECT_EQ(at(2), (std::array<int, 4>{255, 0, 0, 255}));      // 32: red
    EXPECT_EQ(at(3), (std::array<int, 4>{255, 128, 0, 255}));    // 48: orange
    EXPECT_EQ(at(4), (std::array<int, 4>{255, 255, 0, 255}));    // 64: yellow
    EXPECT_EQ(at(5), (std::array<int, 4>{255, 255, 255, 255}));  // 96: white
    EXPECT_EQ(at(6), (std::array<int, 4>{255, 255, 255, 255}));  // beyond: white
    EXPECT_EQ(at(7), (std::array<int, 4>{112, 112, 112, 255}));  // left out, 100 off: the brightest grey
    mask[7] = 0, mask[0] = 0;
    EXPECT_EQ(difference_map(reference, reference, mask).rgba[0], 48);  // left out, agreeing: dim grey
}

TEST(MinPsnr, DefaultsTo35AndTo30ForTheBumpyMirror) {
    EXPECT_EQ(default_min_psnr(Part::Sphere), 35.0);
    EXPECT_EQ(default_min_psnr(Part::Background), 35.0);
    EXPECT_EQ(default_min_psnr(Part::Mirror), 35.0);
    EXPECT_EQ(default_min_psnr(Part::BumpMirror), 30.0);
}

TEST(MinPsnr, ParsedWithinItsRange) {
    for (const auto& [text, value] : {std::pair{"35", 35.0}, std::pair{"1", 1.0}, std::pair{"100", 100.0},
                                      std::pair{"40.5", 40.5}})
    {
        Result<double> parsed = parse_min_psnr(text);
        ASSERT_TRUE(parsed) << text << ": " << parsed.error();
        EXPECT_DOUBLE_EQ(*parsed, value);
    }
    for (const char* text : {"0.99", "100.01", "-35", "abc", "", "inf", "nan", "35dB"}) {
        Result<double> parsed = parse_min_psnr(text);
        ASSERT_FALSE(parsed) << text;
        EXPECT_CONTAINS(parsed.error(), "decibels from 1 to 100");
        EXPECT_CONTAINS(parsed.error(), "\"" + std::string(text) + "\"");
    }
}

}  // namespace
}  // namespace envmap

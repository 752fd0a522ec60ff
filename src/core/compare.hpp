// Checking a picture against the reference render of the same view (envmap-render --compare): the
// pixels to compare, PSNR and the share of pixels off, the verdict, and a heat map of the differences.
// Platform-free: it takes images and a Frame; reading and writing the files is the shell's business.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "frame.hpp"
#include "image.hpp"
#include "result.hpp"

namespace envmap {

// The course's fixed reference view, for a student's own program (README's table, the page's "Use
// the reference view"): the options of envmap-render, the page's URL parameters without the dashes.
constexpr const char* kReferenceView = "--size=512x512 --eye=1.9,0.45,2.0 --target=0,0,0 --up=0,1,0 --fovy=45 "
                                       "--near=0.1 --far=10 --subdivisions=6";

// A picture matches when its PSNR over the compared pixels is at least this (--min-psnr).
constexpr double kDefaultMinPsnr = 35.0;
// Part 4's bumps turn the 8-bit filtering of the normal map into visible differences: a correct
// picture from the CPU reference gets 33.0-36.2 dB against the GL render (default textures, seven
// views), every wrong one measured 22.6 dB or less (a face swapped, a mirrored picture, the normal
// map upside down or mirrored, part 3's picture). Parts 1-3: 45-50 dB correct, 28.2 dB or less wrong.
constexpr double kBumpMirrorMinPsnr = 30.0;
// The threshold of a part when --min-psnr is not given.
double default_min_psnr(Part part);
constexpr double kMinPsnrLowest = 1.0, kMinPsnrHighest = 100.0;  // the range --min-psnr takes
// Pixels whose centre lies within this many pixels of the sphere's projected silhouette, on either
// side, are left out: a student's own mesh and rasteriser differ legitimately there (subdivision 5
// against 6 alone gives 35.7 dB over the whole picture).
constexpr double kSilhouetteBand = 2.0;
// A pixel is "off" when one of its R, G, B is more than this many levels away.
constexpr int kOffLevels = 8;

// The distance in pixels from the point (px, py) of the picture (pixels from its top-left corner:
// pixel (x, y)'s centre is (x + 0.5, y + 0.5)) to the silhouette of the unit sphere at the origin
// as `frame`'s camera projects it, found analytically: the angle between the eye ray and the
// direction to the sphere's centre equals asin(1 / |eye|) on the silhouette. +infinity when no
// silhouette can be seen (the eye inside the sphere, or the sphere behind it).
double silhouette_distance(const Frame& frame, double px, double py);

// One byte per pixel, top row first: 1 where the pixel is compared, 0 where its centre is within
// `band` pixels of the silhouette (silhouette_distance <= band).
std::vector<std::uint8_t> comparison_mask(const Frame& frame, double band = kSilhouetteBand);

// A correct picture of a coarser sphere differs inside the outline too: its flat triangles move the
// reflections (part 3 of the reference view, drawn at level 4 against the reference at 6: 31.9 dB;
// at 5: 40.3 dB). When a picture differs from the reference at the view's level, the reference is
// drawn again at each of these levels, the student's mesh being the course's subdivided
// tetrahedron, and the closest one decides; the threshold stays as it is.
constexpr int kFairSubdivisions[] = {4, 5, 6, 7, 8};

struct Comparison {
    double psnr = 0.0;           // dB over R, G and B of the compared pixels; +infinity when they agree
    double off_share = 0.0;      // of the compared pixels, the share with a channel more than kOffLevels off
    int max_difference = 0;      // the largest channel difference among the compared pixels
    std::size_t compared = 0;    // pixels compared
    std::size_t pixels = 0;      // all pixels
    double min_psnr = kDefaultMinPsnr;
    bool matches = false;        // psnr >= min_psnr
    int subdivisions = 0;        // the level the reference's sphere was drawn at, when not the view's (0)
};

// Fails, naming both sizes, unless `picture` (named `name`, e.g. its file) is width x height.
Status check_picture_size(const Image& picture, int width, int height, const std::string& name);

// Compares `picture` (named `name` in messages, e.g. its file) with the `reference` render over the
// pixels `mask` keeps (all if empty), on R, G and B: alpha is not compared. Fails, naming both
// sizes, when the sizes differ, and when the mask leaves no pixel to compare.
Result<Comparison> compare_pictures(const Image& reference, const Image& picture, const std::vector<std::uint8_t>& mask,
                                    const std::string& name, double min_psnr = kDefaultMinPsnr);

// The one line envmap-render prints (without a newline), the verdict last:
// "PSNR 41.27 dB, 0.35% of pixels more than 8 levels off (2.1% left out at the silhouette; threshold 35 dB): matches"
// The PSNR is "inf" when the compared pixels agree exactly.
std::string comparison_line(const Comparison& comparison);

// The heat map of where two pictures of the same size differ, by each pixel's largest channel
// difference d: black where they agree, through red (d = 32) and yellow (d = 64) to white (d >= 96).
// Pixels the mask leaves out are dimmed grey (48 where they agree, up to 112 at d >= 96). Opaque.
Image difference_map(const Image& reference, const Image& picture, const std::vector<std::uint8_t>& mask);
constexpr int kDifferenceMapWhite = 96;  // the difference shown white

// The value of --min-psnr: decibels from kMinPsnrLowest to kMinPsnrHighest.
Result<double> parse_min_psnr(std::string_view text);

}  // namespace envmap

// The debug cube map: a colour per face, an 8x8 grid, a big upright label, a marker in the
// top-left corner and, along each edge, the label of the face beyond that edge. The letters are
// stroked line segments, antialiased by their distance to the pixel centre.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "cube_face.hpp"
#include "generators.hpp"

namespace envmap::textures {
namespace {

struct Seg {
    double x0, y0, x1, y1;
};

// Stroke glyphs in a box 0.62 wide and 1 high, y down.
std::vector<Seg> glyph(char c) {
    const double W = 0.62, M = W / 2;
    switch (c) {
        case 'X': return {{0, 0, W, 1}, {W, 0, 0, 1}};
        case 'Y': return {{0, 0, M, 0.5}, {W, 0, M, 0.5}, {M, 0.5, M, 1}};
        case 'Z': return {{0, 0, W, 0}, {W, 0, 0, 1}, {0, 1, W, 1}};
        case 'T': return {{0, 0, W, 0}, {M, 0, M, 1}};
        case 'L': return {{0, 0, 0, 1}, {0, 1, W, 1}};
        case '+': return {{0, 0.5, W, 0.5}, {M, 0.5 - M, M, 0.5 + M}};
        case '-': return {{0.04, 0.5, W - 0.04, 0.5}};
        default: return {};
    }
}

double seg_distance(double px, double py, const Seg& s) {
    const double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
    const double l2 = dx * dx + dy * dy;
    double t = l2 > 0 ? ((px - s.x0) * dx + (py - s.y0) * dy) / l2 : 0.0;
    t = clamp01(t);
    const double ex = px - (s.x0 + t * dx), ey = py - (s.y0 + t * dy);
    return std::sqrt(ex * ex + ey * ey);
}

// A line of text laid out in pixels: glyph height `size`, top-left corner at (x, y).
struct Text {
    std::vector<Seg> segs;  // in pixels
    double halfWidth = 1;   // stroke half width in pixels
};

double text_width(const std::string& s, double size) {
    const double advance = 0.62 + 0.34;
    return size * (advance * static_cast<double>(s.size()) - 0.34);
}

Text layout(const std::string& s, double x, double y, double size, double stroke) {
    Text t;
    t.halfWidth = 0.5 * stroke;
    // keep the strokes inside the nominal box
    const double inset = 0.5 * stroke;
    const double sx = (size * 0.62 - 2 * inset) / 0.62, sy = (size - 2 * inset);
    double pen = x;
    for (char c : s) {
        for (const Seg& g : glyph(c))
            t.segs.push_back({pen + inset + g.x0 * sx, y + inset + g.y0 * sy, pen + inset + g.x1 * sx,
                              y + inset + g.y1 * sy});
        pen += size * (0.62 + 0.34);
    }
    return t;
}

// Signed distance (pixels) from a point to the stroked text.
double text_sd(const Text& t, double px, double py) {
    double d = 1e9;
    for (const Seg& s : t.segs) d = std::min(d, seg_distance(px, py, s));
    return d - t.halfWidth;
}

// Coverage of a shape with signed distance sd at a pixel (1-pixel wide antialiasing).
double coverage(double sd) { return clamp01(0.5 - sd); }

const std::array<dvec3, 6> kFaceColours = {{
    {0.86, 0.26, 0.24},  // +X red
    {0.22, 0.78, 0.82},  // -X cyan
    {0.30, 0.72, 0.28},  // +Y green
    {0.78, 0.30, 0.78},  // -Y magenta
    {0.26, 0.42, 0.90},  // +Z blue
    {0.92, 0.82, 0.22},  // -Z yellow
}};

}  // namespace

Image debug_face(int face) {
    constexpr int N = 256;
    const dvec3 white = {1, 1, 1}, black = {0.05, 0.05, 0.05};
    const dvec3 bg = kFaceColours[face];
    const dvec3 gridCol = bg * 0.55;
    const dvec3 lightBg = lerp(bg, white, 0.55);
    Image image = opaque_image(N, N);

    // big label, centred
    const std::string label = kFaceLabels[face];
    const double bigSize = 104.0;
    const double bw = text_width(label, bigSize);
    const Text big = layout(label, 0.5 * (N - bw), 0.5 * (N - bigSize), bigSize, 15.0);

    // corner marker text
    const Text tl = layout("TL", 5.0, 5.0, 15.0, 2.6);

    // neighbour labels: for the midpoint of each edge, step past it and see which face it is
    std::vector<Text> edges;
    const double small = 16.0, margin = 9.0;
    const double mids[4][2] = {{0.0, -1.02}, {1.02, 0.0}, {0.0, 1.02}, {-1.02, 0.0}};  // top right bottom left
    for (int e = 0; e < 4; ++e) {
        const int nb = face_of(face_direction(face, mids[e][0], mids[e][1]));
        const std::string s = kFaceLabels[nb];
        const double w = text_width(s, small);
        double x = 0, y = 0;
        switch (e) {
            case 0: x = 0.5 * (N - w); y = margin; break;
            case 1: x = N - margin - w; y = 0.5 * (N - small); break;
            case 2: x = 0.5 * (N - w); y = N - margin - small; break;
            default: x = margin; y = 0.5 * (N - small); break;
        }
        edges.push_back(layout(s, x, y, small, 2.8));
    }

    for (int j = 0; j < N; ++j) {
        for (int i = 0; i < N; ++i) {
            const double px = i + 0.5, py = j + 0.5;
            dvec3 c = bg;
            // grid: 8x8 cells; lines 2 px, the centre lines 4 px
            auto line_sd = [](double p, double cell, double half) {
                const double m = std::fmod(p, cell);
                return std::min(m, cell - m) - half;
            };
            double g = std::min(line_sd(px, 32.0, 1.0), line_sd(py, 32.0, 1.0));
            g = std::min(g, std::min(std::fabs(px - 128.0), std::fabs(py - 128.0)) - 2.0);
            c = lerp(c, gridCol, coverage(g));
            // edge neighbour labels on a light plate
            for (const Text& t : edges) {
                const double sd = text_sd(t, px, py);
                c = lerp(c, lightBg, coverage(sd - 3.0));
                c = lerp(c, black, coverage(sd));
            }
            // top-left marker: a black right triangle with "TL" in white
            const double tri = (px + py - 60.0) / std::sqrt(2.0);
            c = lerp(c, black, coverage(tri));
            c = lerp(c, white, coverage(text_sd(tl, px, py)));
            // big label: white with a black outline
            const double sd = text_sd(big, px, py);
            c = lerp(c, black, coverage(sd - 4.0));
            c = lerp(c, white, coverage(sd));

            set_pixel(image, i, j, c);
        }
    }
    return image;
}

}  // namespace envmap::textures

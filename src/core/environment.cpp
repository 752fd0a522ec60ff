// One image file as the whole environment (environment.hpp): the kind from the aspect, the checks
// from the header alone, and the conversion into GL cube-map faces.
#include "environment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <glm/gtc/packing.hpp>

namespace envmap {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint16_t kHalfOne = 0x3c00;

// Where each face sits in a cross or strip, in cells, and whether it is turned by 180 degrees.
struct Cell {
    int column, row;
    bool rotated;
};
std::array<Cell, kFaceCount> cells_of(EnvironmentKind kind) {
    switch (kind) {
        case EnvironmentKind::HorizontalCross:  // middle row -X +Z +X -Z, +Y above +Z, -Y below
            return {{{2, 1, false}, {0, 1, false}, {1, 0, false}, {1, 2, false}, {1, 1, false}, {3, 1, false}}};
        case EnvironmentKind::VerticalCross:  // +Y; -X +Z +X; -Y; -Z upside down
            return {{{2, 1, false}, {0, 1, false}, {1, 0, false}, {1, 2, false}, {1, 1, false}, {1, 3, true}}};
        case EnvironmentKind::HorizontalStrip:
            return {{{0, 0, false}, {1, 0, false}, {2, 0, false}, {3, 0, false}, {4, 0, false}, {5, 0, false}}};
        case EnvironmentKind::VerticalStrip:
        case EnvironmentKind::Panorama:
            break;
    }
    return {{{0, 0, false}, {0, 1, false}, {0, 2, false}, {0, 3, false}, {0, 4, false}, {0, 5, false}}};
}

// The cells of a cross or strip, copied texel for texel (4 values a texel, bytes or halves).
template <class T>
std::array<std::vector<T>, kFaceCount> copy_cells(const std::vector<T>& source, int width, EnvironmentKind kind,
                                                  int side) {
    std::array<std::vector<T>, kFaceCount> faces;
    const std::array<Cell, kFaceCount> cells = cells_of(kind);
    const std::size_t row = std::size_t(side) * 4;
    for (int f = 0; f < kFaceCount; ++f) {
        std::vector<T>& face = faces[f];
        face.resize(row * side);
        const Cell& cell = cells[f];
        for (int y = 0; y < side; ++y) {
            const std::size_t from_y = std::size_t(cell.row) * side + (cell.rotated ? side - 1 - y : y);
            const T* from = source.data() + (from_y * width + std::size_t(cell.column) * side) * 4;
            T* to = face.data() + y * row;
            if (!cell.rotated) {
                std::copy(from, from + row, to);
            } else {
                for (int x = 0; x < side; ++x) std::copy(from + (side - 1 - x) * 4, from + (side - x) * 4, to + x * 4);
            }
        }
    }
    return faces;
}

// A panorama resampled into the six faces: each face texel's centre turned into its direction, the
// direction into the panorama's (u, v) and the four texels around it blended in float, the first
// `Channels` of each (an HDR source's alpha is 1 anyway). `texel(i)` gives value i of the source as
// a float; `store(value)` turns a blended value into the face's type.
template <class T, int Channels, class Texel, class Store>
std::array<std::vector<T>, kFaceCount> resample_panorama(int width, int height, int side, Texel texel, Store store) {
    std::array<std::vector<T>, kFaceCount> faces;
    for (std::vector<T>& face : faces) face.resize(std::size_t(side) * side * 4);
    // The blend of the four texels around (u, v) into out[0..3]. Texel centres at (i + 0.5) / size;
    // the top row is v = 1.
    auto sample = [&](double u, double v, T* out) {
        const double px = u * width - 0.5, py = (1.0 - v) * height - 0.5;
        const double fx0 = std::floor(px), fy0 = std::floor(py);
        const float ax = float(px - fx0), ay = float(py - fy0);
        int x0 = int(fx0) % width;
        if (x0 < 0) x0 += width;
        const int x1 = x0 + 1 == width ? 0 : x0 + 1;  // u wraps
        const int y0 = std::clamp(int(fy0), 0, height - 1), y1 = std::clamp(int(fy0) + 1, 0, height - 1);
        const std::size_t i00 = (std::size_t(y0) * width + x0) * 4, i10 = (std::size_t(y0) * width + x1) * 4;
        const std::size_t i01 = (std::size_t(y1) * width + x0) * 4, i11 = (std::size_t(y1) * width + x1) * 4;
        for (int c = 0; c < Channels; ++c) {
            const float top = texel(i00 + c) + (texel(i10 + c) - texel(i00 + c)) * ax;
            const float bottom = texel(i01 + c) + (texel(i11 + c) - texel(i01 + c)) * ax;
            out[c] = store(top + (bottom - top) * ay);
        }
    };
    // The panorama coordinates of a direction (not necessarily of unit length).
    auto panorama_uv = [](const std::array<double, 3>& d, double& u, double& v) {
        const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        u = std::atan2(d[2], d[0]) / (2.0 * kPi) + 0.5;
        v = std::asin(std::clamp(d[1] / length, -1.0, 1.0)) / kPi + 0.5;
    };
    // The work is an atan2 and an asin a texel, and the faces share them: at the same (s, t) the
    // four side faces are +Z turned about the y axis (+X: (x, z) = (1, -sc), +Z's (sc, 1) turned by
    // -90 degrees; -X by +90; -Z by 180), so they have +Z's v and its u shifted by a quarter turn;
    // -Y is +Y mirrored in y and z, so its u is 1 - u and its v 1 - v (the GL table, face_direction).
    for (int y = 0; y < side; ++y) {
        const double t = (y + 0.5) / side;
        for (int x = 0; x < side; ++x) {
            const double s = (x + 0.5) / side;
            double u_side, v_side, u_top, v_top;
            panorama_uv(face_direction(int(Face::PositiveZ), s, t), u_side, v_side);
            panorama_uv(face_direction(int(Face::PositiveY), s, t), u_top, v_top);
            const std::size_t at = (std::size_t(y) * side + x) * 4;
            sample(u_side - 0.25, v_side, faces[int(Face::PositiveX)].data() + at);
            sample(u_side + 0.25, v_side, faces[int(Face::NegativeX)].data() + at);
            sample(u_top, v_top, faces[int(Face::PositiveY)].data() + at);
            sample(1.0 - u_top, 1.0 - v_top, faces[int(Face::NegativeY)].data() + at);
            sample(u_side, v_side, faces[int(Face::PositiveZ)].data() + at);
            sample(u_side + 0.5, v_side, faces[int(Face::NegativeZ)].data() + at);
        }
    }
    return faces;
}

}  // namespace

const char* environment_kind_name(EnvironmentKind kind) {
    switch (kind) {
        case EnvironmentKind::Panorama: return "equirectangular panorama";
        case EnvironmentKind::HorizontalCross: return "horizontal cross";
        case EnvironmentKind::VerticalCross: return "vertical cross";
        case EnvironmentKind::HorizontalStrip: return "horizontal strip";
        case EnvironmentKind::VerticalStrip: return "vertical strip";
    }
    return "environment";
}

Result<EnvironmentKind> environment_kind(const ImageInfo& size, const std::string& name) {
    // 64-bit products: the sides come from headers. With the aspect exact, the cells are whole
    // squares by themselves (3w = 4h makes w a multiple of 4 and h of 3, and so on).
    const std::int64_t w = size.width, h = size.height;
    if (w > 0 && h > 0) {
        if (w == 2 * h) return EnvironmentKind::Panorama;
        if (3 * w == 4 * h) return EnvironmentKind::HorizontalCross;
        if (4 * w == 3 * h) return EnvironmentKind::VerticalCross;
        if (w == 6 * h) return EnvironmentKind::HorizontalStrip;
        if (h == 6 * w) return EnvironmentKind::VerticalStrip;
    }
    return Error{name + ": " + size_text(size.width, size.height) +
                 " is not the shape of an environment: a panorama is 2:1, a cross 4:3 or 3:4, a strip 6:1 or 1:6"};
}

int environment_face_size(EnvironmentKind kind, const ImageInfo& size, const TextureLimits& limits) {
    switch (kind) {
        case EnvironmentKind::HorizontalCross: return size.width / 4;
        case EnvironmentKind::VerticalCross: return size.width / 3;
        case EnvironmentKind::HorizontalStrip: return size.height;
        case EnvironmentKind::VerticalStrip: return size.width;
        case EnvironmentKind::Panorama: break;
    }
    // The equator's texel density: its width spans the four side faces.
    int side = std::max(1, size.width / 4);
    side = std::min(side, limits.max_cube_face);
    if (limits.device_max_cube_face > 0) side = std::min(side, limits.device_max_cube_face);
    return std::max(side, 1);
}

Result<EnvironmentKind> check_environment(const ImageInfo& size, int bytes_per_texel, const std::string& name,
                                          const TextureLimits& limits) {
    if (size.width > kMaxImageSide || size.height > kMaxImageSide)
        return Error{name + ": " + size_text(size.width, size.height) + " is larger than the limit of " +
                     std::to_string(kMaxImageSide) + " pixels a side"};
    Result<EnvironmentKind> kind = environment_kind(size, name);
    if (!kind) return kind;
    const int side = environment_face_size(*kind, size, limits);
    // A cell is copied as it is, so it must fit as a face; a panorama's faces are made to fit.
    if (Status fits = check_cube_face_size(name, side, side, limits); !fits) return Error{fits.error()};
    const std::uint64_t bytes =
        texture_bytes(size.width, size.height, bytes_per_texel) + cube_map_bytes(side, bytes_per_texel);
    const std::string what = std::string("the ") + environment_kind_name(*kind) + " of " +
                             size_text(size.width, size.height) + " and its six faces of " + size_text(side, side) +
                             " need";
    if (Status fits = check_texture_budget(name, what, bytes, 0, limits); !fits) return Error{fits.error()};
    return kind;
}

Result<CubeMap> unwrap_environment(const Image& image, EnvironmentKind kind, const std::string& name,
                                   const TextureLimits& limits) {
    const ImageInfo size{image.width, image.height};
    Result<EnvironmentKind> checked = check_environment(size, image.bytes_per_texel(), name, limits);
    if (!checked) return Error{checked.error()};
    if (*checked != kind)
        return Error{name + ": " + size_text(image.width, image.height) + " is the shape of " +
                     (*checked == EnvironmentKind::Panorama ? "an " : "a ") + environment_kind_name(*checked) +
                     ", not of the " + environment_kind_name(kind) + " asked for"};
    const std::size_t values = std::size_t(image.width) * std::size_t(image.height) * 4;
    if ((image.hdr() ? image.half.size() : image.rgba.size()) != values)
        return Error{name + ": the pixels do not match the size " + size_text(image.width, image.height)};

    const int side = environment_face_size(kind, size, limits);
    CubeMap cube;
    if (kind != EnvironmentKind::Panorama) {
        if (image.hdr()) {
            std::array<std::vector<std::uint16_t>, kFaceCount> faces = copy_cells(image.half, image.width, kind, side);
            for (int f = 0; f < kFaceCount; ++f) cube.faces[f] = Image{side, side, {}, std::move(faces[f])};
        } else {
            std::array<std::vector<std::uint8_t>, kFaceCount> faces = copy_cells(image.rgba, image.width, kind, side);
            for (int f = 0; f < kFaceCount; ++f) cube.faces[f] = Image{side, side, std::move(faces[f]), {}};
        }
        return cube;
    }

    if (image.hdr()) {
        // Halves to floats through a table (256 KiB) rather than a conversion at every tap.
        std::vector<float> table(65536);
        for (std::size_t i = 0; i < table.size(); ++i) table[i] = glm::unpackHalf1x16(std::uint16_t(i));
        const std::uint16_t* half = image.half.data();
        std::array<std::vector<std::uint16_t>, kFaceCount> faces = resample_panorama<std::uint16_t, 3>(
            image.width, image.height, side, [&](std::size_t i) { return table[half[i]]; },
            [](float v) { return glm::packHalf1x16(std::min(v, 65504.0f)); });
        for (int f = 0; f < kFaceCount; ++f) {
            for (std::size_t i = 3; i < faces[f].size(); i += 4) faces[f][i] = kHalfOne;  // alpha, not resampled
            cube.faces[f] = Image{side, side, {}, std::move(faces[f])};
        }
    } else {
        const std::uint8_t* rgba = image.rgba.data();
        std::array<std::vector<std::uint8_t>, kFaceCount> faces = resample_panorama<std::uint8_t, 4>(
            image.width, image.height, side, [&](std::size_t i) { return float(rgba[i]); },
            [](float v) { return std::uint8_t(std::clamp(v + 0.5f, 0.0f, 255.0f)); });  // to nearest
        for (int f = 0; f < kFaceCount; ++f) cube.faces[f] = Image{side, side, std::move(faces[f]), {}};
    }
    return cube;
}

}  // namespace envmap

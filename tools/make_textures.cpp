// envmap-make-textures: writes the project's default textures, procedurally and reproducibly.
//
//   envmap-make-textures OUTDIR
//
// writes
//   OUTDIR/sky/{posx,negx,posy,negy,posz,negz}.jpg    512x512 JPEG: a sunny lake-and-mountains panorama
//   OUTDIR/debug/{posx,negx,posy,negy,posz,negz}.png  256x256 PNG: coloured, gridded, labelled faces
//   OUTDIR/normalmap.png                               512x256 PNG: tangent-space normals, hammered metal
//   OUTDIR/room/{posx,...,negz}.jpg, room.txt           512x512 JPEG: a box room (tiles, a window, a door) seen
//                                                      from its probe, and the room's corners and probe as
//                                                      the options --room and --probe (core/environment_file)
//   OUTDIR/sunsky.hdr                                  1024x512 run-length Radiance .hdr: the HDR showcase,
//                                                      an equirectangular panorama of a sunny sky whose sun
//                                                      (radiance ~3000) saturates at EV 0 and is a disc at -8
//
// Every texel of a cube face is computed from its 3-D direction (textures/cube_face.hpp), so the
// faces meet without seams; so is every pixel of the panorama, which wraps without one. Nothing is
// random: all noise is value/gradient noise from an integer hash (textures/noise.hpp), and the
// output is the same on every run. The files are RGB, without alpha; the .hdr holds linear
// radiance (RGBE). The test `textures_reproducible` (tools/CMakeLists.txt) regenerates everything and
// compares it with the committed files in textures/.

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "core/hdr.hpp"
#include "core/image.hpp"
#include "native/files.hpp"
#include "textures/cube_face.hpp"
#include "textures/generators.hpp"

namespace {

namespace fs = std::filesystem;
using envmap::Image;
using envmap::Result;

constexpr int kSkyFaceSize = 512;
constexpr int kJpegQuality = 90;
constexpr int kChannels = 3;  // RGB
constexpr int kSunSkyWidth = 1024, kSunSkyHeight = 512;

bool ensure_dir(const fs::path& p) {
    std::error_code ec;
    fs::create_directories(p, ec);
    if (ec) {
        std::fprintf(stderr, "envmap-make-textures: cannot create %s: %s\n", p.string().c_str(),
                     ec.message().c_str());
        return false;
    }
    return true;
}

// Writes the bytes of a width x height image to p and says so.
bool write_bytes(const fs::path& p, int width, int height, const std::string& bytes) {
    if (const envmap::Status written = envmap::write_file(p.string(), bytes); !written) {
        std::fprintf(stderr, "envmap-make-textures: %s\n", written.error().c_str());
        return false;
    }
    std::printf("wrote %s (%dx%d, %zu bytes)\n", p.string().c_str(), width, height, bytes.size());
    return true;
}

// Writes encoded image bytes to p and says so.
bool write(const fs::path& p, const Image& image, const Result<std::string>& encoded) {
    if (!encoded) {
        std::fprintf(stderr, "envmap-make-textures: %s: %s\n", p.string().c_str(), encoded.error().c_str());
        return false;
    }
    return write_bytes(p, image.width, image.height, encoded.value());
}

bool write_png(const fs::path& p, const Image& image) {
    return write(p, image, envmap::encode_png(image, kChannels));
}

bool write_jpeg(const fs::path& p, const Image& image) {
    return write(p, image, envmap::encode_jpeg(image, kChannels, kJpegQuality));
}

std::string face_file(int face, const char* extension) {
    return envmap::textures::kFaceNames[face] + std::string(extension);
}

}  // namespace

int main(int argc, char** argv) {
    namespace textures = envmap::textures;
    if (argc != 2) {
        std::fprintf(stderr,
                     "usage: envmap-make-textures OUTDIR\n"
                     "  writes OUTDIR/sky/*.jpg, OUTDIR/debug/*.png, OUTDIR/room/*.jpg and room.txt, OUTDIR/normalmap.png\n"
                     "  and OUTDIR/sunsky.hdr\n");
        return 2;
    }
    const fs::path out = argv[1];
    if (!ensure_dir(out / "sky") || !ensure_dir(out / "debug")) return 1;
    for (int face = 0; face < 6; ++face)
        if (!write_png(out / "debug" / face_file(face, ".png"), textures::debug_face(face))) return 1;
    if (!write_png(out / "normalmap.png", textures::hammered_metal_normals())) return 1;
    const std::array<Image, 6> sky = textures::sky_faces(kSkyFaceSize);
    for (int face = 0; face < 6; ++face)
        if (!write_jpeg(out / "sky" / face_file(face, ".jpg"), sky[face])) return 1;
    if (!ensure_dir(out / "room")) return 1;
    const std::array<Image, 6> room = textures::room_faces(kSkyFaceSize);
    for (int face = 0; face < 6; ++face)
        if (!write_jpeg(out / "room" / face_file(face, ".jpg"), room[face])) return 1;
    const auto numbers = [](textures::dvec3 v) {
        char text[64];
        std::snprintf(text, sizeof text, "%g,%g,%g", v.x, v.y, v.z);
        return std::string(text);
    };
    const std::string options = "--room=" + numbers(textures::kRoomMin) + "," + numbers(textures::kRoomMax) +
                                " --probe=" + numbers(textures::kRoomProbe) + "\n";
    if (const envmap::Status written = envmap::write_file((out / "room" / "room.txt").string(), options); !written) {
        std::fprintf(stderr, "envmap-make-textures: %s\n", written.error().c_str());
        return 1;
    }
    const std::vector<float> sunSky = textures::sun_sky_panorama(kSunSkyWidth, kSunSkyHeight);
    if (!write_bytes(out / "sunsky.hdr", kSunSkyWidth, kSunSkyHeight,
                     envmap::encode_hdr(kSunSkyWidth, kSunSkyHeight, sunSky, true)))
        return 1;
    return 0;
}

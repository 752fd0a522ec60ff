// Fuzz target 1: everything that turns bytes into a validated cube map or normal map.
//
// The first input byte picks what the rest is fed to (its low two bits, and bit 2 in mode 0):
//   0  read_image_info + decode_image: one PNG, JPEG or Radiance .hdr file
//   4  one file as the whole environment: read_image_info, check_environment and, within limits
//      chosen by the next byte, decode_image + unwrap_environment (panorama, cross or strip)
//   1  decode_normal_map, within limits chosen by the next byte
//   2  decode_cube_map: five 16-bit lengths cut the rest into six face files (the last takes what
//      is left); the next byte picks the row flip and a device limit
//   3  a cube-map folder on disk: records (name selector, 16-bit length, contents) become files in
//      a scratch folder; find_cube_map_files (layout detection) and load_cube_map read it back
// Limits are small here (faces up to 256 pixels a side) so that each run stays fast; the fixed
// caps themselves are tested in tests/hardening.
#include <array>
#include <filesystem>
#include <fstream>
#include <string>

#include "native/files.hpp"
#include "core/cubemap.hpp"
#include "core/environment.hpp"
#include "core/hdr.hpp"
#include "core/image.hpp"
#include "fuzz_common.hpp"

using namespace envmap;
using envmap::fuzz::check;
using envmap::fuzz::check_message;
using envmap::fuzz::Reader;

namespace {

constexpr std::size_t kPixelsDecoded = std::size_t(1) << 20;  // mode 0 decodes images up to 1024²

TextureLimits small_limits(std::uint8_t choice) {
    TextureLimits limits;
    limits.max_cube_face = 256;
    limits.max_normal_map = 512;
    limits.max_bytes = std::size_t(2) << 20;
    static const int kDeviceLimits[4] = {0, 16, 64, 1024};
    limits.device_max_cube_face = kDeviceLimits[choice & 3];
    limits.device_max_texture = kDeviceLimits[(choice >> 2) & 3];
    if (choice & 0x10) limits.max_bytes = 100000;  // less than one 256² cube map
    return limits;
}

void check_image(const Image& image) {
    check(image.width > 0 && image.height > 0 && image.width <= kMaxImageSide && image.height <= kMaxImageSide,
          "decoded size out of range");
    const std::size_t values = std::size_t(image.width) * std::size_t(image.height) * 4;
    check(image.hdr() ? image.rgba.empty() && image.half.size() == values : image.rgba.size() == values,
          "pixel buffer size");
    for (std::size_t i = 3; i < image.half.size(); i += 4) check(image.half[i] == 0x3c00, "HDR alpha is not 1");
}

void check_cube(const CubeMap& cube, const TextureLimits& limits) {
    const int size = cube.size();
    for (const Image& face : cube.faces) {
        check_image(face);
        check(face.width == size && face.height == size, "cube map faces not square and alike");
    }
    check(size <= limits.max_cube_face, "face above the fixed cap");
    check(limits.device_max_cube_face == 0 || size <= limits.device_max_cube_face, "face above the device limit");
    for (const Image& face : cube.faces) check(face.hdr() == cube.faces[0].hdr(), "HDR and 8-bit faces mixed");
    check(cube_map_bytes(size, cube.faces[0].bytes_per_texel()) <= limits.max_bytes, "cube map above the memory limit");
}

void one_image(std::string_view bytes) {
    const std::string name = "face.png";
    Result<ImageInfo> info = read_image_info(bytes, name);
    if (!info) {
        check_message(info.error(), name + ": ");
        Result<Image> image = decode_image(bytes, name);
        check(!image, "decode_image accepts what read_image_info refuses");
        check(image.error() == info.error(), "read_image_info and decode_image disagree", image.error());
        return;
    }
    check(info->width > 0 && info->height > 0 && info->width <= kMaxImageSide && info->height <= kMaxImageSide,
          "header size out of range");
    if (std::size_t(info->width) * std::size_t(info->height) > kPixelsDecoded) return;
    Result<Image> image = decode_image(bytes, name);
    if (!image) return check_message(image.error(), name + ": ");
    check_image(*image);
    check(image->width == info->width && image->height == info->height, "header and decoded size differ");
    check(image->hdr() == is_radiance(bytes), "HDR images are the Radiance files");
}

// One file as the environment, the way load_environment takes it: nothing decoded before the
// header has passed check_environment.
void environment(Reader& input) {
    const TextureLimits limits = small_limits(input.byte());
    const std::string_view bytes = input.rest();
    const std::string name = "sky.hdr";
    Result<ImageInfo> info = read_image_info(bytes, name);
    if (!info) return check_message(info.error(), name + ": ");
    const int bytes_per_texel = is_radiance(bytes) ? 8 : 4;
    Result<EnvironmentKind> kind = check_environment(*info, bytes_per_texel, name, limits);
    if (!kind) return check_message(kind.error(), name + ": ");
    check(std::uint64_t(info->width) * std::uint64_t(info->height) * std::uint64_t(bytes_per_texel) <= limits.max_bytes,
          "the source passed above the memory limit");
    Result<Image> image = decode_image(bytes, name);
    if (!image) return check_message(image.error(), name + ": ");
    Result<CubeMap> cube = unwrap_environment(*image, *kind, name, limits);
    check(bool(cube), "unwrap_environment refuses what check_environment took", cube ? "" : cube.error());
    check_cube(*cube, limits);
    check(cube->size() == environment_face_size(*kind, *info, limits), "face size is not the one announced");
    check(cube->faces[0].hdr() == image->hdr(), "faces not in the source's format");
}

void normal_map(Reader& input) {
    const TextureLimits limits = small_limits(input.byte());
    const std::string name = "normalmap.jpg";
    Result<Image> image = decode_normal_map(input.rest(), name, limits);
    if (!image) return check_message(image.error(), name + ": ");
    check_image(*image);
    check(image->width <= limits.max_normal_map && image->height <= limits.max_normal_map, "normal map above the cap");
    check(limits.device_max_texture == 0 ||
              (image->width <= limits.device_max_texture && image->height <= limits.device_max_texture),
          "normal map above the device limit");
    check(std::size_t(image->width) * std::size_t(image->height) * 4 <= limits.max_bytes, "normal map above memory");
}

void cube_map(Reader& input) {
    const std::uint8_t choice = input.byte();
    const TextureLimits limits = small_limits(choice);
    std::array<std::size_t, kFaceCount - 1> lengths;
    for (std::size_t& length : lengths) length = input.u16();
    std::array<std::string_view, kFaceCount> faces;
    for (int i = 0; i < kFaceCount - 1; ++i) faces[i] = input.take(lengths[i]);
    faces[kFaceCount - 1] = input.rest();
    const std::array<std::string, kFaceCount> names = {"px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"};
    Result<CubeMap> cube = decode_cube_map(faces, names, choice & 0x20, limits);
    if (!cube) {
        check_message(cube.error());
        bool named = false;
        for (const std::string& name : names) named = named || cube.error().rfind(name + ": ", 0) == 0;
        check(named, "cube-map message names no face", cube.error());
        return;
    }
    check_cube(*cube, limits);
}

// The scratch folder of mode 3, made once and emptied for every input. (Never destroyed, so that
// the atexit handler that removes it can still use it.)
const std::filesystem::path& scratch_folder() {
    static const std::filesystem::path* folder = [] {
        std::string pattern = (std::filesystem::temp_directory_path() / "envmap-fuzz-XXXXXX").string();
        if (!mkdtemp(pattern.data())) fuzz::fail("cannot make a scratch folder");
        std::atexit([] {
            std::error_code ignored;
            std::filesystem::remove_all(scratch_folder(), ignored);
        });
        return new std::filesystem::path(pattern);
    }();
    return *folder;
}

// A face file name of one of the layouts, with one of the extensions: 96 of them.
std::string known_name(unsigned index) {
    const CubeMapLayout& layout = kCubeMapLayouts[index % kCubeMapLayouts.size()];
    return std::string(layout.stems[(index / kCubeMapLayouts.size()) % kFaceCount]) +
           kImageExtensions[(index / (kCubeMapLayouts.size() * kFaceCount)) % kImageExtensions.size()];
}

void folder(Reader& input) {
    const std::uint8_t choice = input.byte();
    const TextureLimits limits = small_limits(choice);
    const std::filesystem::path& root = scratch_folder();
    std::error_code ignored;
    for (const auto& entry : std::filesystem::directory_iterator(root)) std::filesystem::remove_all(entry, ignored);

    for (int records = 0; records < 16 && !input.empty(); ++records) {
        const std::uint8_t selector = input.byte();
        std::string name;
        if (selector < 0xc0) {
            name = known_name(selector);
        } else if (selector < 0xf0) {  // a name of the input's own
            for (char c : input.take(selector & 0x0f)) name += (c == '/' || c == '\0') ? '_' : c;
            if (name.empty() || name == "." || name == "..") continue;
        } else {  // a folder where a face should be
            std::filesystem::create_directory(root / known_name(selector & 0x0f), ignored);
            continue;
        }
        const std::string_view contents = input.take(input.u16());
        std::ofstream(root / name, std::ios::binary).write(contents.data(), std::streamsize(contents.size()));
    }

    const std::string path = root.string();
    Result<CubeMapFiles> files = find_cube_map_files(path);
    Result<CubeMap> cube = load_cube_map(path, limits);
    if (!files) {
        check_message(files.error(), path + ": ");
        check(!cube && cube.error() == files.error(), "load_cube_map and find_cube_map_files disagree");
        return;
    }
    check(files->layout != nullptr, "no layout");
    for (int i = 0; i < kFaceCount; ++i) {
        const std::string& face = files->paths[i];
        const std::string stem = path + "/" + files->layout->stems[i] + ".";
        check(face.rfind(stem, 0) == 0, "face path not of the layout", face);
        check(std::filesystem::is_regular_file(face), "face path is not a file", face);
    }
    if (!cube) return check_message(cube.error(), path + "/");
    check_cube(*cube, limits);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Reader input(data, size);
    const std::uint8_t mode = input.byte();
    switch (mode & 3) {
        case 0:
            if (mode & 4) environment(input);
            else one_image(input.rest());
            break;
        case 1: normal_map(input); break;
        case 2: cube_map(input); break;
        case 3: folder(input); break;
    }
    return 0;
}

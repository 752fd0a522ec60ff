#include "support/test_support.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "native/files.hpp"

namespace envmap::test {

TempDir::TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "envmap-test-XXXXXX").string();
    if (!mkdtemp(pattern.data())) std::abort();
    path_ = pattern;
}

TempDir::~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
}

Image random_image(int width, int height, std::uint32_t seed) {
    std::mt19937 random(seed);
    Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4)};
    for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = (i % 4 == 3) ? 255 : random() & 0xff;
    return image;
}

Image random_normal_map(int width, int height, std::uint32_t seed) {
    std::mt19937 random(seed);
    Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4)};
    for (std::size_t p = 0; p < std::size_t(width) * height; ++p) {
        image.rgba[p * 4 + 0] = std::uint8_t(88 + random() % 81);
        image.rgba[p * 4 + 1] = std::uint8_t(88 + random() % 81);
        image.rgba[p * 4 + 2] = std::uint8_t(215 + random() % 41);
        image.rgba[p * 4 + 3] = 255;
    }
    return image;
}

CubeMap random_cube_map(int size, std::uint32_t seed) {
    CubeMap cube_map;
    for (int i = 0; i < kFaceCount; ++i) cube_map.faces[i] = random_image(size, size, seed * 7 + i);
    return cube_map;
}

void write_cube_map(const std::string& folder, const CubeMapLayout& layout, const CubeMap& cube_map) {
    std::filesystem::create_directories(folder);
    for (int i = 0; i < kFaceCount; ++i) {
        Image face = cube_map.faces[i];
        if (layout.flip_rows) flip_rows(face);
        const Status written = write_png(folder + "/" + layout.stems[i] + ".png", face);
        ASSERT_TRUE(written) << written.error();
    }
}

void write_file(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

std::string read_file_or_die(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) ADD_FAILURE() << "cannot read " << path;
    std::stringstream bytes;
    bytes << file.rdbuf();
    return bytes.str();
}

double psnr(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask) {
    if (a.width != b.width || a.height != b.height) return 0.0;
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t p = 0; p < std::size_t(a.width) * a.height; ++p) {
        if (!mask.empty() && !mask[p]) continue;
        for (int c = 0; c < 3; ++c) {
            const double d = double(a.rgba[p * 4 + c]) - double(b.rgba[p * 4 + c]);
            sum += d * d;
        }
        count += 3;
    }
    if (count == 0) return 0.0;
    if (sum == 0.0) return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(255.0 * 255.0 / (sum / double(count)));
}

}  // namespace envmap::test

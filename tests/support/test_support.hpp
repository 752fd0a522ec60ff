// Helpers shared by the test suites: scratch folders, random cube maps written in any layout,
// and image comparison.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "core/cubemap.hpp"
#include "core/image.hpp"

namespace envmap::test {

// A fresh folder under the system temp dir, removed with everything in it when it goes.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::string& path() const { return path_; }
    std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

// Every texel a random colour (deterministic for a seed).
Image random_image(int width, int height, std::uint32_t seed);
CubeMap random_cube_map(int size, std::uint32_t seed);
// A random normal map that bumps clearly but stays a plausible one: tangent x and y within about
// +-0.3 of 0, z towards the outside. Much stronger bumps turn the mirror into noise, where the
// slightest difference in a lookup direction decides the colour.
Image random_normal_map(int width, int height, std::uint32_t seed);

// Writes the faces as PNGs named by `layout`, undoing the layout's row flip so that loading the
// folder gives `cube_map` back.
void write_cube_map(const std::string& folder, const CubeMapLayout& layout, const CubeMap& cube_map);

void write_file(const std::string& path, const std::string& bytes);
std::string read_file_or_die(const std::string& path);

// Peak signal-to-noise ratio over the RGB of the pixels where mask is non-zero (all if empty).
// Returns +infinity for identical images.
double psnr(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask = {});

}  // namespace envmap::test

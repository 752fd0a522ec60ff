// The core's data that the course page needs before its wasm is there, written out at build time
// (src/web/CMakeLists.txt runs this with node and puts the JSON into the page's head): the first
// cube-map layout's face names and the image extensions, in the core's order. web/main.js checks
// nothing against copies of these: the page has no copy but this one, made from the C++.
#include <cstdio>

#include "core/cubemap.hpp"

int main() {
    std::printf("{\"firstLayout\":[");
    for (int face = 0; face < envmap::kFaceCount; ++face)
        std::printf("%s\"%s\"", face ? "," : "", envmap::kCubeMapLayouts[0].stems[face]);
    std::printf("],\"extensions\":[");
    for (std::size_t i = 0; i < envmap::kImageExtensions.size(); ++i)
        std::printf("%s\"%s\"", i ? "," : "", envmap::kImageExtensions[i]);
    std::printf("]}\n");
    return 0;
}

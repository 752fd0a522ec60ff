// envmap-compare-textures: checks that freshly generated textures match the committed ones.
//
//   envmap-compare-textures GENERATED_DIR COMMITTED_DIR
//
// For every file under GENERATED_DIR (recursively) ending in .png, .jpg or .jpeg, the file of the
// same relative path under COMMITTED_DIR must exist and decode (stb_image) to the same size,
// channel count and pixels: every channel equal for PNG, within 2 for JPEG (so that small libm
// differences between machines, which move a few JPEG coefficients, are tolerated).
// Exit status 0 when everything matches, 1 on any mismatch, 2 on bad usage.

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wtype-limits"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#endif
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#include <stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace {

namespace fs = std::filesystem;

struct Decoded {
    int w = 0, h = 0, channels = 0;
    std::vector<unsigned char> pixels;
    std::string error;
};

Decoded decode(const fs::path& p) {
    Decoded d;
    unsigned char* data = stbi_load(p.string().c_str(), &d.w, &d.h, &d.channels, 0);
    if (!data) {
        d.error = stbi_failure_reason() ? stbi_failure_reason() : "unknown error";
        return d;
    }
    d.pixels.assign(data, data + static_cast<size_t>(d.w) * d.h * d.channels);
    stbi_image_free(data);
    return d;
}

std::string lower_extension(const fs::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: envmap-compare-textures GENERATED_DIR COMMITTED_DIR\n");
        return 2;
    }
    const fs::path generated = argv[1], committed = argv[2];
    std::error_code ec;
    if (!fs::is_directory(generated, ec) || !fs::is_directory(committed, ec)) {
        std::fprintf(stderr, "envmap-compare-textures: both arguments must be directories\n");
        return 2;
    }

    std::vector<fs::path> files;
    for (fs::recursive_directory_iterator it(generated, ec), end; !ec && it != end; it.increment(ec)) {
        if (!it->is_regular_file()) continue;
        const std::string e = lower_extension(it->path());
        if (e == ".png" || e == ".jpg" || e == ".jpeg") files.push_back(fs::relative(it->path(), generated));
    }
    if (ec) {
        std::fprintf(stderr, "envmap-compare-textures: cannot list %s: %s\n", generated.string().c_str(),
                     ec.message().c_str());
        return 1;
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) {
        std::fprintf(stderr, "envmap-compare-textures: no images found under %s\n", generated.string().c_str());
        return 1;
    }

    int failures = 0;
    for (const fs::path& rel : files) {
        const bool jpeg = lower_extension(rel) != ".png";
        const int limit = jpeg ? 2 : 0;
        const std::string name = rel.generic_string();
        const Decoded a = decode(generated / rel);
        const Decoded b = decode(committed / rel);
        if (!a.error.empty() || !b.error.empty()) {
            std::printf("FAIL %-16s cannot decode: %s%s\n", name.c_str(),
                        !a.error.empty() ? ("generated: " + a.error + " ").c_str() : "",
                        !b.error.empty() ? ("committed: " + b.error).c_str() : "");
            ++failures;
            continue;
        }
        if (a.w != b.w || a.h != b.h || a.channels != b.channels) {
            std::printf("FAIL %-16s generated %dx%dx%d, committed %dx%dx%d\n", name.c_str(), a.w, a.h,
                        a.channels, b.w, b.h, b.channels);
            ++failures;
            continue;
        }
        int maxDiff = 0;
        size_t over = 0;
        for (size_t i = 0; i < a.pixels.size(); ++i) {
            const int diff = std::abs(static_cast<int>(a.pixels[i]) - static_cast<int>(b.pixels[i]));
            maxDiff = std::max(maxDiff, diff);
            if (diff > limit) ++over;
        }
        const bool ok = maxDiff <= limit;
        std::printf("%s %-16s %dx%dx%d  max channel difference %d (limit %d)", ok ? "ok  " : "FAIL", name.c_str(),
                    a.w, a.h, a.channels, maxDiff, limit);
        if (!ok) std::printf(", %zu values over the limit", over);
        std::printf("\n");
        if (!ok) ++failures;
    }
    std::printf("%zu files compared, %d mismatched\n", files.size(), failures);
    return failures == 0 ? 0 : 1;
}

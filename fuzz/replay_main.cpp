// Replays inputs through a fuzz target without libFuzzer, so that every native build (gcc or
// clang, sanitized or not) runs the kept crash inputs as ordinary tests:
//   fuzz_images_replay FILE_OR_FOLDER...
// Exits 0 when every input ran; a broken check aborts, as it would under the fuzzer.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

bool replay(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) return std::fprintf(stderr, "cannot read %s\n", path.c_str()), false;
    const std::vector<char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    std::printf("%s (%zu bytes)\n", path.c_str(), bytes.size());
    std::fflush(stdout);
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    int count = 0;
    bool all_read = true;
    for (int i = 1; i < argc; ++i) {
        std::vector<std::filesystem::path> paths;
        if (std::filesystem::is_directory(argv[i])) {
            for (const auto& entry : std::filesystem::directory_iterator(argv[i]))
                if (entry.is_regular_file()) paths.push_back(entry.path());
        } else {
            paths.push_back(argv[i]);
        }
        for (const auto& path : paths) {
            all_read = replay(path) && all_read;
            ++count;
        }
    }
    if (!all_read || count == 0) return std::fprintf(stderr, "%s\n", count ? "an input was unreadable" : "no inputs"), 1;
    std::printf("%d inputs ran\n", count);
    return 0;
}

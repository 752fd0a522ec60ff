// An installed copy of the programs, as a packager or a TA gets it: `cmake --install` into a scratch
// prefix, the prefix then moved somewhere else, and the installed envmap-render run from an
// unrelated folder. It must find its shaders and textures beside itself (PREFIX/share/envmap), with
// no path of the source or build tree inside it, and draw what the golden images show.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "native/files.hpp"
#include "support/process.hpp"
#include "support/test_support.hpp"

namespace envmap {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

// The variables that would point a program at other data: unset in every child.
const test::Environment kNoOverrides = {{"ENVMAP_DATA_DIR", std::nullopt}, {"ENVMAP_SHADER_DIR", std::nullopt}};

test::Completed run_in(const std::vector<std::string>& argv, const std::string& cwd, const std::string& scratch) {
    test::Process::Options options;
    options.cwd = cwd;
    options.env = kNoOverrides;
    options.stdout_path = scratch + "/out.txt";
    options.stderr_path = scratch + "/err.txt";
    return test::Process(argv, options).finish(test::Seconds(60));
}

class Installed : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        scratch_ = new TempDir;
        const std::string staged = scratch_->file("staged");
        const test::Completed install =
            test::run({ENVMAP_CMAKE, "--install", ENVMAP_BUILD_DIR, "--prefix", staged}, scratch_->path(),
                      test::Seconds(60));
        ASSERT_EQ(install.status, 0) << install.out << install.err;
        // Moved after installing: nothing may depend on where it was put.
        fs::create_directories(scratch_->file("moved"));
        fs::rename(staged, prefix());
        fs::create_directories(scratch_->file("elsewhere"));
    }
    static void TearDownTestSuite() { delete scratch_, scratch_ = nullptr; }
    static std::string prefix() { return scratch_->file("moved/envmap"); }
    static inline TempDir* scratch_ = nullptr;
};

TEST_F(Installed, ThePrograms_TheShadersAndTheTexturesAreInPlace) {
    for (const char* file : {"bin/envmap-render", "bin/envmap", "share/envmap/shaders/envmap.vert",
                             "share/envmap/shaders/envmap.frag", "share/envmap/textures/sky/posx.jpg",
                             "share/envmap/textures/debug/negz.png", "share/envmap/textures/normalmap.png"})
        EXPECT_TRUE(fs::is_regular_file(prefix() + "/" + file)) << file;
}

// In the programs' constant data, that is: a build with debug information names its source files
// in the debug sections, which the programs never read.
TEST_F(Installed, NoPathOfTheSourceOrBuildTreeIsInsideThePrograms) {
#if defined(__SANITIZE_ADDRESS__)
    // The sanitizers put every source file's path into the constant data, for their reports; the
    // plain build is the one that ships, and the one this checks.
    GTEST_SKIP() << "a sanitizer build names its source files in its constant data";
#endif
    for (const char* program : {"bin/envmap-render", "bin/envmap"}) {
        const std::string rodata = scratch_->file("rodata.bin");
        const test::Completed extracted =
            test::run({"objcopy", "-O", "binary", "--only-section=.rodata", prefix() + "/" + program, rodata},
                      scratch_->path());
        ASSERT_EQ(extracted.status, 0) << extracted.err;
        Result<std::string> bytes = read_file(rodata);
        ASSERT_TRUE(bytes) << bytes.error();
        ASSERT_GT(bytes->size(), 1000u) << "no constant data in " << program;
        ASSERT_NE(bytes->find("sphere subdivision level"), std::string::npos) << "not the constant data of " << program;
        EXPECT_EQ(bytes->find(ENVMAP_SOURCE_DIR), std::string::npos) << program << " holds " << ENVMAP_SOURCE_DIR;
        EXPECT_EQ(bytes->find(ENVMAP_BUILD_DIR), std::string::npos) << program << " holds " << ENVMAP_BUILD_DIR;
    }
}

TEST_F(Installed, EnvmapRenderDrawsTheGoldenPicturesFromAnotherFolder) {
    for (int part = 1; part <= 4; ++part) {
        const std::string output = scratch_->file("elsewhere/part" + std::to_string(part) + ".png");
        const test::Completed rendered =
            run_in({prefix() + "/bin/envmap-render", "--part", std::to_string(part), "--size", "256x256",
                    "--eye=1.2,0.8,2.5", "--output", output},
                   scratch_->file("elsewhere"), scratch_->path());
        ASSERT_EQ(rendered.status, 0) << rendered.err;
        Result<Image> actual = load_image(output);
        ASSERT_TRUE(actual) << actual.error();
        Result<Image> golden =
            load_image(std::string(ENVMAP_TEST_DIR) + "/render/golden/part" + std::to_string(part) + ".png");
        ASSERT_TRUE(golden) << golden.error();
        // The golden images' own tolerance (tests/render): part 4's normal map filters coarsely.
        EXPECT_GE(test::psnr(*actual, *golden), part == 4 ? 30.0 : 45.0) << "part " << part;
    }
}

TEST_F(Installed, AMissingDataFolderIsNamed) {
    const std::string bare = scratch_->file("bare");
    fs::create_directories(bare + "/bin");
    fs::copy_file(prefix() + "/bin/envmap-render", bare + "/bin/envmap-render");
    const test::Completed rendered =
        run_in({bare + "/bin/envmap-render", "--part", "1", "--output", scratch_->file("bare.png")}, bare,
               scratch_->path());
    EXPECT_EQ(rendered.status, 3);
    EXPECT_NE(rendered.err.find(bare + "/share/envmap/textures/sky: no such folder"), std::string::npos)
        << rendered.err;
    EXPECT_FALSE(fs::exists(scratch_->file("bare.png")));
}

TEST_F(Installed, TheDesktopProgramStartsItsHelpAnywhere) {
    const test::Completed help = run_in({prefix() + "/bin/envmap", "--help"}, scratch_->file("elsewhere"),
                                        scratch_->path());
    EXPECT_EQ(help.status, 0) << help.err;
    EXPECT_NE(help.out.find("--screenshot"), std::string::npos) << help.out;
}

}  // namespace
}  // namespace envmap

// Cube-map folders: the four layouts are found in GL face order with any of the image extensions,
// the course layout is flipped back on load, and every broken folder gets a message that names the
// file and says what is wrong.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "native/files.hpp"
#include "core/cubemap.hpp"
#include "core/image_bytes.hpp"
#include "core/text_matchers.hpp"
#include "support/test_support.hpp"

namespace envmap {
namespace {

using test::TempDir;

const char* const kGlOrder[kFaceCount] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

// Writes a face in the format that `extension` names (PNG exactly, JPEG lossily).
void write_face(const std::string& path, const std::string& extension, const Image& image) {
    test::write_file(path, extension == ".png" ? test::png_of(image) : test::jpeg_file(image));
}

bool same_pixels(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.rgba == b.rgba;
}

TEST(CubeMapLayouts, AreTheFourOfTheIssueInGlOrder) {
    ASSERT_EQ(kCubeMapLayouts.size(), 4u);
    const std::array<std::array<std::string, kFaceCount>, 4> expected = {{
        {"posx", "negx", "posy", "negy", "posz", "negz"},
        {"px", "nx", "py", "ny", "pz", "nz"},
        {"right", "left", "top", "bottom", "front", "back"},
        {"cm_left", "cm_right", "cm_top", "cm_bottom", "cm_back", "cm_front"},
    }};
    for (int l = 0; l < 4; ++l)
        for (int i = 0; i < kFaceCount; ++i) EXPECT_EQ(kCubeMapLayouts[l].stems[i], expected[l][i]) << l << " " << i;
    EXPECT_FALSE(kCubeMapLayouts[0].flip_rows);
    EXPECT_FALSE(kCubeMapLayouts[1].flip_rows);
    EXPECT_FALSE(kCubeMapLayouts[2].flip_rows);
    EXPECT_TRUE(kCubeMapLayouts[3].flip_rows) << "the course uploads with UNPACK_FLIP_Y_WEBGL";
    for (int i = 0; i < kFaceCount; ++i) EXPECT_STREQ(face_label(Face(i)), kGlOrder[i]);
}

TEST(FindCubeMapFiles, FindsEveryLayoutInGlOrderWithEveryExtension) {
    for (const CubeMapLayout& layout : kCubeMapLayouts) {
        for (const char* extension : {".png", ".jpg", ".jpeg"}) {
            SCOPED_TRACE(std::string(layout.name) + " " + extension);
            TempDir dir;
            for (int i = 0; i < kFaceCount; ++i)
                write_face(dir.file(std::string(layout.stems[i]) + extension), extension, test::random_image(4, 4, i));
            Result<CubeMapFiles> files = find_cube_map_files(dir.path());
            ASSERT_TRUE(files) << files.error();
            EXPECT_EQ(files->layout, &layout);
            for (int i = 0; i < kFaceCount; ++i)
                EXPECT_EQ(std::filesystem::path(files->paths[i]),
                          std::filesystem::path(dir.file(std::string(layout.stems[i]) + extension)))
                    << kGlOrder[i];
        }
    }
}

TEST(FindCubeMapFiles, AcceptsMixedExtensionsAndPrefersPng) {
    TempDir dir;
    const CubeMapLayout& layout = kCubeMapLayouts[0];
    const char* extensions[kFaceCount] = {".png", ".jpg", ".jpeg", ".png", ".jpg", ".jpeg"};
    for (int i = 0; i < kFaceCount; ++i)
        write_face(dir.file(std::string(layout.stems[i]) + extensions[i]), extensions[i], test::random_image(4, 4, i));
    write_face(dir.file("posx.jpg"), ".jpg", test::random_image(4, 4, 9));  // beside posx.png
    Result<CubeMapFiles> files = find_cube_map_files(dir.path());
    ASSERT_TRUE(files) << files.error();
    for (int i = 0; i < kFaceCount; ++i)
        EXPECT_EQ(std::filesystem::path(files->paths[i]).filename().string(),
                  std::string(layout.stems[i]) + extensions[i]);
}

TEST(FindCubeMapFiles, IgnoresOtherFilesAndPicksTheCompleteLayout) {
    TempDir dir;
    const CubeMap cube = test::random_cube_map(4, 3);
    test::write_cube_map(dir.path(), kCubeMapLayouts[2], cube);  // right/left/...
    // Stray files: a readme, and a few faces of another layout that is not complete.
    test::write_file(dir.file("readme.txt"), "faces by us");
    test::write_file(dir.file("px.png"), test::png_of(cube.faces[0]));
    test::write_file(dir.file("nx.png"), test::png_of(cube.faces[1]));
    Result<CubeMapFiles> files = find_cube_map_files(dir.path());
    ASSERT_TRUE(files) << files.error();
    EXPECT_EQ(files->layout, &kCubeMapLayouts[2]);
}

TEST(LoadCubeMap, ReturnsTheFacesOfEveryLayoutFlippedBackForTheCourse) {
    const CubeMap cube = test::random_cube_map(8, 42);
    for (const CubeMapLayout& layout : kCubeMapLayouts) {
        SCOPED_TRACE(layout.name);
        TempDir dir;
        test::write_cube_map(dir.path(), layout, cube);
        Result<CubeMap> loaded = load_cube_map(dir.path());
        ASSERT_TRUE(loaded) << loaded.error();
        EXPECT_EQ(loaded->size(), 8);
        for (int i = 0; i < kFaceCount; ++i) EXPECT_TRUE(same_pixels(loaded->faces[i], cube.faces[i])) << kGlOrder[i];
    }
}

TEST(LoadCubeMap, FlipsTheCourseFilesAndNotTheOthers) {
    // The same files on disk, once under standard names and once under the course's names.
    const CubeMap files_on_disk = test::random_cube_map(8, 5);
    TempDir standard, course;
    for (int i = 0; i < kFaceCount; ++i) {
        test::write_file(standard.file(std::string(kCubeMapLayouts[0].stems[i]) + ".png"),
                         test::png_of(files_on_disk.faces[i]));
        test::write_file(course.file(std::string(kCubeMapLayouts[3].stems[i]) + ".png"),
                         test::png_of(files_on_disk.faces[i]));
    }
    Result<CubeMap> a = load_cube_map(standard.path()), b = load_cube_map(course.path());
    ASSERT_TRUE(a) << a.error();
    ASSERT_TRUE(b) << b.error();
    for (int i = 0; i < kFaceCount; ++i) {
        EXPECT_TRUE(same_pixels(a->faces[i], files_on_disk.faces[i])) << kGlOrder[i];
        Image flipped = files_on_disk.faces[i];
        flip_rows(flipped);
        EXPECT_TRUE(same_pixels(b->faces[i], flipped)) << kGlOrder[i];
        // Row 0 of the loaded course face is the file's last row.
        EXPECT_TRUE(std::equal(b->faces[i].rgba.begin(), b->faces[i].rgba.begin() + 8 * 4,
                               files_on_disk.faces[i].rgba.end() - 8 * 4));
    }
}

TEST(LoadCubeMap, ReadsJpegFaces) {
    TempDir dir;
    for (int i = 0; i < kFaceCount; ++i) {
        const std::uint8_t level = std::uint8_t(40 * i + 20);
        write_face(dir.file(std::string(kCubeMapLayouts[1].stems[i]) + ".jpg"), ".jpg",
                   solid_image(16, 16, level, std::uint8_t(255 - level), 128));
    }
    Result<CubeMap> loaded = load_cube_map(dir.path());
    ASSERT_TRUE(loaded) << loaded.error();
    for (int i = 0; i < kFaceCount; ++i) {
        const int level = 40 * i + 20;
        const Image& face = loaded->faces[i];
        ASSERT_EQ(face.width, 16);
        for (std::size_t p = 0; p < face.rgba.size(); p += 4) {
            ASSERT_NEAR(face.rgba[p], level, 3) << kGlOrder[i];
            ASSERT_NEAR(face.rgba[p + 1], 255 - level, 3) << kGlOrder[i];
            ASSERT_NEAR(face.rgba[p + 2], 128, 3) << kGlOrder[i];
            ASSERT_EQ(face.rgba[p + 3], 255) << kGlOrder[i];
        }
    }
}

// --- Broken folders: each message names the file (or folder) and says what is wrong. ---

TEST(CubeMapErrors, MissingFolder) {
    TempDir dir;
    const std::string folder = dir.file("no-such-sky");
    Result<CubeMap> loaded = load_cube_map(folder);
    ASSERT_FALSE(loaded);
    EXPECT_CONTAINS(loaded.error(), folder);
    EXPECT_CONTAINS(loaded.error(), "no such folder");
}

TEST(CubeMapErrors, FileInsteadOfFolder) {
    // A file is taken as a one-file environment (environment.hpp); a square image is none.
    TempDir dir;
    test::write_file(dir.file("sky.png"), test::png_of(test::random_image(4, 4, 1)));
    Result<CubeMap> loaded = load_cube_map(dir.file("sky.png"));
    ASSERT_FALSE(loaded);
    EXPECT_CONTAINS(loaded.error(), dir.file("sky.png"));
    EXPECT_CONTAINS(loaded.error(), "4x4 is not the shape of an environment");
    test::write_file(dir.file("sky.txt"), "no image");
    loaded = load_cube_map(dir.file("sky.txt"));
    ASSERT_FALSE(loaded);
    EXPECT_CONTAINS(loaded.error(), dir.file("sky.txt") + ": not a PNG, JPEG or Radiance .hdr image");
}

TEST(CubeMapErrors, MissingFaceNamesTheFaceAndTheLayoutsLookedFor) {
    const CubeMap cube = test::random_cube_map(4, 8);
    for (const CubeMapLayout& layout : kCubeMapLayouts) {
        for (int missing = 0; missing < kFaceCount; ++missing) {
            SCOPED_TRACE(std::string(layout.name) + " without " + layout.stems[missing]);
            TempDir dir;
            test::write_cube_map(dir.path(), layout, cube);
            std::filesystem::remove(dir.file(std::string(layout.stems[missing]) + ".png"));
            Result<CubeMap> loaded = load_cube_map(dir.path());
            ASSERT_FALSE(loaded);
            const std::string& message = loaded.error();
            EXPECT_CONTAINS(message, dir.path());
            EXPECT_CONTAINS(message, std::string("face ") + layout.stems[missing] + " (" + kGlOrder[missing] +
                                         ") is missing");
            EXPECT_CONTAINS(message, "found 5 of 6");
            for (const CubeMapLayout& other : kCubeMapLayouts)
                for (const char* stem : other.stems) EXPECT_CONTAINS(message, stem);
            EXPECT_CONTAINS(message, ".jpeg");
            EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
        }
    }
}

TEST(CubeMapErrors, EmptyFolderListsTheLayoutsLookedFor) {
    TempDir dir;
    test::write_file(dir.file("sky.hdr"), "not ours");
    Result<CubeMap> loaded = load_cube_map(dir.path());
    ASSERT_FALSE(loaded);
    EXPECT_CONTAINS(loaded.error(), dir.path());
    EXPECT_CONTAINS(loaded.error(), "no cube map faces found");
    EXPECT_CONTAINS(loaded.error(), "posx negx posy negy posz negz");
    EXPECT_CONTAINS(loaded.error(), "cm_left cm_right cm_top cm_bottom cm_back cm_front");
}

// A posx/negx folder of good random faces with one face replaced by `bytes`.
std::string folder_with_bad_face(const TempDir& dir, int face, const std::string& bytes) {
    test::write_cube_map(dir.path(), kCubeMapLayouts[0], test::random_cube_map(8, 21));
    const std::string path = dir.file(std::string(kCubeMapLayouts[0].stems[face]) + ".png");
    test::write_file(path, bytes);
    return path;
}

void expect_face_error(int face, const std::string& bytes, std::initializer_list<std::string> needles) {
    TempDir dir;
    const std::string path = folder_with_bad_face(dir, face, bytes);
    Result<CubeMap> loaded = load_cube_map(dir.path());
    ASSERT_FALSE(loaded);
    EXPECT_CONTAINS(loaded.error(), path) << "names the file";
    for (const std::string& needle : needles) EXPECT_CONTAINS(loaded.error(), needle);
    EXPECT_EQ(loaded.error().find('\n'), std::string::npos) << "one line";
}

TEST(CubeMapErrors, UndecodableFace) {
    // Keep the chunk structure, spoil the compressed data.
    const std::string garbage(40, '\x5a');
    const std::string png = test::kPngSignature + test::png_ihdr(8, 8, 8, 6) + test::png_chunk("IDAT", garbage) +
          test::png_chunk("IEND", "");
    expect_face_error(2, png, {"cannot decode"});
}

TEST(CubeMapErrors, TruncatedFaces) {
    const std::string png = test::png_of(test::random_image(8, 8, 1));
    expect_face_error(3, png.substr(0, png.size() / 2), {"truncated PNG"});
    const std::string jpeg = test::jpeg_file(test::random_image(8, 8, 1));
    expect_face_error(4, jpeg.substr(0, jpeg.size() / 2), {"truncated JPEG"});
}

TEST(CubeMapErrors, NonSquareFace) {
    expect_face_error(1, test::png_of(test::random_image(8, 6, 1)), {"8x6", "square"});
}

TEST(CubeMapErrors, FacesOfDifferentSizes) {
    TempDir dir;
    const std::string path = folder_with_bad_face(dir, 5, test::png_of(test::random_image(16, 16, 1)));
    Result<CubeMap> loaded = load_cube_map(dir.path());
    ASSERT_FALSE(loaded);
    EXPECT_CONTAINS(loaded.error(), path);
    EXPECT_CONTAINS(loaded.error(), "16x16");
    EXPECT_CONTAINS(loaded.error(), dir.file("posx.png") + " is 8x8");
    EXPECT_CONTAINS(loaded.error(), "same size");
}

TEST(CubeMapErrors, AbsurdHeader) {
    expect_face_error(0, test::png_claiming(100000, 100000), {"100000x100000", "limit"});
}

TEST(CubeMapErrors, NonImageFace) {
    expect_face_error(2, "P3\n2 2\n255\n0 0 0 255 255 255 0 0 0 255 255 255\n", {"not a PNG, JPEG or Radiance .hdr"});
}

TEST(CubeMapErrors, EmptyFace) { expect_face_error(4, "", {"empty file"}); }

TEST(ValidateFaces, NamesTheOffendingFace) {
    std::array<ImageInfo, kFaceCount> faces;
    std::array<std::string, kFaceCount> names;
    for (int i = 0; i < kFaceCount; ++i) {
        faces[i] = {4, 4};
        names[i] = kGlOrder[i] + std::string(".png");
    }
    EXPECT_TRUE(validate_faces(faces, names));
    faces[3] = {4, 5};
    Status status = validate_faces(faces, names);
    ASSERT_FALSE(status);
    EXPECT_CONTAINS(status.error(), "-Y.png: 4x5, but cube map faces must be square");
    faces[3] = {2, 2};
    status = validate_faces(faces, names);
    ASSERT_FALSE(status);
    EXPECT_CONTAINS(status.error(), "-Y.png: 2x2, but +X.png is 4x4");
}

}  // namespace
}  // namespace envmap

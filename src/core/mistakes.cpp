#include "mistakes.hpp"

#include <cstdio>
#include <utility>

#include <glm/matrix.hpp>

namespace envmap {
namespace {

constexpr int kAllParts = (1 << 1) | (1 << 2) | (1 << 3) | (1 << 4) | (1 << 5);
constexpr int kWithBackground = kAllParts & ~(1 << 1);
constexpr int part_bit(Part part) { return 1 << int(part); }
constexpr int kMirrors = part_bit(Part::Mirror) | part_bit(Part::BumpMirror);

std::vector<Mistake> make_catalogue() {
    std::vector<Mistake> catalogue = {
        {"normal-lookup", "the mirror was looked up with its normal instead of the reflected eye ray",
         "a mirror looks up reflect(p_w - e, n): the ray from the eye, reflected about the normal",
         MistakeKind::Shader, kMirrors, Part::Sphere, 3},
        {"eye-reversed", "the eye ray was taken as e - p instead of p - e",
         "the incident ray runs from the eye to the surface: i = p_w - e", MistakeKind::Shader, kMirrors, Part::Sphere, 1},
        {"reflect-arguments-swapped", "reflect's arguments were swapped: reflect(n, i)",
         "GLSL's reflect(I, N) takes the incident ray first, then the normal", MistakeKind::Shader, kMirrors,
         Part::Sphere, 2},
        {"normal-map-not-rotated", "the normal map's 2c - 1 was used as the world normal, not rotated to the sphere",
         "the normal map holds tangent-space normals: rotate_to_normal(n, 2c - 1) turns them to world space",
         MistakeKind::Shader, part_bit(Part::BumpMirror), Part::Sphere, 4},
        {"normal-map-not-decoded", "the normal map's colour c was rotated instead of 2c - 1",
         "a normal map stores 0.5 + 0.5 n: decode it with 2c - 1 before rotating it", MistakeKind::Shader,
         part_bit(Part::BumpMirror), Part::Sphere, 5},
        {"view-not-inverted", "the background's M_tex was built with V instead of its inverse",
         "M_tex = [(V^-1)3x3 0; 0 0] * P^-1: invert the view's rotation (for lookAt, its transpose) first",
         MistakeKind::Description, kWithBackground},
        {"x-faces-swapped", "+X and -X are exchanged (the course's cm_left and cm_right)",
         "the course's +X face is cm_left.png and -X is cm_right.png: check the order of the six files",
         MistakeKind::CubeMap, kAllParts},
        {"faces-not-flipped", "every face is upside down: the course's faces uploaded without UNPACK_FLIP_Y_WEBGL",
         "call gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, true) before the faces' texImage2D", MistakeKind::CubeMap,
         kAllParts},
        {"flipped-vertically", "the picture is upside down: its rows were saved as readPixels gives them, bottom first",
         "flip the rows before writing the file, or save the canvas (toBlob) in the task that drew it",
         MistakeKind::Picture, kAllParts},
    };
    static const char* const kPartIds[] = {"", "part-1", "part-2", "part-3", "part-4", "part-5"};
    static const char* const kPartLines[] = {"", "the picture is part 1's (the sphere alone, looked up with its normal)",
                                             "the picture is part 2's (the sphere looked up with its normal, and the background)",
                                             "the picture is part 3's (the mirror sphere)",
                                             "the picture is part 4's (the bump-mapped mirror)",
                                             "the picture is part 5's (the glass sphere)"};
    for (int shown = 1; shown <= kPartCount; ++shown)
        catalogue.push_back({kPartIds[shown], kPartLines[shown],
                             "check that the program draws the part being checked (--part, or the page's part)",
                             MistakeKind::Frame, kAllParts & ~(1 << shown), Part(shown)});
    return catalogue;
}

}  // namespace

const std::vector<Mistake>& mistake_catalogue() {
    static const std::vector<Mistake> catalogue = make_catalogue();
    return catalogue;
}

std::vector<const Mistake*> mistakes_for(Part part) {
    std::vector<const Mistake*> list;
    for (const Mistake& mistake : mistake_catalogue())
        if (mistake.parts & part_bit(part)) list.push_back(&mistake);
    return list;
}

const Mistake* find_mistake(const std::string& id) {
    for (const Mistake& mistake : mistake_catalogue())
        if (id == mistake.id) return &mistake;
    return nullptr;
}

Frame mistake_frame(const Mistake& mistake, const Frame& frame) {
    Frame changed = frame;
    if (mistake.kind == MistakeKind::Frame) changed.part = mistake.shown;
    return changed;
}

void change_description(const Mistake& mistake, DrawDescription& description) {
    if (mistake.kind != MistakeKind::Description) return;
    // view-not-inverted: the view's own rotation where its inverse belongs.
    DrawUniforms& u = description.uniforms;
    glm::mat4 rotation(0.0f);
    const glm::mat3 view_rotation(u.view);
    for (int column = 0; column < 3; ++column) rotation[column] = glm::vec4(view_rotation[column], 0.0f);
    u.texture_matrix = rotation * glm::inverse(u.projection);
}

CubeMap mistake_cube_map(const Mistake& mistake, const CubeMap& cube_map) {
    CubeMap changed = cube_map;
    if (mistake.kind != MistakeKind::CubeMap) return changed;
    if (std::string(mistake.id) == "x-faces-swapped") std::swap(changed.faces[0], changed.faces[1]);
    else
        for (Image& face : changed.faces) flip_rows(face);  // faces-not-flipped
    return changed;
}

void change_picture(const Mistake& mistake, Image& picture) {
    if (mistake.kind == MistakeKind::Picture) flip_rows(picture);  // flipped-vertically
}

std::string mistake_shader(const Mistake& mistake, const std::string& envmap_frag, const std::string& mistakes_frag) {
    // envmap.frag up to its own main(): its declarations and helpers, then mistakes.frag's main(),
    // counted from its own second line as source string 1 (a driver's message says "1:LINE").
    const std::size_t main_at = envmap_frag.find("\nvoid main()");
    const std::size_t first_line = mistakes_frag.find('\n');
    if (main_at == std::string::npos || first_line == std::string::npos) return {};
    return envmap_frag.substr(0, main_at + 1) + "#define MISTAKE " + std::to_string(mistake.shader) + "\n#line 2 1\n" +
           mistakes_frag.substr(first_line + 1);
}

const VariantScore* likely_mistake(const std::vector<VariantScore>& scores, double reference_psnr, double min_psnr) {
    constexpr double kTie = 0.05;  // dB: closer than this, the earlier variant is named
    const VariantScore* best = nullptr;
    for (const VariantScore& score : scores)
        if (!best || score.psnr > best->psnr + kTie) best = &score;
    if (!best || best->psnr < min_psnr || best->psnr <= reference_psnr) return nullptr;
    return best;
}

std::string likely_mistake_line(const VariantScore* likely) {
    if (!likely) return "likely mistake: none known";
    char figure[32];
    std::snprintf(figure, sizeof figure, " (%.1f dB)", likely->psnr);
    return std::string("likely mistake: ") + likely->mistake->id + ": " + likely->mistake->what + figure;
}

}  // namespace envmap

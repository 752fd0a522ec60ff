#include "mistakes.hpp"

#include <iterator>
#include <utility>

#include <glm/matrix.hpp>

namespace envmap {
namespace {

constexpr int kAllParts = (1 << 1) | (1 << 2) | (1 << 3) | (1 << 4) | (1 << 5) | (1 << 6);
constexpr int kWithBackground = kAllParts & ~(1 << 1);
constexpr int part_bit(Part part) { return 1 << int(part); }
constexpr int kMirrors = part_bit(Part::Mirror) | part_bit(Part::BumpMirror);

std::vector<Mistake> make_catalogue() {
    std::vector<Mistake> catalogue = {
        {"normal-lookup", MistakeKind::Shader, kMirrors, Part::Sphere, 3},
        {"eye-reversed", MistakeKind::Shader, kMirrors, Part::Sphere, 1},
        {"reflect-arguments-swapped", MistakeKind::Shader, kMirrors, Part::Sphere, 2},
        {"normal-map-not-rotated", MistakeKind::Shader, part_bit(Part::BumpMirror), Part::Sphere, 4},
        {"normal-map-not-decoded", MistakeKind::Shader, part_bit(Part::BumpMirror), Part::Sphere, 5},
        {"view-not-inverted", MistakeKind::Description, kWithBackground},
        {"x-faces-swapped", MistakeKind::CubeMap, kAllParts},
        {"faces-not-flipped", MistakeKind::CubeMap, kAllParts},
        {"flipped-vertically", MistakeKind::Picture, kAllParts},
    };
    // Another part's picture: one of the course's four or the glass (part 6's ball, lit, is not a
    // picture a student makes by mistake for another part).
    static const char* const kPartIds[] = {"", "part-1", "part-2", "part-3", "part-4", "part-5"};
    for (int shown = 1; shown < int(std::size(kPartIds)); ++shown)
        catalogue.push_back({kPartIds[shown], MistakeKind::Frame, kAllParts & ~(1 << shown), Part(shown)});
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

FaceChange mistake_faces(const Mistake& mistake) {
    FaceChange change;
    if (mistake.kind != MistakeKind::CubeMap) return change;
    if (std::string(mistake.id) == "x-faces-swapped") std::swap(change.source[0], change.source[1]);
    else change.flip = true;  // faces-not-flipped
    return change;
}

CubeMap mistake_cube_map(const Mistake& mistake, const CubeMap& cube_map) {
    const FaceChange change = mistake_faces(mistake);
    CubeMap changed = cube_map;
    for (int face = 0; face < kFaceCount; ++face) {
        changed.faces[face] = cube_map.faces[change.source[face]];
        if (change.flip) flip_rows(changed.faces[face]);
    }
    return changed;
}

bool flips_picture(const Mistake& mistake) { return mistake.kind == MistakeKind::Picture; }  // flipped-vertically

void change_picture(const Mistake& mistake, Image& picture) {
    if (flips_picture(mistake)) flip_rows(picture);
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

}  // namespace envmap

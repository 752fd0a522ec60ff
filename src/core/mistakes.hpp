// The mistakes students make in the week-7 exercises, by name: each is a variant of the reference
// picture that a renderer can draw, so that a picture which differs from the reference can be told
// what it most likely got wrong (envmap-render --compare). Platform-free: the variants are changes
// of the frame, of its description, of the cube map, or of the finished picture; the shell draws them.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "cubemap.hpp"
#include "draw.hpp"
#include "frame.hpp"
#include "image.hpp"

namespace envmap {

// What a variant changes.
enum class MistakeKind {
    Picture,      // the finished picture (rows flipped)
    CubeMap,      // the faces the program was given
    Frame,        // the frame: another part's picture
    Description,  // a uniform of the draws (a matrix built wrongly)
    Shader,       // the look-up: shaders/mistakes.frag with MISTAKE = Mistake::shader
};

struct Mistake {
    const char* id;  // "x-faces-swapped"
    MistakeKind kind;
    int parts;         // a bit (1 << part) for each part it can happen in
    Part shown = Part::Sphere;  // MistakeKind::Frame: the part whose picture it draws
    int shader = 0;             // MistakeKind::Shader: mistakes.frag's MISTAKE_<ID> (the id upper-cased)
};

// The catalogue, in the order a tie is decided: a mistake that belongs to the part checked comes
// before "part-N" (part 3 looked up with the normal is part 2's picture: it is named normal-lookup).
const std::vector<Mistake>& mistake_catalogue();
// The mistakes that can happen in `part`, in the catalogue's order.
std::vector<const Mistake*> mistakes_for(Part part);
const Mistake* find_mistake(const std::string& id);

// The variant's inputs: the frame to describe (Frame), the description's change (Description), the
// faces (CubeMap: GL order, as the renderer takes them), the picture (Picture, in place), and for a
// Shader mistake the fragment shader: envmap.frag's declarations and helpers (all before its main),
// MISTAKE defined, then mistakes.frag's main ("" if either text lacks its parts).
Frame mistake_frame(const Mistake& mistake, const Frame& frame);
void change_description(const Mistake& mistake, DrawDescription& description);
// A CubeMap mistake's faces: face i (GL order) of the variant is face source[i] of the cube map,
// its rows flipped where `flip` (no change for the other kinds). mistake_cube_map applies it to
// pixels; the page, whose faces are the browser's images, uploads by it.
struct FaceChange {
    std::array<int, kFaceCount> source{0, 1, 2, 3, 4, 5};
    bool flip = false;
};
FaceChange mistake_faces(const Mistake& mistake);
CubeMap mistake_cube_map(const Mistake& mistake, const CubeMap& cube_map);
void change_picture(const Mistake& mistake, Image& picture);
// change_picture's one change, for a shell that changes the picture itself: its rows upside down.
bool flips_picture(const Mistake& mistake);
std::string mistake_shader(const Mistake& mistake, const std::string& envmap_frag, const std::string& mistakes_frag);

// A variant's score against the student's picture: PSNR over the compared pixels.
struct VariantScore {
    const Mistake* mistake = nullptr;
    double psnr = 0.0;
};
// The likely mistake: the variant nearest the picture, when it scores at least `min_psnr` and more
// than the reference did (`reference_psnr`); ties (within 0.05 dB) go to the earlier in `scores`.
// nullptr when none is that near: "none known".
const VariantScore* likely_mistake(const std::vector<VariantScore>& scores, double reference_psnr, double min_psnr);

// The words, apart from the catalogue (core/mistake_texts.cpp), so that what only draws and scores
// the variants (the course page's first module) does not carry them: what the picture shows was
// done, in one line, and where to look.
struct MistakeText {
    const char* what;
    const char* hint;
};
MistakeText mistake_text(const Mistake& mistake);
// "likely mistake: x-faces-swapped: +X and -X are exchanged ... (41.3 dB)" or "likely mistake: none known".
std::string likely_mistake_line(const VariantScore* likely);

}  // namespace envmap

#include <cstdio>
#include <cstring>

#include "mistakes.hpp"

namespace envmap {

MistakeText mistake_text(const Mistake& mistake) {
    static const struct {
        const char* id;
        MistakeText text;
    } kTexts[] = {
        {"normal-lookup", {"the mirror was looked up with its normal instead of the reflected eye ray",
                           "a mirror looks up reflect(p_w - e, n): the ray from the eye, reflected about the normal"}},
        {"eye-reversed", {"the eye ray was taken as e - p instead of p - e",
                          "the incident ray runs from the eye to the surface: i = p_w - e"}},
        {"reflect-arguments-swapped", {"reflect's arguments were swapped: reflect(n, i)",
                                       "GLSL's reflect(I, N) takes the incident ray first, then the normal"}},
        {"normal-map-not-rotated",
         {"the normal map's 2c - 1 was used as the world normal, not rotated to the sphere",
          "the normal map holds tangent-space normals: rotate_to_normal(n, 2c - 1) turns them to world space"}},
        {"normal-map-not-decoded", {"the normal map's colour c was rotated instead of 2c - 1",
                                    "a normal map stores 0.5 + 0.5 n: decode it with 2c - 1 before rotating it"}},
        {"view-not-inverted",
         {"the background's M_tex was built with V instead of its inverse",
          "M_tex = [(V^-1)3x3 0; 0 0] * P^-1: invert the view's rotation (for lookAt, its transpose) first"}},
        {"x-faces-swapped", {"+X and -X are exchanged (the course's cm_left and cm_right)",
                             "the course's +X face is cm_left.png and -X is cm_right.png: check the order of the six files"}},
        {"faces-not-flipped", {"every face is upside down: the course's faces uploaded without UNPACK_FLIP_Y_WEBGL",
                               "call gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, true) before the faces' texImage2D"}},
        {"flipped-vertically",
         {"the picture is upside down: its rows were saved as readPixels gives them, bottom first",
          "flip the rows before writing the file, or save the canvas (toBlob) in the task that drew it"}},
    };
    for (const auto& entry : kTexts)
        if (std::strcmp(entry.id, mistake.id) == 0) return entry.text;
    static const char* const kPartLines[] = {"", "the picture is part 1's (the sphere alone, looked up with its normal)",
                                             "the picture is part 2's (the sphere looked up with its normal, and the background)",
                                             "the picture is part 3's (the mirror sphere)",
                                             "the picture is part 4's (the bump-mapped mirror)",
                                             "the picture is part 5's (the glass sphere)"};
    if (mistake.kind == MistakeKind::Frame)
        return {kPartLines[int(mistake.shown)],
                "check that the program draws the part being checked (--part, or the page's part)"};
    return {"", ""};
}

std::string likely_mistake_line(const VariantScore* likely) {
    if (!likely) return "likely mistake: none known";
    char figure[32];
    std::snprintf(figure, sizeof figure, " (%.1f dB)", likely->psnr);
    return std::string("likely mistake: ") + likely->mistake->id + ": " + mistake_text(*likely->mistake).what + figure;
}

}  // namespace envmap

// The picture of a named mistake (core/mistakes.hpp), drawn the same way by every shell that
// checks pictures: envmap-render --compare and the course page's "Check your own solution".
#pragma once

#include <optional>
#include <utility>

#include "core/mistakes.hpp"
#include "core/result.hpp"
#include "gl/renderer.hpp"

namespace envmap {

// Draws the variant of `mistake` of `frame`: the frame it changes, described by `files` (the
// renderer of the shader files) and changed as the mistake says, drawn by `files` or, for a faces
// or look-up mistake, by a renderer the shell makes, and the finished picture changed. The shell:
//   Result<Image> shell.draw(Renderer&, const DrawDescription&)  draws at the frame's size, reads back
//   Result<Renderer*> shell.renderer_for(const Mistake&)         CubeMap: the files' shaders with
//       mistake_faces' faces; Shader: mistake_shader's program with the faces; both with the normal map
// nullopt where the mistake cannot be drawn in this view (a look-up mistake of a tone-mapped or
// debug view: mistakes.frag draws the course's own look only).
template <class Shell>
Result<std::optional<Image>> draw_mistake_variant(const Mistake& mistake, const Frame& frame, Renderer& files, Shell& shell) {
    DrawDescription description = files.describe(mistake_frame(mistake, frame));
    change_description(mistake, description);
    Renderer* renderer = &files;
    if (mistake.kind == MistakeKind::Shader || mistake.kind == MistakeKind::CubeMap) {
        if (mistake.kind == MistakeKind::Shader && !description.draws[kSphereDraw].plain) return std::optional<Image>{};
        Result<Renderer*> own = shell.renderer_for(mistake);
        if (!own) return Error{own.error()};
        renderer = *own;
    }
    Result<Image> picture = shell.draw(*renderer, description);
    if (!picture) return Error{picture.error()};
    Image changed = std::move(picture).value();
    change_picture(mistake, changed);
    return std::optional<Image>(std::move(changed));
}

}  // namespace envmap

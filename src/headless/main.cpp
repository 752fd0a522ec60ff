// envmap-render: draws one part of week 7 into a PNG, with no display and no GPU.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "context.hpp"
#include "core/compare.hpp"
#include "core/exit.hpp"
#include "core/face_files.hpp"
#include "core/mistakes.hpp"
#include "gl/mistake_variant.hpp"
#include "core/options.hpp"
#include "gl/renderer.hpp"
#include "native/assets.hpp"
#include "native/files.hpp"

using namespace envmap;

namespace {

int fail(int status, const std::string& message) {
    std::fprintf(stderr, "envmap-render: %s\n", message.c_str());
    return status;
}

void print_usage() {
    std::printf("Usage: envmap-render --part N [options] --output FILE.png\n"
                "       envmap-render --part N [options] --compare IMAGE.png [--diff DIFF.png] [--min-psnr DB]\n"
                "       envmap-render --part N [options] --compare DIR [--report FILE.csv] [--min-psnr DB]\n"
                "Renders one exercise of week 7 (environment and normal mapping) without a display.\n\n"
                "%s"
                "  --backend NAME       which backend draws: osmesa (default) or egl (EGL surfaceless);\n"
                "                       on the course page backend=webgl2 (default) or webgpu\n"
                "  --output FILE.png    where to write the picture (required unless --compare is given)\n"
                "  --compare IMAGE.png  check a picture of the same view (PNG or JPEG, the size of --size)\n"
                "                       against this render, and print one line: the PSNR over R, G, B,\n"
                "                       the share of pixels more than %d levels off in a channel, and\n"
                "                       \"matches\" or \"differs\". Pixels within %g px of the sphere's\n"
                "                       silhouette are left out (meshes differ there); alpha is ignored.\n"
                "                       When it differs, a second line names the likely mistake (the\n"
                "                       nearest of the known ones, drawn as variants) or \"none known\"\n"
                "  --compare DIR        check every .png, .jpg and .jpeg in DIR, in name order: each\n"
                "                       picture's lines begin with its name\n"
                "  --report FILE.csv    with --compare: write file,psnr_db,off_percent,verdict,likely_mistake\n"
                "                       a row per picture (verdict matches, differs or error)\n"
                "  --diff DIFF.png      with --compare: write a heat map of the differences, black where\n"
                "                       the pictures agree, red, yellow, white from %d levels off; the\n"
                "                       band left out is dim grey\n"
                "  --min-psnr DB        with --compare: the PSNR a match needs, %g to %g (default %g;\n"
                "                       %g for part 4, whose bumps make the normal map's filtering show)\n"
                "  --export-faces DIR   write the environment (--cubemap) as six face files in DIR and\n"
                "                       exit: PNG, or .hdr for HDR environments, for your own program\n"
                "  --layout L           with --export-faces: course (cm_left.png ... cm_front.png, upside\n"
                "                       down, as the course's code loads them with UNPACK_FLIP_Y; default),\n"
                "                       posx, px or right\n"
                "  --help               this text\n\n"
                "Exit status: 0 done (with --compare: matches; DIR: all match), 1 differs (--compare; DIR: any\n"
                "picture differs or cannot be read), 2 bad option,\n"
                "3 bad input file (or a picture to compare of another size), 4 no GL context, 5 render failed.\n",
                scene_options_help().c_str(), kOffLevels, kSilhouetteBand, kDifferenceMapWhite, kMinPsnrLowest,
                kMinPsnrHighest, kDefaultMinPsnr, kBumpMirrorMinPsnr);
}

// --export-faces DIR: the environment's six faces as files of `layout` in DIR (made if missing), for
// a student's own program; nothing is rendered.
int export_faces(const SceneOptions& scene, const std::string& folder, const std::string& layout_name) {
    const CubeMapLayout* layout = layout_named(layout_name);
    if (!layout)
        return fail(kExitBadOption, "--layout: expected " + std::string(kLayoutNames) + ", got \"" + layout_name + "\"");
    Result<CubeMap> cube_map = load_cube_map(scene.cubemap.empty() ? default_cubemap_dir() : scene.cubemap);
    if (!cube_map) return fail(kExitBadInput, cube_map.error());
    Result<std::array<FaceFile, kFaceCount>> files = face_files(*cube_map, *layout);
    if (!files) return fail(kExitBadInput, files.error());
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error || !std::filesystem::is_directory(folder))
        return fail(kExitBadInput, folder + ": cannot make the folder (" + (error ? error.message() : "not a folder") + ")");
    std::string names;
    for (const FaceFile& file : *files) {
        if (Status written = write_file(folder + "/" + file.name, file.bytes); !written)
            return fail(kExitBadInput, written.error());
        names += (names.empty() ? "" : " ") + file.name;
    }
    std::printf("envmap-render: %s: %s (%dx%d, the %s layout%s)\n", folder.c_str(), names.c_str(), cube_map->size(),
                cube_map->size(), layout_name.c_str(), layout->flip_rows ? ", upside down: load them with UNPACK_FLIP_Y" : "");
    return kExitOk;
}


// What every picture of a run is compared with, each made once when first needed: the pixels
// compared (the mask), the reference at the view's level and at the levels a student's sphere may
// have (kFairSubdivisions), and the variant of each named mistake that can happen in the view's part
// (core/mistakes.hpp).
class References {
public:
    References(Renderer& renderer, const Frame& frame, const SceneTextures& textures, const ShaderSources& shaders)
        : renderer_(renderer), frame_(frame), textures_(textures), shaders_(shaders), mask_(comparison_mask(frame)) {}

    const std::vector<std::uint8_t>& mask() const { return mask_; }

    // The reference at `level`, kept for the run.
    Result<const Image*> at_level(int level) {
        if (auto kept = levels_.find(level); kept != levels_.end()) return &kept->second;
        Frame coarser = frame_;
        coarser.subdivisions = level;
        Result<Image> drawn = draw(renderer_.describe(coarser));
        if (!drawn) return Error{drawn.error()};
        return &levels_.emplace(level, std::move(drawn).value()).first->second;
    }

    Result<const std::vector<std::pair<const Mistake*, Image>>*> variants() {
        if (drawn_variants_) return &variants_;
        for (const Mistake* mistake : mistakes_for(frame_.part)) {
            Result<std::optional<Image>> drawn = draw_mistake_variant(*mistake, frame_, renderer_, *this);
            if (!drawn) return Error{drawn.error()};
            if (*drawn) variants_.emplace_back(mistake, std::move(**drawn));
        }
        own_.reset();
        drawn_variants_ = true;
        return &variants_;
    }

    // For draw_mistake_variant (gl/mistake_variant.hpp): a description drawn and read back, and a
    // renderer of a faces or look-up mistake (one at a time).
    Result<Image> draw(Renderer& renderer, const DrawDescription& description) {
        if (Status prepared = renderer.prepare(description); !prepared) return Error{prepared.error()};
        renderer.draw(description);
        return read_pixels(frame_.width, frame_.height);
    }
    Result<Renderer*> renderer_for(const Mistake& mistake) {
        ShaderSources sources = shaders_;
        if (mistake.kind == MistakeKind::Shader) {
            if (mistakes_frag_.empty()) {
                Result<std::string> text = read_file(shader_dir() + "/mistakes.frag");
                if (!text) return Error{text.error()};
                mistakes_frag_ = std::move(text).value();
            }
            sources.fragment = {shader_dir() + "/mistakes.frag (" + mistake.id + ")",
                                mistake_shader(mistake, shaders_.fragment.text, mistakes_frag_)};
            sources.own_files = false;  // a variant may leave a uniform unused (normal-lookup: u_eye)
        }
        own_.reset();
        Result<Renderer> renderer = Renderer::create(sources, frame_);
        if (!renderer) return Error{renderer.error()};
        if (mistake.kind == MistakeKind::CubeMap) renderer->set_cube_map(mistake_cube_map(mistake, textures_.cube_map));
        else renderer->set_cube_map(textures_.cube_map);
        renderer->set_normal_map(textures_.normal_map);
        own_.emplace(std::move(renderer).value());
        return &*own_;
    }

private:
    Result<Image> draw(const DrawDescription& description) { return draw(renderer_, description); }

    Renderer& renderer_;
    const Frame& frame_;
    const SceneTextures& textures_;
    const ShaderSources& shaders_;
    const std::vector<std::uint8_t> mask_;
    std::string mistakes_frag_;
    std::map<int, Image> levels_;
    std::vector<std::pair<const Mistake*, Image>> variants_;
    std::optional<Renderer> own_;  // renderer_for's
    bool drawn_variants_ = false;
};

// One picture checked: its comparison with the nearest reference, that reference (kept by
// References), and when it differs the likely mistake (none: "none known").
struct Checked {
    Comparison comparison;
    const Image* reference = nullptr;
    std::optional<VariantScore> likely;
};

Result<Checked> check_picture(References& references, const Image& picture, const std::string& name, double min_psnr,
                              int subdivisions) {
    Result<const Image*> reference = references.at_level(subdivisions);
    if (!reference) return Error{reference.error()};
    Result<Comparison> comparison = compare_pictures(**reference, picture, references.mask(), name, min_psnr);
    if (!comparison) return Error{comparison.error()};
    Checked checked{*comparison, *reference, std::nullopt};
    // Differs at the view's level: the reference at the levels a student's sphere may have instead.
    for (int level : kFairSubdivisions) {
        if (checked.comparison.matches || level == subdivisions) continue;
        Result<const Image*> other = references.at_level(level);
        if (!other) return Error{other.error()};
        Result<Comparison> closer = compare_pictures(**other, picture, references.mask(), name, min_psnr);
        if (closer && closer->psnr > checked.comparison.psnr) {
            checked.comparison = *closer;
            checked.comparison.subdivisions = level;
            checked.reference = *other;
        }
    }
    if (checked.comparison.matches) return checked;
    Result<const std::vector<std::pair<const Mistake*, Image>>*> variants = references.variants();
    if (!variants) return Error{variants.error()};
    std::vector<VariantScore> scores;
    for (const auto& [mistake, variant] : **variants) {
        Result<Comparison> score = compare_pictures(variant, picture, references.mask(), name, min_psnr);
        if (score) scores.push_back({mistake, score->psnr});
    }
    if (const VariantScore* likely = likely_mistake(scores, checked.comparison.psnr, min_psnr)) checked.likely = *likely;
    return checked;
}

// The lines of one checked picture: the comparison, and when it differs the likely mistake.
std::string checked_lines(const Checked& checked, const std::string& prefix) {
    std::string lines = prefix + comparison_line(checked.comparison) + "\n";
    if (!checked.comparison.matches)
        lines += prefix + likely_mistake_line(checked.likely ? &*checked.likely : nullptr) + "\n";
    return lines;
}

// A --report field: quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

// A plain number for --report: "inf" where the pictures agree exactly, else two decimals.
std::string csv_number(double value) {
    if (value > 1e300) return "inf";
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", value);
    return text;
}

// The --report row of one picture: its figures, or "error" when it could not be checked.
std::string report_row(const std::string& name, const Result<Checked>& checked) {
    if (!checked) return csv_field(name) + ",,,error,\n";
    const Comparison& c = checked->comparison;
    return csv_field(name) + "," + csv_number(c.psnr) + "," + csv_number(100.0 * c.off_share) + "," +
           (c.matches ? "matches" : "differs") + "," + (c.matches ? "" : checked->likely ? checked->likely->mistake->id : "none") +
           "\n";
}

bool is_picture_name(const std::string& name) {
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    for (const char* extension : {".png", ".jpg", ".jpeg"}) {
        const std::size_t length = std::char_traits<char>::length(extension);
        if (lower.size() > length && lower.compare(lower.size() - length, length, extension) == 0) return true;
    }
    return false;
}

}  // namespace

int main(int argc, char** argv) {
    Result<std::vector<Argument>> arguments = split_arguments(argc, argv, {"--help"});
    if (!arguments) return fail(kExitBadOption, arguments.error());

    SceneOptions scene;
    std::string output;
    std::string compare, diff, report;  // --compare, --diff, --report
    std::string export_dir, layout_name;  // --export-faces, --layout
    double min_psnr = 0.0;  // --min-psnr, or the part's default
    bool min_psnr_given = false;
    Backend backend = Backend::OSMesa;
    for (const Argument& argument : *arguments) {
        if (argument.name == "help") return print_usage(), kExitOk;
        Result<bool> applied = apply_scene_option(argument, scene);
        if (!applied) return fail(kExitBadOption, applied.error());
        if (*applied) continue;
        if (argument.name == "output") {
            if (!argument.has_value) return fail(kExitBadOption, "--output: missing value (the PNG file to write)");
            output = argument.value;
        } else if (argument.name == "compare" || argument.name == "diff" || argument.name == "report") {
            if (!argument.has_value) return fail(kExitBadOption, "--" + argument.name + ": missing value");
            if (argument.value.empty()) return fail(kExitBadOption, "--" + argument.name + ": empty path");
            (argument.name == "compare" ? compare : argument.name == "diff" ? diff : report) = argument.value;
        } else if (argument.name == "min-psnr") {
            if (!argument.has_value) return fail(kExitBadOption, "--min-psnr: missing value");
            Result<double> parsed = parse_min_psnr(argument.value);
            if (!parsed) return fail(kExitBadOption, "--min-psnr: " + parsed.error());
            min_psnr = *parsed;
            min_psnr_given = true;
        } else if (argument.name == "export-faces" || argument.name == "layout") {
            if (!argument.has_value || argument.value.empty())
                return fail(kExitBadOption, "--" + argument.name + ": missing value");
            (argument.name == "layout" ? layout_name : export_dir) = argument.value;
        } else if (argument.name == "backend") {
            if (argument.value != "osmesa" && argument.value != "egl")
                return fail(kExitBadOption, "--backend: expected osmesa or egl, got \"" + argument.value + "\"");
            backend = argument.value == "egl" ? Backend::Egl : Backend::OSMesa;
        } else {
            return fail(kExitBadOption, "--" + argument.name + ": unknown option (see --help)");
        }
    }
    if (!layout_name.empty() && export_dir.empty()) return fail(kExitBadOption, "--layout: needs --export-faces DIR");
    if (!export_dir.empty()) {
        if (!output.empty() || !compare.empty())
            return fail(kExitBadOption, "--export-faces: writes the faces and nothing else (leave out --output and --compare)");
        return export_faces(scene, export_dir, layout_name.empty() ? "course" : layout_name);
    }
    if (output.empty() && compare.empty())
        return fail(kExitBadOption, "--output: required (the PNG file to write), unless --compare or --export-faces is given");
    if (compare.empty() && !diff.empty()) return fail(kExitBadOption, "--diff: needs --compare IMAGE.png");
    if (compare.empty() && min_psnr_given) return fail(kExitBadOption, "--min-psnr: needs --compare IMAGE.png");
    if (compare.empty() && !report.empty()) return fail(kExitBadOption, "--report: needs --compare IMAGE.png or DIR");
    const bool folder = !compare.empty() && std::filesystem::is_directory(compare);
    if (folder && !diff.empty()) return fail(kExitBadOption, "--diff: needs --compare IMAGE.png, not a folder (" + compare + ")");
    if (folder && !output.empty())
        return fail(kExitBadOption, "--output: needs --compare IMAGE.png, not a folder (" + compare + ")");
    if (!report.empty() && (report == compare || report == output || report == diff))
        return fail(kExitBadOption, "--report: must not overwrite " + report);
    if (!compare.empty() && (output == compare || diff == compare))
        return fail(kExitBadOption, (output == compare ? "--output" : "--diff") + std::string(": must not overwrite ") +
                                        "the picture to compare, " + compare);
    if (Status valid = validate_scene(scene); !valid) return fail(kExitBadOption, valid.error());

    // The picture to compare is read first: not an image, or not the size of the view, is said
    // before anything is rendered.
    Image picture;
    std::vector<std::string> names;  // --compare DIR: its pictures, in name order
    if (folder) {
        Result<std::vector<std::string>> listed = list_files(compare);
        if (!listed) return fail(kExitBadInput, listed.error());
        for (const std::string& name : *listed)
            if (is_picture_name(name)) names.push_back(name);
        std::sort(names.begin(), names.end());
    } else if (!compare.empty()) {
        Result<Image> loaded = load_image(compare);
        if (!loaded) return fail(kExitBadInput, loaded.error());
        picture = std::move(loaded).value();
        if (Status same = check_picture_size(picture, scene.frame.width, scene.frame.height, compare); !same)
            return fail(kExitBadInput, same.error());
    }

    // Every input is checked before a context is made: bad files fail fast, with no GL involved.
    Result<SceneTextures> textures = load_scene_textures(scene);
    if (!textures) return fail(kExitBadInput, textures.error());
    // A folder with its own room (textures/room/room.txt) sets --room and --probe unless given.
    if (textures->room)
        if (Status room = use_folder_room(scene.frame, *textures->room, scene); !room) return fail(kExitBadOption, room.error());
    Result<ShaderSources> shaders = load_shaders();
    if (!shaders) return fail(kExitBadInput, shaders.error());

    Result<std::unique_ptr<HeadlessContext>> context = HeadlessContext::create(backend);
    if (!context) return fail(kExitNoContext, context.error());
    if (Status fits = check_device_limits(*textures); !fits) return fail(kExitBadInput, fits.error());
    const Frame& frame = scene.frame;
    Result<RenderTarget> target = RenderTarget::create(frame.width, frame.height);
    if (!target) return fail(kExitRenderFailed, target.error());
    target->bind();
    Result<Renderer> renderer = Renderer::create(*shaders, frame);
    if (!renderer) return fail(kExitRenderFailed, renderer.error());
    const CubeMap& environment = environment_of(*textures, frame);
    renderer->set_cube_map(environment);
    renderer->set_normal_map(textures->normal_map);
    // The textures are in: what the frame needs beyond its programs (mipmaps, the glossy map).
    for (const DrawDescription& description : renderer->describe_all(frame)) {
        if (Status prepared = renderer->prepare(description); !prepared) return fail(kExitRenderFailed, prepared.error());
        renderer->draw(description);
    }

    const Image render = read_pixels(frame.width, frame.height);
    if (compare.empty()) {
        if (Status written = write_png(output, render); !written) return fail(kExitBadInput, written.error());
        return kExitOk;
    }

    // Compared before anything is written, so that a failure leaves no file behind.
    const double threshold = min_psnr_given ? min_psnr : default_min_psnr(frame.part);
    References references(*renderer, frame, *textures, *shaders);
    std::string csv = "file,psnr_db,off_percent,verdict,likely_mistake\n";
    auto write_report = [&]() -> Status { return report.empty() ? Status{Ok{}} : write_file(report, csv); };
    if (!folder) {
        Result<Checked> checked = check_picture(references, picture, compare, threshold, frame.subdivisions);
        if (!checked) return fail(kExitBadOption, checked.error());
        if (!output.empty())
            if (Status written = write_png(output, *checked->reference); !written) return fail(kExitBadInput, written.error());
        if (!diff.empty())
            if (Status written = write_png(diff, difference_map(*checked->reference, picture, references.mask())); !written)
                return fail(kExitBadInput, written.error());
        std::printf("%s", checked_lines(*checked, "").c_str());
        csv += report_row(compare, checked);
        if (Status written = write_report(); !written) return fail(kExitBadInput, written.error());
        return checked->comparison.matches ? kExitOk : kExitDiffers;
    }

    // --compare DIR: every picture in name order; one that cannot be read, or is of another size, is
    // that picture's error, and the others go on.
    bool all_match = true;
    for (const std::string& name : names) {
        const std::string path = compare + "/" + name;
        Result<Image> loaded = load_image(path);
        Status same = loaded ? check_picture_size(*loaded, frame.width, frame.height, path) : Status{Error{loaded.error()}};
        Result<Checked> checked = same ? check_picture(references, *loaded, path, threshold, frame.subdivisions)
                                       : Result<Checked>(Error{same.error()});
        all_match = all_match && checked && checked->comparison.matches;
        if (checked) std::printf("%s", checked_lines(*checked, name + ": ").c_str());
        else std::printf("%s: error: %s\n", name.c_str(), checked.error().c_str());
        csv += report_row(name, checked);
    }
    if (Status written = write_report(); !written) return fail(kExitBadInput, written.error());
    return all_match ? kExitOk : kExitDiffers;
}
